#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""makePattern.py: a pattern job's parameters turned into the case's files.

    ./makePattern.py JOB CASE [-size SIZE]

JOB is a job folder (patterns/<name>/): its patternParameters (the chamber,
the slot, the pattern plates' STL files, the cavities, the vent plugs, the
vent settings, the shot; lengths in mm) and its STL files (mm, in the
pattern's frame, see README.md); with -size, JOB/sizes/SIZE's entries
replace the parameters' (e.g. a geometryScale and 2 mm clusters). CASE is the mesh case (a copy of the
template's 0, constant and system), into which it writes
  constant/triSurface/<plate>.stl  each pattern in the chamber's frame [m]
  constant/triSurface/<cavity>.stl each cavity's closed surface [m]
  system/chamberGeometry           the derived numbers in SI units that
                                   blockMeshDict, controlDict, 0/ and the
                                   cloud include (the chamber's blocks and
                                   slot, the shot, the probes)
  system/patternSurfaces           the surfaces, features and patches of
                                   snappyHexMeshDict
  system/surfaceFeatureExtractDict the pattern surfaces' feature edges
  system/topoSetDict, createPatchDict  the wall faces under each vent
                                   group's plugs, made its own patch
  constant/ventGroups              the groups, their plugs and insert
  constant/patternCavities         the cavities of cavityMass
  ventSettings/<setting>           one constant/ventSettings a setting
Every entry is checked first; a wrong one stops here, before any mesh,
naming the file and the entry.
"""
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from patternSurfaces import read_stl, write_stl      # noqa: E402

PLATES = ('swingPlate', 'pressurePlate')
# a pattern's wall patch; the plate's own (swingPlate, pressurePlate) is
# the blocks' end, the plate where it has no pattern
PATTERN = {'swingPlate': 'swingPattern', 'pressurePlate': 'pressurePattern'}
# The mesh's size from which the pressure's PCG takes a GAMG preconditioner
# (system/fvSolution), as run/disamatic/makeChamber.py's
GAMG_CELLS = 8000


def fail(where, message):
    sys.exit(f"makePattern: {message}\n    file: {where}")


# -- reading an OpenFOAM dictionary -------------------------------------------

def read_dict(path):
    """The dictionary as nested Python dicts; values as lists of tokens
    (numbers as floats, nested lists as lists). foamDictionary -expand
    resolves #include, $variables and #eval as OpenFOAM does."""
    if not os.path.isfile(path):
        fail(path, 'no such file')
    r = subprocess.run(['foamDictionary', '-expand', path], text=True,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if r.returncode:
        err = [l for l in r.stderr.splitlines() if l.strip()]
        fail(path, 'foamDictionary cannot read it:\n    '
             + '\n    '.join(err[-6:]))
    text = re.sub(r'/\*.*?\*/', ' ', r.stdout, flags=re.S)
    text = re.sub(r'//[^\n]*', ' ', text)
    toks = re.findall(r'"[^"]*"|[(){};]|[^\s(){};"]+', text)
    pos = 0

    def value():
        nonlocal pos
        out = []
        while toks[pos] not in (';', '}'):
            out.append(item())
        if toks[pos] == ';':
            pos += 1
        return out

    def item():
        nonlocal pos
        t = toks[pos]; pos += 1
        if t == '(':
            out = []
            while toks[pos] != ')':
                out.append(item())
            pos += 1
            return out
        if t.startswith('"'):
            return t[1:-1]
        try:
            return float(t)
        except ValueError:
            return t

    def block():
        nonlocal pos
        d = {}
        while pos < len(toks) and toks[pos] != '}':
            key = toks[pos].strip('"'); pos += 1
            if toks[pos] == '{':
                pos += 1
                d[key] = block()
                pos += 1
            else:
                d[key] = value()
        return d

    d = block()
    d.pop('FoamFile', None)
    return d


class Entries:
    """Typed access to a dictionary's entries with errors that name the
    file and the entry."""
    def __init__(self, path, d, scope=''):
        self.path, self.d, self.scope = path, d, scope

    def where(self, key):
        return f"{self.scope}{key}"

    def has(self, key):
        return key in self.d

    def sub(self, key, optional=False):
        if key not in self.d:
            if optional:
                return None
            fail(self.path, f"keyword {self.where(key)} missing")
        if not isinstance(self.d[key], dict):
            fail(self.path, f"{self.where(key)} must be a dictionary")
        return Entries(self.path, self.d[key], f"{self.scope}{key}/")

    def keys(self):
        return list(self.d)

    def raw(self, key, default=None):
        if key not in self.d:
            if default is not None:
                return default
            fail(self.path, f"keyword {self.where(key)} missing")
        return self.d[key]

    def number(self, key, default=None, positive=True):
        v = self.raw(key, None if default is None else [default])
        if len(v) != 1 or not isinstance(v[0], (int, float)):
            fail(self.path, f"{self.where(key)} must be a number, not "
                 f"{' '.join(map(str, v))}")
        if positive and v[0] <= 0:
            fail(self.path, f"{self.where(key)} = {v[0]:g} must be positive")
        return v[0]

    def vector(self, key, n, default=None):
        v = self.raw(key, None if default is None else [default])
        if (len(v) != 1 or not isinstance(v[0], list) or len(v[0]) != n
                or not all(isinstance(q, (int, float)) for q in v[0])):
            fail(self.path, f"{self.where(key)} must be a list of {n} "
                 f"numbers")
        return v[0]

    def word(self, key, default=None):
        v = self.raw(key, None if default is None else [default])
        if len(v) != 1 or not isinstance(v[0], str):
            fail(self.path, f"{self.where(key)} must be a single word")
        return v[0]

    def words(self, key):
        v = self.raw(key)
        if (len(v) != 1 or not isinstance(v[0], list)
                or not all(isinstance(q, str) for q in v[0])):
            fail(self.path, f"{self.where(key)} must be a list of names")
        return v[0]


# -- surfaces -----------------------------------------------------------------

def edges_closed(tris):
    """The number of edges not shared by exactly two triangles (0: the
    surface is closed)."""
    count = {}
    key = lambda p: tuple(round(q, 6) for q in p)
    for t in tris:
        for k in range(3):
            e = tuple(sorted((key(t[k]), key(t[(k + 1) % 3]))))
            count[e] = count.get(e, 0) + 1
    return sum(1 for n in count.values() if n != 2)


def volume(tris):
    return sum((a[0]*(b[1]*c[2] - b[2]*c[1]) - a[1]*(b[0]*c[2] - b[2]*c[0])
                + a[2]*(b[0]*c[1] - b[1]*c[0]))/6 for a, b, c in tris)


def to_chamber(tris, frame, D):
    """Pattern-frame triangles [mm] in the chamber's frame [m]: on the
    pressure plate (z = D, facing -z) z is mirrored, so the triangles'
    order is reversed to keep the normals outward."""
    mm = 1e-3
    if frame == 'pressurePlate':
        return [tuple((p[0]*mm, p[1]*mm, (D - p[2])*mm) for p in (a, c, b))
                for a, b, c in tris]
    return [tuple(tuple(q*mm for q in p) for p in t) for t in tris]


def load_surface(job, path_in_job, params, entry, frame, D, scale):
    """A closed STL of the job, checked, in the chamber's frame [m]
    (its lengths times the job's geometryScale)."""
    path = os.path.join(job, path_in_job)
    if not os.path.isfile(path):
        fail(params, f"{entry}: no STL file {path}")
    tris = read_stl(path)
    if not tris:
        fail(params, f"{entry}: {path} holds no triangles")
    open_edges = edges_closed(tris)
    if open_edges:
        fail(params, f"{entry}: {path} is not a closed surface ({open_edges}"
             f" edges not shared by two triangles): a solid's STL must be "
             f"watertight (surfaceCheck {path} shows where)")
    if scale != 1:
        tris = [tuple(tuple(scale*q for q in p) for p in t) for t in tris]
    out = to_chamber(tris, frame, D)
    if volume(out) < 0:     # inward normals: turn them out
        out = [(a, c, b) for a, b, c in out]
    return out


def bounds(tris):
    pts = [p for t in tris for p in t]
    return ([min(p[i] for p in pts) for i in range(3)],
            [max(p[i] for p in pts) for i in range(3)])


def point_triangle(p, t):
    """The distance from the point p to the triangle t."""
    a, b, c = t
    sub = lambda u, v: [u[i] - v[i] for i in range(3)]
    dot = lambda u, v: sum(u[i]*v[i] for i in range(3))
    ab, ac, ap = sub(b, a), sub(c, a), sub(p, a)
    n = [ab[1]*ac[2] - ab[2]*ac[1], ab[2]*ac[0] - ab[0]*ac[2],
         ab[0]*ac[1] - ab[1]*ac[0]]
    nn = dot(n, n)
    if nn > 0:
        # barycentric coordinates of the projection
        d = dot(ap, n)/nn
        q = [p[i] - d*n[i] for i in range(3)]
        def inside(u, v, w):
            m = [ (v[1]-u[1])*(w[2]-u[2]) - (v[2]-u[2])*(w[1]-u[1]),
                  (v[2]-u[2])*(w[0]-u[0]) - (v[0]-u[0])*(w[2]-u[2]),
                  (v[0]-u[0])*(w[1]-u[1]) - (v[1]-u[1])*(w[0]-u[0])]
            return dot(m, n) >= 0
        if inside(a, b, q) and inside(b, c, q) and inside(c, a, q):
            return abs(d)*nn**0.5
    def seg(u, v):
        uv, up = sub(v, u), sub(p, u)
        s = max(0, min(1, dot(up, uv)/(dot(uv, uv) or 1)))
        return sum((up[i] - s*uv[i])**2 for i in range(3))**0.5
    return min(seg(a, b), seg(b, c), seg(c, a))


def wall_distance(p, W, H, D, slot, pattern_tris):
    """The distance [mm] from p to the nearest wall of the chamber: the
    side walls, the floor, the roof beside the slot, a plate without a
    pattern, or a pattern's surface."""
    x, y, z = p
    inside = lambda lo, v, hi: lo <= v <= hi
    gaps = []
    if inside(0, y, H) and inside(0, z, D):
        gaps += [abs(x), abs(x - W)]
    if inside(0, x, W) and inside(0, z, D):
        gaps.append(abs(y))
        x0s, x1s, z0s, z1s = slot
        if not (x0s < x < x1s and z0s < z < z1s):
            gaps.append(abs(y - H))
    for plate, zp in (('swingPlate', 0), ('pressurePlate', D)):
        if plate in pattern_tris:
            gaps.append(min(point_triangle(p, t)
                            for t in pattern_tris[plate]))
        elif inside(0, x, W) and inside(0, y, H):
            gaps.append(abs(z - zp))
    return min(gaps) if gaps else float('inf')


# -- the case -----------------------------------------------------------------

def main():
    args = sys.argv[1:]
    size = None
    if '-size' in args:
        i = args.index('-size')
        size = args[i + 1]
        del args[i:i + 2]
    if len(args) != 2:
        sys.exit(__doc__)
    job, case = args
    params = os.path.join(job, 'patternParameters')
    d = read_dict(params)
    if size and size != 'default':
        # the size's entries replace the job's (sub-dictionaries merged)
        path = os.path.join(job, 'sizes', size)
        if not os.path.isfile(path):
            fail(params, f"no size {size} (no file {path})")
        def merge(a, b):
            for k, val in b.items():
                if isinstance(val, dict) and isinstance(a.get(k), dict):
                    merge(a[k], val)
                else:
                    a[k] = val
        merge(d, read_dict(path))
        params = f"{params} with {path}"
    P = Entries(params, d)
    mm = 1e-3

    # Every length of the geometry (chamber, slot, patterns, cavities,
    # plugs) times geometryScale: a job drawn small runs at full size
    G = P.number('geometryScale', default=1)
    c = P.number('cellSize')
    ch = P.sub('chamber')
    W, H, D = (G*ch.number(k) for k in ('width', 'height', 'depth'))
    sl = P.sub('slot')
    Ls, Ws, S = (G*sl.number(k) for k in ('length', 'width', 'height'))
    xc, zc = (G*q for q in sl.vector('centre', 2, default=[W/2/G, D/2/G]))
    x0s, x1s, z0s, z1s = xc - Ls/2, xc + Ls/2, zc - Ws/2, zc + Ws/2
    if not (0 < x0s and x1s < W and 0 < z0s and z1s < D):
        fail(params, f"slot: the slot ({x0s:g}..{x1s:g} x {z0s:g}..{z1s:g} "
             f"mm) must lie inside the roof (0..{W:g} x 0..{D:g} mm) with "
             f"wall on each side")

    # The pattern plates
    tri_dir = os.path.join(case, 'constant', 'triSurface')
    os.makedirs(tri_dir, exist_ok=True)
    for name in os.listdir(tri_dir):
        os.remove(os.path.join(tri_dir, name))
    pats = P.sub('patterns')
    zmin, zmax = 0.0, D
    surfaces = []
    pattern_tris = {}
    for plate in pats.keys():
        if plate not in PLATES:
            fail(params, f"patterns/{plate}: a pattern sits on swingPlate or"
                 f" pressurePlate, not {plate}")
        e = pats.sub(plate)
        tris = load_surface(job, e.word('file'), params,
                            f"patterns/{plate}/file", plate, D, G)
        lo, hi = bounds(tris)
        tol = 1e-6
        if (lo[0] > tol or lo[1] > tol or hi[0] < W*mm - tol
                or hi[1] < H*mm - tol):
            fail(params, f"patterns/{plate}: the pattern ({lo[0]/mm:g}..."
                 f"{hi[0]/mm:g} x {lo[1]/mm:g}..{hi[1]/mm:g} mm) must cover "
                 f"the plate, 0..{W:g} x 0..{H:g} mm (a pattern outside the "
                 f"chamber, or in the wrong units: the file is in mm)")
        # The air space reaches behind the plate as deep as its recesses:
        # the blocks end inside the plate, on the cell grid of the slot's
        # edges, at least a quarter cell before its back (which must lie
        # 1.5 cells behind its deepest recess; Allrun checks that the
        # blocks' end was cut away)
        if plate == 'pressurePlate':
            front = lo[2]/mm
            zmax = z1s + c*math.floor((hi[2]/mm - 0.25*c - z1s)/c)
        else:
            front = D - hi[2]/mm
            zmin = z0s - c*math.floor((z0s - lo[2]/mm - 0.25*c)/c)
        if front <= 0:
            fail(params, f"patterns/{plate}: the pattern fills the chamber's"
                 f" depth (it reaches the other plate)")
        behind = zmax - D if plate == 'pressurePlate' else -zmin
        back = hi[2]/mm - D if plate == 'pressurePlate' else -lo[2]/mm
        if behind < 0.5*c:
            fail(params, f"patterns/{plate}: the pattern's back lies "
                 f"{back:.3g} mm behind the plate's face; it must "
                 f"lie at least 1.5 cells ({1.5*c:g} mm) behind its deepest "
                 f"recess")
        pattern_tris[plate] = [tuple(tuple(q/mm for q in p) for p in t)
                               for t in tris]
        name = PATTERN[plate]
        write_stl(os.path.join(tri_dir, name + '.stl'), tris, name)
        surfaces.append(name)

    # The blocks: the chamber in 3 x 3 columns about the slot, the slot on
    # top; cells of about cellSize
    xs = [0, x0s, x1s, W]
    zs = [zmin, z0s, z1s, zmax]
    n = lambda a, b: max(1, round((b - a)/c))
    nx = [n(xs[i], xs[i + 1]) for i in range(3)]
    nz = [n(zs[k], zs[k + 1]) for k in range(3)]
    ny, ns = n(0, H), n(H, H + S)

    # The cavities
    cavs = P.sub('cavities')
    cavity_lines = []
    for name in cavs.keys():
        e = cavs.sub(name)
        frame = e.word('frame', default='pressurePlate')
        if frame not in PLATES + ('chamber',):
            fail(params, f"cavities/{name}/frame: swingPlate, pressurePlate"
                 f" or chamber, not {frame}")
        tris = load_surface(job, e.word('surface'), params,
                            f"cavities/{name}/surface", frame, D, G)
        lo, hi = bounds(tris)
        if (hi[0] <= 0 or lo[0] >= W*mm or hi[1] <= 0 or lo[1] >= H*mm
                or hi[2] <= zmin*mm or lo[2] >= zmax*mm):
            fail(params, f"cavities/{name}: the surface lies outside the "
                 f"chamber")
        write_stl(os.path.join(tri_dir, name + '.stl'), tris, name)
        cavity_lines.append(f'{name} {{ surface "{name}.stl"; }}')

    # The vent plugs, by group
    vents = P.sub('vents')
    ins = vents.sub('insert')
    insert = {
        'openAreaFraction': ins.number('openAreaFraction'),
        'slotWidth': ins.number('slotWidth')*mm,
        'slotDepth': ins.number('slotDepth')*mm,
        'lossCoefficient': ins.number('lossCoefficient', default=1.5),
    }
    if insert['openAreaFraction'] > 1:
        fail(params, "vents/insert/openAreaFraction must be in (0, 1]")
    own = vents.sub('groups', optional=True)
    group_insert = {}
    for g in (own.keys() if own else []):
        e = own.sub(g).sub('insert')
        group_insert[g] = dict(insert)
        for k in e.keys():
            if k not in insert:
                fail(params, f"vents/groups/{g}/insert/{k}: not an entry of"
                     f" the insert ({' '.join(insert)})")
            scale = mm if k in ('slotWidth', 'slotDepth') else 1
            group_insert[g][k] = e.number(k)*scale
    plugs = vents.sub('plugs')
    groups = {}
    for name in plugs.keys():
        e = plugs.sub(name)
        g = e.word('group')
        centre = [G*q for q in e.vector('centre', 3)]
        d = G*e.number('diameter')
        gap = wall_distance(centre, W, H, D, (x0s, x1s, z0s, z1s),
                            pattern_tris)
        if gap > 0.25*c:
            fail(params, f"vents/plugs/{name}: centre ({' '.join('%g' % q for q in centre)}) mm "
                 f"lies off every wall of the chamber (the nearest, the "
                 f"plates, the side walls, the floor, the roof or a pattern, "
                 f"is {gap:.3g} mm away)")
        groups.setdefault(g, []).append((name, centre, d))
    for g in group_insert:
        if g not in groups:
            fail(params, f"vents/groups/{g}: no plug of vents/plugs is in "
                 f"group {g}")
    settings = P.sub('settings')
    if not settings.keys():
        fail(params, "settings: no vent setting given")
    for s in settings.keys():
        for g in settings.words(s):
            if g not in groups:
                fail(params, f"settings/{s}: vent group {g} has no plugs in "
                     f"vents/plugs (groups: {' '.join(sorted(groups))})")

    # The shot and the sand
    shot = P.sub('shot')
    sand = P.sub('sand')
    dc = sand.number('clusterDiameter')
    spacing = sand.number('latticeSpacing')
    if spacing <= dc:
        fail(params, "sand/latticeSpacing must exceed sand/clusterDiameter")
    if c < 2*dc:
        fail(params, f"cellSize = {c:g} mm: the air's cells must be at "
             f"least two cluster diameters ({2*dc:g} mm) for the averaged "
             f"(unresolved) coupling")
    n1, n2 = int(Ls/spacing + 1e-9), int(Ws/spacing + 1e-9)
    sandFraction = n1*n2*(math.pi/6)*dc**3/(Ls*Ws*spacing)
    airSpeed = shot.number('shotAirSpeed', default=20)
    duration = shot.number('shotDuration')
    writeInterval = shot.number('writeInterval', default=0.025)
    # Courant number 0.45 at the slot air speed, and at most 90 us per 4 mm
    # of cluster diameter (the slot's gate, run/disamatic/makeChamber.py)
    step = min(0.45*c*mm/airSpeed, 9e-5*dc/4)
    deltaT = writeInterval/math.ceil(writeInterval/step)

    v = lambda *p: '(' + ' '.join('%.9g' % (q*mm) for q in p) + ')'
    # blockMesh: 4 x 2 x 4 chamber vertices, then the slot's top
    verts = [v(x, y, z) for z in zs for y in (0, H) for x in xs]
    verts += [v(x, H + S, z) for z in (z0s, z1s) for x in (x0s, x1s)]
    vid = lambda i, j, k: k*8 + j*4 + i
    blocks, faces = [], {'walls': [], 'swingPlate': [], 'pressurePlate': [],
                         'shotSlot': []}
    for k in range(3):
        for i in range(3):
            h = [vid(i, 0, k), vid(i + 1, 0, k), vid(i + 1, 1, k),
                 vid(i, 1, k), vid(i, 0, k + 1), vid(i + 1, 0, k + 1),
                 vid(i + 1, 1, k + 1), vid(i, 1, k + 1)]
            blocks.append(f"hex ({' '.join(map(str, h))}) "
                          f"({nx[i]} {ny} {nz[k]}) simpleGrading (1 1 1)")
            faces['walls'].append((h[0], h[1], h[5], h[4]))     # floor
            if (i, k) != (1, 1):
                faces['walls'].append((h[3], h[7], h[6], h[2]))  # roof
            if i == 0:
                faces['walls'].append((h[0], h[4], h[7], h[3]))
            if i == 2:
                faces['walls'].append((h[1], h[2], h[6], h[5]))
            if k == 0:
                faces['swingPlate'].append((h[0], h[3], h[2], h[1]))
            if k == 2:
                faces['pressurePlate'].append((h[4], h[5], h[6], h[7]))
    s0 = [vid(1, 1, 1), vid(2, 1, 1), 32 + 1, 32, vid(1, 1, 2),
          vid(2, 1, 2), 32 + 3, 32 + 2]
    blocks.append(f"hex ({' '.join(map(str, s0))}) ({nx[1]} {ns} {nz[1]}) "
                  f"simpleGrading (1 1 1)")
    faces['shotSlot'].append((s0[3], s0[7], s0[6], s0[2]))
    faces['walls'] += [(s0[0], s0[4], s0[7], s0[3]), (s0[1], s0[2], s0[6], s0[5]),
                       (s0[0], s0[3], s0[2], s0[1]), (s0[4], s0[5], s0[6], s0[7])]

    geo = [
        f'// Written by makePattern.py from {params}: do not edit; edit the',
        '// parameters and rerun ./Allrun.',
        '',
        '// blockMesh: the chamber in 3 x 3 blocks about the slot and the',
        '// slot on top; z reaches behind the plates as deep as the patterns\'',
        '// recesses (snappyHexMesh cuts the patterns out)',
        'blockVertices (' + ' '.join(verts) + ');',
        'blockList (' + ' '.join(blocks) + ');',
    ]
    for name, fl in faces.items():
        kind = 'patch' if name == 'shotSlot' else 'wall'
        geo.append(f'{name}Faces (' + ' '.join(
            '(' + ' '.join(map(str, f)) + ')' for f in fl) + ');')
        geo.append(f'{name}Type {kind};')
    geo += [
        '// a point in the air: inside the slot, which no pattern reaches',
        f'locationInMesh {v(xc + 0.11*c, H + 0.37*S, zc + 0.07*c)};',
        '',
        '// Shot slot: injection lattice (ShotSlotInjection)',
        f'slotOrigin {v(x0s, H + S - 0.1*c, z0s)};',
        f'slotSpan1 {v(Ls, 0, 0)};',
        f'slotSpan2 {v(0, 0, Ws)};',
        f'clusterDiameter {dc*mm:.9g};',
        f'latticeSpacing {spacing*mm:.9g};',
        f'shotSpeed {shot.number("shotSpeed", default=4):.9g};',
        f'shotAirVelocity (0 {-airSpeed:.9g} 0);',
        f"slotWidth {min(Ls, Ws)*mm:.9g};  // the slot's narrow side [m]",
        f'hopperPressure {shot.number("hopperPressure"):.9g};  // [bar] gauge',
        f'hopperRampTime {shot.number("hopperRampTime"):.9g};  // [s]',
        f'sandColumnLength {shot.number("sandColumnLength")*mm:.9g};  // [m]',
        f'shotDuration {duration:.9g};',
        f'shotEnd {duration + 1e-3:.9g};  // air ramps down in 1 ms',
        f'endTime {shot.number("endTime"):.9g};',
        f'slotSandFraction {sandFraction:.6g};',
        f'slotAirFraction {1 - sandFraction:.6g};',
        '// Air step: Courant number 0.45 at the slot air speed, at most '
        '90 us per 4 mm of cluster diameter (the slot\'s gate)',
        f'deltaT {deltaT:.9g};',
        f'writeInterval {writeInterval:g};',
        f'cellSize {c*mm:.9g};',
        '',
        '// Pressure probes: under the slot and the chamber\'s centre',
        f'probeLocations ({v(xc, H - c/2, zc)} {v(W/2, H/2, D/2)});',
    ]
    # The pressure's preconditioner by the mesh's size (system/fvSolution;
    # the threshold is run/disamatic/makeChamber.py's)
    air = sum(nx)*ny*sum(nz)
    geo += ['', '// The pressure\'s preconditioner (system/fvSolution): '
            f'GAMG from {GAMG_CELLS} cells, here {air} in the background blocks',
            f"pressurePreconditioner {'GAMG' if air >= GAMG_CELLS else 'FDIC'};"]
    with open(os.path.join(case, 'system', 'chamberGeometry'), 'w') as out:
        out.write('\n'.join(geo) + '\n')

    # snappyHexMesh's surfaces and features
    sh = ['// Written by makePattern.py: the pattern plates', '',
          'patternGeometry', '{']
    sh += [f'    {s} {{ type triSurfaceMesh; file "{s}.stl"; }}'
           for s in surfaces]
    sh += ['}', '', 'patternFeatures', '(']
    sh += [f'    {{ file "{s}.eMesh"; level 0; }}' for s in surfaces]
    sh += [');', '', 'patternRefinement', '{']
    sh += [f'    {s} {{ level (0 0); patchInfo {{ type wall; }} }}'
           for s in surfaces]
    sh += ['}']
    with open(os.path.join(case, 'system', 'patternSurfaces'), 'w') as out:
        out.write('\n'.join(sh) + '\n')
    fe = [foam_header('surfaceFeatureExtractDict', 'system')]
    for s in surfaces:
        # only the edges inside the chamber: the plate's own outline
        # beyond the walls would pull the walls' points out to it
        box = f"{v(-0.25*c, -0.25*c, zmin)} {v(W + 0.25*c, H + 0.25*c, zmax)}"
        fe.append(f"{s}.stl\n{{\n    extractionMethod extractFromSurface;\n"
                  f"    includedAngle 150;   // edges sharper than 30 degrees\n"
                  f"    subsetFeatures {{ insideBox {box}; }}\n"
                  f"    writeObj no;\n}}\n")
    with open(os.path.join(case, 'system', 'surfaceFeatureExtractDict'),
              'w') as out:
        out.write('\n'.join(fe))

    # The faces each group's plugs may cover: within the plug's radius
    # plus a cell of its centre, on the walls (ventPlug maps the exact
    # covered fraction of each; the faces it does not touch stay walls)
    walls = '(walls swingPlate pressurePlate swingPattern pressurePattern)'
    ts = [foam_header('topoSetDict', 'system'), 'actions', '(']
    cp = [foam_header('createPatchDict', 'system'), 'pointSync false;',
          '', 'patches', '(']
    for g, members in groups.items():
        for q, (name, centre, d) in enumerate(members):
            ts.append(f"    {{ name {g}Plugs; type faceSet; action "
                      f"{'new' if q == 0 else 'add'}; source sphereToFace; "
                      f"origin {v(*centre)}; radius {(d/2 + c)*mm:.9g}; }}"
                      f"   // {name}")
        ts.append(f"    {{ name {g}Plugs; type faceSet; action subset; "
                  f"source patchToFace; patch \"{walls[1:-1].replace(' ', '|')}\"; }}")
        cp.append(f"    {{ name {g}Vent; patchInfo {{ type wall; }} "
                  f"constructFrom set; set {g}Plugs; }}")
    # The air cells inside each cavity (a cavity with none stops Allrun:
    # checkPatches.py reads the set's size from log.topoSet)
    for name in cavs.keys():
        ts.append(f"    {{ name {name}Cells; type cellSet; action new; source "
                  f"surfaceToCell; file \"constant/triSurface/{name}.stl\"; "
                  f"useSurfaceOrientation true; outsidePoints (); includeCut "
                  f"false; includeInside true; includeOutside false; "
                  f"nearDistance -1; curvature -100; }}")
    ts.append(');')
    cp.append(');')
    with open(os.path.join(case, 'system', 'topoSetDict'), 'w') as out:
        out.write('\n'.join(ts) + '\n')
    with open(os.path.join(case, 'system', 'createPatchDict'), 'w') as out:
        out.write('\n'.join(cp) + '\n')

    # The vent groups and settings
    vg = [foam_header('ventGroups', 'constant'),
          f'// Written by makePattern.py from {params}', '',
          f'ambientPressure {vents.number("ambientPressure", default=0, positive=False):g};  // Pa, gauge',
          'clogging        false;', '',
          'ventInsert', '{', '    type             slots;']
    vg += [f'    {k:<16} {val:.9g};' for k, val in insert.items()]
    vg += ['}', '', 'groups', '{']
    for g, members in groups.items():
        vg.append(f'    {g}')
        vg.append('    {')
        vg.append(f'        patches     ({g}Vent);')
        if g in group_insert:
            vg.append('        resistance')
            vg.append('        {')
            vg.append('            type             slots;')
            vg += [f'            {k:<16} {val:.9g};'
                   for k, val in group_insert[g].items()]
            vg.append('        }')
        else:
            vg.append('        resistance  { $ventInsert; }')
        vg.append('        plugs')
        vg.append('        {')
        for name, centre, d in members:
            vg.append(f'            {name} {{ centre {v(*centre)}; '
                      f'diameter {d*mm:.9g}; }}')
        vg += ['        }', '    }']
    vg.append('}')
    with open(os.path.join(case, 'constant', 'ventGroups'), 'w') as out:
        out.write('\n'.join(vg) + '\n')
    sdir = os.path.join(case, 'ventSettings')
    os.makedirs(sdir, exist_ok=True)
    for name in os.listdir(sdir):
        os.remove(os.path.join(sdir, name))
    for s in settings.keys():
        with open(os.path.join(sdir, s), 'w') as out:
            out.write(foam_header('ventSettings', 'constant')
                      + f'// Setting {s} of {params}\n\n'
                      + '#include "$FOAM_CASE/constant/ventGroups"\n\n'
                      + f'openGroups ({" ".join(settings.words(s))});\n')
    with open(os.path.join(case, 'system', 'ventFlows'), 'w') as out:
        out.write('// Written by makePattern.py: the air\'s volume flow through '
                  'each vent group\'s patch and the slot\n'
                  + ''.join(f'{p} {{ $patchFlow; name {p}; }}\n'
                            for p in [g + 'Vent' for g in groups]
                            + ['shotSlot']))
    with open(os.path.join(case, 'constant', 'patternCavities'), 'w') as out:
        out.write('// Written by makePattern.py: the cavities to weigh\n'
                  + '\n'.join(cavity_lines) + '\n')

    print(f"makePattern: {params}: chamber {W:g} x {H:g} x {D:g} mm, "
          f"cells of {c:g} mm ({air} in the background blocks), patterns "
          f"{' '.join(surfaces) or 'none'}, cavities {' '.join(cavs.keys())}, "
          f"vent groups " + ', '.join(f"{g} ({len(m)} plugs, "
          f"{sum(math.pi/4*d*d for _, _, d in m):.1f} mm^2)"
          for g, m in groups.items())
          + f", settings {' '.join(settings.keys())}")


def foam_header(obj, location):
    return ('FoamFile\n{\n    version     2.0;\n    format      ascii;\n'
            f'    class       dictionary;\n    location    "{location}";\n'
            f'    object      {obj};\n}}\n\n')


if __name__ == '__main__':
    main()
