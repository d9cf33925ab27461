#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""bulkDensity: the clusters' density gives the green sand's bulk density.

Runs the fill test (run/calibration/bulkDensity: 3440 clusters of 4 mm
riddled into a 70 mm steel cup and settled for 0.3 s) for four fills that
differ in the lattice jitter, two at a time, and reads each settled
sand's bulk density in the measuring box inside the bed (the mass of the
clusters whose centres lie in it over its volume, averaged over the last
0.05 s). Checks, against the green sand's measured loose bulk density
(bulkDensity in constant/greenSandCoefficients, the reference):
- the mean over the fills within 2 % of it. A loose cohesive packing
  differs from fill to fill: solid fractions 0.492-0.515 over these four,
  a standard deviation of 2 %, so the mean of four carries about 1 %, and
  a change of the contact law that moves the packing by 0.01 fails (the
  adhesive friction load moved it by 0.015);
- each fill within 4 %, about two standard deviations of a fill;
- the chamber's and the twins' coefficient files carry the same
  bulkDensity and clusterDensity as the fill test's, so that pocket
  masses and the twins' loads are grams of this green sand.
"""
import math
import os
import re

import directions as D
import verification as V

SEEDS = (0, 1, 2, 3)
MEAN_TOL, FILL_TOL = 0.02, 0.04
USERS = [os.path.join(V.ROOT, 'run', 'disamatic')] + [
    os.path.join(D.CASES, c) for c in ('sandPile', 'slump', 'ringShear')]


def value(case, entry):
    return float(V.get_entry(case, D.COEFFS, entry))


def main():
    folders = [D.clone('bulkDensity', 'bulkDensity', 'seed%d' % s)
               for s in SEEDS]
    D.run_all(folders, 'bulkDensity',
              options=[('-seed', str(s)) for s in SEEDS])

    V.header('Fill test: settled bulk density against bulkDensity')
    target = value(folders[0], 'bulkDensity')
    densities = []
    for seed, folder in zip(SEEDS, folders):
        log = os.path.join(folder, 'log.bulkDensity')
        out = open(log).read() if os.path.exists(log) else ''
        m = re.search(r'^bulkDensity: (\S+) kg/m\^3 measured.*solid fraction'
                      r' (\S+), clusterDensity = bulkDensity/phi = (\S+)',
                      out, re.M)
        V.require('fill %d: the fill test ran' % seed,
                  m is not None,
                  out[-2000:] if m is None else '')
        if m:
            print('fill %d: solid fraction %s, rule clusterDensity %s kg/m^3'
                  % (seed, m.group(2), m.group(3)))
            densities.append(float(m.group(1)))
            V.check('fill %d bulk density [kg/m^3]' % seed,
                    densities[-1], target, FILL_TOL)
    if len(densities) == len(SEEDS):
        mean = sum(densities)/len(densities)
        sd = math.sqrt(sum((x - mean)**2 for x in densities)
                       / (len(densities) - 1))
        print('%d fills: mean %.1f kg/m^3, standard deviation of a fill %.1f'
              ' kg/m^3 (%.1f %%)' % (len(densities), mean, sd, 100*sd/mean))
        V.check('mean bulk density of the fills [kg/m^3]', mean, target,
                MEAN_TOL)

    V.header('The chamber and the twins use the same sand')
    cluster = value(folders[0], 'clusterDensity')
    for case in USERS:
        name = os.path.relpath(case, V.ROOT)
        V.check(name + ' bulkDensity [kg/m^3]', value(case, 'bulkDensity'),
                target, 1e-12)
        V.check(name + ' clusterDensity [kg/m^3]',
                value(case, 'clusterDensity'), cluster, 1e-12)
    V.finish()


if __name__ == '__main__':
    main()
