#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""sweep: what each calibration test pins down.

Runs a calibration case (its test size) once (or -realisations times)
for each value of each swept coefficient, the others at the case's
values, and writes, in
sweeps/<case>/:
- sweep.csv and sweep.md: every run's observables;
- <coefficient>.png: each observable against that coefficient (gnuplot);
- sensitivity.md: the change of each observable over each coefficient's
  range, the lever of each test.

  ./sweep.py                         the sand pile, all four coefficients
  ./sweep.py -case ringShear         the ring shear test (or slump)
  ./sweep.py -case ringShearSchulze  the ring shear's Schulze procedure
  ./sweep.py -case chamber -realisations 4
                                     the chamber itself (../disamatic,
                                     vent setting 3, coupled): its
                                     pockets and the sand injected
  ./sweep.py -coefficients W,muRpp   some of them (names below)
  ./sweep.py -coefficients muSpp -values muSpp=0.1,0.2,0.3
                                     other values than the ranges below
  ./sweep.py -jobs 2                 runs at a time (default: the cores)
  ./sweep.py -realisations 4         each value poured/filled 4 times
                                     (Allrun -seed 0..3): means, their
                                     standard errors, a run's scatter
  ./sweep.py -realisations 4 -firstSeed 4   other fills (seeds 4..7)
  ./sweep.py -set sandParticle/youngsModulus=5e7
                                     every run with an entry of
                                     constant/greenSandCoefficients set
                                     (here the pile at the chamber's
                                     modulus, as the ring shear's case
                                     is)

A test-size run is one realisation of a chaotic granular flow: another
fill of the same sand (another seed) moves the pile's height by about
0.6 mm and the slump by 1.2 mm, as much as some coefficients do over
their ranges. The sensitivity table therefore gives each change with its
standard error, and names the coefficient that leads each observable and
by what factor over the next one.

Coefficients (constant/greenSandCoefficients of the case) and their
ranges, each around the representative value of the chamber's file:
  muSpp  particleParticle/staticFriction     0.3  0.6  0.9
  muRpp  particleParticle/rollingResistance  0.1  0.3  0.5
  W      particleParticle/cohesionEnergy     0    0.05 0.1   [J/m^2]
  muRpw  particleWall/rollingResistance      0.05 0.2  0.4
and, not swept unless named, the softened modulus of the clusters (does
a test's answer depend on it? the chamber's pockets are converged from
10 E on, validation/performance/README.md):
  E      sandParticle/youngsModulus          5e6  1e7  5e7   [Pa]
