#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""patternSurfaces.py: closed STL solids of box-built patterns, and STL I/O.

A moulding pattern is drawn out of the sand along its plate's normal, so it
has no undercuts: it is a relief, a height over the plate. `relief` makes
the closed surface of such a solid from boxes laid on a plate (a rib or a
boss protrudes, a pocket is recessed), as a CAD export of the pattern
would be; `box` makes a closed box (a cavity's volume). Both write ASCII STL
in mm, in the pattern's frame: x and y on the plate, z out of the plate
into the chamber (z = 0 the plate's face, a recess at z < 0).

The faces are split about an off-centre point and carry every vertex of
their neighbours, so the surface is closed (each edge on two triangles)
and no triangle edge runs through the centre of an aligned cell face
(snappyHexMesh's cut test). `read_stl` and `write_stl` are the ASCII and
binary STL reader and the ASCII writer the case's scripts share.
"""
import struct


def read_stl(path):
    """The triangles of an STL file (ASCII or binary): a list of three
    (x, y, z) tuples each."""
    with open(path, 'rb') as f:
        data = f.read()
    if len(data) >= 84:
        n = struct.unpack('<I', data[80:84])[0]
        if len(data) == 84 + 50*n:
            tris = []
            for i in range(n):
                v = struct.unpack('<12f', data[84 + 50*i:84 + 50*i + 48])
                tris.append((v[3:6], v[6:9], v[9:12]))
            return tris
    tris, loop = [], []
    for line in data.decode('ascii', 'replace').splitlines():
        w = line.split()
        if w and w[0] == 'vertex':
            loop.append(tuple(float(q) for q in w[1:4]))
            if len(loop) == 3:
                tris.append(tuple(loop))
                loop = []
    return tris


def write_stl(path, tris, name):
    """An ASCII STL of the triangles, one solid `name`."""
    def normal(a, b, c):
        u = [b[i] - a[i] for i in range(3)]
        v = [c[i] - a[i] for i in range(3)]
        n = [u[1]*v[2] - u[2]*v[1], u[2]*v[0] - u[0]*v[2],
             u[0]*v[1] - u[1]*v[0]]
        s = sum(q*q for q in n)**0.5 or 1
        return [q/s for q in n]
    with open(path, 'w') as out:
        out.write(f'solid {name}\n')
        for t in tris:
            out.write('facet normal %g %g %g\n outer loop\n' % tuple(normal(*t)))
            for p in t:
                out.write('  vertex %.9g %.9g %.9g\n' % tuple(p))
            out.write(' endloop\nendfacet\n')
        out.write(f'endsolid {name}\n')


def _fan(poly, centre):
    """Triangles of a planar convex polygon (outward counter-clockwise)
    about an interior point."""
    return [(centre, poly[i], poly[(i + 1) % len(poly)])
            for i in range(len(poly))]


def _inner(a, b, c, d, s=0.37, t=0.41):
    """An off-centre point of the quadrilateral a b c d (bilinear)."""
    return tuple((1-s)*(1-t)*a[i] + s*(1-t)*b[i] + s*t*c[i] + (1-s)*t*d[i]
                 for i in range(3))


def relief(plate, back, features):
    """The closed surface of a pattern plate with its relief.

    plate:    (x0, y0, x1, y1) the plate's extent [mm]
    back:     z of the plate's back (negative, below every recess) [mm]
    features: boxes (x0, y0, x1, y1, z): over that rectangle the pattern's
              surface is at height z (z > 0 a rib or boss, z < 0 a pocket);
              a later box replaces an earlier one where they overlap.
    Returns the triangles, outward normals."""
    xs = sorted({plate[0], plate[2]} | {f[k] for f in features for k in (0, 2)
                                       if plate[0] < f[k] < plate[2]})
    ys = sorted({plate[1], plate[3]} | {f[k] for f in features for k in (1, 3)
                                       if plate[1] < f[k] < plate[3]})
    nx, ny = len(xs) - 1, len(ys) - 1
    h = [[0.0]*ny for _ in range(nx)]
    for i in range(nx):
        for j in range(ny):
            cx, cy = (xs[i] + xs[i+1])/2, (ys[j] + ys[j+1])/2
            for f in features:
                if f[0] < cx < f[2] and f[1] < cy < f[3]:
                    h[i][j] = float(f[4])
    if any(h[i][j] <= back for i in range(nx) for j in range(ny)):
        raise ValueError('relief: the back must lie below every recess')

    def height(i, j):       # a column's top, or the back outside the plate
        return h[i][j] if 0 <= i < nx and 0 <= j < ny else back

    def levels(i, j):       # the heights that meet at grid corner (i, j)
        return sorted({back} | {height(a, b) for a in (i-1, i)
                                for b in (j-1, j)})

    tris = []
    for i in range(nx):
        for j in range(ny):
            z = h[i][j]
            a, b = (xs[i], ys[j]), (xs[i+1], ys[j])
            c, d = (xs[i+1], ys[j+1]), (xs[i], ys[j+1])
            top = [a + (z,), b + (z,), c + (z,), d + (z,)]
            tris += _fan(top, _inner(*top))
            bot = [a + (back,), d + (back,), c + (back,), b + (back,)]
            tris += _fan(bot, _inner(*bot))

    def wall(p, q, ip, iq, lo, hi):
        """The vertical face over the grid edge p -> q (the solid on its
        left seen from above) from z lo to hi, with the corner levels
        between as vertices."""
        if hi <= lo:
            return
        up_q = [z for z in levels(*iq) if lo < z < hi]
        down_p = [z for z in reversed(levels(*ip)) if lo < z < hi]
        poly = ([(p[0], p[1], lo), (q[0], q[1], lo)]
                + [(q[0], q[1], z) for z in up_q]
                + [(q[0], q[1], hi), (p[0], p[1], hi)]
                + [(p[0], p[1], z) for z in down_p])
        quad = [(p[0], p[1], lo), (q[0], q[1], lo), (q[0], q[1], hi),
                (p[0], p[1], hi)]
        tris.extend(_fan(poly, _inner(*quad)))

    # Faces normal to x: between columns (i-1, j) and (i, j)
    for i in range(nx + 1):
        for j in range(ny):
            zl, zr = height(i-1, j), height(i, j)
            p, q = (xs[i], ys[j]), (xs[i], ys[j+1])
            if zr > zl:     # the right column stands higher: face -x
                wall(q, p, (i, j+1), (i, j), zl, zr)
            elif zl > zr:
                wall(p, q, (i, j), (i, j+1), zr, zl)
    # Faces normal to y: between columns (i, j-1) and (i, j)
    for i in range(nx):
        for j in range(ny + 1):
            zb, zt = height(i, j-1), height(i, j)
            p, q = (xs[i], ys[j]), (xs[i+1], ys[j])
            if zt > zb:     # the upper column stands higher: face -y
                wall(p, q, (i, j), (i+1, j), zb, zt)
            elif zb > zt:
                wall(q, p, (i+1, j), (i, j), zt, zb)
    return tris


def box(lo, hi):
    """The closed surface of a box, outward normals."""
    return relief((lo[0], lo[1], hi[0], hi[1]), lo[2],
                  [(lo[0], lo[1], hi[0], hi[1], hi[2])])
