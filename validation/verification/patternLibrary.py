#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""The pattern library (run/patternShot/patterns/) at its test sizes.

Each job is copied to the build folder and run by run/patternShot/Allrun
(mesh, every setting it names here, the report without pictures):
- twoPockets, run/disamatic's chamber through the template (its pattern an
  STL, its vents round plugs of the same open areas), all three settings.
  References: run/disamatic's mesh (1226 cubes of 8 mm, README) and its
  table (run/disamatic/README.md, 4-shot means of the suite's
  disamaticVents): sand injected within 3 %, each pocket within 1.5 g
  (about three times a shot's scatter of 0.3-0.6 g, README); each pocket
  holds more than 5 g more with its own vent open (the README's finding).
  The template's sand file is run/disamatic's, character for character.
- ribShadow, two mirror-image pockets, a rib over one, pocket vents
  closed, beside its control without the rib (-size noRib): without the
  rib the pockets agree within 1 g (the chamber is symmetric; two shots'
  scatter); with it the shadowed pocket holds at least 1 g less than
  without it, and the free one stays within 1.5 g of its control.
- partLike, patterns on both plates (bosses off the cell grid), a deep
  narrow pocket and a shallow one, plugs smaller than a cell: the mesh
  passes checkMesh with snapped (non-orthogonal, below 65 degrees) cells,
  the groups' open areas equal their plugs' within 1 %, both settings run
  and the report has both cavities; the sand balance closes.
About 5 minutes on 2 cores.
"""

import math
import os
import re
import shutil
import subprocess

import verification as V

TEMPLATE = os.path.join(V.ROOT, 'run', 'patternShot')


def run_job(name, *options, size=None):
    """Copy the library job to the build folder (inputs only) and run it;
    return its output folder."""
    src = os.path.join(TEMPLATE, 'patterns', name)
    job = os.path.join(V.BUILD, 'patternLibrary', name)
    if size is None:
        if os.path.exists(job):
            shutil.rmtree(job)
        shutil.copytree(src, job, ignore=shutil.ignore_patterns(
            'mesh', 'runs', 'report', '*.stl', 'noRib', 'full'))
        # the sizes/ folder is an input: copy it back whole
        if os.path.isdir(os.path.join(src, 'sizes')):
            shutil.rmtree(os.path.join(job, 'sizes'), ignore_errors=True)
            shutil.copytree(os.path.join(src, 'sizes'),
                            os.path.join(job, 'sizes'))
    cmd = [os.path.join(TEMPLATE, 'Allrun'), '-job', job, '-noPictures']
    cmd += list(options) + (['-size', size] if size else [])
    proc = subprocess.run(cmd, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    out = job if size is None else os.path.join(job, size)
    V.require(f'{name}{" -size " + size if size else ""}: Allrun ends',
              proc.returncode == 0, f'exit {proc.returncode}')
    if proc.returncode:
        print(proc.stdout[-4000:])
        V.finish()
    return out


def final_masses(out, setting):
    """The cavities' final masses [g] of a run, by name."""
    log = open(os.path.join(out, 'runs', setting, 'log.sandShotFoam')).read()
    last = [l for l in log.splitlines() if l.startswith('cavityMass:')][-1]
    return {m.group(1): 1000*float(m.group(2))
            for m in re.finditer(r'(\w+) = (\S+) kg', last)}


def injected(out, setting):
    rows, _ = V.time_series(os.path.join(out, 'runs', setting), 'sandMass.dat')
    return 1000*rows[-1][1], max(abs(r[5]) for r in rows)


def disamatic_table():
    """run/disamatic/README.md's table: setting name -> (injected, upper,
    lower) [g]."""
    text = open(os.path.join(V.ROOT, 'run', 'disamatic', 'README.md')).read()
    rows = re.findall(r'^\| \d (\w+) \| ([\d.]+) \|[^|]+\|[^|]+\|[^|]+\| '
                      r'([\d.]+) \| ([\d.]+) \|$', text, re.M)
    return {r[0]: tuple(float(x) for x in r[1:]) for r in rows}


def two_pockets():
    V.header('twoPockets: run/disamatic through the template')
    sand = [open(os.path.join(V.ROOT, 'run', c, 'constant',
                              'greenSandCoefficients')).read()
            for c in ('patternShot', 'disamatic')]
    V.require("the template's greenSandCoefficients is run/disamatic's",
              sand[0] == sand[1], '' if sand[0] == sand[1] else
              'run/patternShot/constant/greenSandCoefficients differs')
    out = run_job('twoPockets')
    check = open(os.path.join(out, 'mesh', 'log.checkMesh')).read()
    cells = int(re.search(r'cells:\s+(\d+)', check).group(1))
    V.check('air cells (run/disamatic: 1226)', cells, 1226, abs_tol=0)
    nonorth = float(re.search(r'non-orthogonality Max: (\S+)', check).group(1))
    V.bound('non-orthogonality max [deg] (cubes)', nonorth, upper=1e-3)
    ref = disamatic_table()
    V.require('run/disamatic README table read', len(ref) == 3,
              ' '.join(ref))
    mass = {}
    for s, (inj, upper, lower) in ref.items():
        m = final_masses(out, s)
        mass[s] = m
        got, balance = injected(out, s)
        V.check(f'{s}: sand injected [g]', got, inj, rel_tol=0.03)
        V.check(f'{s}: upper pocket [g]', m['upperPocket'], upper,
                abs_tol=1.5)
        V.check(f'{s}: lower pocket [g]', m['lowerPocket'], lower,
                abs_tol=1.5)
        V.bound(f'{s}: sand balance error [kg]', balance, upper=1e-9)
    V.bound('lower pocket: its vent open (2 - 1) [g]',
            mass['lowerPocketVents']['lowerPocket']
            - mass['noPocketVents']['lowerPocket'], 5)
    V.bound('upper pocket: its vent open (3 - 2) [g]',
            mass['bothPocketVents']['upperPocket']
            - mass['lowerPocketVents']['upperPocket'], 5)


def rib_shadow():
    V.header('ribShadow: the rib shadows its pocket (pocket vents closed)')
    rib = run_job('ribShadow', '-settings', 'noPocketVents')
    ctrl = run_job('ribShadow', '-settings', 'noPocketVents', size='noRib')
    with_rib = final_masses(rib, 'noPocketVents')
    without = final_masses(ctrl, 'noPocketVents')
    for k in ('freePocket', 'shadowedPocket'):
        print(f'    {k}: {with_rib[k]:.2f} g with the rib, '
              f'{without[k]:.2f} g without')
    V.bound('no rib: |free - shadowed| [g]',
            abs(without['freePocket'] - without['shadowedPocket']), upper=1)
    V.bound('shadowed pocket: no rib - rib [g]',
            without['shadowedPocket'] - with_rib['shadowedPocket'], 1)
    V.check('free pocket: rib against no rib [g]', with_rib['freePocket'],
            without['freePocket'], abs_tol=1.5)


def part_like():
    V.header('partLike: patterns on both plates, bosses off the grid')
    out = run_job('partLike')
    check = open(os.path.join(out, 'mesh', 'log.checkMesh')).read()
    V.require('checkMesh: Mesh OK', '\nMesh OK.' in check)
    nonorth = float(re.search(r'non-orthogonality Max: (\S+)', check).group(1))
    V.bound('non-orthogonality max [deg] (snapped)', nonorth, 1, 65)
    plugs = {'plates': [18, 18, 12], 'walls': [18, 18], 'deep': [6, 6],
             'shallow': [16]}
    for s in ('allVents', 'noPocketVents'):
        log = open(os.path.join(out, 'runs', s, 'log.sandShotFoam')).read()
        for g, ds in plugs.items():
            m = re.search(rf'^\s*{g}: \w+, .*open face area (\S+) mm\^2',
                          log, re.M)
            V.check(f'{s}: {g} open area [mm^2]', float(m.group(1)) if m
                    else 0, sum(math.pi/4*d*d for d in ds), rel_tol=0.01)
        V.bound(f'{s}: sand balance error [kg]', injected(out, s)[1],
                upper=1e-9)
    report = open(os.path.join(out, 'report', 'cavityMasses.md')).read()
    for cavity in ('deepPocket', 'shallowPocket'):
        V.require(f'report: {cavity}', f'{cavity} CFD-DEM [g]' in report)


if __name__ == '__main__':
    part_like()
    rib_shadow()
    two_pockets()
    V.finish()
