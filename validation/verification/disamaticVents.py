#!/usr/bin/env python3
"""disamaticVents: the chamber's vent settings over repeated shots.

Runs run/disamatic at its default size (the 128 x 96 x 40 mm chamber, a
reduced machine chamber) for vent settings 1 (no pocket vents) and 2 (the
lower pocket's vents open), shots that differ only in the jitter seed,
four a setting with the air coupled and two DEM-only:
  ./Allrun -vents "1 2" -coupled -seed "0 1 2 3" -noReport
  ./Allrun -vents "1 2" -dem -demEach -seed "0 1" -noReport
and, beside it in another folder, setting 3 twice at the test size. It
checks
- the vent effect with the air coupled: opening the lower pocket's vents
  raises its sand by at least 2 standard errors of the difference of the
  means (four shots a setting; one-sided, about 95 % confidence; the
  standard deviation of a shot pooled over all the groups of repeated
  shots). Measured 2026-12-15 at this size over 8 shots a setting:
  +3.1 g on 13.8 g, a shot scattering by about 1 g, so the check fails by
  chance in about 1.4 % of runs (simulated). In CI of 54fcf7d (the
  current kernel and air settings): +2.08 g on 15.41 g, 3.0 standard
  errors, a shot scattering by 0.97 g;
- no vent effect DEM-only: without the air the setting does not enter the
  model, so the same difference, over two shots a setting, lies within 3.5
  standard errors (a false alarm in about 0.8 % of runs);
- the sand balance, injected = in the chamber + retained + escaped, to
  1e-12 kg in every step of every run;
- repeatability: setting 3 run again in the same folder gives the same
  pocket masses to 1e-12 kg.
Why repeated shots rather than one run a setting: OpenFOAM's PairCollision
sums the contacts of particles sharing a cell in memory-address order, so a
change of the heap layout (another folder, a longer openGroups list)
changes the last bits, which the granular flow amplifies into another,
statistically equivalent shot (README of run/disamatic). The upper pocket's
masses are printed, not asserted: it fills beside the jet, and opening
its vents changes it by +0.13 g (standard error 0.49 g) over 12 shots a
setting, no effect (README of run/disamatic).
"""
import math
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import verification as V  # noqa: E402

CASE = os.path.join(V.ROOT, 'run', 'disamatic')
BUILD = os.path.join(V.ROOT, 'validation', 'build', 'verification')
WORK = os.path.join(BUILD, 'disamaticVents')
REPEAT = os.path.join(BUILD, 'disamaticVentsRepeat')
# Four shots a setting coupled (the vent effect), two DEM-only (no effect)
SEEDS = (0, 1, 2, 3)
DEM_SEEDS = (0, 1)
SETTINGS = {1: '1-noPocketVents', 2: '2-lowerPocketVents'}


def setup(work):
    if os.path.exists(work):
        shutil.rmtree(work)

    def ignore(folder, entries):
        skip = {'polyMesh', 'triSurface', 'chamberGeometry'}
        if os.path.samefile(folder, CASE):
            skip |= {e for e in entries
                     if e in ('runs', 'report') or V.is_output(e)}
        return [e for e in entries if e in skip]
    shutil.copytree(CASE, work, ignore=ignore)


def allrun(work, *args):
    return subprocess.Popen(['./Allrun', '-noReport'] + list(args),
                            cwd=work, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)


def wait(*procs):
    for p in procs:
        out, _ = p.communicate()
        if p.returncode:
            sys.stdout.write(out[-6000:])
            raise SystemExit('disamaticVents: Allrun failed')


def rows(work, run, sub, name):
    """Numbers of runs/<run>/postProcessing/<sub>/0/<name>."""
    path = os.path.join(work, 'runs', run, 'postProcessing', sub, '0', name)
    with open(path) as f:
        return [[float(x) for x in line.split()] for line in f
                if line.strip() and not line.startswith('#')]


def pockets(work, run):
    last = rows(work, run, 'lagrangian/sandCloud/cavities',
                'cavityMass.dat')[-1]
    return {'upper': last[1], 'lower': last[3]}


def name(setting, coupled, seed):
    n = SETTINGS[setting] + ('' if coupled else '-dem')
    return n + ('-seed%d' % seed if seed else '')


