#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""Serial against decomposePar + mpirun -np 2 (run/verification/settlingBed).

The first 40 ms of the settling bed (2025 spheres falling; from 10 ms on
the lower layers land and pile up) run once serially and twice on two
ranks:
- split down the middle of the bed (system/decomposeParDict), so that
  contacts across the processor boundary are evaluated through the
  engine's images of the other rank's particles;
- split across the fall, by the particles each cell holds at the start
  (decomposePar's weightField, BALANCE: the ranks share the particles,
  not the cells): the cut lies at the bed's median height (274 and 302
  cells, 2026-12-22, where halving the cells gives 288 each), and the
  upper rank's spheres fall through it onto the lower's.
Each must agree with the serial run on the particle count exactly, on
the mass to 1e-8 and on the linear kinetic energy of every step to KE_TOL
relative: forces are summed in another order on two ranks, so round-off
may differ, and it grows through the bed's contacts where the spheres
cross the cut (2026-12-23: 0 on both engines, both splits, to the log's
ten digits; greenSandFast across the fall was 5.5e-8 while it dropped
the histories of the pairs whose particle changed processor).

On greenSandFast, a third: the collapsing column of validation/performance
(bedBenchmark.py --case column, 9826 spheres, cohesion off), cut through
the column by the particles at the start (weightField, along the run-out
x), 100 fluid steps of 20 sub-steps: the sand slumps across the cut in
contact, so pairs whose tangential and rolling springs are loaded change
processor. The processor a particle leaves sends its pairs' histories to
the one it enters; the linear and rotational kinetic energy of every step
must agree with the serial run to COLUMN_TOL relative. With the
histories dropped at the crossing (the engine before 5647e4b) the
rotational energy was 7.5e-4 off by the 30th step and 3.8e-2 by the
60th; with them carried the two runs print the same ten digits to the
84th and differ by 6.9e-10 at the 100th (2026-12-23).

And the 1e4 bed of bedBenchmark.py (10051 spheres on a lattice) on 2
ranks cut at mid-box, which runs through a plane of sphere centres: those
spheres change processor at every step, in both directions, and the
engine keeps its list through each such renumbering (renumberRows), its
search of all pairs (checkNeighbourList) checking at every sub-step that
every touching pair is listed, once. A renumbering that took the pair of
two spheres crossing each other's way from the last list as well as from
the search listed it twice (found by this check, 2026-12-23). Run again
with the rolling spring, serially and on 2 ranks, its linear and
rotational kinetic energy of every step must match to FACE_TOL
(measured: 1e-14 and 9.5e-11).
Before bffa44c OpenFOAM's injection tracked each new sphere over the
first step before the engine did, and in parallel that move stopped at
the processor face, so the spheres on it started 8.1e-7 m higher than
serially (1.3e-4 apart after the first step). The constant torque is not
used here: in a resting lattice the relative spins are round-off, the
torque's sign follows them, and the other order of the sums on 2 ranks
gave 1.0e-6 by the second step and 3.4e-5 by the tenth (friction or the
rolling resistance alone, or the spring: 1e-14).
"""
import os
import re
import shutil
import subprocess
import sys

import verification as V
from settlingBed import log_series

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', 'performance'))
import bedBenchmark as B  # noqa: E402

KE_TOL = {'down the middle': 1e-8, 'by the particles': 1e-8}
COLUMN_N = 10000        # about; the lattice makes 9826
COLUMN_STEPS = 2000     # DEM steps: 100 fluid steps of 20
COLUMN_TOL = 1e-7       # 145 times the carried histories' 6.9e-10
FACE_TOL = 1e-8         # 100 times the 9.5e-11 measured; 1.3e-4 with the
                        # injection's pre-move (before bffa44c)
CELLS = (6, 16, 6)              # system/blockMeshDict: 24 x 64 x 24 mm
BOX = (0.024, 0.064, 0.024)     # [m]


def largest_difference(runs, serial, key):
    """The largest relative difference of log_series entry KEY over the
    steps whose serial value is positive."""
    return max(abs(a[key] - c[key])/c[key] for a, c in zip(runs, serial)
               if c[key] > 0)


def check_energies(runs, serial, tol, against=''):
    """The largest relative differences of the linear and the rotational
    kinetic energy over the steps, each within TOL of 0."""
    for key, name in (('ke', 'linear'), ('rke', 'rotational')):
        V.check('largest relative difference of %s kinetic energy%s'
                % (name, against), largest_difference(runs, serial, key), 0,
                abs_tol=tol)


def write_weights(case):
    """0/cellWeight from the case's constant/bedPositions."""
    with open(os.path.join(case, 'constant', 'bedPositions')) as f:
        text = f.read()
    points = [tuple(float(v) for v in m.groups()) for m in
              re.finditer(r'^\((\S+) (\S+) (\S+)\)$', text, re.M)]
    V.write_cell_weights(case, points, BOX, CELLS)


def column(ranks):
    """The collapsing column on RANKS ranks; its solver log."""
    path = os.path.join(V.BUILD, 'parallel-column-np%d' % ranks)
    if os.path.exists(path):
        shutil.rmtree(path)
    # bedBenchmark's defaults: 20 DEM steps a fluid step, cells of 4
    # diameters; cut along x by the particles, an even number of cells
    B.foam_case(path, 'column', COLUMN_N, COLUMN_STEPS, 'fast', ranks, 'x',
                20, 4, balance=True, divisor=2)
    if ranks == 1:
        return V.run_commands(path, [['blockMesh'], ['sandShotFoam']])
    return V.run_parallel(path, np=ranks)


