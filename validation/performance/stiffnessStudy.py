#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""stiffnessStudy: does the chamber's result depend on the softened modulus?

The chamber's clusters are softened (E = 50 MPa, constant/
greenSandCoefficients; the twins' 5 MPa) so that the collision sub-step is
long; the impacts of the shot then overlap beyond the few per cent of the
radius that Hertz's law is written for (the solver's overlap monitor says
how far). DEM practice accepts a softened modulus where the bulk result
is shown insensitive to it (Lommen et al. 2014; Paulick et al. 2015).
This study runs the default chamber (run/disamatic, the air coupled) at
its E and at --factor times E (default 10), --seeds shots each of the
vent settings --vents (default 3), and reports
- the pocket masses, their mean and shot-to-shot standard deviation at
  each modulus, and the change of the mean in standard errors of the
  difference (the result is insensitive where that is within 2);
- the change over the shot-to-shot scatter (the standard deviation of a
  shot pooled over the two moduli): within 1, the modulus moves a pocket
  less than one shot differs from another;
- the sand injected (the shot itself) and the sand the slot held back;
- how dense the packed sand is: the mean bulk density of the chamber's
  300 densest cells at the end (sandBulkDensity);
- the largest and the mean contact overlap over radius (overlap.dat),
  and a step's largest: its median and 99th percentile over the steps;
- the cost: the solver's CPU time (ExecutionTime) at the stiffer modulus
  over the softened one's, run for run.
One chamber after the other, two shots at a time (Allrun). About 5
minutes with --seeds 6 on this machine (50 and 500 MPa, 2026-12-24).

    validation/performance/stiffnessStudy.py [--factor 10] [--seeds 3]
        [--vents 3] [--base 1]

--base B runs the pair at B E and B factor E instead (e.g. --base 0.1:
the twins' 5 MPa against the chamber's 50 MPa).
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', 'verification'))
import verification as V  # noqa: E402
import disamaticVents as D  # noqa: E402

WORK = os.path.join(V.ROOT, 'validation', 'build', 'studies', 'stiffness')
COEFFS = 'constant/greenSandCoefficients'


def execution_time(work, run):
    log = os.path.join(work, 'runs', run, 'log.sandShotFoam')
    with open(log) as f:
        times = re.findall(r'^ExecutionTime = (\S+) s', f.read(), re.M)
    return float(times[-1])


def held_back(work, run):
    """The sand the slot held back over the shot [kg] (the log's last
    'Sand held back at the slot')."""
    log = os.path.join(work, 'runs', run, 'log.sandShotFoam')
    with open(log) as f:
        return float(re.findall(r'Sand held back at the slot\s+= (\S+)',
                                f.read())[-1])


def densest_cells(work, run, count=300):
    """The mean bulk density [kg/m^3] of the count densest cells at the
    run's last time (sandBulkDensity, written binary or ascii): how dense
    the packed sand is."""
    case = os.path.join(work, 'runs', run)
    last = max((d for d in os.listdir(case) if re.match(r'^[0-9.]+$', d)),
               key=float)
    values = V.internal_field(case, last, 'sandBulkDensity')
    densest = sorted(values)[-count:]
    return sum(densest)/len(densest)


