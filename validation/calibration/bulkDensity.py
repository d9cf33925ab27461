#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""bulkDensity: the clusters' density gives the green sand's bulk density.

Runs the fill test (run/calibration/bulkDensity: 3440 clusters of 4 mm
riddled into a 70 mm steel cup and settled for 0.3 s) for two fills that
differ in the lattice jitter, and reads the settled sand's bulk density in
the measuring box inside the bed (the mass of the clusters whose centres
lie in it over its volume, averaged over the last 0.05 s). Checks, against
the green sand's measured loose bulk density (bulkDensity in
constant/greenSandCoefficients, the reference):
- each fill's bulk density within 3 % of it (the two fills differ by
  about 2 %, solid fractions 0.516 and 0.526; a 3 % miss is a solid
  fraction off by 0.016, what a change of the contact law does to the
  packing: the adhesive friction load took it from 0.535 to 0.520, so a
  change that needs the rule applied again fails here);
- the chamber's and the twins' coefficient files carry the same
  bulkDensity and clusterDensity as the fill test's, so that pocket
  masses and the twins' loads are grams of this green sand.
"""
import os
import re
import subprocess

import directions as D
import verification as V

SEEDS = (0, 1)
TOL = 0.03
USERS = [os.path.join(V.ROOT, 'run', 'disamatic')] + [
    os.path.join(D.CASES, c) for c in ('sandPile', 'slump', 'ringShear')]


def value(case, entry):
    return float(V.get_entry(case, D.COEFFS, entry))


def main():
    folders = [D.clone('bulkDensity', 'bulkDensity', 'seed%d' % s)
               for s in SEEDS]
    procs = [subprocess.Popen(['./Allrun', '-seed', str(s)], cwd=f,
                              stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True,
                              errors='replace')
             for f, s in zip(folders, SEEDS)]
    outputs = [p.communicate()[0] for p in procs]

    V.header('Fill test: settled bulk density against bulkDensity')
    target = value(folders[0], 'bulkDensity')
    for seed, proc, out in zip(SEEDS, procs, outputs):
        m = re.search(r'^bulkDensity: (\S+) kg/m\^3 measured.*solid fraction'
                      r' (\S+), clusterDensity = bulkDensity/phi = (\S+)',
                      out, re.M)
        V.require('fill %d: the fill test ran' % seed,
                  proc.returncode == 0 and m is not None,
                  out[-2000:] if m is None else '')
        if m:
            print('fill %d: solid fraction %s, rule clusterDensity %s kg/m^3'
                  % (seed, m.group(2), m.group(3)))
            V.check('fill %d bulk density [kg/m^3]' % seed,
                    float(m.group(1)), target, TOL)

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
