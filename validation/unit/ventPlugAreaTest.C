/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives

Description
    Unit tests of the disc-polygon overlap (discPolygonArea.H) that maps a
    vent plug onto the wall faces it covers, against closed forms: a disc
    inside a face, a face inside a disc, a disc on a corner (a quarter) and
    on an edge (a half), the circular segment of a disc over an edge, and
    a disc spread over a grid of faces (their sum is the disc's area).
\*---------------------------------------------------------------------------*/

#include "discPolygonArea.H"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using ventGeometry::discPolygonArea;
using ventGeometry::point2;

namespace
{

const double pi = 3.14159265358979323846;

std::vector<point2> square(double x0, double y0, double side)
{
    return {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
}

} // End anonymous namespace


TEST(discPolygonArea, discInsideAFaceIsTheDisc)
{
    const double r = 0.0015;
    EXPECT_NEAR(discPolygonArea({0.004, 0.005}, r, square(0, 0, 0.01)),
        pi*r*r, 1e-15);
}


TEST(discPolygonArea, faceInsideADiscIsTheFace)
{
    EXPECT_NEAR(discPolygonArea({0.005, 0.005}, 0.02, square(0, 0, 0.01)),
        1e-4, 1e-15);
}


TEST(discPolygonArea, cornerTakesAQuarterAndEdgeAHalf)
{
    const double r = 0.003;
    EXPECT_NEAR(discPolygonArea({0, 0}, r, square(0, 0, 0.01)),
        0.25*pi*r*r, 1e-15);
    EXPECT_NEAR(discPolygonArea({0.005, 0}, r, square(0, 0, 0.01)),
        0.5*pi*r*r, 1e-15);
}


TEST(discPolygonArea, discOverAnEdgeLosesItsSegment)
{
    // Centre at height h below the face's edge: the face holds the
    // circular segment r^2 acos(h/r) - h sqrt(r^2 - h^2)
    const double r = 0.004, h = 0.0015;
    const double segment = r*r*std::acos(h/r) - h*std::sqrt(r*r - h*h);
    EXPECT_NEAR(discPolygonArea({0.005, -h}, r, square(0, 0, 0.01)),
        segment, 1e-15);
    // The orientation of the polygon does not matter
    std::vector<point2> clockwise(square(0, 0, 0.01));
    std::swap(clockwise[1], clockwise[3]);
    EXPECT_NEAR(discPolygonArea({0.005, -h}, r, clockwise), segment, 1e-15);
}


TEST(discPolygonArea, facesOfAGridShareTheDiscExactly)
{
    // Discs anywhere on a grid of 4 mm faces, some smaller than a face,
    // some over several: the faces' shares add up to the disc
    std::mt19937 random(7);
    std::uniform_real_distribution<double> at(0.01, 0.03), size(0.0005, 0.008);
    for (int trial = 0; trial < 50; ++trial)
    {
        const point2 c{at(random), at(random)};
        const double r = size(random);
        double sum = 0;
        for (int i = 0; i < 10; ++i)
        {
            for (int j = 0; j < 10; ++j)
            {
                sum += discPolygonArea(c, r, square(0.004*i, 0.004*j, 0.004));
            }
        }
        EXPECT_NEAR(sum, pi*r*r, 1e-12*pi*r*r) << "trial " << trial;
    }
}


TEST(discPolygonArea, nonConvexFaceTakesOnlyItsOwnPart)
{
    // An L of three unit squares round a disc centred on its inner corner
    // holds three quarters of the disc
    const std::vector<point2> ell
    {
        {0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}
    };
    const double r = 0.5;
    EXPECT_NEAR(discPolygonArea({1, 1}, r, ell), 0.75*pi*r*r, 1e-14);
}
