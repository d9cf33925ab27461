#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""sweep: what each calibration test pins down.

Runs a calibration case (its test size) once for each value of each swept
coefficient, the others at the case's values, and writes, in
sweeps/<case>/:
- sweep.csv and sweep.md: every run's observables;
- <coefficient>.png: each observable against that coefficient (gnuplot);
- sensitivity.md: the change of each observable over each coefficient's
  range, the lever of each test.

  ./sweep.py                         the sand pile, all four coefficients
  ./sweep.py -case ringShear         the ring shear test (or slump)
  ./sweep.py -case ringShearSchulze  the ring shear's Schulze procedure
  ./sweep.py -coefficients W,muRpp   some of them (names below)
  ./sweep.py -jobs 2                 runs at a time (default: the cores)

Coefficients (constant/greenSandCoefficients of the case) and their
ranges, each around the representative value of the chamber's file:
  muSpp  particleParticle/staticFriction     0.3  0.6  0.9
  muRpp  particleParticle/rollingResistance  0.1  0.3  0.5
  W      particleParticle/cohesionEnergy     0    0.05 0.1   [J/m^2]
  muRpw  particleWall/rollingResistance      0.05 0.2  0.4
"""
import argparse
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
}

# Each case: its observables, each read from a postProcessing file of the
# run: ('last', column) of its last data line, ('line', k, column) of its
# k-th data line, ('mean', column) over its data lines, or ('header', key)
# the number after "# key" in its header
PILE = 'postProcessing/lagrangian/sandCloud/pile/0/pileProfile.dat'
LOCUS = 'postProcessing/lagrangian/sandCloud/shear/0/yieldLocus.dat'
PRESHEAR = 'postProcessing/lagrangian/sandCloud/shear/0/preShear.dat'
SLUMP = 'postProcessing/lagrangian/sandCloud/slump/0/pileProfile.dat'
CASES = {
    'sandPile': [
        ('height', PILE, ('last', 2), 'm'),
        ('baseRadius', PILE, ('last', 3), 'm'),
        ('angleOfRepose', PILE, ('last', 4), 'deg'),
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
    'slump': [
        ('slump', SLUMP, ('last', 5), 'm'),
        ('spread', SLUMP, ('last', 6), 'm'),
    ],
}

# A sweep that is a case run another way: its case folder and Allrun's
# options
VARIANTS = {
    'ringShearSchulze': ('ringShear', ['-procedure', 'schulze']),
}

COEFFS_FILE = 'constant/greenSandCoefficients'


def is_output(entry):
    if entry.startswith(('log.', 'processor')) or entry.endswith('.foam'):
        return True
    if entry in ('postProcessing', 'sweeps'):
        return True
    try:
        return float(entry) != 0
    except ValueError:
        return False


def make_run(case, folder, entry, value):
    if os.path.exists(folder):
        shutil.rmtree(folder)
    src = os.path.join(HERE, case)
    shutil.copytree(src, folder, ignore=lambda d, e: [
        x for x in e if os.path.samefile(d, src) and is_output(x)])
    subprocess.run(['foamDictionary', '-entry', entry, '-set', repr(value),
                    os.path.join(folder, COEFFS_FILE)], check=True,
                   stdout=subprocess.DEVNULL)


def read_value(folder, entry):
    return float(subprocess.run(
        ['foamDictionary', '-entry', entry, '-value',
         os.path.join(folder, COEFFS_FILE)], check=True,
        stdout=subprocess.PIPE, text=True).stdout)


def read_observable(path, how):
    with open(path) as f:
        lines = [line.split() for line in f if line.strip()]
    data = [l for l in lines if not l[0].startswith('#')]
    if how[0] == 'last':
        return float(data[-1][how[1]])
    if how[0] == 'line':
        return float(data[how[1]][how[2]])
    if how[0] == 'mean':
        return sum(float(l[how[1]]) for l in data)/len(data)
    for l in lines:
        if l[0] == '#' and len(l) > 2 and l[1] == how[1]:
            return float(l[2])
    raise SystemExit('sweep: no "# %s" in %s' % (how[1], path))


def observables(case, folder):
    return {name: read_observable(os.path.join(folder, path), how)
            for name, path, how, _ in CASES[case]}


def run_all(runs, jobs, options=()):
    """runs: list of folders; Allrun (with options) in each, `jobs` at a
    time."""
    waiting, running = list(runs), []
    start = time.time()
    while waiting or running:
        while waiting and len(running) < jobs:
            folder = waiting.pop(0)
            log = open(os.path.join(folder, 'log.Allrun'), 'w')
            running.append((folder, subprocess.Popen(
                ['./Allrun'] + list(options), cwd=folder, stdout=log,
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


def plot(out, coef, rows, spec):
    label = COEFFICIENTS[coef][2]
    data = os.path.join(out, coef + '.dat')
    names = [n for n, _, _, _ in spec]
    with open(data, 'w') as f:
        f.write('# %s %s\n' % (coef, ' '.join(names)))
        for value, obs in rows:
            f.write('%g %s\n' % (value, ' '.join('%.6g' % obs[n]
                                                 for n in names)))
    n = len(names)
    script = ['set terminal pngcairo noenhanced size %d,360' % (360*n),
              "set output '%s'" % os.path.join(out, coef + '.png'),
              'set multiplot layout 1,%d' % n, 'set grid']
    for k, (name, _, _, unit) in enumerate(spec):
        script += ["set xlabel '%s'" % label,
                   "set ylabel '%s [%s]'" % (name, unit),
                   "plot '%s' using 1:%d with linespoints pt 7 notitle"
                   % (data, k + 2)]
    script.append('unset multiplot')
    subprocess.run(['gnuplot'], input='\n'.join(script), text=True,
                   check=True)


def main():
    ap = argparse.ArgumentParser(
        description='Sweep the green-sand coefficients over a calibration '
                    'case (see the docstring of this script).')
    ap.add_argument('-case', default='sandPile', choices=sorted(CASES))
    ap.add_argument('-coefficients', default=','.join(COEFFICIENTS))
    ap.add_argument('-jobs', type=int, default=os.cpu_count() or 1)
    ap.add_argument('-output', default=None,
                    help='folder of the runs and results (default '
                         'sweeps/<case>)')
    args = ap.parse_args()
    if not os.environ.get('SANDSHOT_DIR'):
        raise SystemExit('sweep: source etc/bashrc of sandShotFoam first')
    coefs = args.coefficients.split(',')
    for c in coefs:
        if c not in COEFFICIENTS:
            raise SystemExit('sweep: unknown coefficient %s (one of %s)'
                             % (c, ', '.join(COEFFICIENTS)))
    spec = CASES[args.case]
    case, options = VARIANTS.get(args.case, (args.case, []))
    out = os.path.abspath(args.output
                          or os.path.join(HERE, 'sweeps', args.case))
    os.makedirs(out, exist_ok=True)

    # The case as it is (one run), then each coefficient's other values
    base = os.path.join(out, 'base')
    make_run(case, base, COEFFICIENTS[coefs[0]][0],
             read_value(os.path.join(HERE, case), COEFFICIENTS[coefs[0]][0]))
    folders, plan = [base], {}
    for c in coefs:
        entry, values, _ = COEFFICIENTS[c]
        here = read_value(base, entry)
        plan[c] = []
        for v in values:
            if abs(v - here) < 1e-12:
                plan[c].append((v, base))
                continue
            folder = os.path.join(out, '%s-%g' % (c, v))
            make_run(case, folder, entry, v)
            folders.append(folder)
            plan[c].append((v, folder))
    print('sweep: %d runs of %s, %d at a time' % (len(folders), case,
                                                   args.jobs), flush=True)
    run_all(folders, args.jobs, options)

    names = [n for n, _, _, _ in spec]
    csv = ['coefficient,entry,value,' + ','.join(names)]
    md = ['# Sweep of %s (test size)' % args.case, '',
          '| coefficient | value | ' + ' | '.join(
              '%s [%s]' % (n, u) for n, _, _, u in spec) + ' |',
          '|---|---|' + '---|'*len(names)]
    sens = ['# What %s is sensitive to' % args.case, '',
            'Change of each observable from the lowest to the highest value '
            'of each coefficient (the others at the case\'s values).', '',
            '| coefficient | range | ' + ' | '.join(
                'change of %s [%s]' % (n, u)
                for n, _, _, u in spec) + ' |',
            '|---|---|' + '---|'*len(names)]
    for c in coefs:
        rows = [(v, observables(args.case, f)) for v, f in plan[c]]
        plot(out, c, rows, spec)
        for v, obs in rows:
            csv.append('%s,%s,%g,%s' % (c, COEFFICIENTS[c][0], v, ','.join(
                '%.6g' % obs[n] for n in names)))
            md.append('| %s | %g | %s |' % (COEFFICIENTS[c][2], v, ' | '.join(
                '%.4g' % obs[n] for n in names)))
        lo, hi = rows[0], rows[-1]
        sens.append('| %s | %g to %g | %s |' % (
            COEFFICIENTS[c][2], lo[0], hi[0],
            ' | '.join('%+.4g' % (hi[1][n] - lo[1][n]) for n in names)))
    for name, text in (('sweep.csv', csv), ('sweep.md', md),
                       ('sensitivity.md', sens)):
        with open(os.path.join(out, name), 'w') as f:
            f.write('\n'.join(text) + '\n')
    print('\n'.join(md + [''] + sens))
    print('sweep: results in %s' % out)


if __name__ == '__main__':
    sys.exit(main())
