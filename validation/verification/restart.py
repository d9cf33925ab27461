#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""Restart from a written time (run/verification/obliqueImpact).

The oblique impacts are run once uninterrupted to 0.6 ms and once stopped at
0.2 ms, in the middle of the contacts (they last 0.1-0.33 ms), and restarted
from that written time. The tangential overlap lives in the parcels'
collision records, which are written and read back, so the restarted run
must end where the uninterrupted one ends: final velocities and spins
within 1e-6 relative (the written fields have 10 significant digits).

The same for a load-controlled wall given by formula (an analyticWalls
servo plane, whose position and speed are state kept in the cloud's output
properties): the wall sphere of run/verification/normalImpact hits a
plane that a servo pushes towards it, stopped at 0.1 ms mid-contact and
restarted; the sphere's final velocity and the plane's final position
within 1e-6 relative of the uninterrupted run's.

The same for the rolling spring (rollingModel elasticPlastic on both
contact types), whose torque is a second history of each contact, kept in
a second collision record (collisionHistories.H): a sphere put on top of
another on the plane of run/verification/rolling, a fifth of a radius off
centre, rolls off it; stopped at 20 ms while it rolls over the lower
sphere and restarted. Both spheres' final velocities and spins within 1e-6
relative of the uninterrupted run's, and the spring must have carried a
torque (the spheres' spins differ from those without rolling resistance
by more than 1 %).
"""

import math
import os

import verification as V
import normalImpact


def final_state(case):
    tracks = V.particle_history(case)
    return {k: v[-1] for k, v in tracks.items()}


def run_split(case, interval, stop, end):
    """Run the case to the written time stop (writeInterval interval),
    then restart it from there to end."""
    V.set_entry(case, 'system/controlDict', 'writeInterval', interval)
    V.set_entry(case, 'system/controlDict', 'endTime', stop)
    V.run(case)
    V.set_entry(case, 'system/controlDict', 'startFrom', 'latestTime')
    V.set_entry(case, 'system/controlDict', 'endTime', end)
    rc, log = V.run_solver(case)
    V.require('restarted run ends normally', rc == 0 and 'End' in log)


def main():
    full = V.clone('obliqueImpact', 'restart-full')
    V.run(full)

    part = V.clone('obliqueImpact', 'restart-split')
    run_split(part, 200, 0.0002, 0.0006)

    a, b = final_state(full), final_state(part)
    V.header('Restart at 0.2 ms (mid-contact) against the uninterrupted run')
    V.require('same particles at the end', sorted(a) == sorted(b),
              '%d particles' % len(a))
    worst_u = max(abs(b[k][5] - a[k][5])/abs(a[k][5]) for k in a)
    worst_w = max(abs(b[k][10] - a[k][10])/abs(a[k][10]) for k in a)
    V.check('largest relative difference of U_x', worst_u, 0, abs_tol=1e-6)
    V.check('largest relative difference of spin', worst_w, 0, abs_tol=1e-6)

    V.header('Restart at 0.1 ms (mid-contact) of a servo plane')
    servo = 'servo { load constant 0.05; maxSpeed 0.5; }'
    ends = []
    for name, stop in (('restart-servo-full', None),
                       ('restart-servo-split', 0.0001)):
        case = V.clone('normalImpact', name)
        normalImpact.with_plane(case, 0, 0.6, motion=servo)
        if stop:
            run_split(case, 100, stop, 0.001)
            plane = case + '/postProcessing/lagrangian/sandCloud/tester/%g/' \
                'plane.dat' % stop
        else:
            V.run(case)
            plane = case + '/postProcessing/lagrangian/sandCloud/tester/0/' \
                'plane.dat'
        tracks = V.particle_history(case)
        sphere = tracks[sorted(tracks)[2]][-1]
        with open(plane) as f:
            position = float([l for l in f if not l.startswith('#')][-1]
                             .split()[1])
        ends.append((sphere[5], position))
    (u_full, s_full), (u_split, s_split) = ends
    V.require('the plane moved', abs(s_full) > 1e-5, '%g m' % s_full)
    V.check('wall sphere U_x', u_split, u_full, 1e-6)
    V.check('plane displacement [m]', s_split, s_full, 1e-6)

    V.header('Restart at 20 ms of a sphere rolling off another '
             '(rolling spring)')
    ends = {}
    for name, stop, mur in (('restart-spring-full', None, 0.3),
                            ('restart-spring-split', 0.02, 0.3),
                            ('restart-spring-none', None, 0)):
        case = V.clone('rolling', name)
        stacked_spheres(case, mur)
        V.set_entry(case, 'system/controlDict', 'endTime', 0.05)
        if stop:
            run_split(case, 2000, stop, 0.05)
        else:
            V.run(case)
        ends[name] = final_state(case)
    a, b = ends['restart-spring-full'], ends['restart-spring-split']
    c = ends['restart-spring-none']
    V.require('same particles at the end', sorted(a) == sorted(b) == sorted(c),
              '%d particles' % len(a))
    worst = max(relative(b[k][5:11], a[k][5:11]) for k in a)
    V.check('largest relative difference of U and spin', worst, 0,
            abs_tol=1e-6)
    V.bound('spins without rolling resistance, relative difference',
            max(relative(c[k][8:11], a[k][8:11]) for k in a), lower=0.01)
    V.finish()


def relative(values, reference):
    """Largest difference over the largest reference magnitude."""
    scale = max(abs(r) for r in reference)
    return max(abs(v - r) for v, r in zip(values, reference))/scale


def stacked_spheres(case, mur):
    """Two 2 mm spheres of run/verification/rolling, one on top of the
    other (just touching), a fifth of a radius off centre, no speed; the
    rolling spring on both contact types, mu_r = mur."""
    R = 0.001
    lower = (0.01, R - 5e-7, 0.003)
    upper = (0.01 + 0.2*R, lower[1] + math.sqrt((2*R - 5e-7)**2
                                                 - (0.2*R)**2), 0.003)
    with open(os.path.join(case, 'constant', 'spherePositions'), 'w') as f:
        f.write('FoamFile { version 2.0; format ascii; class vectorField;'
                ' object spherePositions; }\n(\n(%.12g %.12g %.12g)\n'
                '(%.12g %.12g %.12g)\n)\n' % (lower + upper))
    V.set_entry(case, V.CLOUD, 'subModels/injectionModels/sphere/U0',
                '(0 0 0)')
    for contact in (V.PAIR, V.WALL):
        V.set_entry(case, V.CLOUD, contact + 'rollingModel', 'elasticPlastic')
        V.set_entry(case, V.CLOUD, contact + 'rollingResistance', mur)


if __name__ == '__main__':
    main()
