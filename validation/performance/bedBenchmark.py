#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""DEM throughput benchmark: the same dense bed in sandShotFoam on its two
collision engines (greenSandFast, the arrays engine; pairCollision with
greenSandPair/greenSandWall), in OpenFOAM's stock pairSpringSliderDashpot
(through sandShotFoam: same cloud, same solver, only the pair and wall
models differ) and in LIGGGHTS (Debian package, the closest equivalent
law), serially and on MPI ranks, alternating the codes run after run.

The bed (--case bed, the default): N spheres of 2 mm (2500 kg/m^3, E 5 MPa,
nu 0.3) on a simple cubic lattice of 0.9999 d spacing in a box with walls,
under gravity: a dense bed at rest in contact from the first step
(coordination number 6 inside, less at the walls), with cohesion and
rolling resistance on. It is a benchmark bed, not a random packing:
settling 1e5 spheres first would take longer than the benchmark.

The flowing case (--case column): the same spheres as a column a wide, a
deep and 2a tall against the end wall of a box 4a long, on a lattice of
1.02 d jittered by up to 0.01 d (the same positions in both codes, from a
fixed seed), cohesion off: the column slumps and runs out along the box
for the whole run, so the contacts change and the neighbour lists are
rebuilt as in a shot. It starts in one end of the box: a decomposition
along the box (--split x, the slab) puts all of it on one rank, one across
it (--split y) halves it by symmetry.

Laws (where they differ):
- sandShotFoam: greenSandPair/greenSandWall: Hertz-Mindlin with damping
  from e = 0.3, Coulomb mu_s 0.6, constant JKR cohesion 1.5 pi R W
  (W 0.05 J/m^2), constant-torque rolling mu_r 0.3;
- LIGGGHTS 3.8: hertz, tangential history, cohesion sjkr (force = k A_contact,
  k = 5e4 J/m^3, a different cohesion law), rolling_friction cdt (0.3),
  same E, nu, e, mu;
- OpenFOAM stock: pairSpringSliderDashpot (Hertz-like spring, slider,
  dashpot; no rolling resistance, no cohesion), wallSpringSliderDashpot.
DEM step 2.4e-5 s (0.2 Rayleigh times) for all; in OpenFOAM a fluid step
holds --subSteps DEM sub-steps (default 20, as in a CFD-DEM run: the fast
engine tracks the particles through the mesh once a fluid step), and the
rates count DEM sub-steps (each engine's own count, from its log).

Reported per code, size and rank count (median of the repeats):
particle-timesteps per second (from the solver's own timer, start-up and
the first steps excluded), wall time per step, peak memory (largest
process), mean coordination number and kinetic energy at the end (the
same physics check: a fast wrong answer shows), the ratio to LIGGGHTS and
the whole run's wall time (start-up, and with --rebalance the balances,
included).

Usage: bedBenchmark.py [--case bed|column] [--sizes 10000,40000,100000]
                       [--ranks 1,2] [--split x|y] [--balance]
                       [--rebalance LEGS] [--repeats 3]
                       [--slowRepeats N] [--steps 200 (column: 4000)]
                       [--subSteps 20]
                       [--codes fast,fastPartial,green,stock,liggghts]
