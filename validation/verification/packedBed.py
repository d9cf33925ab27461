#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""A fixed packed bed with air forced through it: pressure drop against the
Ergun equation over a range of superficial speeds.

Case run/verification/packedBed: 3000 spheres of 1 mm on a simple cubic
lattice (bed porosity 1 - pi/6 = 0.476, read back from the solver's alphac),
30 mm deep, held in place, in a slip-walled duct; the air is coupled to the
bed through the ErgunWenYu drag (Ergun's law at alpha_c < 0.8).

Reference (Ergun, Chem. Eng. Prog. 48 (1952) 89):
    dp/L = 150 mu (1-e)^2 U/(e^3 d^2) + 1.75 rho (1-e) U^2/(e^3 d)
with U the superficial speed and e the bed porosity.
- The bed's pressure drop (inlet minus outlet, the whole duct): within
  10 %. The solver's cell-centred coupling smears the bed's two edges over
  about half a cell each, which costs ~3 % here (1 mm cells on a 30 mm bed).
- The pressure gradient inside the bed (from p at two cells 9 mm apart):
  within 1 %: the drag and the air's momentum balance match exactly away
  from the edges.
Five speeds from 0.05 to 1 m/s (particle Reynolds number 3 to 67: viscous to
inertial Ergun regime).

The coarse-grained drag (coarseGrainDrag, grainDiameter 0.25 mm: each 1 mm
sphere stands for 64 grains) at two speeds: the same bed must then drop the
pressure of a bed of 0.25 mm grains at the same porosity (Ergun with
d = 0.25 mm, 16 times the viscous term), to the same tolerances.

The air solved at every second step of the sand (system/controlDict
sandStepsPerAirStep 2) at 0.5 m/s: the same drops, to the same tolerances,
as the air's step then carries the momentum the bed gave it over both of
the sand's steps (half of it if only the last step's were kept).
"""

import os
import verification as V

RHO, NU, D, L = 1.2, 1.5e-5, 1e-3, 0.03
MU = RHO*NU
NX, NY = 5, 60                     # cells across and along the duct
DY = 1e-3                          # cell height [m]


GRAIN = 0.25e-3                    # coarseGrainDrag's grain diameter [m]


def ergun_gradient(u, e, d=D):
    return (150*MU*(1 - e)**2*u/(e**3*d**2)
            + 1.75*RHO*(1 - e)*u*u/(e**3*d))


def cell(i, j, k):
    return i + NX*(j + NY*k)


def main():
    V.header('Packed bed against the Ergun equation')
    measured = []
    runs = [(u, None, 1) for u in (0.05, 0.1, 0.2, 0.5, 1.0)]
    runs += [(u, GRAIN, 1) for u in (0.02, 0.1)]
    runs += [(0.5, None, 2)]
    for u, grain, airSteps in runs:
        d = grain or D
        case = V.clone('packedBed', 'packedBed-%g%s%s'
                       % (u, '-grain%g' % grain if grain else '',
                          '-air%d' % airSteps if airSteps > 1 else ''))
        for entry in ('boundaryField/inlet/value', 'internalField'):
            V.set_entry(case, '0/U', entry, 'uniform (0 %g 0)' % u)
        if airSteps > 1:
            V.header('the air solved every %d steps of the sand' % airSteps)
            V.set_entry(case, 'system/controlDict', 'sandStepsPerAirStep',
                        airSteps)
        if grain:
            V.header('coarseGrainDrag, grains of %g mm in the 1 mm spheres'
                     % (1e3*grain))
            V.set_entry(case, V.CLOUD, 'subModels/particleForces',
                        '{ coarseGrainDrag { alphac alphac; grainDiameter '
                        '%g; } }' % grain)
        V.run(case)
        rows, _ = V.time_series(case, 'surfaceFieldValue.dat',
                                folder='inletPressure')
        dp = RHO*rows[-1][1]                     # outlet p = 0
        alphac = V.internal_field(case, '0.01', 'alphac')
        bed = [a for a in alphac if a < 0.99]
        e = sum(bed)/len(bed)
        V.check('u = %g m/s: bed porosity' % u, e, 1 - 3.141592653589793/6,
                rel_tol=1e-6)
        V.check('  bed pressure drop [Pa], Re_p = %.3g' % (u*d/NU), dp,
                ergun_gradient(u, e, d)*L, rel_tol=0.10)
        if not grain and airSteps == 1:
            measured.append((u, dp))
        p = V.internal_field(case, '0.01', 'p')
        j1, j2 = 15, 24                          # y = 15.5 and 24.5 mm
        grad = RHO*(p[cell(2, j1, 2)] - p[cell(2, j2, 2)])/((j2 - j1)*DY)
        V.check('  pressure gradient inside the bed [Pa/m]', grad,
                ergun_gradient(u, e, d), rel_tol=0.01)
    V.plot(os.path.join(V.BUILD, 'packedBed.png'),
           'Fixed bed of 1 mm spheres: pressure drop against Ergun',
           'superficial air speed [m/s]', 'bed pressure drop [Pa]',
           [('sandShotFoam', measured, 'points'),
            ('Ergun, porosity %.3f' % e,
             [(k/50, ergun_gradient(k/50, e)*L) for k in range(51)],
             'lines')])
    V.finish()


if __name__ == '__main__':
    main()
