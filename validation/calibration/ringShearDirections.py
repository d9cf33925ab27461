#!/usr/bin/env python3
"""ringShearDirections: the ring shear test responds to its coefficients in
the directions physics demands (issue 5, section 3), and its tester obeys
the laws it is built on.

Shears run/calibration/ringShear (test size: 1176 clusters of 4 mm, three
stages at 250, 500 and 1000 Pa) with one coefficient low and high, the
others at the case's values, and checks:
- more static friction (mu_s,p-p 0.1 against 0.9) gives a higher steady
  shear stress: the mean over the three stages of tau/sigma rises by more
  than RATIO_GAIN;
- more cohesion (W 0 against 0.4 J/m^2) gives a higher steady shear stress
  at the lowest normal stress, by more than TAU_GAIN;
- the servo holds the lid's load: every stage's mean normal stress within
  5 % of its target (a load-controlled test);
- the torques of the sand on the tester's four walls (the turning floor and
  side walls, the held lid) balance over each stage to within 5 % of the
  lid's: the sand's angular momentum is steady, and every contact's
  reaction reached its wall (Newton's third law).
The thresholds are about 3 standard deviations of the difference of two
runs (the scatter from run to run: run/calibration/README.md).
"""
import os

import directions as D
import verification as V

OUT = 'postProcessing/lagrangian/sandCloud/'
LOCUS = OUT + 'shear/0/yieldLocus.dat'
WALLS = ('floor', 'inner', 'outer', 'lid')

RATIO_GAIN = 0.10       # tau/sigma, mu_s,p-p 0.1 -> 0.9
TAU_GAIN = 30.0         # [Pa] at 250 Pa, W 0 -> 0.4
LOAD_TOL = 0.05
TORQUE_TOL = 0.05

DIRECTIONS = [
    ('static friction mu_s,p-p', 'particleParticle/staticFriction',
     0.1, 0.9),
    ('cohesion W [J/m^2]', 'particleParticle/cohesionEnergy', 0.0, 0.4),
]


def stages(folder):
    """(start, end, sigma, tau) of each stage."""
    return [row[1:5] for row in D.data_lines(os.path.join(folder, LOCUS))]


def stage_means(folder, column, t0, t1):
    """Mean of a column of each wall's file over t0 < t <= t1."""
    means = {}
    for wall in WALLS:
        rows = [r for r in D.data_lines(
            os.path.join(folder, OUT + 'tester/0/%s.dat' % wall))
            if t0 < r[0] <= t1 + 1e-9]
        means[wall] = sum(r[column] for r in rows)/len(rows)
    return means


def check_tester(folder, label):
    for k, (t0, t1, sigma, tau) in enumerate(stages(folder)):
        load = stage_means(folder, 5, t0, t1)
        target = stage_means(folder, 6, t0, t1)['lid']
        V.check('%s stage %d lid load [N]' % (label, k + 1), load['lid'],
                target, LOAD_TOL)
        # Torques about +y: the lid's axis is its normal, -y
        torque = stage_means(folder, 7, t0, t1)
        lid = -torque['lid']
        total = torque['floor'] + torque['inner'] + torque['outer'] + lid
        V.bound('%s stage %d torque imbalance / lid torque'
                % (label, k + 1), abs(total)/abs(lid), upper=TORQUE_TOL)
        print('    stage %d: sigma %.0f Pa (lid load %.3f N), tau %.1f Pa, '
              'tau/sigma %.3f' % (k + 1, sigma, load['lid'], tau, tau/sigma))


def main():
    folders = []
    for what, entry, low, high in DIRECTIONS:
        key = entry.split('/')[1]
        folders += [D.clone('ringShear', 'ringShearDirections',
                            '%s-%g' % (key, v), [(entry, v)])
                    for v in (low, high)]
    D.run_all(folders, 'ringShearDirections')

    V.header('The tester: servo load and torque balance')
    for f in folders:
        check_tester(f, os.path.basename(f))

    V.header('Directions: steady shear stress from the low to the high value')
    (f_lo, f_hi, c_lo, c_hi) = folders
    ratio = {f: sum(s[3]/s[2] for s in stages(f))/3 for f in (f_lo, f_hi)}
    V.bound('mu_s,p-p 0.1 -> 0.9: gain of mean tau/sigma',
            ratio[f_hi] - ratio[f_lo], lower=RATIO_GAIN)
    tau = {f: stages(f)[0][3] for f in (c_lo, c_hi)}
    V.bound('W 0 -> 0.4: gain of tau at the lowest stress [Pa]',
            tau[c_hi] - tau[c_lo], lower=TAU_GAIN)
    for f in folders:
        print('%s: friction angle %.1f deg, cohesion %.0f Pa'
              % (os.path.basename(f),
                 D.header_value(os.path.join(f, LOCUS), 'frictionAngle_deg'),
                 D.header_value(os.path.join(f, LOCUS), 'cohesion_Pa')))
    V.finish()


if __name__ == '__main__':
    main()
