#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""The coupled sand shot on run/verification/ventedBox: mass and air volume
balance, restart, serial against two ranks, the hopper-driven shot, the
pressure-driven inlet and vent clogging.

- Mass balance, every step: injected = in domain + retained + escaped to
  1e-12 kg (each counted where it happens: injector, cloud, vents, open
  patches); the injected mass is the massFlowRate table's integral to
  within one lattice layer (the injection is by whole layers). The vents
  are walls: no sand escapes, and sand rests on the floor vent.
- Air volume balance over the shot: the sand entering displaces air, so
  air out of the vents = air in + sand volume in (1 %), and the air's
  continuity holds: out - in = -change of the air volume (1e-6).
- Restart from a written time in the middle of the shot (25 ms) against the
  uninterrupted run, at 100 ms: same particles and injected mass, the same
  sand in the box, resting on the vents to within five particles, and the mean
  chamber pressure of the rest of the shot within 2 %. (DEM trajectories
  are chaotic: round-off in the restart's written fields grows, so
  particle-by-particle equality is not expected.)
- decomposePar + mpirun -np 2 (split through the slot and the floor vent)
  against the serial run: same checks.
- Pressure-driven inlet (shot total pressure 1000 Pa, sand volume fraction
  0.3): the sand's mass flow follows the air through the slot,
  injected + held back at the slot = rho_p 0.3 A_slot integral(u_slot dt)
  within one layer + 3 %; with every vent closed no air and no sand enters.
- Clogging on: sand retained on a vent lowers its open fraction, so the
  chamber pressure during the shot is higher than with clogging off.
- Hopper-driven shot (constant/shotColumn: 0.3 bar over a 0.1 m column):
  the sand and air inflows the log reports equal Ergun's and Beverloo's
  laws evaluated here at the logged hopper and chamber pressures (1e-6);
  the air entering the box through the slot is the column's (1 %); the
  sand injected plus the sand the slot held back (its layers wait while
  the sand below has not moved on) is the logged mass flow's integral
  within one layer; with the floor vent closed the chamber's pressure at
  the slot is higher and less air enters and less sand is driven in than
  with both groups open.
