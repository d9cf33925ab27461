#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""A run re-balanced by particle count (runParallelBalanced in
etc/sandShotRunFunctions: sandShotBalance and redistributePar between
legs) against the serial run (run/verification/settlingBed).

The first 40 ms of the settling bed (2025 spheres falling onto the floor)
on 2 ranks, first cut across the fall a quarter of the way up (the
manual method: the lowest 4 of 16 cell layers on rank 0), re-balanced
every 10 ms (at each written time), written in binary (restarts bit for
bit; ascii's 10 digits would perturb the bed):
- before the first balance the cut leaves the ranks unequal (more than
  60 % of the spheres on one);
- each balance's prediction (sandShotBalance: the particles of each rank
  after it) is what the next leg starts with (the solver's "Particles a
  rank at the start"), and the ranks then differ by at most BALANCE_TOL of
  the particles (the cut is between cells: a packed 4 mm cell holds
  about ten of the 2 mm spheres);
- the run agrees with the serial one: the same steps, the particle count
  exactly, the mass to 1e-8; the linear kinetic energy of every step the
  same to 1e-12 relative through the second balance (20 ms; measured: the
  same to the bit until 36.9 ms, 2026-12-22) and to KE_TOL at the end
  (on a moved cut the images' forces are summed in another order; the
  round-off first shows 6.9 ms after the third balance, 4.4e-9, and the
  bed's contacts grow it to 1.7e-5 at 40 ms; the static cut gives the
  serial run's energies to the bit);
- redistributePar moved the contacts' histories with the particles (the
  collision records: a restart without them stops, they must be read);
- every written time (10-40 ms) is reconstructed, holding all the spheres.
"""
import os
import re

import verification as V
from settlingBed import log_series

KE_TOL = 1e-4
KE_TOL_EARLY = 1e-12    # through EARLY [s]
EARLY = 0.02
BALANCE_TOL = 0.02
CELLS = (6, 16, 6)      # system/blockMeshDict
INTERVAL = 0.01     # [s]: 500 steps of 2e-5 s, the written times


def main():
    serial = V.clone('settlingBed', 'rebalance-serial')
    balanced = V.clone('settlingBed', 'rebalance-np2')
    for case in (serial, balanced):
        V.set_entry(case, 'system/controlDict', 'endTime', 0.04)
        V.set_entry(case, 'system/controlDict', 'writeInterval', 500)
        # Restarts bit for bit (ascii's 10 digits would perturb the bed)
        V.set_entry(case, 'system/controlDict', 'writeFormat', 'binary')
    # The first cut: the lowest quarter of the cells on rank 0 (blockMesh's
    # order, x fastest)
    V.set_entry(balanced, 'system/decomposeParDict', 'method', 'manual')
    V.set_entry(balanced, 'system/decomposeParDict', 'coeffs',
                '{ dataFile "cellDecomposition"; }')
    nx, ny, nz = CELLS
    with open(os.path.join(balanced, 'constant', 'cellDecomposition'),
              'w') as f:
        f.write('FoamFile { version 2.0; format ascii; class labelList; '
                'object cellDecomposition; }\n%d\n(\n%s\n)\n'
                % (nx*ny*nz, '\n'.join(
                    '0' if j < ny//4 else '1' for k in range(nz)
                    for j in range(ny) for i in range(nx))))
    s = log_series(V.run(serial))

    V.run_commands(balanced, (
        ['blockMesh'], ['./makeBedPositions.py'], ['decomposePar'],
        ['bash', '-c', '. "$WM_PROJECT_DIR"/bin/tools/RunFunctions'
         ' && . "$SANDSHOT_DIR"/etc/sandShotRunFunctions'
         ' && runParallelBalanced %r 0' % INTERVAL]))
    with open(os.path.join(balanced, 'log.sandShotFoam')) as f:
        log = f.read()
    b = log_series(log)

    V.header('Settling bed, 40 ms, 2 ranks re-balanced every 10 ms')
    starts = [(int(a), int(c)) for a, c in re.findall(
        r'^Particles a rank at the start: (\d+)-(\d+)$', log, re.M)]
    predicted = []
    for block in re.findall(r'((?:^sandShotBalance:     rank \d+: .*\n)+)',
                            log, re.M):
        after = sorted(int(x) for x in re.findall(
            r'cells and (\d+) particles after', block))
        predicted.append(tuple(after))
    V.check('balances', len(predicted), round(0.04/INTERVAL) - 1, 0)
    V.check('legs', len(starts), round(0.04/INTERVAL), 0)
    first = re.search(r'rank 0: \d+ cells and (\d+) particles now; .*\n'
                      r'sandShotBalance:     rank 1: \d+ cells and (\d+) '
                      r'particles now', log)
    n0, n1 = (int(x) for x in first.groups())
    V.bound('the first cut at 10 ms: the larger rank\'s share',
            max(n0, n1)/(n0 + n1), lower=0.6)
    for k, (after, start) in enumerate(zip(predicted, starts[1:])):
        V.check('balance %d: the next leg starts with the predicted '
                'smaller share' % (k + 1), start[0], after[0], 0)
        V.check('balance %d: and larger share' % (k + 1), start[1],
                after[1], 0)
        V.bound('balance %d: ranks differ by, of the particles'
                % (k + 1), (after[1] - after[0])/sum(after),
                upper=BALANCE_TOL)

    V.check('steps', len(b), len(s), 0)
    V.check('particles at the end', b[-1]['n'], s[-1]['n'], 0)
    worst_m = max(abs(a['mass'] - c['mass'])/c['mass'] for a, c in zip(b, s))
    diffs = [(c['t'], abs(a['ke'] - c['ke'])/c['ke']) for a, c in zip(b, s)
             if c['ke'] > 0]
    V.check('largest relative difference of the mass', worst_m, 0,
            abs_tol=1e-8)
    V.check('largest relative difference of kinetic energy to %g s'
            % EARLY, max(d for t, d in diffs if t <= EARLY + 1e-9), 0,
            abs_tol=KE_TOL_EARLY)
    V.check('largest relative difference of kinetic energy',
            max(d for t, d in diffs), 0, abs_tol=KE_TOL)

    with open(os.path.join(balanced, 'log.redistributePar')) as f:
        moved = f.read()
    for field in ('collisionRecordsPairData', 'collisionRecordsWallData',
                  'angularMomentum'):
        V.require('redistributePar moved %s' % field, field in moved)

    for t in ('0.01', '0.02', '0.03', '0.04'):
        positions = os.path.join(balanced, t, 'lagrangian', 'sandCloud',
                                 'positions')
        n = 0
        if os.path.exists(positions):
            with open(positions, 'rb') as f:
                m = re.search(rb'\n(\d+)\s*\n?\(', f.read())
            n = int(m.group(1)) if m else 0
        V.check('reconstructed %s s: particles' % t, n, s[-1]['n'], 0)
    V.finish()


if __name__ == '__main__':
    main()
