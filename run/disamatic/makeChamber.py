#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""makeChamber.py: the DISAMATIC chamber's surfaces and derived numbers.

Reads system/chamberParameters (lengths in mm), overlaid by the entries of
sizes/<size> when -size <size> is given, and writes
  constant/triSurface/<patch>.stl  one closed surface of the air space in
                                   parts, one part per patch, for
                                   snappyHexMesh (ASCII STL, metres);
  system/chamberGeometry           the derived numbers in SI units that
                                   blockMeshDict, snappyHexMeshDict,
                                   controlDict, 0/ and sandCloudProperties
                                   include.
The air space (chamber, slot, pockets, minus the rib) is assembled from
cubes of cellSize, so its faces lie on faces of the background mesh and
snappyHexMesh cuts it exactly. Each face square is split into four
triangles about an off-centre point, so that the cut test (a line through
the face centre) never runs along a triangle edge.
"""
import functools
import math
import os
import subprocess
import sys

# The longest step the slot's gate allows for 4 mm clusters [s]
SLOT_STEP = 9e-5
# The mesh's size from which the pressure's PCG takes a GAMG preconditioner
# instead of FDIC (system/fvSolution: GAMG took 1.43 times FDIC's air time on
# 1226 cells, 0.90 on 9808)
GAMG_CELLS = 8000


@functools.lru_cache(maxsize=None)
def foam_value(path, entry):
    """The value of an entry of an OpenFOAM dictionary, read by
    foamDictionary (#include, $variables and #eval resolved as every
    OpenFOAM tool resolves them); None when it has no such entry."""
    out = subprocess.run(['foamDictionary', '-entry', entry, '-value', path],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                         text=True)
    return out.stdout.strip() if out.returncode == 0 else None

def number_or_list(text):
    """A number, or a (nested) list of numbers: ( ( 8 8 24 24 ) ... )"""
    tok = text.replace('(', ' ( ').replace(')', ' ) ').split()
    def value(i):
        if tok[i] != '(':
            return float(tok[i]), i + 1
        out = []; i += 1
        while tok[i] != ')':
            v, i = value(i)
            out.append(v)
        return out, i + 1
    return value(0)[0]

def main():
    size = 'default'
    if '-size' in sys.argv:
        size = sys.argv[sys.argv.index('-size') + 1]
    base = 'system/chamberParameters'
    files = [base]
    if size != 'default':
        path = os.path.join('sizes', size)
        if not os.path.isfile(path):
            sys.exit(f"makeChamber: no size '{size}' (no file {path})")
        files.insert(0, path)     # its entries replace the base's

    def get(name, sub=None):
        # the first file with the top-level entry gives it whole
        for path in files:
            if foam_value(path, name) is None:
                continue
            text = foam_value(path, name if sub is None else f"{name}/{sub}")
            if text is not None:
                try:
                    return number_or_list(text)
                except (ValueError, IndexError):
                    sys.exit(f"makeChamber: {name} = {text} in {path} is "
                             f"not a number or a list of numbers")
            break
        where = name if sub is None else f"{name}.{sub}"
        sys.exit(f"makeChamber: keyword {where} missing in "
                 f"system/chamberParameters (size {size})")

    c = get('cellSize')
    W, H, D = get('chamberWidth'), get('chamberHeight'), get('chamberDepth')
    Ls, Ws, S = get('slotLength'), get('slotWidth'), get('slotHeight')
    pockets = {}
    for name in ('upperPocket', 'lowerPocket'):
        pockets[name] = {k: get(name, k)
                         for k in ('x0', 'y0', 'width', 'height', 'depth')}
    rib = {k: get('rib', k)
           for k in ('x0', 'y0', 'width', 'height', 'protrusion')}

    # Every length on the cell grid
    lengths = [('chamberWidth', W), ('chamberHeight', H),
               ('chamberDepth', D), ('slotLength', Ls), ('slotWidth', Ws),
               ('slotHeight', S)]
    for name, p in list(pockets.items()) + [('rib', rib)]:
        lengths += [(f"{name}.{k}", v) for k, v in p.items()]
    for group in ('swingPlateVents', 'pressurePlateVents', 'wallVents'):
        for r in get(group):
            lengths += [(group, v) for v in r]
    for name, v in lengths:
        if v < 0 or abs(v/c - round(v/c)) > 1e-9:
            sys.exit(f"makeChamber: {name} = {v} mm in "
                     f"system/chamberParameters must be a non-negative "
                     f"multiple of cellSize = {c} mm")
    if (W - Ls) % (2*c) or (D - Ws) % (2*c):
        sys.exit("makeChamber: slotLength and slotWidth must leave a whole "
                 "number of cells each side (system/chamberParameters)")
    for name, p in pockets.items():
        if p['x0'] + p['width'] > W or p['y0'] + p['height'] > H:
            sys.exit(f"makeChamber: {name} lies outside the pressure plate "
                     f"(system/chamberParameters)")

    x0s, x1s = (W - Ls)/2, (W + Ls)/2
    z0s, z1s = (D - Ws)/2, (D + Ws)/2
    P = max(p['depth'] for p in pockets.values())

    def inside(p, x, y):
        return (p['x0'] < x < p['x0'] + p['width']
                and p['y0'] < y < p['y0'] + p['height'])

    def fluid(x, y, z):
        if 0 < x < W and 0 < y < H and 0 < z < D:
            return not (inside(rib, x, y) and z > D - rib['protrusion'])
        if 0 < x < W and 0 < y < H and D < z:
            return any(inside(p, x, y) and z < D + p['depth']
                       for p in pockets.values())
        return x0s < x < x1s and H < y < H + S and z0s < z < z1s

    def in_rect(r, a, b):
        return r[0] < a < r[2] and r[1] < b < r[3]

    def patch_of(x, y, z, axis):
        """Patch of the face of centre (x, y, z), normal along axis."""
        if axis == 1 and abs(y - (H + S)) < 1e-9:
            return 'shotSlot'
        if axis == 2:
            for name, p in pockets.items():
                if abs(z - (D + p['depth'])) < 1e-9 and inside(p, x, y):
                    return name + 'Vent'
            if abs(z) < 1e-9 and any(in_rect(r, x, y)
                                     for r in get('swingPlateVents')):
                return 'swingPlateVents'
            if abs(z - D) < 1e-9 and any(in_rect(r, x, y)
                                         for r in get('pressurePlateVents')):
                return 'pressurePlateVents'
        if axis == 0 and (abs(x) < 1e-9 or abs(x - W) < 1e-9):
            if any(in_rect(r, y, z) for r in get('wallVents')):
                return 'wallVents'
        return 'walls'

    # Faces between air and solid cubes, oriented out of the air
    nx, ny, nz = int(W/c) + 2, int((H + S)/c) + 2, int((D + P)/c) + 2
    lo = -c
    centre = lambda i: lo + (i + 0.5)*c
    facets = {}
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                x, y, z = centre(i), centre(j), centre(k)
                if not fluid(x, y, z):
                    continue
                for axis in range(3):
                    for sign in (-1, 1):
                        n = [0, 0, 0]; n[axis] = sign
                        if fluid(x + n[0]*c, y + n[1]*c, z + n[2]*c):
                            continue
                        f = [x + n[0]*c/2, y + n[1]*c/2, z + n[2]*c/2]
                        facets.setdefault(patch_of(*f, axis), []).append(
                            (f, axis, sign))

    os.makedirs('constant/triSurface', exist_ok=True)
    for name in os.listdir('constant/triSurface'):
        if name.endswith('.stl'):
            os.remove(os.path.join('constant/triSurface', name))
    mm = 1e-3
    for name, faces in sorted(facets.items()):
        with open(f'constant/triSurface/{name}.stl', 'w') as out:
            out.write(f'solid {name}\n')
            for f, axis, sign in faces:
                a, b = [(axis + 1) % 3, (axis + 2) % 3]
                def pt(u, v):
                    p = list(f); p[a] += u*c; p[b] += v*c
                    return [q*mm for q in p]
                corners = [pt(-.5, -.5), pt(.5, -.5), pt(.5, .5), pt(-.5, .5)]
                if sign < 0:
                    corners.reverse()
                mid = pt(-.13, -.09)      # off-centre, see the docstring
                n = [0, 0, 0]; n[axis] = sign
                for q in range(4):
                    out.write('facet normal %g %g %g\n outer loop\n' % tuple(n))
                    for v in (mid, corners[q], corners[(q + 1) % 4]):
                        out.write('  vertex %.9g %.9g %.9g\n' % tuple(v))
                    out.write(' endloop\nendfacet\n')
            out.write(f'endsolid {name}\n')

    # Derived numbers
    d = get('clusterDiameter')*mm
    spacing = get('latticeSpacing')*mm
    n1, n2 = int(Ls*mm/spacing + 1e-9), int(Ws*mm/spacing + 1e-9)
    sandFraction = n1*n2*(3.141592653589793/6)*d**3/(Ls*mm*Ws*mm*spacing)
    speed = get('shotSpeed')
    airSpeed = get('shotAirSpeed')
    if airSpeed < speed:
        sys.exit("makeChamber: shotAirSpeed must be at least shotSpeed "
                 "(system/chamberParameters): the air carries the sand")
    # Courant number 0.45 at the slot air speed, and at most 90 us per 4 mm
    # of cluster diameter (the slot's gate holds a layer back while a
    # cluster lies within 1.5 d plus the step's advance of the slot plane:
    # on longer steps it held back layers in free flight; the default
    # chamber injected 377, 397 and 404 g at 180, 90 and 45 us, doc/shot.md);
    # a whole number of steps between writes
    writeInterval = 0.025
    step = min(0.45*c*mm/airSpeed, SLOT_STEP*d/0.004)
    deltaT = writeInterval/math.ceil(writeInterval/step)
    v = lambda *p: '(' + ' '.join('%.9g' % (q*mm) for q in p) + ')'
    background = [v(lo, lo, lo), v(lo + nx*c, lo, lo),
                  v(lo + nx*c, lo + ny*c, lo), v(lo, lo + ny*c, lo),
                  v(lo, lo, lo + nz*c), v(lo + nx*c, lo, lo + nz*c),
                  v(lo + nx*c, lo + ny*c, lo + nz*c),
                  v(lo, lo + ny*c, lo + nz*c)]
    lines = [
        '// Written by makeChamber from system/chamberParameters (size %s):'
        % size,
        '// do not edit; edit the parameters and rerun makeChamber.',
        '',
        '// Background mesh for snappyHexMesh: the air space and one cell',
        '// around it, cells of cellSize [m]',
    ]
    for q, p in enumerate(background):
        lines.append(f'backgroundVertex{q} {p};')
    lines += [
        f'backgroundCells ({nx} {ny} {nz});',
        f'locationInMesh {v(W/2 + 0.31*c, H/2 + 0.27*c, D/2 + 0.23*c)};',
        '',
        '// Shot slot: injection lattice (ShotSlotInjection)',
        f'slotOrigin {v(x0s, H + S - 0.1*c, z0s)};',
        f'slotSpan1 {v(Ls, 0, 0)};',
        f'slotSpan2 {v(0, 0, Ws)};',
        f'clusterDiameter {d:.9g};',
        f'latticeSpacing {spacing:.9g};',
        f'shotSpeed {speed:.9g};',
        f'shotAirVelocity (0 {-airSpeed:.9g} 0);',
        f'slotWidth {Ws*mm:.9g};  // the slot\'s narrow side [m]',
        f'hopperPressure {get("hopperPressure"):.9g};  // [bar] gauge',
        f'hopperRampTime {get("hopperRampTime"):.9g};  // [s]',
        f'sandColumnLength {get("sandColumnLength")*mm:.9g};  // [m]',
        f'shotDuration {get("shotDuration"):.9g};',
        f'shotEnd {get("shotDuration") + 1e-3:.9g};  // air ramps down in 1 ms',
        f'endTime {get("endTime"):.9g};',
        '// Sand volume fraction of the stream: '
        f'{n1} x {n2} clusters a layer over the slot, layers one spacing apart',
        f'slotSandFraction {sandFraction:.6g};',
        f'slotAirFraction {1 - sandFraction:.6g};',
        '// Air step: Courant number 0.45 at the slot air speed, at most '
        '90 us per 4 mm of cluster diameter (the slot\'s gate)',
        f'deltaT {deltaT:.9g};',
        f'writeInterval {writeInterval:g};',
        f'cellSize {c*mm:.9g};',
        '',
        '// Cavities (cavityMass): the pockets behind the pressure plate',
    ]
    for name, p in pockets.items():
        lines.append(f"{name}Min {v(p['x0'], p['y0'], D)};")
        lines.append(f"{name}Max {v(p['x0'] + p['width'], p['y0'] + p['height'], D + p['depth'])};")
    # Where the air's pressure is probed (system/controlDict): under the
    # slot, the chamber's centre and each pocket's centre
    probes = [v(x0s + Ls/2, H - c/2, z0s + Ws/2), v(W/2, H/2, D/2)]
    probes += [v(p['x0'] + p['width']/2, p['y0'] + p['height']/2,
                 D + p['depth']/2) for p in pockets.values()]
    lines += ['', '// Pressure probes (probes in controlDict): under the slot, the '
              'chamber\'s centre, ' + ', '.join(pockets),
              'probeLocations (' + ' '.join(probes) + ');']
    cells = sum(1 for i in range(nx) for j in range(ny) for k in range(nz)
                if fluid(centre(i), centre(j), centre(k)))
    # The pressure's preconditioner by the mesh's size (system/fvSolution)
    lines += ['', '// The pressure\'s preconditioner (system/fvSolution): '
              f'GAMG from {GAMG_CELLS} air cells, here {cells}',
              'pressurePreconditioner '
              f"{'GAMG' if cells >= GAMG_CELLS else 'FDIC'};"]
    with open('system/chamberGeometry', 'w') as out:
        out.write('\n'.join(lines) + '\n')

    print(f"makeChamber: size {size}, chamber {W:g} x {H:g} x {D:g} mm, "
          f"{cells} air cells of {c:g} mm, patches "
          + ', '.join(f"{k} ({len(f)} faces)" for k, f in sorted(facets.items())))

if __name__ == '__main__':
    main()
