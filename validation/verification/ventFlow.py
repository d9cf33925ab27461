#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""A vent alone: air pushed through it at a known flow gives its law's
pressure drop; a closed vent passes no air.

Case run/verification/ventFlow: a slip-walled duct, air in at a fixed
speed u, out through the vent group "outlet" (patch outletVent, the duct's
full cross-section), and a second group "side" (part of a side wall).
- The pressure in the duct (chamberPressure.dat, volume average) is the
  vent's drop, against dp = A u + B |u| u with A and B computed here from
  the vent's description (slots: A = 12 mu L/(w^2 phi), B = K rho/(2
  phi^2)), or given directly (coefficients); within 1 %.
- With "side" closed its air flow is zero, and the outlet carries
  rho u A_duct; with "outlet" closed and "side" open the air goes out the
  side vent instead.
- Vent plugs (a plug on four faces' corner; one inside a face and one
  across an edge): the open area mapped onto the faces is the plugs' area
  (1 %), and the drop is the law's at the plugs' own speed u A_duct/A_plugs
  (1 %).
"""

import math
import os
import re
import verification as V

RHO, NU = 1.2, 1.5e-5
AREA = 0.02*0.02                 # duct cross-section [m^2]
VENTS = 'constant/ventSettings'


def run_case(name, speed, edits=()):
    case = V.clone('ventFlow', 'ventFlow-' + name)
    V.set_entry(case, '0/U', 'boundaryField/inlet/value',
                'uniform (%g 0 0)' % speed)
    V.set_entry(case, '0/U', 'internalField', 'uniform (%g 0 0)' % speed)
    for entry, value in edits:
        V.set_entry(case, VENTS, entry, value)
    V.run(case)
    p = V.time_series(case, 'chamberPressure.dat')[0][-1][1]
    flow, columns = V.time_series(case, 'ventAirMassFlow.dat')
    groups = columns.split()[1:]
    return p, dict(zip(groups, flow[-1][1:]))


def main():
    V.header('Vent alone: pressure drop against the vent law (1 %)')

    # slots: 10 % open, 0.3 mm wide, 5 mm deep, K = 1.5 (the case's values)
    phi, w, L, K = 0.1, 0.3e-3, 5e-3, 1.5
    A = 12*RHO*NU*L/(w**2*phi)
    B = K*RHO/(2*phi**2)
    for u in (0.5, 2.0, 8.0):
        p, flow = run_case('slots-%g' % u, u)
        V.check('slots vent, u = %g m/s: dp [Pa]' % u, p, A*u + B*u*u,
                rel_tol=0.01)
        V.check('  outlet air flow [kg/s]', flow['outlet'], RHO*u*AREA,
                rel_tol=1e-6)
        V.check('  closed side vent air flow [kg/s]', flow['side'], 0,
                abs_tol=1e-9*RHO*u*AREA)

    # Plugs of the same insert at any position and size (ventPlug): the
    # outlet's 2 x 2 faces of 10 mm pass air only where a plug covers them,
    # at the plug's own speed u_p = u A_duct/A_plugs
    plugCases = {
        # one plug of 8 mm on the faces' common corner (a quarter on each)
        'plug-on-four-faces': {'centre': [(0.1, 0.01, 0.01)],
                               'diameter': [0.008]},
        # one of 3 mm inside a face, one of 6 mm across an edge
        'plugs-in-a-face-and-across-an-edge': {
            'centre': [(0.1, 0.004, 0.005), (0.1, 0.015, 0.01)],
            'diameter': [0.003, 0.006]},
    }
    u = 0.5
    for name, plugs in plugCases.items():
        entries = ' '.join(
            'p%d { centre (%g %g %g); diameter %g; }' % ((k,) + c + (d,))
            for k, (c, d) in enumerate(zip(plugs['centre'],
                                           plugs['diameter'])))
        case = V.clone('ventFlow', 'ventFlow-' + name)
        V.set_entry(case, '0/U', 'boundaryField/inlet/value',
                    'uniform (%g 0 0)' % u)
        V.set_entry(case, '0/U', 'internalField', 'uniform (%g 0 0)' % u)
        V.set_entry(case, VENTS, 'groups/outlet/plugs', '{ %s }' % entries)
        log = V.run(case)
        p = V.time_series(case, 'chamberPressure.dat')[0][-1][1]
        rows, columns = V.time_series(case, 'ventAirMassFlow.dat')
        flow = dict(zip(columns.split()[1:], rows[-1][1:]))
        plugArea = sum(math.pi*d*d/4 for d in plugs['diameter'])
        m = re.search(r'outlet: open, .*open face area (\S+) mm\^2 '
                      r'\((\d+) plugs of (\S+) mm\^2\)', log)
        V.require('%s: the log gives the open area' % name, m is not None)
        V.check('  open face area mapped onto the faces [mm^2]',
                float(m.group(1)), 1e6*plugArea, rel_tol=0.01)
        V.check('  the plugs\' area in the log [mm^2]', float(m.group(3)),
                1e6*plugArea, rel_tol=1e-5)
        up = u*AREA/plugArea
        V.check('  dp [Pa] at the plugs\' speed %.2f m/s' % up, p,
                A*up + B*up*up, rel_tol=0.01)
        V.check('  outlet air flow [kg/s]', flow['outlet'], RHO*u*AREA,
                rel_tol=1e-6)

    # resistance given directly
    res = 'groups/outlet/resistance'
    A, B, u = 500.0, 20.0, 3.0
    p, flow = run_case('coefficients', u, [
        (res, '{ type coefficients; linear %g; quadratic %g; }' % (A, B))])
    V.check('coefficients vent, u = 3 m/s: dp [Pa]', p, A*u + B*u*u,
            rel_tol=0.01)

    # the vent setting swapped: outlet closed, side open
    A, B = 1000.0, 10.0                        # side group's coefficients
    p, flow = run_case('swapped', u, [('openGroups', '(side)')])
    V.check('outlet closed: outlet air flow [kg/s]', flow['outlet'], 0,
            abs_tol=1e-9*RHO*u*AREA)
    V.check('outlet closed: side air flow [kg/s]', flow['side'],
            RHO*u*AREA, rel_tol=1e-6)
    V.check('outlet closed: dp over the side vent [Pa]', p,
            A*(u*AREA/0.05/0.02) + B*(u*AREA/0.05/0.02)**2, rel_tol=0.01)
    V.finish()


if __name__ == '__main__':
    main()
