#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""ringShearDirections: the ring shear test responds to its coefficients in
the directions physics demands (issue 5, section 3), and its tester obeys
the laws it is built on.

Shears run/calibration/ringShear (test size: 1176 clusters of 4 mm, three
stages at 250, 500 and 1000 Pa; at 5 MPa, directions.RING_SHEAR_MODULUS) with the static friction low and high, the
others at the case's values, and checks:
- more static friction (mu_s,p-p 0.1 against 0.9) gives a higher steady
  shear stress: the mean tau/sigma of stages 2 and 3 (where the servo holds
  the load within 10 %), averaged over two fills a value, rises by more
  than RATIO_GAIN;
- the servo holds the lid's load: the mean normal stress of stages 2 and 3
  within 10 % of its target, of stage 1 within 35 % (after coming down onto
  the loose fill the lid overshoots, then the fill compacts as the shear
  starts: at mu_s,p-p 0.9 one fill's stage-1 mean came out 20 % high,
  2026-12-23), or within two standard errors of the stage's mean where
  these are wider (block means). The stick-slip that swung the load at
  mu_s,p-p 0.9 by +-20 % (2026-12-15) came at a collision sub-step of 0.2
  Rayleigh times, at which that sand's Schulze pre-shear stick-slips too;
  the case takes 0.1 (run/calibration/README.md);
- the torques of the sand on the tester's four walls (the turning floor and
  side walls, the held lid) balance over each stage to within 5 % of the
  lid's: the sand's angular momentum is steady, and every contact's
  reaction reached its wall (Newton's third law).
The threshold is about half the weakest change measured: 0.334 to 0.389
over two fills a value on 2026-12-19 (clusters of 1680 kg/m^3, the bars
on the steel set); with the bars gripping and the shorter sub-step,
0.369 to 0.567 (2026-12-23). A stage's tau scatters by some 20-40 Pa from
run to run (README of run/calibration), hence two fills a value. The test
shears at an inertial number of 0.03-0.04, not quasi-statically (the
Schulze procedure is). tau/sigma uses the measured sigma, so the
tolerance of stages 2-3 is 10 %.

Cohesion is checked by ringShearCohesion.py, on the Schulze procedure:
steady shear of fills of different W compares fills of different
densities (the more cohesive the looser, still compacting when the stages
are read; run/calibration/README.md).
"""
import math
import os
import statistics

import directions as D
import verification as V

OUT = 'postProcessing/lagrangian/sandCloud/'
LOCUS = OUT + 'shear/0/yieldLocus.dat'
WALLS = ('floor', 'inner', 'outer', 'lid')

RATIO_GAIN = 0.025      # tau/sigma of stages 2-3, mu_s,p-p 0.1 -> 0.9
SEEDS = (0, 1)          # fills a value, the gain from their means
LOAD_TOL = (0.35, 0.1, 0.1)
BLOCKS = 5              # blocks of a stage's window for the load's error
TORQUE_TOL = 0.05

DIRECTIONS = [
    ('static friction mu_s,p-p', 'particleParticle/staticFriction',
     0.1, 0.9),
]


def stages(folder):
    """(start, end, sigma, tau) of each stage."""
    return [row[1:5] for row in D.data_lines(os.path.join(folder, LOCUS))]


def stage_rows(folder, wall, t0, t1):
    """Rows of a wall's file over t0 < t <= t1."""
    return [r for r in D.data_lines(
        os.path.join(folder, OUT + 'tester/0/%s.dat' % wall))
        if t0 < r[0] <= t1 + 1e-9]


def stage_means(folder, column, t0, t1):
    """Mean of a column of each wall's file over t0 < t <= t1."""
    means = {}
    for wall in WALLS:
        rows = stage_rows(folder, wall, t0, t1)
        means[wall] = sum(r[column] for r in rows)/len(rows)
    return means


def lid_load_error(folder, t0, t1):
    """Standard error of the lid load's mean over t0 < t <= t1, from the
    means of BLOCKS consecutive blocks (the load's fluctuations are
    correlated over tens of milliseconds)."""
    rows = stage_rows(folder, 'lid', t0, t1)
    n = len(rows)
    blocks = [rows[b*n//BLOCKS:(b + 1)*n//BLOCKS] for b in range(BLOCKS)]
    means = [sum(r[5] for r in block)/len(block) for block in blocks]
    return statistics.stdev(means)/math.sqrt(BLOCKS)


def check_tester(folder, label):
    for k, (t0, t1, sigma, tau) in enumerate(stages(folder)):
        load = stage_means(folder, 5, t0, t1)
        target = stage_means(folder, 6, t0, t1)['lid']
        # Within its tolerance or two standard errors of the stage's mean
        # load, whichever is wider (a sand that slips in bursts swings it)
        se = lid_load_error(folder, t0, t1)
        V.check('%s stage %d lid load [N]' % (label, k + 1), load['lid'],
                target, max(LOAD_TOL[k], 2*se/target))
        # Torques about +y: the lid's axis is its normal, -y
        torque = stage_means(folder, 7, t0, t1)
        lid = -torque['lid']
        total = torque['floor'] + torque['inner'] + torque['outer'] + lid
        V.bound('%s stage %d torque imbalance / lid torque'
                % (label, k + 1), abs(total)/abs(lid), upper=TORQUE_TOL)
        print('    stage %d: sigma %.0f Pa (lid load %.3f N), tau %.1f Pa, '
              'tau/sigma %.3f' % (k + 1, sigma, load['lid'], tau, tau/sigma))


def main():
    folders, options = [], []
    for what, entry, low, high in DIRECTIONS:
        key = entry.split('/')[1]
        for v in (low, high):
            for seed in SEEDS:
                folders.append(D.clone('ringShear', 'ringShearDirections',
                                       '%s-%g-seed%d' % (key, v, seed),
                                       [(entry, v), D.RING_SHEAR_MODULUS]))
                options.append(['-seed', str(seed)])
    D.run_all(folders, 'ringShearDirections', options=options)

    V.header('The tester: servo load and torque balance')
    for f in folders:
        check_tester(f, os.path.basename(f))

    V.header('Directions: steady shear stress from the low to the high value')
    n = len(SEEDS)
    ratio = [sum(sum(s[3]/s[2] for s in stages(f)[1:])/2 for f in group)/n
             for group in (folders[:n], folders[n:2*n])]
    print('tau/sigma of stages 2-3, mean of %d fills: %.3f -> %.3f'
          % (n, ratio[0], ratio[1]))
    V.bound('mu_s,p-p 0.1 -> 0.9: gain of tau/sigma, stages 2-3',
            ratio[1] - ratio[0], lower=RATIO_GAIN)
    for f in folders:
        print('%s: friction angle %.1f deg, cohesion %.0f Pa'
              % (os.path.basename(f),
                 D.header_value(os.path.join(f, LOCUS), 'frictionAngle_deg'),
                 D.header_value(os.path.join(f, LOCUS), 'cohesion_Pa')))
    V.finish()


if __name__ == '__main__':
    main()
