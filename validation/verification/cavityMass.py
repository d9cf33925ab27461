#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""Cavities to weigh, as boxes and as closed STL surfaces (cavityMass), and
where and when the sand fills (fillTime).

Case run/verification/packedBed, two steps: 3000 spheres of 1 mm held on a
simple cubic lattice (y = 10-40 mm) in a 10 x 60 x 10 mm duct of 2 x 1 x 2
mm cells, so that every cell of the bed holds four sphere centres (a solid
fraction of pi/6) and the positions are known here exactly. Cavities:
- a box that reaches 6 mm above the bed, and the same box as an STL in mm
  (scale 0.001);
- that box cut in two along a slanted plane, two prisms as STL surfaces.
References, counted here from the lattice (a centre in the shape):
- each cavity's sand mass, exactly (relative 1e-9); the prisms' masses add
  up to the box's;
- each cavity's volume (the header), the box's and half of it (1e-9 for
  the box, 1e-6 for a surface: an STL holds single-precision vertices);
- the unfilled part of the box (air cells filled below half the packed
  fill): the 54 of its 144 cells above the bed, 0.375 exactly;
- a surface with one triangle removed (not closed) and a missing file stop
  the run naming the cavity and the file.
The fill fields (fillTime) on the same bed: each bed cell's bulk density is
its four spheres' mass over its volume, zero elsewhere (1e-9); the bed's
cells are filled at the first step and the others never (-1); a restart
keeps the fill times it reads.
"""

import os
import re
import verification as V

D = 1e-3                                   # sphere diameter [m]
RHO0 = 1e12                                # the case's (holds the bed)
MASS = RHO0*3.141592653589793/6*D**3       # one sphere [kg]
BOX = ((1.1, 30.1, 1.1), (8.9, 45.9, 8.9))  # mm: 6 mm above the bed's top
PACKED = 3.141592653589793/6               # the lattice's solid fraction
BULK = PACKED*RHO0                         # and its bulk density [kg/m^3]
NX, NY, NZ = 5, 60, 5                      # the duct's cells (2 x 1 x 2 mm)
STEP = 0.00025                             # the case's time step [s]
CUT = ((1.1, 30.1), (8.9, 45.9))           # the prisms' slanted plane, in x-y


def lattice():
    return [((i + 0.5), 10 + (j + 0.5), (k + 0.5))
            for i in range(10) for j in range(30) for k in range(10)]


def side(p):
    """> 0 above the cut (the upper-left prism), < 0 below."""
    (x0, y0), (x1, y1) = CUT
    return (x1 - x0)*(p[1] - y0) - (y1 - y0)*(p[0] - x0)


def in_box(p):
    lo, hi = BOX
    return all(lo[a] < p[a] < hi[a] for a in range(3))


def stl(path, triangles):
    with open(path, 'w') as f:
        f.write('solid cavity\n')
        for a, b, c in triangles:
            f.write('facet normal 0 0 0\n outer loop\n')
            for v in (a, b, c):
                f.write('  vertex %.9g %.9g %.9g\n' % v)
            f.write(' endloop\nendfacet\n')
        f.write('endsolid cavity\n')


def quad(a, b, c, d):
    return [(a, b, c), (a, c, d)]


def prism(tri, z0, z1):
    """A triangle (x-y, counter-clockwise) extruded from z0 to z1."""
    (a, b, c) = [(p[0], p[1], z0) for p in tri]
    (A, B, C) = [(p[0], p[1], z1) for p in tri]
    return ([(a, c, b), (A, B, C)] + quad(a, b, B, A) + quad(b, c, C, B)
            + quad(c, a, A, C))


def box(lo, hi):
    x = (lo[0], hi[0])
    y = (lo[1], hi[1])
    z = (lo[2], hi[2])

    def v(i, j, k):
        return (x[i], y[j], z[k])
    return (quad(v(0, 0, 0), v(0, 1, 0), v(1, 1, 0), v(1, 0, 0))
            + quad(v(0, 0, 1), v(1, 0, 1), v(1, 1, 1), v(0, 1, 1))
            + quad(v(0, 0, 0), v(1, 0, 0), v(1, 0, 1), v(0, 0, 1))
            + quad(v(0, 1, 0), v(0, 1, 1), v(1, 1, 1), v(1, 1, 0))
            + quad(v(0, 0, 0), v(0, 0, 1), v(0, 1, 1), v(0, 1, 0))
            + quad(v(1, 0, 0), v(1, 1, 0), v(1, 1, 1), v(1, 0, 1)))


def setup(name, cavities, files):
    case = V.clone('packedBed', 'cavityMass-' + name)
    V.set_entry(case, 'system/controlDict', 'endTime', 0.0005)
    V.set_entry(case, 'system/controlDict', 'writeInterval', 2)
    surfaces = os.path.join(case, 'constant', 'triSurface')
    os.makedirs(surfaces, exist_ok=True)
    for file, triangles in files.items():
        stl(os.path.join(surfaces, file), triangles)
    V.set_entry(case, V.CLOUD, 'cloudFunctions',
                '{ cavities { type cavityMass; packedSolidFraction %.12g; '
                'unfilledThreshold 0.5; cavities { %s } } '
                'fill { type fillTime; bulkDensity %.12g; fillThreshold 0.5; }'
                ' }' % (PACKED, cavities, BULK))
    return case


def main():
    V.header('Cavities as boxes and closed STL surfaces (cavityMass)')
    lo, hi = BOX
    points = lattice()
    assert min(abs(side(p)) for p in points if in_box(p)) > 1e-6
    expected = {
        'box': sum(in_box(p) for p in points),
        'boxSurface': sum(in_box(p) for p in points),
        'upperPrism': sum(in_box(p) and side(p) > 0 for p in points),
        'lowerPrism': sum(in_box(p) and side(p) < 0 for p in points)}
    volume = (hi[0] - lo[0])*(hi[1] - lo[1])*(hi[2] - lo[2])*1e-9
    volumes = {'box': volume, 'boxSurface': volume,
               'upperPrism': volume/2, 'lowerPrism': volume/2}

    (x0, y0), (x1, y1) = CUT
    upper = [(x0, y0), (x1, y1), (x0, y1)]
    lower = [(x0, y0), (x1, y0), (x1, y1)]
    files = {'box.stl': box(lo, hi),
             'upperPrism.stl': prism(upper, lo[2], hi[2]),
             'lowerPrism.stl': prism(lower, lo[2], hi[2])}
    cavities = ('box { min (%g %g %g); max (%g %g %g); } '
                % tuple(1e-3*c for c in lo + hi)
                + ' '.join('%s { surface "%s.stl"; scale 0.001; }'
                           % (n, 'box' if n == 'boxSurface' else n)
                           for n in ('boxSurface', 'upperPrism',
                                     'lowerPrism')))
    case = setup('shapes', cavities, files)
    log = V.run(case)

    path = os.path.join(case, 'postProcessing', 'lagrangian', 'sandCloud',
                        'cavities', '0', 'cavityMass.dat')
    text = open(path).read()
    header = text.split('\n')
    names = re.search(r'^# t (.*)$', text, re.M).group(1).split()
    last = [float(v) for v in header[-2].split()]
    row = dict(zip(names, last[1:]))
    for name, count in expected.items():
        V.check('%s: sand mass [kg] (%d sphere centres)' % (name, count),
                row[name + '_mass'], count*MASS, rel_tol=1e-9)
        v = re.search(r'^# %s: .*volume (\S+) m\^3' % name, text, re.M)
        # an STL holds single-precision vertices
        V.check('  volume [m^3]', float(v.group(1)), volumes[name],
                rel_tol=1e-9 if name == 'box' else 1e-6)
    V.check('prisms together: sand mass [kg]',
            row['upperPrism_mass'] + row['lowerPrism_mass'],
            row['box_mass'], rel_tol=1e-12)
    for name in ('box', 'boxSurface'):
        V.check('%s: unfilled part of its volume (54 of 144 cells)' % name,
                row[name + '_unfilled'], 54/144, rel_tol=1e-12)
    V.require('the log says which cavities are unfilled',
              re.search(r'^cavityFill: .*box unfilled \(37\.5 %', log, re.M)
              is not None)

    # The fill fields (fillTime): the bed's 750 cells hold four sphere
    # centres each, the bulk density of the lattice, filled at the first
    # step; the others are empty and never filled
    bed = [i + NX*(j + NY*k) for i in range(NX) for j in range(10, 40)
           for k in range(NZ)]
    rho = V.internal_field(case, '0.0005', 'sandBulkDensity')
    tFill = V.internal_field(case, '0.0005', 'fillTime')
    inBed = set(bed)
    V.check('bed cells: bulk density [kg/m^3], smallest', min(
        rho[c] for c in bed), 4*MASS/(2e-3*1e-3*2e-3), rel_tol=1e-9)
    V.check('  largest', max(rho[c] for c in bed), 4*MASS/(2e-3*1e-3*2e-3),
            rel_tol=1e-9)
    V.check('other cells: largest bulk density [kg/m^3]',
            max(rho[c] for c in range(len(rho)) if c not in inBed), 0,
            abs_tol=1e-9)
    V.check('bed cells filled at the first step [s], latest',
            max(tFill[c] for c in bed), STEP, rel_tol=1e-9)
    V.check('  earliest', min(tFill[c] for c in bed), STEP, rel_tol=1e-9)
    V.check('other cells: never filled (-1)',
            max(tFill[c] for c in range(len(tFill)) if c not in inBed), -1,
            abs_tol=1e-12)
    # A restart keeps the fill times it reads
    V.set_entry(case, 'system/controlDict', 'startFrom', 'latestTime')
    V.set_entry(case, 'system/controlDict', 'endTime', 0.00075)
    V.set_entry(case, 'system/controlDict', 'writeInterval', 1)
    code, _ = V.run_solver(case)
    V.require('the restart runs', code == 0)
    tFill = V.internal_field(case, '0.00075', 'fillTime')
    V.check('after a restart at 0.0005 s: bed cells\' fill time [s]',
            max(tFill[c] for c in bed), STEP, rel_tol=1e-9)

    # A surface with a hole, and a missing file
    leaky = {'leaky.stl': box(lo, hi)[1:]}
    case = setup('open-surface', 'leaky { surface "leaky.stl"; scale 0.001; }',
                 leaky)
    log = V.run(case, expect_failure=True)
    V.require('a surface that is not closed stops the run naming it',
              'FOAM FATAL' in log and 'leaky' in log and 'not closed' in log)
    case = setup('missing-surface', 'gone { surface "gone.stl"; }', {})
    log = V.run(case, expect_failure=True)
    V.require('a missing surface file stops the run naming it',
              'FOAM FATAL' in log and 'gone.stl' in log)
    V.finish()


if __name__ == '__main__':
    main()