def crossing_bed(ranks, spring):
    """The 1e4 bed on RANKS ranks, on 2 its cut through a plane of centres
    and the list checked at every sub-step; with the rolling spring if
    SPRING, else the constant torque; its solver log."""
    path = os.path.join(V.BUILD, 'parallel-bed-np%d%s'
                        % (ranks, '-spring' if spring else ''))
    if os.path.exists(path):
        shutil.rmtree(path)
    # bedBenchmark's 1e4 bed at its defaults (200 DEM steps, 20 a fluid
    # step, cells of 4 diameters); 4 cells along x, so the cut falls at
    # mid-box, on the middle of its 23 lattice planes
    B.foam_case(path, 'bed', 10000, 200, 'fast', ranks, 'x', 20, 4,
                divisor=2)
    cloud = os.path.join(path, 'constant', 'sandCloudProperties')
    text = open(cloud).read()
    if spring:
        # The lattice rests, its relative spins are round-off, and the
        # constant torque's sign follows them: another order of the sums
        # (2 ranks) gives another bed, where the spring gives the same
        text = re.sub(r'rollingResistance \S+;',
                      r'\g<0> rollingModel elasticPlastic;', text)
    if ranks > 1:
        text = text.replace('partialRebuild false;',
                            'partialRebuild false; checkNeighbourList true;')
    open(cloud, 'w').write(text)
    if ranks == 1:
        return V.run_commands(path, [['blockMesh'], ['sandShotFoam']])
    return V.run_parallel(path)


def main():
    serial = V.clone('settlingBed', 'parallel-serial')
    V.set_entry(serial, 'system/controlDict', 'endTime', 0.04)
    V.set_entry(serial, 'system/controlDict', 'writeInterval', 500)
    parallel = V.clone('settlingBed', 'parallel-np2')
    V.set_entry(parallel, 'system/controlDict', 'endTime', 0.04)
    V.set_entry(parallel, 'system/controlDict', 'writeInterval', 500)
    s = log_series(V.run(serial))

    p = log_series(V.run_parallel(
        parallel, setup=(['blockMesh'], ['./makeBedPositions.py'])))

    balanced = V.clone('settlingBed', 'parallel-np2-balanced')
    V.set_entry(balanced, 'system/controlDict', 'endTime', 0.04)
    V.set_entry(balanced, 'system/controlDict', 'writeInterval', 500)
    V.set_entry(balanced, 'system/decomposeParDict', 'coeffs/n', '(1 2 1)')
    V.foam_dictionary(balanced, 'system/decomposeParDict', 'weightField',
                      '-add', 'cellWeight')
    subprocess.run(['./makeBedPositions.py'], cwd=balanced, check=True)
    write_weights(balanced)
    b = log_series(V.run_parallel(balanced))

    for label, runs in (('down the middle', p), ('by the particles', b)):
        V.header('Settling bed, 40 ms: serial against 2 ranks split %s'
                 % label)
        V.check('steps', len(runs), len(s), 0)
        V.check('particles at the end', runs[-1]['n'], s[-1]['n'], 0)
        worst_m = max(abs(a['mass'] - c['mass'])/c['mass']
                      for a, c in zip(runs, s))
        worst_k = largest_difference(runs, s, 'ke')
        V.check('largest relative difference of the mass', worst_m, 0,
                abs_tol=1e-8)
        V.check('largest relative difference of kinetic energy', worst_k, 0,
                abs_tol=KE_TOL[label])

    if os.environ.get('SANDSHOT_COLLISION_MODEL') == 'greenSandFast':
        serial_log, parallel_log = column(1), column(2)
        s, p = log_series(serial_log), log_series(parallel_log)
        V.header('Collapsing column, 100 fluid steps: serial against 2 '
                 'ranks cut through it')
        V.check('steps', len(p), len(s), 0)
        V.check('particles at the end', p[-1]['n'], s[-1]['n'], 0)
        carried = sum(int(c) for c in re.findall(
            r'(\d+) pair histories from another processor', parallel_log))
        V.bound('pair histories taken from another processor', carried,
                lower=1)
        check_energies(p, s, COLUMN_TOL)

        log = crossing_bed(2, spring=False)
        V.header('Bed cut through a plane of centres, 2 ranks: the list '
                 'kept through the crossings, checked')
        steps = re.findall(r'greenSandFast: \d+ sub-steps', log)
        V.check('steps run, every sub-step checked', len(steps), 10, 0)
        V.bound('steps whose list was renumbered',
                len(re.findall(r'renumbered', log)), lower=1)
        V.header('The same bed with the rolling spring: serial against 2 '
                 'ranks')
        s = log_series(crossing_bed(1, spring=True))
        p = log_series(crossing_bed(2, spring=True))
        V.check('steps against the serial run', len(p), len(s), 0)
        check_energies(p, s, FACE_TOL, ' against the serial run')
    V.finish()


if __name__ == '__main__':
    main()
