/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Description
    The area a disc and a polygon share, in the plane: how much of a wall
    face a vent plug covers (ventPlug). Exact, for any simple polygon (not
    only convex) in either orientation.

    The polygon's area is the sum of the signed triangles (c, p_i, p_i+1)
    from the disc's centre c; the shared area is the same sum over each
    triangle's intersection with the disc. An edge is cut where it crosses
    the circle: a piece inside the circle adds its triangle, a piece outside
    adds the circle's sector over the same angle, r^2 theta/2.

    Pure C++ (no OpenFOAM), so that it is unit-tested on its own
    (validation/unit/ventPlugAreaTest.C).
\*---------------------------------------------------------------------------*/

#ifndef discPolygonArea_H
#define discPolygonArea_H

#include <array>
#include <cmath>
#include <vector>

namespace ventGeometry
{

typedef std::array<double, 2> point2;

//- Signed area of the disc (centre at the origin, radius r) within the
//  triangle (origin, a, b)
inline double discTriangleArea(const point2& a, const point2& b, double r)
{
    const double dx = b[0] - a[0];
    const double dy = b[1] - a[1];

    // Where the edge a + t (b - a) crosses the circle, 0 < t < 1
    const double qa = dx*dx + dy*dy;
    const double qb = 2*(a[0]*dx + a[1]*dy);
    const double qc = a[0]*a[0] + a[1]*a[1] - r*r;
    double cuts[4] = {0, 0, 0, 1};
    int nCuts = 1;
    const double disc = qb*qb - 4*qa*qc;
    if (qa > 0 && disc > 0)
    {
        const double s = std::sqrt(disc);
        for (const double t : {(-qb - s)/(2*qa), (-qb + s)/(2*qa)})
        {
            if (t > 0 && t < 1)
            {
                cuts[nCuts++] = t;
            }
        }
    }
    cuts[nCuts++] = 1;

    double area = 0;
    for (int k = 0; k + 1 < nCuts; ++k)
    {
        const double t0 = cuts[k], t1 = cuts[k + 1];
        const point2 p{a[0] + t0*dx, a[1] + t0*dy};
        const point2 q{a[0] + t1*dx, a[1] + t1*dy};
        const double cross = p[0]*q[1] - p[1]*q[0];
        const double mx = 0.5*(p[0] + q[0]);
        const double my = 0.5*(p[1] + q[1]);
        if (mx*mx + my*my <= r*r)
        {
            area += 0.5*cross;
        }
        else
        {
            const double dot = p[0]*q[0] + p[1]*q[1];
            area += 0.5*r*r*std::atan2(cross, dot);
        }
    }
    return area;
}


//- Area shared by the disc (centre c, radius r) and the polygon
inline double discPolygonArea
(
    const point2& c,
    const double r,
    const std::vector<point2>& polygon
)
{
    const std::size_t n = polygon.size();
    double area = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const point2& a = polygon[i];
        const point2& b = polygon[(i + 1) % n];
        area += discTriangleArea
        (
            point2{a[0] - c[0], a[1] - c[1]},
            point2{b[0] - c[0], b[1] - c[1]},
            r
        );
    }
    return std::abs(area);
}

} // End namespace ventGeometry

#endif

// ************************************************************************* //
