#!/usr/bin/env python3
"""disamaticVents: the chamber's vent settings at the test size.

Runs run/disamatic (./Allrun -size test): settings 1 and 3 with the air
coupled and DEM-only, another jitter seed of setting 1 (both), and a
second run of setting 3 in the same folder. It checks
- the sand balance, injected = in the chamber + retained + escaped, to
  1e-12 kg in every step of every run;
- repeatability: setting 3 run again in the same folder gives the same
  pocket masses to 1e-12 kg.
It prints, not asserts, the pocket masses of setting 3 against setting 1
(coupled and DEM-only) beside the scatter of two shots of setting 1 that
differ only in the jitter seed. Measured (README of run/disamatic): the
change with the vent setting is within that scatter, coupled and DEM-only,
so "opening a pocket's vents adds sand" is not shown by this model at
these sizes. DEM-only runs of the two settings are not bitwise equal
either: OpenFOAM's PairCollision sums the contacts of particles sharing a
cell in memory-address order, so any change of the heap layout (a longer
openGroups list) changes the last bits, which the granular flow amplifies.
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
    # Settings 1 and 3 coupled and a DEM-only run, then another seed of
    # setting 1 (coupled and DEM-only), the DEM-only run of setting 3 and a
    # repeat of setting 3: two at a time
    wait(allrun('-vents', '1 3'))
    shutil.move(os.path.join(WORK, 'runs', '3-bothPocketVents'),
                os.path.join(WORK, 'runs', 'first-3-bothPocketVents'))
    wait(allrun('-vents', '1', '-seed', '1'))
    wait(allrun('-vents', '3', '-dem'), allrun('-vents', '3', '-coupled'))

    m = {r: pockets(r) for r in (
        '1-noPocketVents', '3-bothPocketVents', 'first-3-bothPocketVents',
        '1-noPocketVents-seed1', '1-noPocketVents-dem',
        '3-bothPocketVents-dem', '1-noPocketVents-dem-seed1')}
    print('\nPocket sand [g] at the end of the shot:')
    for r, v in m.items():
        print('  %-28s upper %8.3f  lower %8.3f'
              % (r, 1000*v['upper'], 1000*v['lower']))

    print('\nAir coupled, setting 3 against 1 (not asserted, see above):')
    for pocket in ('upper', 'lower'):
        scatter = abs(m['1-noPocketVents'][pocket]
                      - m['1-noPocketVents-seed1'][pocket])
        gain = m['3-bothPocketVents'][pocket] - m['1-noPocketVents'][pocket]
        print('  %s pocket: %+.2f g with its vents open; scatter of two '
              'shots %.2f g' % (pocket, 1000*gain, 1000*scatter))

    print('DEM only, setting 3 against 1 (not asserted, see above):')
    for pocket in ('upper', 'lower'):
        scatter = abs(m['1-noPocketVents-dem'][pocket]
                      - m['1-noPocketVents-dem-seed1'][pocket])
        change = (m['3-bothPocketVents-dem'][pocket]
                  - m['1-noPocketVents-dem'][pocket])
        print('  %s pocket: %+.2f g; scatter of two shots %.2f g'
              % (pocket, 1000*change, 1000*scatter))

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
