#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""A new user's pattern, end to end, through the template run/patternShot.

The pattern is none of the library's: a plate whose surface is a smooth
height field (a round boss and a round bowl-shaped pocket with sloped
walls, on a 2 mm grid of triangles), written here as a CAD export would be
(ASCII STL in mm, the pattern's frame), with the bowl's volume as a closed
16-sided prism for the cavity. A job folder with its patternParameters (a
96 x 64 x 40 mm chamber, 8 mm cells, three vent groups of round plugs: a
plug in the bowl's bottom, one on the swing plate, one on a side wall; two
vent settings; a 0.06 s shot) goes through run/patternShot/Allrun:
- the mesh: snappyHexMesh snaps to the sloped surfaces, checkMesh passes;
  the bowl's cavity holds cells;
- every setting runs to its end and the report names the cavity in each;
- the open area each group maps onto the wall faces equals its plugs'
  area within 1 % (the log's line), the plugs lying on snapped faces;
- the sand balance closes;
- a calibration's coefficients file (-sand, without the drag's
  grainDiameter) is read over the template's green sand.
Bad input stops Allrun before the solver, naming the job's
patternParameters and the entry (no runs/ folder made): an STL that is not
closed, a pattern that does not cover the plate (outside the chamber), a
plug off the walls, a setting naming an unknown group, a cavity in the
pattern's solid (no cells), a pattern whose back is too thin, a cavity's
missing STL; -sand naming a file that is not there.
"""

import math
import os
import re
import shutil
import subprocess
import sys

import verification as V

TEMPLATE = os.path.join(V.ROOT, 'run', 'patternShot')
sys.path.insert(0, TEMPLATE)
from patternSurfaces import write_stl, read_stl, box     # noqa: E402

W, H, D = 96, 64, 40
BOWL = (28, 24, 14, 12)        # centre x, y, radius, depth [mm]
BOSS = (68, 36, 10, 8)         # centre x, y, radius, height


def height(x, y):
    """The pattern's surface: flat, a bowl with 2 mm sloped walls, a
    boss with 2 mm sloped sides (pattern frame, mm)."""
    r = math.hypot(x - BOWL[0], y - BOWL[1])
    if r < BOWL[2]:
        return -BOWL[3]*min(1, (BOWL[2] - r)/2)
    r = math.hypot(x - BOSS[0], y - BOSS[1])
    if r < BOSS[2]:
        return BOSS[3]*min(1, (BOSS[2] - r)/2)
    return 0.0


def terrain(x0, y0, x1, y1, step, back):
    """A closed solid: the height field on a grid of step (two triangles a
    square), vertical sides, a flat back at z = back."""
    nx, ny = int(round((x1 - x0)/step)), int(round((y1 - y0)/step))
    X = [x0 + i*step for i in range(nx + 1)]
    Y = [y0 + j*step for j in range(ny + 1)]
    top = [[(X[i], Y[j], height(X[i], Y[j])) for j in range(ny + 1)]
           for i in range(nx + 1)]
    bot = [[(X[i], Y[j], back) for j in range(ny + 1)] for i in range(nx + 1)]
    tris = []
    for i in range(nx):
        for j in range(ny):
            a, b, c, d = top[i][j], top[i+1][j], top[i+1][j+1], top[i][j+1]
            tris += [(a, b, c), (a, c, d)]
            a, b, c, d = bot[i][j], bot[i+1][j], bot[i+1][j+1], bot[i][j+1]
            tris += [(a, c, b), (a, d, c)]
    ring = ([(i, 0) for i in range(nx)] + [(nx, j) for j in range(ny)]
            + [(i, ny) for i in range(nx, 0, -1)]
            + [(0, j) for j in range(ny, 0, -1)])
    for k in range(len(ring)):
        (i, j), (p, q) = ring[k], ring[(k + 1) % len(ring)]
        a, b = bot[i][j], bot[p][q]
        c, d = top[p][q], top[i][j]
        tris += [(a, b, c), (a, c, d)]
    return tris


def prism(cx, cy, r, z0, z1, n=16):
    """A closed n-sided prism about (cx, cy) from z0 to z1."""
    ring = [(cx + r*math.cos(2*math.pi*k/n), cy + r*math.sin(2*math.pi*k/n))
            for k in range(n)]
    tris = []
    for k in range(n):
        (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % n]
        tris += [((cx, cy, z1), (x0, y0, z1), (x1, y1, z1)),
                 ((cx, cy, z0), (x1, y1, z0), (x0, y0, z0)),
                 ((x0, y0, z0), (x1, y1, z0), (x1, y1, z1)),
                 ((x0, y0, z0), (x1, y1, z1), (x0, y0, z1))]
    return tris


PARAMETERS = '''FoamFile { version 2.0; format ascii; class dictionary;
           object patternParameters; }
// A new user's job (validation/verification/patternShot.py): a bowl and a
// boss on the pressure plate. Lengths in mm.
cellSize        8;
chamber         { width %(W)g; height %(H)g; depth %(D)g; }
slot            { length 32; width 16; height 8; }
patterns        { pressurePlate { file "myPattern.stl"; } }
cavities        { bowl { surface "bowl.stl"; frame pressurePlate; } }
vents
{
    insert      { openAreaFraction 0.1; slotWidth 0.3; slotDepth 5; }
    plugs
    {
        bowlPlug    { group bowl;  centre (%(bx)g %(by)g %(bz)g); diameter 10; }
        swingPlug   { group swing; centre (48 12 0); diameter 16; }
        wallPlug    { group side;  centre (0 40 20); diameter 12; }
    }
}
settings
{
    bowlOpen    (swing side bowl);
    bowlClosed  (swing side);
}
shot
{
    hopperPressure 1; hopperRampTime 0.01; sandColumnLength 200;
    shotDuration 0.05; endTime 0.06;
}
sand            { clusterDiameter 4; latticeSpacing 4.5; }
''' % dict(W=W, H=H, D=D, bx=BOWL[0], by=BOWL[1], bz=D + BOWL[3])


def make_job(name):
    """A job folder with the user's STL files, in the build folder."""
    job = os.path.join(V.BUILD, 'patternShot', name)
    if os.path.exists(job):
        shutil.rmtree(job)
    os.makedirs(job)
    write_stl(os.path.join(job, 'myPattern.stl'),
              terrain(-8, -8, W + 8, H + 8, 2, -BOWL[3] - 16), 'myPattern')
    write_stl(os.path.join(job, 'bowl.stl'),
              prism(BOWL[0], BOWL[1], BOWL[2] - 1, -BOWL[3], 0), 'bowl')
    with open(os.path.join(job, 'patternParameters'), 'w') as f:
        f.write(PARAMETERS)
    return job


def allrun(job, *options):
    proc = subprocess.run([os.path.join(TEMPLATE, 'Allrun'), '-job', job,
                           '-noPictures'] + list(options),
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True)
    return proc.returncode, proc.stdout


CALIBRATED = """FoamFile { version 2.0; format ascii; class dictionary;
           object greenSandCoefficients; }
// a calibration's result, as sandDiscrepancy writes it (no grainDiameter)
particleParticle { staticFriction 0.55; rollingResistance 0.25; }
"""


def end_to_end():
    V.header('a new pattern STL through the template')
    job = make_job('newUser')
    sand = os.path.join(job, 'calibrated')
    with open(sand, 'w') as f:
        f.write(CALIBRATED)
    rc, out = allrun(job, '-sand', sand)
    if rc:
        print(out[-4000:])
    V.require('Allrun ends without error', rc == 0, f'exit {rc}')
    check = open(os.path.join(job, 'mesh', 'log.checkMesh')).read()
    V.require('checkMesh: Mesh OK', '\nMesh OK.' in check)
    nonorth = float(re.search(r'non-orthogonality Max: (\S+)', check).group(1))
    V.bound('mesh non-orthogonality max [deg]', nonorth, 1e-3, 65)
    cells = re.search(r'cavities bowl (\d+) cells', out)
    V.bound('cells in the bowl (snapped, checkPatches)',
            int(cells.group(1)) if cells else 0, 1)
    for s in ('bowlOpen', 'bowlClosed'):
        log = open(os.path.join(job, 'runs', s, 'log.sandShotFoam')).read()
        V.require(f'{s}: the solver ends', '\nEnd' in log)
        for g, d in (('bowl', 10), ('swing', 16), ('side', 12)):
            m = re.search(rf'^\s*{g}: \w+, .*open face area (\S+) mm\^2', log,
                          re.M)
            V.check(f'{s}: {g} open area [mm^2] (plug)',
                    float(m.group(1)) if m else 0, math.pi/4*d*d,
                    rel_tol=0.01)
        bal, _ = V.time_series(os.path.join(job, 'runs', s), 'sandMass.dat')
        worst = max(abs(r[5]) for r in bal)
        V.bound(f'{s}: sand balance error [kg]', worst, upper=1e-9)
        # the calibrated sand over the template's
        coeffs = subprocess.run(
            ['foamDictionary', '-expand', os.path.join(
                job, 'runs', s, 'constant', 'greenSandCoefficients')],
            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
            text=True).stdout
        pp = re.search(r'particleParticle\s*\{([^}]*)\}', coeffs)
        V.require(f'{s}: the calibrated sand read over the template',
                  pp and re.search(r'staticFriction\s+0.55;', pp.group(1))
                  and re.search(r'rollingResistance\s+0.25;', pp.group(1))
                  and re.search(r'^grainDiameter\s', coeffs, re.M))
    report = open(os.path.join(job, 'report', 'cavityMasses.md')).read()
    # the cavity table: a row a setting, its open groups second
    rows = [l for l in report.splitlines()
            if re.match(r'\| bowl(Open|Closed) \| swing side', l)]
    V.require('report: a row a setting', len(rows) == 2, f'{len(rows)} rows')
    V.require('report: the bowl cavity in the table',
              'bowl CFD-DEM [g]' in report)
    masses = [float(l.split('|')[3]) for l in rows]
    V.bound('sand in the bowl, each setting [g]', min(masses), 1e-3)


def expect_error(label, must_contain, edit_params=None, edit_job=None):
    job = make_job('bad-' + label.replace(' ', '-'))
    if edit_params:
        path = os.path.join(job, 'patternParameters')
        text = open(path).read()
        for old, new in edit_params:
            assert old in text, (old, label)
            text = text.replace(old, new)
        open(path, 'w').write(text)
    if edit_job:
        edit_job(job)
    rc, out = allrun(job)
    missing = [s for s in must_contain + ['patternParameters']
               if s not in out]
    ran = os.path.exists(os.path.join(job, 'runs'))
    V.require(f'{label}: stops before the solver, names it',
              rc != 0 and not missing and not ran,
              f'exit {rc}' + (f', missing {missing}' if missing else '')
              + (', runs/ made' if ran else ''))
    if missing or not rc:
        print(out[-1500:])


def open_stl(job):
    path = os.path.join(job, 'myPattern.stl')
    tris = read_stl(path)
    write_stl(path, tris[:-1], 'myPattern')


def bad_input():
    V.header('bad input stops before the solver')
    job = make_job('bad-sand-missing')
    rc, out = allrun(job, '-sand', os.path.join(job, 'noSuchFile'))
    V.require('-sand of a missing file: stops, names it',
              rc != 0 and 'noSuchFile' in out
              and not os.path.exists(os.path.join(job, 'runs')))
    expect_error('STL not closed', ['patterns/pressurePlate/file',
                                    'not a closed surface'],
                 edit_job=open_stl)
    expect_error('pattern outside the chamber',
                 ['patterns/pressurePlate', 'must cover the plate'],
                 edit_params=[('chamber         { width %g;' % W,
                               'chamber         { width 400;')])
    expect_error('plug off the walls', ['vents/plugs/wallPlug',
                                        'lies off every wall'],
                 edit_params=[('centre (0 40 20)', 'centre (30 40 20)')])
    expect_error('unknown group', ['settings/bowlClosed', 'vent group top'],
                 edit_params=[('bowlClosed  (swing side)',
                               'bowlClosed  (swing side top)')])
    expect_error('cavity in the solid', ['cavities/bowl', 'no air cell'],
                 edit_job=lambda job: write_stl(
                     os.path.join(job, 'bowl.stl'),
                     prism(60, 20, 6, -BOWL[3] - 12, -BOWL[3] - 4), 'bowl'))
    expect_error('pattern too thin', ['patterns/pressurePlate',
                                      "the pattern's back lies 4 mm"],
                 edit_job=lambda job: write_stl(
                     os.path.join(job, 'myPattern.stl'),
                     box((-8, -8, -4), (W + 8, H + 8, 0)), 'myPattern'))
    expect_error('cavity STL missing', ['cavities/bowl/surface',
                                        'no STL file'],
                 edit_job=lambda job: os.remove(os.path.join(job, 'bowl.stl')))


if __name__ == '__main__':
    bad_input()
    end_to_end()
    V.finish()