"""
import argparse
import glob
import math
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))

COEFFICIENTS = {
    'muSpp': ('particleParticle/staticFriction', (0.3, 0.6, 0.9),
              'mu_s,p-p'),
    'muRpp': ('particleParticle/rollingResistance', (0.1, 0.3, 0.5),
              'mu_r,p-p'),
    'W': ('particleParticle/cohesionEnergy', (0.0, 0.05, 0.1),
          'W [J/m^2]'),
    'muRpw': ('particleWall/rollingResistance', (0.05, 0.2, 0.4),
              'mu_r,p-w'),
    # Not calibrated: whether a test answers to the softened modulus
    'E': ('sandParticle/youngsModulus', (5e6, 1e7, 5e7), 'E [Pa]'),
}
CALIBRATED = ('muSpp', 'muRpp', 'W', 'muRpw')

# Each case: its observables, each read from a postProcessing file of the
# run: ('last', column) of its last data line, ('line', k, column) of its
# k-th data line, ('mean', column) over its data lines, ('window', column,
# t0, t1) over the lines of time t0 to t1, ('drop', column, t0, t1) that
# mean minus the last line's value, or ('header', key) the number after
# "# key" in its header
PILE = 'postProcessing/lagrangian/sandCloud/pile/0/pileProfile.dat'
LOCUS = 'postProcessing/lagrangian/sandCloud/shear/0/yieldLocus.dat'
PRESHEAR = 'postProcessing/lagrangian/sandCloud/shear/0/preShear.dat'
SLUMP = 'postProcessing/lagrangian/sandCloud/slump/0/pileProfile.dat'
CHAMBER = 'runs/*/postProcessing/'
CASES = {
    'sandPile': [
        ('height', PILE, ('last', 2), 'm'),
        ('baseRadius', PILE, ('last', 3), 'm'),
        ('angleOfRepose', PILE, ('last', 4), 'deg'),
        # the pile while the sand still pours (0.5-0.65 s of the 0.684 s
        # pour): a heap whose surface flows, its height set by how far the
        # clusters roll; and how far it sinks once the pour stops (that
        # height minus the final one), which cohesion holds up
        ('heightPouring', PILE, ('window', 2, 0.5, 0.65), 'm'),
        ('settlingDrop', PILE, ('drop', 2, 0.5, 0.65), 'm'),
        # the settled pile's shoulder (the profile at flankRadius, 0.7 of
        # the base radius), which cohesion holds up
        ('flankHeight', PILE, ('last', 5), 'm'),
        # the upper cone's angle (the chord of the settled profile between
        # upperSlope's radii), which rolling resistance sets
        ('upperSlope', PILE, ('last', 6), 'deg'),
    ],
    'ringShear': [
        ('tau250', LOCUS, ('line', 0, 4), 'Pa'),
        ('tau500', LOCUS, ('line', 1, 4), 'Pa'),
        ('tau1000', LOCUS, ('line', 2, 4), 'Pa'),
        ('frictionAngle', LOCUS, ('header', 'frictionAngle_deg'), 'deg'),
        ('cohesion', LOCUS, ('header', 'cohesion_Pa'), 'Pa'),
    ],
    'ringShearSchulze': [
        ('preShear1000', PRESHEAR, ('mean', 4), 'Pa'),
        ('failure250', LOCUS, ('line', 0, 4), 'Pa'),
        ('failure500', LOCUS, ('line', 1, 4), 'Pa'),
        ('failure750', LOCUS, ('line', 2, 4), 'Pa'),
        ('frictionAngle', LOCUS, ('header', 'frictionAngle_deg'), 'deg'),
        ('cohesion', LOCUS, ('header', 'cohesion_Pa'), 'Pa'),
    ],
    # the chamber itself (run/disamatic, setting 3, coupled): what the
    # prediction answers to; Allrun writes the shot to runs/<its name>/
    'chamber': [
        ('upperPocket', CHAMBER + 'lagrangian/sandCloud/cavities/0/'
         'cavityMass.dat', ('last', 1), 'kg'),
        ('lowerPocket', CHAMBER + 'lagrangian/sandCloud/cavities/0/'
         'cavityMass.dat', ('last', 3), 'kg'),
        ('sandInjected', CHAMBER + 'sandShot/0/sandMass.dat',
         ('last', 1), 'kg'),
    ],
    'slump': [
        # the fill before the lift, and the spread early in the collapse
        # (the discrepancy study's observables, its studyDict)
        ('fillHeight', SLUMP, ('window', 2, 0.2, 0.25), 'm'),
        ('spreadEarly', SLUMP, ('window', 6, 0.45, 0.5), 'm'),
        ('slump', SLUMP, ('last', 5), 'm'),
        ('spread', SLUMP, ('last', 6), 'm'),
        # the radius of 95 % of the sand (pileProfile's runOut): the
        # clusters rolled out over the plate, stopped by mu_r,p-w
        ('runOut', SLUMP, ('last', 7), 'm'),
    ],
}

# A sweep that is a case run another way: its case folder and Allrun's
# options
VARIANTS = {
    'ringShearSchulze': ('ringShear', ['-procedure', 'schulze']),
    'chamber': (os.path.join('..', 'disamatic'),
                ['-vents', '3', '-coupled', '-noReport']),
}

COEFFS_FILE = 'constant/greenSandCoefficients'


def is_output(entry):
    if entry.startswith(('log.', 'processor')) or entry.endswith('.foam'):
        return True
    if entry in ('postProcessing', 'sweeps', 'runs', 'report'):
        return True
    try:
        return float(entry) != 0
    except ValueError:
        return False


def make_run(case, folder, entry, value, fixed=()):
    """The case copied to folder, with entry = value and each (entry,
    value) of fixed set in its coefficients."""
    if os.path.exists(folder):
        shutil.rmtree(folder)
    src = os.path.join(HERE, case)
    shutil.copytree(src, folder, ignore=lambda d, e: [
        x for x in e if os.path.samefile(d, src) and is_output(x)])
    for e, v in list(fixed) + [(entry, repr(value))]:
        subprocess.run(['foamDictionary', '-entry', e, '-set', v,
                        os.path.join(folder, COEFFS_FILE)], check=True,
                       stdout=subprocess.DEVNULL)


def parse_fixed(case, settings, swept):
    """-set ENTRY=VALUE: entries of the case's coefficients, each there
    already (a misspelt one must not be added unread) and not swept."""
    fixed = []
    path = os.path.join(HERE, case, COEFFS_FILE)
    for s in settings:
        entry, sep, value = s.partition('=')
        if not sep or not entry or not value:
            raise SystemExit('sweep: -set wants ENTRY=VALUE, not %r' % s)
        if entry in swept:
            raise SystemExit('sweep: -set %s: that entry is swept' % entry)
        try:
            read_value(os.path.join(HERE, case), entry)
        except (subprocess.CalledProcessError, ValueError):
            raise SystemExit('sweep: -set %s: no number %s in %s'
                             % (s, entry, path))
        try:
            float(value)
        except ValueError:
            raise SystemExit('sweep: -set %s: %r is not a number'
                             % (s, value))
        fixed.append((entry, value))
    return fixed


def read_value(folder, entry):
    return float(subprocess.run(
        ['foamDictionary', '-entry', entry, '-value',
         os.path.join(folder, COEFFS_FILE)], check=True,
        stdout=subprocess.PIPE, text=True).stdout)


def read_observable(path, how):
    if '*' in path:
        found = glob.glob(path)
        if len(found) != 1:
            raise SystemExit('sweep: %d files match %s, not one'
                             % (len(found), path))
        path = found[0]
    with open(path) as f:
        lines = [line.split() for line in f if line.strip()]
    data = [l for l in lines if not l[0].startswith('#')]
    if how[0] == 'last':
        return float(data[-1][how[1]])
    if how[0] == 'line':
        return float(data[how[1]][how[2]])
    if how[0] == 'mean':
        return sum(float(l[how[1]]) for l in data)/len(data)
    if how[0] in ('window', 'drop'):
        rows = [float(l[how[1]]) for l in data
                if how[2] - 1e-9 <= float(l[0]) <= how[3] + 1e-9]
        if not rows:
            raise SystemExit('sweep: no lines of %g to %g s in %s'
                             % (how[2], how[3], path))
        mean = sum(rows)/len(rows)
        return mean - float(data[-1][how[1]]) if how[0] == 'drop' else mean
    for l in lines:
        if l[0] == '#' and len(l) > 2 and l[1] == how[1]:
            return float(l[2])
    raise SystemExit('sweep: no "# %s" in %s' % (how[1], path))


def observables(case, folder):
    return {name: read_observable(os.path.join(folder, path), how)
            for name, path, how, _ in CASES[case]}


def run_all(runs, jobs, options=()):
    """runs: list of (folder, seed); Allrun (with options and -seed) in
    each, `jobs` at a time."""
    waiting, running = list(runs), []
    start = time.time()
    while waiting or running:
        while waiting and len(running) < jobs:
            folder, seed = waiting.pop(0)
            log = open(os.path.join(folder, 'log.Allrun'), 'w')
            running.append((folder, subprocess.Popen(
                ['./Allrun'] + list(options) + ['-seed', str(seed)],
                cwd=folder, stdout=log,
                stderr=subprocess.STDOUT), log))
        time.sleep(2)
        for item in list(running):
            folder, proc, log = item
            if proc.poll() is not None:
                log.close()
                running.remove(item)
                if proc.returncode:
                    raise SystemExit('sweep: %s failed; see its log.*'
                                     % folder)
                print('sweep: %s done (%.0f s)'
                      % (os.path.relpath(folder, HERE), time.time() - start),
                      flush=True)


def plot(out, coef, rows, spec, scale, unit):
    """One PNG a coefficient: each observable's mean against its value,
    with the standard error of the mean as error bars."""
    label = COEFFICIENTS[coef][2]
    data = os.path.join(out, coef + '.dat')
    names = [n for n, _, _, _ in spec]
    with open(data, 'w') as f:
        f.write('# %s %s (mean, standard error)\n' % (coef, ' '.join(names)))
        for value, st in rows:
            f.write('%g %s\n' % (value, ' '.join(
                '%.6g %.3g' % (st[n][0], 0 if st[n][1] != st[n][1]
                               else st[n][1]) for n in names)))
    n = len(names)
    script = ['set terminal pngcairo noenhanced size %d,360' % (360*n),
              "set output '%s'" % os.path.join(out, coef + '.png'),
              'set multiplot layout 1,%d' % n, 'set grid', 'set offsets '
              'graph 0.05, graph 0.05, graph 0.05, graph 0.05']
    for k, name in enumerate(names):
        script += ["set xlabel '%s'" % label,
                   "set ylabel '%s [%s]'" % (name, unit[name]),
                   "plot '%s' using 1:%d:%d with yerrorlines pt 7 notitle"
                   % (data, 2*k + 2, 2*k + 3)]
    script.append('unset multiplot')
    subprocess.run(['gnuplot'], input='\n'.join(script), text=True,
                   check=True)


def main():
    ap = argparse.ArgumentParser(
        description='Sweep the green-sand coefficients over a calibration '
                    'case (see the docstring of this script).')
    ap.add_argument('-case', default='sandPile', choices=sorted(CASES))
    ap.add_argument('-coefficients', default=','.join(CALIBRATED))
    ap.add_argument('-jobs', type=int, default=os.cpu_count() or 1)
    ap.add_argument('-realisations', type=int, default=1,
                    help='runs a value, Allrun -seed 0..N-1 (default 1)')
    ap.add_argument('-firstSeed', type=int, default=0,
                    help='the first realisation\'s seed (default 0)')
    ap.add_argument('-set', action='append', default=[],
                    metavar='ENTRY=VALUE',
                    help='an entry of the case\'s greenSandCoefficients '
                         'set in every run (repeatable)')
    ap.add_argument('-values', action='append', default=[],
                    metavar='COEFFICIENT=V1,V2,...',
                    help='the values swept for a coefficient, in place of '
                         'its range in this script\'s docstring '
                         '(repeatable), e.g. '
                         'muSpp=0.1,0.2,0.3')
    ap.add_argument('-output', default=None,
                    help='folder of the runs and results (default '
                         'sweeps/<case>)')
    args = ap.parse_args()
    if not os.environ.get('SANDSHOT_DIR'):
        raise SystemExit('sweep: source etc/bashrc of sandShotFoam first')
    if args.realisations < 1 or args.firstSeed < 0:
        raise SystemExit('sweep: -realisations must be at least 1 and '
                         '-firstSeed not negative')
    coefs = args.coefficients.split(',')
    for c in coefs:
        if c not in COEFFICIENTS:
            raise SystemExit('sweep: unknown coefficient %s (one of %s)'
                             % (c, ', '.join(COEFFICIENTS)))
    sweptValues = {c: COEFFICIENTS[c][1] for c in coefs}
    for v in args.values:
        c, _, text = v.partition('=')
        if c not in coefs:
            raise SystemExit('sweep: -values %s: %s is not among the swept '
                             'coefficients (%s)' % (v, c, ','.join(coefs)))
        try:
            sweptValues[c] = tuple(sorted(float(x) for x in text.split(',')))
        except ValueError:
            raise SystemExit('sweep: -values %s: the values must be numbers '
                             'separated by commas' % v)
        if len(sweptValues[c]) < 2:
            raise SystemExit('sweep: -values %s: at least two values' % v)
    spec = CASES[args.case]
    case, options = VARIANTS.get(args.case, (args.case, []))
    fixed = parse_fixed(case, args.set,
                        [COEFFICIENTS[c][0] for c in coefs])
    out = os.path.abspath(args.output
                          or os.path.join(HERE, 'sweeps', args.case))
    os.makedirs(out, exist_ok=True)

    # The case as it is, then each coefficient's other values; each
    # `-realisations` times, realisation k with Allrun -seed k
    nReal = args.realisations
    base = os.path.join(out, 'base')
    runs = []      # (folder, seed)

    def point(folder, entry, value):
        folders = []
        for k in range(args.firstSeed, args.firstSeed + nReal):
            f = folder if k == 0 else '%s-seed%d' % (folder, k)
            make_run(case, f, entry, value, fixed)
            runs.append((f, k))
            folders.append(f)
        return folders

    entry0 = COEFFICIENTS[coefs[0]][0]
    baseFolders = point(base, entry0,
                        read_value(os.path.join(HERE, case), entry0))
    plan = {}
    for c in coefs:
        entry, _, _ = COEFFICIENTS[c]
        values = sweptValues[c]
        here = read_value(baseFolders[0], entry)
        plan[c] = []
        for v in values:
            if abs(v - here) < 1e-12:
                plan[c].append((v, baseFolders))
                continue
            plan[c].append((v, point(os.path.join(out, '%s-%g' % (c, v)),
                                     entry, v)))
    print('sweep: %d runs of %s (%d realisations a value), %d at a time'
          % (len(runs), case, nReal, args.jobs), flush=True)
    run_all(runs, args.jobs, options)

    names = [n for n, _, _, _ in spec]
    shown = {'m': (1e3, 'mm'), 'kg': (1e3, 'g')}    # the tables' units
    scale = {n: shown.get(u, (1, u))[0] for n, _, _, u in spec}
    unit = {n: shown.get(u, (1, u))[1] for n, _, _, u in spec}

    def stats(folders):
        """Mean, standard error of the mean and variance of one run, for
        each observable, over a point's realisations (in the table's
        units)."""
        obs = [observables(args.case, f) for f in folders]
        out = {}
        for n in names:
            x = [o[n]*scale[n] for o in obs]
            m = sum(x)/len(x)
            var = (sum((xi - m)**2 for xi in x)/(len(x) - 1)
                   if len(x) > 1 else float('nan'))
            out[n] = (m, math.sqrt(var/len(x)), var, x)
        return out

    csv = ['coefficient,entry,value,seed,' + ','.join(names)]
    md = ['# Sweep of %s (%s, %d realisation%s a value%s)'
          % (args.case, 'its default size' if args.case == 'chamber'
             else 'test size', nReal, 's' if nReal > 1 else '',
             ''.join(', %s = %s' % f for f in fixed)), '',
          '| coefficient | value | ' + ' | '.join(
              '%s [%s]' % (n, unit[n]) for n in names) + ' |',
          '|---|---|' + '---|'*len(names)]
    changes = {}       # coefficient -> {observable: (change, its error)}
    pooled = {n: [0.0, 0] for n in names}
    seen = set()
    for c in coefs:
        rows = [(v, f, stats(f)) for v, f in plan[c]]
        plot(out, c, [(v, st) for v, _, st in rows], spec, scale, unit)
        for v, folders, st in rows:
            for k, f in enumerate(folders):
                csv.append('%s,%s,%g,%d,%s' % (
                    c, COEFFICIENTS[c][0], v, args.firstSeed + k,
                    ','.join('%.6g' % (st[n][3][k]/scale[n])
                             for n in names)))
            md.append('| %s | %g | %s |' % (
                COEFFICIENTS[c][2], v, ' | '.join(
                    ('%.4g +- %.2g' % st[n][:2]) if nReal > 1
                    else '%.4g' % st[n][0] for n in names)))
            if nReal > 1 and folders[0] not in seen:
                seen.add(folders[0])
                for n in names:
                    pooled[n][0] += st[n][2]*(nReal - 1)
                    pooled[n][1] += nReal - 1
        lo, hi = rows[0][2], rows[-1][2]
        changes[c] = {n: (hi[n][0] - lo[n][0],
                          math.sqrt(hi[n][1]**2 + lo[n][1]**2))
                      for n in names}

    sens = ['# What %s is sensitive to' % args.case, '',
            'Change of each observable from the lowest to the highest value '
            'of each coefficient (the others at the case\'s values), the '
            'mean of %d realisation%s a value%s.'
            % (nReal, 's' if nReal > 1 else '',
               ' +- its standard error' if nReal > 1 else ''), '',
            '| coefficient | range | ' + ' | '.join(
                'change of %s [%s]' % (n, unit[n]) for n in names) + ' |',
            '|---|---|' + '---|'*len(names)]
    for c in coefs:
        label = COEFFICIENTS[c][2]
        values = sweptValues[c]
        sens.append('| %s | %g to %g | %s |' % (
            label, values[0], values[-1], ' | '.join(
                ('%+.3g +- %.2g' % changes[c][n]) if nReal > 1
                else '%+.4g' % changes[c][n][0] for n in names)))
    if nReal > 1:
        sens.append('| a run\'s scatter (standard deviation, pooled) | | '
                    + ' | '.join('%.2g' % math.sqrt(pooled[n][0]
                                                    / pooled[n][1])
                                 for n in names) + ' |')
    # Which coefficient leads each observable, by what factor over the next
    lead = ['', '| observable | leads | by (its change over the next '
            'largest) | the next |', '|---|---|---|---|']
    for n in names:
        order = sorted(coefs, key=lambda c: -abs(changes[c][n][0]))
        first = order[0]
        nxt = order[1] if len(order) > 1 else None
        ratio = (abs(changes[first][n][0])/abs(changes[nxt][n][0])
                 if nxt and changes[nxt][n][0] else float('inf'))
        lead.append('| %s | %s | %.2g | %s |' % (
            n, COEFFICIENTS[first][2], ratio,
            COEFFICIENTS[nxt][2] if nxt else '-'))
    sens += lead
    for name, text in (('sweep.csv', csv), ('sweep.md', md),
                       ('sensitivity.md', sens)):
        with open(os.path.join(out, name), 'w') as f:
            f.write('\n'.join(text) + '\n')
    print('\n'.join(md + [''] + sens))
    print('sweep: results in %s' % out)


if __name__ == '__main__':
    sys.exit(main())