def pooled_sd(groups):
    """Standard deviation of one shot, pooled over groups of repeated
    shots (each about its own mean)."""
    ss = sum(sum((v - sum(g)/len(g))**2 for v in g) for g in groups)
    return math.sqrt(ss/(sum(len(g) for g in groups) - len(groups)))


def main():
    setup(WORK)
    setup(REPEAT)
    shots = allrun(WORK, '-vents', '1 2', '-coupled',
                   '-seed', ' '.join(str(k) for k in SEEDS))
    # The DEM-only shots in the same folder once its mesh is there, and the
    # repeat at the test size in its own folder, beside the coupled shots
    stamp = os.path.join(WORK, 'constant', 'polyMesh', 'stamp')
    while not os.path.exists(stamp) and shots.poll() is None:
        time.sleep(2)
    dem = allrun(WORK, '-vents', '1 2', '-dem', '-demEach',
                 '-seed', ' '.join(str(k) for k in DEM_SEEDS))
    repeat = allrun(REPEAT, '-size', 'test', '-vents', '3', '-coupled')
    wait(repeat)
    shutil.move(os.path.join(REPEAT, 'runs', '3-bothPocketVents'),
                os.path.join(REPEAT, 'runs', 'first-3-bothPocketVents'))
    repeat = allrun(REPEAT, '-size', 'test', '-vents', '3', '-coupled')
    wait(repeat, dem, shots)

    runs = [(s, True, k) for s in SETTINGS for k in SEEDS] \
        + [(s, False, k) for s in SETTINGS for k in DEM_SEEDS]
    m = {r: pockets(WORK, name(*r)) for r in runs}
    print('\nPocket sand [g] at the end of the shot (default size):')
    for (s, c, k), v in m.items():
        print('  %-32s upper %7.3f  lower %7.3f'
              % (name(s, c, k), 1000*v['upper'], 1000*v['lower']))

    groups = {(c, st): [m[(st, c, k)]['lower']
                        for k in (SEEDS if c else DEM_SEEDS)]
              for c in (True, False) for st in SETTINGS}
    shot_sd = pooled_sd(list(groups.values()))
    print('\nLower pocket: one shot scatters by %.2f g (sd pooled over the '
          '4 groups of repeated shots)' % (1000*shot_sd))
    change = {}
    for c, label, seeds in ((True, 'air coupled', SEEDS),
                            (False, 'DEM only', DEM_SEEDS)):
        print('%s, setting 2 (lower pocket vents open) against 1:' % label)
        for pocket in ('upper', 'lower'):
            means = [sum(m[(st, c, k)][pocket] for k in seeds)/len(seeds)
                     for st in (1, 2)]
            print('  %s pocket: %.2f -> %.2f g (%+.2f g)'
                  % (pocket, 1000*means[0], 1000*means[1],
                     1000*(means[1] - means[0])))
        lower = groups[(c, 2)], groups[(c, 1)]
        change[c] = (sum(lower[0])/len(lower[0]) - sum(lower[1])/len(lower[1]),
                     shot_sd*math.sqrt(2.0/len(seeds)))

    V.header('Vent effect: the lower pocket with its vents open, %d shots '
             'a setting coupled, %d DEM-only' % (len(SEEDS), len(DEM_SEEDS)))
    gain, se = change[True]
    V.bound('air coupled: gain / its standard error', gain/se, lower=2.0)
    dem, se = change[False]
    V.bound('DEM only: |change| / its standard error', abs(dem)/se,
            upper=3.5)

    V.header('Sand balance: injected = in chamber + retained + escaped')
    for (s, c, k) in m:
        r = name(s, c, k)
        balance = max(abs(row[5]) for row in rows(WORK, r, 'sandShot',
                                                  'sandMass.dat'))
        V.check('%s: max |imbalance| [kg]' % r, balance, 0, abs_tol=1e-12)

    V.header('Repeatability: setting 3 run twice in the same folder '
             '(test size)')
    again = pockets(REPEAT, '3-bothPocketVents')
    first = pockets(REPEAT, 'first-3-bothPocketVents')
    for pocket in ('upper', 'lower'):
        V.check('%s pocket sand [kg]' % pocket, again[pocket], first[pocket],
                abs_tol=1e-12)
    V.finish()


if __name__ == '__main__':
    main()