def overlap(work, run):
    """A run's largest and mean overlap over radius, and the median and
    99th percentile over its steps with contacts of a step's largest."""
    r = D.rows(work, run, 'sandShot', 'overlap.dat')
    counted = [row for row in r if row[3] > 0]
    mean = (sum(row[2]*row[3] for row in counted)
            / max(sum(row[3] for row in counted), 1))
    steps = sorted(row[1] for row in counted) or [0.0]
    return (max(row[1] for row in r), mean, steps[len(steps)//2],
            steps[int(0.99*len(steps))])


def stats(values):
    m = sum(values)/len(values)
    sd = (math.sqrt(sum((v - m)**2 for v in values)/(len(values) - 1))
          if len(values) > 1 else 0.0)
    return m, sd


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--factor', type=float, default=10)
    ap.add_argument('--seeds', type=int, default=3)
    ap.add_argument('--vents', default='3')
    ap.add_argument('--base', type=float, default=1)
    args = ap.parse_args()

    folders = {'E': os.path.join(WORK, '%gE' % args.base),
               'stiff': os.path.join(WORK, '%gE' % (args.base*args.factor))}
    for f in folders.values():
        D.setup(f)
    E = args.base*float(
        V.get_entry(folders['E'], COEFFS, 'sandParticle/youngsModulus'))
    V.set_entry(folders['E'], COEFFS, 'sandParticle/youngsModulus', E)
    V.set_entry(folders['stiff'], COEFFS, 'sandParticle/youngsModulus',
                args.factor*E)

    seeds = ' '.join(str(k) for k in range(args.seeds))
    # One chamber after the other, each two shots at a time (Allrun)
    for f in folders.values():
        p = subprocess.run(
            ['./Allrun', '-noReport', '-vents', args.vents, '-coupled',
             '-seed', seeds], cwd=f, stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT, text=True)
        if p.returncode:
            sys.stdout.write(p.stdout[-4000:])
            raise SystemExit('stiffnessStudy: Allrun failed')

    settings = [int(s) for s in args.vents.split()]
    print('\nThe chamber at E = %g Pa and %g E, %d shots a setting'
          % (E, args.factor, args.seeds))
    for s in settings:
        runs = [D.name(s, True, k) for k in range(args.seeds)]
        res = {}
        for key, f in folders.items():
            res[key] = dict(
                pockets=[D.pockets(f, r) for r in runs],
                injected=[D.injected(f, r) for r in runs],
                held=[held_back(f, r) for r in runs],
                densest=[densest_cells(f, r) for r in runs],
                overlap=[overlap(f, r) for r in runs],
                cpu=[execution_time(f, r) for r in runs])
        print('\nsetting %d' % s)
        print('| | E | %g E | change / standard error | change / scatter |'
              % args.factor)
        print('|---|---|---|---|---|')

        def row(label, a, b, digits):
            sd = math.sqrt((a[1]**2 + b[1]**2)/2)
            se = sd*math.sqrt(2/args.seeds)
            nan = float('nan')
            print('| %s | %.*f +- %.*f | %.*f +- %.*f | %+.1f | %+.1f |'
                  % (label, digits, a[0], digits, a[1], digits, b[0],
                     digits, b[1], (b[0] - a[0])/se if se > 0 else nan,
                     (b[0] - a[0])/sd if sd > 0 else nan))

        for pocket in ('lower', 'upper'):
            row('%s pocket [g]' % pocket,
                stats([1e3*p[pocket] for p in res['E']['pockets']]),
                stats([1e3*p[pocket] for p in res['stiff']['pockets']]), 2)
        for key, label in (('injected', 'sand injected [g]'),
                           ('held', 'sand held back at the slot [g]')):
            row(label, stats([1e3*v for v in res['E'][key]]),
                stats([1e3*v for v in res['stiff'][key]]), 1)
        row('the 300 densest cells\' sand [kg/m^3]',
            stats(res['E']['densest']), stats(res['stiff']['densest']), 0)
        for i, what in ((0, 'largest'), (1, 'mean')):
            print('| %s overlap/radius | %.3f | %.3f | | |'
                  % (what, max(o[i] for o in res['E']['overlap']),
                     max(o[i] for o in res['stiff']['overlap'])))

        def spread(side):
            o = res[side]['overlap']
            return '%.3f / %.3f-%.3f' % (
                max(x[2] for x in o), min(x[3] for x in o),
                max(x[3] for x in o))
        print('| a step\'s largest overlap/radius: median / 99 %% of the '
              'steps (range over the shots) | %s | %s | | |'
              % (spread('E'), spread('stiff')))
        ratio = [b/a for a, b in zip(res['E']['cpu'], res['stiff']['cpu'])]
        print('| solver CPU time [s] | %.0f | %.0f | %.2f times | |'
              % (stats(res['E']['cpu'])[0], stats(res['stiff']['cpu'])[0],
                 sum(ratio)/len(ratio)))


if __name__ == '__main__':
    main()