"""

import math
import os
import re
import verification as V

LAYER = 9*2500*math.pi/6*0.002**3           # 9 clusters of 2 mm a layer
PARTICLE = LAYER/9
SHOT = 0.05
CLOUD = V.CLOUD
INJ = 'subModels/injectionModels/shot/'


def mass_rows(case):
    rows, columns = V.time_series(case, 'sandMass.dat')
    names = columns.split()
    return [dict(zip(names, r)) for r in rows]


def mean_pressure(case, t0, t1):
    rows, _ = V.time_series(case, 'chamberPressure.dat')
    sel = [p for t, p in rows if t0 < t <= t1 + 1e-12]
    return sum(sel)/len(sel)


def particles(log):
    return int(log.split('progress:')[-1].split('particles = ')[1]
               .split(',')[0])


def balance(case):
    """Air volume balance of a coupled run (airBalance.dat)."""
    rows, _ = V.time_series(case, 'airBalance.dat')
    dt = rows[1][0] - rows[0][0]
    air_in = sum(r[1] for r in rows)*dt
    air_out = sum(r[2] for r in rows)*dt
    # the first row is after one step: add back that step's net outflow
    volume0 = rows[0][3] + (rows[0][2] - rows[0][1])*dt
    change = rows[-1][3] - volume0
    sand = rows[-1][4]
    print('air in %.5g m^3, out %.5g m^3, air volume change %.5g m^3, sand '
          'volume injected %.5g m^3' % (air_in, air_out, change, sand))
    V.check('air out - air in = sand volume injected [m^3]',
            air_out - air_in, sand, rel_tol=0.01)
    V.check('air out - air in = -change of the air volume [m^3]',
            air_out - air_in, -change, rel_tol=1e-6)


def column_flows(hopper, chamber, d):
    """Ergun's and Beverloo's laws for the column of ventedBox's
    constant/shotColumn (written out here, independent of the solver)."""
    pa, rho, mu = 101325.0, 1.2, 1.2*1.5e-5
    L, phi, dg, rho_g, b = d['length'], d['packing'], d['grainDiameter'], \
        d['grainDensity'], d['slotWidth']
    A = 0.008*0.008
    ph, ps = pa + hopper, pa + chamber
    dpe = max((ph*ph - ps*ps)/(2*ps), 0)
    eps = 1 - phi
    a = 150*mu*phi**2/(eps**3*dg**2)
    bb = 1.75*rho*ps/pa*phi/(eps**3*dg)
    G = dpe/L
    j = (-a + math.sqrt(a*a + 4*bb*G))/(2*bb)
    rho_b = phi*rho_g
    g_eff = 9.81 + dpe/(rho_b*L)
    W = 1.03*rho_b*(A/b)*(b - 1.5*dg)**1.5*math.sqrt(g_eff)
    us = W/(rho_b*A)
    return A*(j + eps*us), W


def held_back(log):
    """The sand the slot held back over the run [kg] (the injection's last
    'Sand held back at the slot' line; its layers waited for the sand below
    them to move on)."""
    found = re.findall(r'Sand held back at the slot\s+= (\S+)', log)
    return float(found[-1]) if found else 0.0


def hopper_checks(case, vents, log):
    d = {k: float(V.get_entry(case, 'constant/shotColumn', 'column/' + k))
         for k in ('length', 'packing', 'grainDiameter', 'grainDensity')}
    d['slotWidth'] = float(V.get_entry(case, 'constant/shotColumn',
                                       'slotWidth'))
    shot, _ = V.time_series(case, 'shot.dat')
    worst_air = worst_sand = 0
    for t, hopper, chamber, air, sand, _ in shot:
        ref_air, ref_sand = column_flows(hopper, chamber, d)
        worst_air = max(worst_air, abs(air - ref_air)/max(ref_air, 1e-30))
        worst_sand = max(worst_sand, abs(sand - ref_sand)/max(ref_sand, 1e-30))
    V.check('%s: logged air inflow against Ergun, largest rel. error'
            % vents, worst_air, 0, abs_tol=1e-6)
    V.check('%s: logged sand inflow against Beverloo, largest rel. error'
            % vents, worst_sand, 0, abs_tol=1e-6)
    dt = shot[1][0] - shot[0][0]
    air_column = sum(r[3] for r in shot)*dt
    air_box, _ = V.time_series(case, 'airBalance.dat')
    air_slot = sum(r[1] for r in air_box)*dt
    V.check('%s: air in through the slot = the column\'s [m^3]' % vents,
            air_slot, air_column, rel_tol=0.01)
    injected = mass_rows(case)[-1]['injected']
    driven = sum(r[4] for r in shot)*dt
    V.check('%s: sand injected + held back = integral of the mass flow [kg]'
            % vents, injected + held_back(log), driven, abs_tol=LAYER)
    V.require('%s: the log states the incompressible check' % vents,
              'incompressible check: largest chamber gauge' in log)
    late = [r[2] for r in shot if r[0] > 0.01]
    return sum(late)/len(late), air_column, injected, driven


def compare(label, case, ref, ref_log, log):
    a, b = mass_rows(case)[-1], mass_rows(ref)[-1]
    V.check('%s: particles at 100 ms' % label, particles(log),
            particles(ref_log), abs_tol=0)
    V.check('%s: sand injected [kg]' % label, a['injected'], b['injected'],
            abs_tol=1e-12)
    V.check('%s: sand in box + retained [kg]' % label,
            a['inDomain'] + a['retained'], b['inDomain'] + b['retained'],
            abs_tol=1e-12)
    # resting sand: the particles within 1 % of a radius of a vent face,
    # which the chaotic packing moves in and out of that band
    for group in ('roof', 'floor'):
        V.check('%s: resting on %s vents [kg]' % (label, group), a[group],
                b[group], abs_tol=5*PARTICLE)
    V.check('%s: mean chamber pressure 25-50 ms [Pa]' % label,
            mean_pressure(case, 0.025, SHOT), mean_pressure(ref, 0.025, SHOT),
            rel_tol=0.02)


def main():
    V.header('Coupled shot: mass balance')
    full = V.clone('ventedBox', 'coupledShot-full')
    full_log = V.run(full)
    rows = mass_rows(full)
    worst = max(abs(r['imbalance']) for r in rows)
    V.check('largest |injected - in box - retained - escaped| [kg]', worst,
            0, abs_tol=1e-12)
    V.check('sand injected [kg] (0.1 kg/s for 50 ms)', rows[-1]['injected'],
            0.1*SHOT, abs_tol=LAYER)
    V.check('particles x particle mass = injected - escaped [kg]',
            particles(full_log)*PARTICLE,
            rows[-1]['injected'] - rows[-1]['escaped'], rel_tol=1e-9)
    print('retained: roof %.4g kg, floor %.4g kg; escaped %.4g kg'
          % (rows[-1]['roof'], rows[-1]['floor'], rows[-1]['escaped']))
    V.check('vents are walls: sand escaped [kg]', rows[-1]['escaped'], 0,
            abs_tol=0)
    # Sinks would hold none: a few particles show the vent is a wall (10-14
    # rest there in the runs of 2026-12-14 to 12-21; the pair order, and
    # with it the pile, changes from run to run)
    V.require('sand rests on the floor vent under the slot',
              rows[-1]['floor'] > 4.5*PARTICLE,
              '%.4g kg' % rows[-1]['floor'])

    V.header('Coupled shot: air volume balance')
    balance(full)

    V.header('Coupled shot: restart at 25 ms against the uninterrupted run')
    part = V.clone('ventedBox', 'coupledShot-restart')
    V.set_entry(part, 'system/controlDict', 'endTime', 0.025)
    V.run(part)
    V.set_entry(part, 'system/controlDict', 'endTime', 0.1)
    rc, restart_log = V.run_solver(part)
    V.require('restarted run ends normally', rc == 0 and 'End' in restart_log)
    compare('restart', part, full, full_log, restart_log)

    V.header('Coupled shot: serial against decomposePar + mpirun -np 2')
    par = V.clone('ventedBox', 'coupledShot-np2')
    par_log = V.run_parallel(par)
    compare('2 ranks', par, full, full_log, par_log)

    V.header('Pressure-driven shot')
    for vents in ('(roof floor)', '()'):
        name = 'open' if vents != '()' else 'closed'
        case = V.clone('ventedBox', 'coupledShot-pressure-' + name)
        V.set_entry(case, '0/p', 'boundaryField/shotSlot',
                    '{ type uniformTotalPressure; '
                    'p0 table ((0 0) (0.005 833.3) (1 833.3)); '
                    'value uniform 0; }')
        V.set_entry(case, '0/U', 'boundaryField/shotSlot',
                    '{ type pressureInletOutletVelocity; '
                    'value uniform (0 0 0); }')
        V.set_entry(case, CLOUD, INJ + 'mode', 'pressureDriven')
        V.set_entry(case, CLOUD, INJ + 'patch', 'shotSlot')
        V.set_entry(case, CLOUD, INJ + 'sandVolumeFraction', 0.3)
        V.set_entry(case, 'constant/ventSettings', 'openGroups', vents)
        V.set_entry(case, 'system/controlDict', 'endTime', SHOT)
        V.run(case)
        injected = mass_rows(case)[-1]['injected']
        held = held_back(open(os.path.join(case, 'log.sandShotFoam')).read())
        slot, _ = V.time_series(case, 'surfaceFieldValue.dat',
                                folder='slotAir')
        dt = slot[1][0] - slot[0][0]
        # the injection of a step uses the slot air speed of the step before
        volume = sum(max(-r[2], 0)*dt for r in slot[:-1])*0.008*0.008
        expected = 2500*0.3*volume
        if name == 'open':
            print('slot air speed at 50 ms %.4g m/s' % -slot[-1][2])
            print('vents open: %.4g kg injected, %.4g kg held back at the '
                  'slot' % (injected, held))
            V.check('vents open: sand injected + held back [kg]',
                    injected + held, expected, abs_tol=LAYER + 0.03*expected)
            V.require('vents open: sand enters', injected > 10*LAYER,
                      '%.4g kg' % injected)
        else:
            V.check('vents closed: sand injected [kg]', injected, 0,
                    abs_tol=LAYER)

    V.header('Vent clogging')
    clog = V.clone('ventedBox', 'coupledShot-clogging')
    V.set_entry(clog, 'constant/ventSettings', 'clogging', 'true')
    V.set_entry(clog, 'system/controlDict', 'endTime', SHOT)
    V.run(clog)
    p_on, p_off = mean_pressure(clog, 0.025, SHOT), mean_pressure(full, 0.025,
                                                                   SHOT)
    V.require('clogging raises the chamber pressure (25-50 ms)',
              p_on > 1.01*p_off, '%.4g Pa > %.4g Pa' % (p_on, p_off))

    V.header('Hopper-driven shot')
    shots = {}
    for vents in ('(roof floor)', '(roof)'):
        case = V.clone('ventedBox', 'coupledShot-hopper-' +
                       vents.strip('()').replace(' ', '-'))
        V.set_entry(case, '0/U', 'boundaryField/shotSlot',
                    '{ type shotInletVelocity; value uniform (0 0 0); }')
        V.set_entry(case, CLOUD, INJ + 'mode', 'hopperPressure')
        V.set_entry(case, 'constant/ventSettings', 'openGroups', vents)
        V.set_entry(case, 'system/controlDict', 'endTime', SHOT)
        log = V.run(case)
        shots[vents] = hopper_checks(case, vents, log)
    both, roof = shots['(roof floor)'], shots['(roof)']
    print('both groups open: chamber at slot %.4g Pa, air %.4g L, sand '
          '%.4g g (driven %.4g g); roof only: %.4g Pa, %.4g L, %.4g g '
          '(driven %.4g g)'
          % (both[0], both[1]*1e3, both[2]*1e3, both[3]*1e3, roof[0],
             roof[1]*1e3, roof[2]*1e3, roof[3]*1e3))
    V.require('floor vent closed: higher chamber pressure at the slot',
              roof[0] > both[0], '%.4g > %.4g Pa' % (roof[0], both[0]))
    V.require('floor vent closed: less air in', roof[1] < both[1],
              '%.5g < %.5g m^3' % (roof[1], both[1]))
    # The column's sand (injected + held back at the slot): in this small
    # box the slot, not the column, limits what enters (4.807 g both)
    V.require('floor vent closed: less sand driven in', roof[3] < both[3],
              '%.5g < %.5g kg' % (roof[3], both[3]))
    V.finish()


if __name__ == '__main__':
    main()