(fastPartial: greenSandFast rebuilding only the moved particles' rows,
partialRebuild true)
Writes validation/build/performance/results-<case>-<date>.md and prints the
table (copy it into validation/performance/README.md).
"""

import argparse
import datetime
import math
import os
import random
import re
import shutil
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', 'verification'))
import verification as V  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, '..', '..'))
BUILD = os.path.join(ROOT, 'validation', 'build', 'performance')

D = 2e-3
SPACING = 0.9999*D
DT = 2.4e-5
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1',
           OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')


def lattice(n):
    """nx, ny, nz of a bed of about n spheres, nz = nx*0.8 (a flat bed)."""
    nx = max(2, round((n/0.8)**(1/3)))
    nz = max(2, round(n/(nx*nx)))
    return nx, nx, nz


COLUMN_SPACING = 1.02*D
COLUMN_JITTER = 0.01*D


def geometry(case, n):
    """The box (L, W, H) and the sphere centres of a case of about n."""
    if case == 'bed':
        nx, ny, nz = lattice(n)
        centres = [((i + 0.5)*SPACING, (j + 0.5)*SPACING, (k + 0.5)*SPACING)
                   for k in range(nz) for j in range(ny) for i in range(nx)]
        return (nx*SPACING, ny*SPACING, nz*SPACING + 2*D), centres
    a = max(2, round((n/2)**(1/3)))
    rng = random.Random(1)
    s, e = COLUMN_SPACING, COLUMN_JITTER
    centres = [((i + 0.5)*s + rng.uniform(-e, e),
                (j + 0.5)*s + rng.uniform(-e, e),
                (k + 0.5)*s + rng.uniform(-e, e))
               for k in range(2*a) for j in range(a) for i in range(a)]
    return (4*a*s, a*s, 2*a*s + 2*D), centres


def descendants(pid):
    """The process ids under pid (its children, theirs, ...)."""
    parent = {}
    for entry in os.listdir('/proc'):
        if entry.isdigit():
            try:
                with open('/proc/%s/stat' % entry) as f:
                    fields = f.read().rsplit(')', 1)[1].split()
                parent[int(entry)] = int(fields[1])
            except (OSError, IndexError, ValueError):
                pass
    found, frontier = [], [pid]
    while frontier:
        p = frontier.pop()
        kids = [c for c, pp in parent.items() if pp == p]
        found += kids
        frontier += kids
    return found


def private_peak(pid, done, peak):
    """Poll the processes under pid every 50 ms until done is set: the
    largest private (anonymous) resident set of any of them [kB], peak[0].
    The resident set that /usr/bin/time reports also counts the pages of
    the shared libraries a process has touched (OpenFOAM's take about 90
    MB), which the page cache shares between processes."""
    polls, pids = 0, []
    while not done.is_set():
        if not pids or polls % 20 == 0:
            # the process tree once a second (mpirun starts its ranks late)
            pids = descendants(pid)
        polls += 1
        for p in pids:
            try:
                with open('/proc/%d/status' % p) as f:
                    m = re.search(r'^RssAnon:\s+(\d+) kB', f.read(), re.M)
                if m:
                    peak[0] = max(peak[0], int(m.group(1)))
            except OSError:
                pass
        done.wait(0.05)


def sh(cmd, cwd, log=None):
    """Run cmd under /usr/bin/time -v: (output, peak resident set of its
    largest process [MB], peak private resident set of any [MB])."""
    import threading
    proc = subprocess.Popen(['/usr/bin/time', '-v'] + cmd, cwd=cwd, env=ENV,
                            text=True, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT)
    done, peak = threading.Event(), [0]
    sampler = threading.Thread(target=private_peak,
                               args=(proc.pid, done, peak))
    sampler.start()
    stdout = proc.communicate()[0]
    done.set()
    sampler.join()
    if log:
        with open(os.path.join(cwd, log), 'w') as f:
            f.write(stdout)
    if proc.returncode != 0:
        print(stdout[-3000:])
        raise SystemExit('%s failed in %s' % (' '.join(cmd), cwd))
    rss = re.findall(r'Maximum resident set size \(kbytes\): (\d+)',
                     stdout)
    return (stdout, (int(rss[-1])/1024 if rss else float('nan')),
            peak[0]/1024 if peak[0] else float('nan'))


FOAM_HEADER = '''FoamFile
{
    version 2.0; format ascii; class %s; object %s;
}
'''

GREEN = '''
        pairModel greenSandPair;
        greenSandPairCoeffs
        {
            restitution 0.3; staticFriction 0.6; rollingResistance 0.3;
            cohesionEnergy %(W)r; nSubCycles %(sub)d;
        }
        wallModel greenSandWall;
        greenSandWallCoeffs
        {
            youngsModulus 5e6; poissonsRatio 0.3; restitution 0.3;
            staticFriction 0.6; rollingResistance 0.3; cohesionEnergy 0;
        }
'''

STOCK = '''
        pairModel pairSpringSliderDashpot;
        pairSpringSliderDashpotCoeffs
        {
            useEquivalentSize no; alpha 0.12; b 1.5; mu 0.6;
            cohesionEnergyDensity 0; collisionResolutionSteps 12;
        }
        wallModel wallSpringSliderDashpot;
        wallSpringSliderDashpotCoeffs
        {
            useEquivalentSize no; collisionResolutionSteps 12;
            youngsModulus 5e6; poissonsRatio 0.3; alpha 0.12; b 1.5;
            mu 0.6; cohesionEnergyDensity 0;
        }
'''


def foam_case(path, case, n, steps, law, ranks, split, subSteps, cellSize,
              balance=False, legs=1, divisor=1):
    (L, W, H), centres = geometry(case, n)
    h = cellSize*D
    cells = [max(1, int(L/h)), max(1, int(W/h)), max(1, int(H/h))]
    # Along the split axis a multiple of every rank count run (cells of at
    # least h still): the simple decomposition shares cells by count, so
    # an odd row would be cut in two along its length, one rank taking a
    # row more of the sand and each rank's box reaching over that row
    a = 'xyz'.index(split)
    cells[a] = divisor*max(1, int((L, W, H)[a]/h/divisor))
    for sub in ('0', 'constant', 'system'):
        os.makedirs(os.path.join(path, sub), exist_ok=True)
    w = lambda name, text: open(os.path.join(path, name), 'w').write(text)
    w('system/blockMeshDict', FOAM_HEADER % ('dictionary', 'blockMeshDict') + '''
vertices ((0 0 0) (%(L)r 0 0) (%(L)r %(W)r 0) (0 %(W)r 0)
          (0 0 %(H)r) (%(L)r 0 %(H)r) (%(L)r %(W)r %(H)r) (0 %(W)r %(H)r));
blocks (hex (0 1 2 3 4 5 6 7) (%(c0)d %(c1)d %(c2)d) simpleGrading (1 1 1));
boundary (walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4)
          (3 7 6 2) (0 3 2 1) (4 5 6 7)); });
''' % dict(L=L, W=W, H=H, c0=cells[0], c1=cells[1], c2=cells[2]))
    w('system/controlDict', FOAM_HEADER % ('dictionary', 'controlDict') + '''
application sandShotFoam; startFrom startTime; startTime 0; stopAt endTime;
endTime %r; deltaT %r; writeControl timeStep; writeInterval %d;
purgeWrite 0; writeFormat binary; writePrecision 10; timeFormat general;
timePrecision 8; runTimeModifiable false;
''' % (steps*DT, subSteps*DT,
       steps//subSteps//legs if legs > 1 else steps//subSteps + 1))
    w('system/fvSchemes', FOAM_HEADER % ('dictionary', 'fvSchemes') + '''
ddtSchemes { default Euler; } gradSchemes { default Gauss linear; }
divSchemes { default none; } laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; } snGradSchemes { default corrected; }
''')
    w('system/fvSolution', FOAM_HEADER % ('dictionary', 'fvSolution') + '\n')
    w('system/decomposeParDict', FOAM_HEADER % ('dictionary',
      'decomposeParDict') + '''
numberOfSubdomains %d; method simple; coeffs { n (%s); }
%s''' % (ranks, ' '.join(str(ranks if a == split else 1) for a in 'xyz'),
           'weightField cellWeight;\n' if balance else ''))
    if balance:
        # decomposePar's weightField: the particles each cell holds at the
        # start, so that the ranks share the particles, not the cells
        V.write_cell_weights(path, centres, (L, W, H), cells)
    w('constant/g', FOAM_HEADER % ('uniformDimensionedVectorField', 'g') +
      'dimensions [0 1 -2 0 0 0 0]; value (0 0 -9.81);\n')
    w('constant/transportProperties', FOAM_HEADER % ('dictionary',
      'transportProperties') + 'rhoInf 1.2; nu 1.5e-5;\n')
    w('0/U', FOAM_HEADER % ('volVectorField', 'U') + '''
dimensions [0 1 -1 0 0 0 0]; internalField uniform (0 0 0);
boundaryField { walls { type noSlip; } }
''')
    with open(os.path.join(path, 'constant/bedPositions'), 'w') as f:
        f.write(FOAM_HEADER % ('vectorField', 'bedPositions'))
        f.write('%d\n(\n' % len(centres))
        for c in centres:
            f.write('(%.9g %.9g %.9g)\n' % c)
        f.write(')\n')
    w('constant/sandCloudProperties', FOAM_HEADER % ('dictionary',
      'sandCloudProperties') + '''
solution { active true; coupled false; transient yes;
  cellValueSourceCorrection off;
  interpolationSchemes { rho cell; U cell; mu cell; }
  integrationSchemes { U Euler; } }
constantProperties { rho0 2500; youngsModulus 5e6; poissonsRatio 0.3; }
subModels
{
    particleForces { gravity; }
    injectionModels
    {
        bed
        {
            type manualInjection; massTotal 0; parcelBasisType fixed;
            nParticle 1; SOI 0; positionsFile "bedPositions"; U0 (0 0 0);
            sizeDistribution { type fixedValue;
                               fixedValueDistribution { value %r; } }
        }
    }
    dispersionModel none;
    patchInteractionModel standardWallInteraction;
    standardWallInteractionCoeffs { type rebound; }
    surfaceFilmModel none;
    stochasticCollisionModel none;
    collisionModel %s;
    pairCollisionCoeffs
    {
        maxInteractionDistance %r;
        writeReferredParticleCloud no;
%s
    }
    greenSandFastCoeffs
    {
        $pairCollisionCoeffs; skin 0.25; partialRebuild %s;
    }
}
cloudFunctions
{
    final { type particleHistory; interval %d; maxParticles %d; }
}
''' % (D, 'greenSandFast' if law in ('fast', 'fastPartial') else 'pairCollision',
       D,
       (STOCK if law == 'stock' else GREEN % dict(
           sub=subSteps, W=(0.05 if case == 'bed' else 0.0))),
       'true' if law == 'fastPartial' else 'false',
       max(1, steps//subSteps - 1),     # the first and the last step
       len(centres) + 10))
    return len(centres)


def run_foam(path, ranks, legs=1, steps=None, subSteps=None):
    """(DEM steps timed, seconds, peak MB, kinetic energy, coordination,
    the whole run's wall seconds). legs > 1: runParallelBalanced
    (etc/sandShotRunFunctions) re-balances the ranks legs - 1 times."""
    for cmd in (['blockMesh'],) + ((['decomposePar', '-force'],)
                                   if ranks > 1 else ()):
        sh(cmd, path, 'log.' + cmd[0])
    cmd = ['sandShotFoam'] if ranks == 1 else [
        'mpirun', '--oversubscribe', '-np', str(ranks), 'sandShotFoam',
        '-parallel']
    if legs > 1:
        cmd = ['bash', '-c', '. "$WM_PROJECT_DIR"/bin/tools/RunFunctions && '
               '. "$SANDSHOT_DIR"/etc/sandShotRunFunctions && '
               'runParallelBalanced %r' % (steps//subSteps//legs*subSteps*DT)]
    start = time.time()
    out, rss, anon = sh(cmd, path, 'log.balancedRun' if legs > 1
                        else 'log.sandShotFoam')
    whole = time.time() - start
    if legs > 1:
        out = open(os.path.join(path, 'log.sandShotFoam')).read()
    # Collision sub-steps a fluid step, as each engine reports them
    sub = re.findall(r'^\s+(\d+) move-collide subCycles$', out, re.M) or \
        re.findall(r'greenSandFast: (\d+) sub-steps', out)
    sub = int(sub[-1]) if sub else 1
    # the solver's wall clock at each step's end (microseconds; the
    # ExecutionTime line's CPU seconds are printed to 10 ms), leg by leg
    # (each restarts it); the run's first steps are not timed, nor a leg's
    # last: the run's last writes the particles' history for the energy
    # and coordination check (1e5 lines of text: 0.3 s more than a step of
    # 0.23 s at 1e5; LIGGGHTS' loop time has no such write)
    steps, seconds = 0, 0.0
    for leg, text in enumerate(out.split('Starting time loop')[1:]):
        times = [float(x) for x in re.findall(r'^stepClock: wall (\S+) s',
                                              text, re.M)]
        skip = min(2 if leg == 0 else 0, len(times) - 2)
        last = len(times) - 2 if len(times) - 2 > skip else len(times) - 1
        steps += (last - skip)*sub
        seconds += times[last] - times[skip]
    ke = float(re.findall(r'Linear kinetic energy\s+= ([0-9.e+-]+)',
                          out)[-1])
    ke += float(re.findall(r'Rotational kinetic energy\s+= ([0-9.e+-]+)',
                           out)[-1])
    return steps, seconds, rss, anon, ke, foam_coordination(path), whole


def foam_coordination(path):
    """Mean particle-particle contacts a particle at the last step."""
    import glob
    files = glob.glob(os.path.join(path, 'postProcessing', 'lagrangian',
                                   '*', '*', '*', 'particleHistory.dat'))
    rows = {}
    last = -1
    for name in files:
        for line in open(name):
            if line.startswith('#'):
                continue
            v = line.split()
            t = float(v[0])
            if t > last + 1e-12:
                rows, last = {}, t
            if abs(t - last) < 1e-12:
                rows[(v[1], v[2])] = (float(v[4]), float(v[5]), float(v[6]),
                                      float(v[3]))
    return coordination(list(rows.values()))


def coordination(points):
    if not points:
        return float('nan')
    grid = {}
    for i, (x, y, z, d) in enumerate(points):
        grid.setdefault((int(x/D), int(y/D), int(z/D)), []).append(i)
    contacts = 0
    for i, (x, y, z, d) in enumerate(points):
        cx, cy, cz = int(x/D), int(y/D), int(z/D)
        for a in (-1, 0, 1):
            for b in (-1, 0, 1):
                for c in (-1, 0, 1):
                    for j in grid.get((cx + a, cy + b, cz + c), ()):
                        if j <= i:
                            continue
                        X, Y, Z, dj = points[j]
                        if (x - X)**2 + (y - Y)**2 + (z - Z)**2 \
                                < (0.5*(d + dj))**2:
                            contacts += 1
    return 2*contacts/len(points)


def liggghts_case(path, case, n, steps, ranks, split):
    (L, W, H), centres = geometry(case, n)
    os.makedirs(path, exist_ok=True)
    with open(os.path.join(path, 'data.spheres'), 'w') as f:
        f.write('LIGGGHTS data: the spheres of bedBenchmark.py\n\n'
                '%d atoms\n1 atom types\n\n0 %r xlo xhi\n0 %r ylo yhi\n'
                '0 %r zlo zhi\n\nAtoms\n\n' % (len(centres), L, W, H))
        for i, c in enumerate(centres):
            # atom_style granular: id type diameter density x y z
            f.write('%d 1 %r 2500 %.9g %.9g %.9g\n' % ((i + 1, D) + c))
    walls = ''.join(
        'fix w%d all wall/gran model hertz tangential history '
        'rolling_friction cdt primitive type 1 %s %r\n' % (i, p, v)
        for i, (p, v) in enumerate([('xplane', 0.0), ('xplane', L),
                                    ('yplane', 0.0), ('yplane', W),
                                    ('zplane', 0.0), ('zplane', H)]))
    text = '''atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
processors %(grid)s
read_data data.spheres
neighbor %(skin)r bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5e6
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.3
fix m4 all property/global coefficientFriction peratomtypepair 1 0.6
fix m5 all property/global coefficientRollingFriction peratomtypepair 1 0.3
fix m6 all property/global cohesionEnergyDensity peratomtypepair 1 %(k)r
pair_style gran model hertz tangential history cohesion sjkr rolling_friction cdt
pair_coeff * *
timestep %(dt)r
%(walls)sfix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix integr all nve/sphere
compute rke all erotate/sphere
compute cn all contact/atom
compute cnave all reduce ave c_cn
thermo_style custom step atoms ke c_rke c_cnave cpu
thermo %(steps)d
run %(steps)d
''' % dict(skin=0.1*D, dt=DT, walls=walls, steps=steps,
           k=(5e4 if case == 'bed' else 0.0),
           grid=' '.join(str(ranks if a == split else 1) for a in 'xyz'))
    open(os.path.join(path, 'in.bed'), 'w').write(text)
    return len(centres)


def run_liggghts(path, ranks):
    cmd = ['liggghts', '-in', 'in.bed', '-log', 'log.liggghts']
    if ranks > 1:
        cmd = ['mpirun', '--oversubscribe', '-np', str(ranks)] + cmd
    start = time.time()
    out, rss, anon = sh(cmd, path)
    whole = time.time() - start
    loop = re.findall(r'Loop time of ([0-9.e+-]+) on \d+ procs for (\d+) '
                      r'steps with (\d+) atoms', out)[-1]
    thermo = re.findall(r'^\s+(\d+)\s+(\d+)\s+([0-9.e+-]+)\s+([0-9.e+-]+)'
                        r'\s+([0-9.e+-]+)\s+([0-9.e+-]+)\s*$', out, re.M)[-1]
    ke = float(thermo[2]) + float(thermo[3])
    return (int(loop[1]), float(loop[0]), rss, anon, ke, float(thermo[4]),
            whole)


def ensure_liggghts():
    if shutil.which('liggghts'):
        return
    print('Installing LIGGGHTS (Debian package liggghts) ...')
    sudo = [] if os.geteuid() == 0 else ['sudo']
    subprocess.run(sudo + ['apt-get', 'install', '-y', 'liggghts'],
                   check=True, stdout=subprocess.DEVNULL)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--case', choices=('bed', 'column'), default='bed')
    ap.add_argument('--sizes', default='10000,40000,100000')
    ap.add_argument('--ranks', default='1,2')
    ap.add_argument('--split', choices=('x', 'y', 'z'), default='x',
                    help='the axis the ranks divide (simple decomposition)')
    ap.add_argument('--repeats', type=int, default=3)
    ap.add_argument('--steps', type=int, default=None,
                    help='DEM steps (default 200 for the bed, 4000 for '
                         'the column)')
    ap.add_argument('--slowRepeats', type=int, default=None,
                    help='repeats of the tracking-every-sub-step codes '
                         '(green, stock), if fewer: they take minutes a run '
                         'at 1e5')
    ap.add_argument('--subSteps', type=int, default=20,
                    help='DEM steps a fluid step (OpenFOAM codes)')
    ap.add_argument('--codes', default='fast,green,stock,liggghts')
    ap.add_argument('--balance', action='store_true',
                    help='decompose by the particles each cell holds at the '
                         'start (decomposePar weightField), not by cells')
    ap.add_argument('--rebalance', type=int, default=1, metavar='LEGS',
                    help='on more than one rank, run the OpenFOAM codes in '
                         'LEGS legs and re-balance the ranks by particle '
                         'count between them (runParallelBalanced, '
                         'etc/sandShotRunFunctions); default 1: no re-balance')
    ap.add_argument('--cellSize', type=float, default=4,
                    help='the OpenFOAM mesh\'s cells, in sphere diameters '
                         '(default 4: the machine-sized chamber\'s 8 mm cells '
                         'over its 2 mm clusters, within unresolved CFD-DEM\'s '
                         'cells of 3-5 diameters)')
    args = ap.parse_args()
    if args.steps is None:
        args.steps = 200 if args.case == 'bed' else 4000
    ensure_liggghts()
    if not os.environ.get('SANDSHOT_DIR'):
        raise SystemExit('Source etc/bashrc first (the OpenFOAM environment)')
    sizes = [int(float(s)) for s in args.sizes.split(',')]
    ranks = [int(r) for r in args.ranks.split(',')]
    codes = args.codes.split(',')
    divisor = math.lcm(*ranks)
    results = {}
    for n in sizes:
        for np_ in ranks:
            for rep in range(args.repeats):
                for code in codes:       # alternate the codes run by run
                    if code in ('green', 'stock') and args.slowRepeats \
                            is not None and rep >= args.slowRepeats:
                        continue
                    path = os.path.join(BUILD, '%s-%s-%d-np%d'
                                        % (args.case, code, n, np_))
                    if os.path.exists(path):
                        shutil.rmtree(path)
                    if code == 'liggghts':
                        count = liggghts_case(path, args.case, n,
                                              args.steps, np_, args.split)
                        r = run_liggghts(path, np_)
                    else:
                        legs = args.rebalance if np_ > 1 else 1
                        count = foam_case(path, args.case, n, args.steps,
                                          code, np_, args.split,
                                          args.subSteps, args.cellSize,
                                          args.balance, legs, divisor)
                        r = run_foam(path, np_, legs, args.steps,
                                     args.subSteps)
                    steps, seconds, rss, anon, ke, cn, whole = r
                    rate = count*steps/seconds
                    results.setdefault((code, n, np_), []).append(
                        (rate, seconds/steps, rss, ke, cn, count, anon,
                         whole))
                    print('%-8s N=%-7d ranks=%d run %d: %.3g particle-steps/s,'
                          ' %.3g s/step, %.0f MB (private %.0f MB), KE %.3g '
                          'J, CN %.2f, whole run %.1f s'
                          % (code, count, np_, rep + 1, rate, seconds/steps,
                             rss, anon, ke, cn, whole), flush=True)
    names = {'fast': 'sandShotFoam greenSandFast',
             'fastPartial': 'sandShotFoam greenSandFast, moved rows rebuilt',
             'green': 'sandShotFoam greenSandPair',
             'stock': 'OpenFOAM pairSpringSliderDashpot',
             'liggghts': 'LIGGGHTS 3.8'}
    lines = ['| code | N | ranks | particle-steps/s | s/step | peak MB/rank |'
             ' MB per 1000 particles | private MB/rank | private MB per '
             '1000 particles | KE end [J] | CN end | vs LIGGGHTS |'
             ' whole run [s] |',
             '|---|---|---|---|---|---|---|---|---|---|---|---|---|']
    for (code, n, np_), runs in sorted(results.items(),
                                       key=lambda kv: (kv[0][1], kv[0][2],
                                                       kv[0][0])):
        med = lambda k: statistics.median(r[k] for r in runs)
        ref = results.get(('liggghts', n, np_))
        ratio = (med(0)/statistics.median(r[0] for r in ref)) if ref \
            else float('nan')
        count = runs[0][5]
        lines.append('| %s | %d | %d | %.3g | %.3g | %.0f | %.2f | %.0f | '
                     '%.2f | %.3g | %.2f | %.3f | %.1f |'
                     % (names[code], count, np_, med(0), med(1), med(2),
                        1000*med(2)*np_/count, med(6),
                        1000*med(6)*np_/count, med(3), med(4), ratio,
                        med(7)))
    table = '\n'.join(lines)
    stamp = datetime.date.today().isoformat()
    out = os.path.join(BUILD, 'results-%s-%s.md' % (args.case, stamp))
    with open(out, 'w') as f:
        f.write('# %s benchmark, %s (%d steps, median of %d runs, ranks '
                'split along %s%s%s, OpenFOAM cells of %g diameters)\n\n'
                '%s\n'
                % (args.case, stamp, args.steps, args.repeats, args.split,
                   ' by the particles (weightField)' if args.balance else '',
                   ', re-balanced between %d legs' % args.rebalance
                   if args.rebalance > 1 else '',
                   args.cellSize, table))
    print('\n' + table + '\n\nwritten to %s' % out)


if __name__ == '__main__':
    main()
