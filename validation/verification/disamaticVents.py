#!/usr/bin/env python3
"""disamaticVents: the chamber's vent settings at the test size.

Runs run/disamatic (./Allrun -size test) and checks what the study's main
result rests on:
- with the air coupled, the vent setting changes the sand in the pockets:
  opening the lower pocket's vents (setting 2 against 1) increases the
  lower pocket's sand, opening the upper pocket's as well (3 against 2)
  increases the upper pocket's; each increase must exceed twice the
  scatter of repeated shots (the same setting, another jitter seed) and
  three clusters' mass;
- DEM-only, the vent setting does not change the pockets' sand beyond that
  scatter (here the runs are identical: without the air the model does not
  see which vents are open);
- the sand balance, injected = in the chamber + retained + escaped, holds
  to 1e-12 kg in every step of every run;
- the default run is repeatable: a second run of setting 3 gives the same
  pocket masses to 1e-12 kg (serial runs are deterministic).
"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import verification as V  # noqa: E402

CASE = os.path.join(V.ROOT, 'run', 'disamatic')
WORK = os.path.join(V.ROOT, 'validation', 'build', 'verification',
                    'disamaticVents')
CLUSTER = 2500*3.141592653589793/6*0.004**3     # one 4 mm cluster [kg]


def setup():
    if os.path.exists(WORK):
        shutil.rmtree(WORK)
    def ignore(folder, entries):
        skip = {'polyMesh', 'triSurface', 'chamberGeometry'}
        if os.path.samefile(folder, CASE):
            skip |= {e for e in entries
                     if e in ('runs', 'report') or V.is_output(e)}
        return [e for e in entries if e in skip]
    shutil.copytree(CASE, WORK, ignore=ignore)


def allrun(*args):
    return subprocess.Popen(['./Allrun', '-size', 'test', '-noReport']
                            + list(args), cwd=WORK, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)


def wait(*procs):
    for p in procs:
        out, _ = p.communicate()
        if p.returncode:
            sys.stdout.write(out[-6000:])
            raise SystemExit('disamaticVents: Allrun failed')


def rows(run, sub, name):
    """Numbers of runs/<run>/postProcessing/<sub>/0/<name>."""
    path = os.path.join(WORK, 'runs', run, 'postProcessing', sub, '0', name)
    with open(path) as f:
        return [[float(x) for x in line.split()] for line in f
                if line.strip() and not line.startswith('#')]


def pockets(run):
    last = rows(run, 'lagrangian/sandCloud/cavities', 'cavityMass.dat')[-1]
    return {'upper': last[1], 'lower': last[3]}


def main():
    setup()
    # The three settings and a DEM-only run, then another seed of setting 1
    # (coupled and DEM-only), the DEM-only run of setting 3 and a repeat
    # of setting 3: two at a time
    wait(allrun())
    shutil.move(os.path.join(WORK, 'runs', '3-bothPocketVents'),
                os.path.join(WORK, 'runs', 'first-3-bothPocketVents'))
    wait(allrun('-vents', '1', '-seed', '1'))
    wait(allrun('-vents', '3', '-dem'), allrun('-vents', '3', '-coupled'))

    m = {r: pockets(r) for r in (
        '1-noPocketVents', '2-lowerPocketVents', '3-bothPocketVents',
        'first-3-bothPocketVents', '1-noPocketVents-seed1',
        '1-noPocketVents-dem', '3-bothPocketVents-dem',
        '1-noPocketVents-dem-seed1')}
    print('\nPocket sand [g] at the end of the shot:')
    for r, v in m.items():
        print('  %-28s upper %8.3f  lower %8.3f'
              % (r, 1000*v['upper'], 1000*v['lower']))

    V.header('Air coupled: the vents steer the sand')
    for pocket, closed, opened in (('lower', '1-noPocketVents',
                                    '2-lowerPocketVents'),
                                   ('upper', '2-lowerPocketVents',
                                    '3-bothPocketVents')):
        scatter = abs(m['1-noPocketVents'][pocket]
                      - m['1-noPocketVents-seed1'][pocket])
        gain = m[opened][pocket] - m[closed][pocket]
        need = max(2*scatter, 3*CLUSTER)
        V.require('%s pocket: opening its vents adds sand' % pocket,
                  gain > need, '%+.2f g > %.2f g' % (1000*gain, 1000*need))

    V.header('DEM only: the vent setting does not matter')
    for pocket in ('upper', 'lower'):
        scatter = abs(m['1-noPocketVents-dem'][pocket]
                      - m['1-noPocketVents-dem-seed1'][pocket])
        change = abs(m['3-bothPocketVents-dem'][pocket]
                     - m['1-noPocketVents-dem'][pocket])
        V.require('%s pocket: setting 3 against 1 within scatter' % pocket,
                  change <= max(scatter, CLUSTER),
                  '%.2f g <= %.2f g' % (1000*change,
                                         1000*max(scatter, CLUSTER)))

    V.header('Sand balance: injected = in chamber + retained + escaped')
    for r in m:
        balance = max(abs(row[5]) for row in rows(r, 'sandShot',
                                                  'sandMass.dat'))
        V.check('%s: max |imbalance| [kg]' % r, balance, 0, abs_tol=1e-12)

    V.header('Repeatability: setting 3 run twice')
    for pocket in ('upper', 'lower'):
        V.check('%s pocket sand [kg]' % pocket,
                m['3-bothPocketVents'][pocket],
                m['first-3-bothPocketVents'][pocket], abs_tol=1e-12)
    V.finish()


if __name__ == '__main__':
    main()
