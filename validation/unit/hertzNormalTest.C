/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
File
    validation/unit/hertzNormalTest.C

Description
    GoogleTest unit tests of the contact-law kernel (src/contactLaw): the
    Hertz normal part: elastic force, dashpot, the no-tension clamp.
    Every check states its tolerance and why (contactTestData.H: the
    reference grains and helpers).

\*---------------------------------------------------------------------------*/

#include "contactTestData.H"

using namespace contactLaw;
using namespace contactTest;


// * * * * * * * * * * * * * * * * Hertz normal * * * * * * * * * * * * * * * //

// 1e-12: the overlap comes from positions at 2 mm, which leaves ~1e-13 of a
// 10 um overlap; the rest is a few roundings
TEST(HertzNormal, ElasticForceAtRest)
{
    const double delta = 1e-5;
    const grainPair pr = stackedPair(grainR, grainR, delta);
    const contactGeometry g = pairGeometry(pr.i, pr.j);
    const contactParameters p = makeParameters(0.5);   // damping is on

    ASSERT_EQ(g.normalSpeed, 0);
    EXPECT_LE(relError(g.effectiveRadius, pairRstar), 1e-15);
    EXPECT_LE(relError(g.effectiveMass, pairMstar), 1e-15);

    const double reference = hertzElastic(grainEstar, pairRstar, delta);
    EXPECT_LE(relError(hertzNormal(g, p), reference), 1e-12);
}

// Damping adds 2 sqrt(5/6) beta sqrt(S_n m*) |v_n| approaching and removes
// it separating; same 1e-12 as above
TEST(HertzNormal, DampingOpposesNormalMotion)
{
    const double delta = 1e-5, speed = 0.1;
    const contactParameters p = makeParameters(0.5);
    ASSERT_GT(p.dampingRatio, 0);

    const double elastic = hertzElastic(grainEstar, pairRstar, delta);
    const double dashpot =
        hertzDashpot(p.dampingRatio, grainEstar, pairRstar, pairMstar, delta);
    ASSERT_GT(elastic, dashpot*speed);   // not clamped in this test

    grainPair pr = stackedPair(grainR, grainR, delta);

    pr.i.velocity = {0, 0, -speed};
    const double approaching = hertzNormal(pairGeometry(pr.i, pr.j), p);
    EXPECT_GT(approaching, elastic);
    EXPECT_LE(relError(approaching, elastic + dashpot*speed), 1e-12);

    pr.i.velocity = {0, 0, speed};
    const double separating = hertzNormal(pairGeometry(pr.i, pr.j), p);
    EXPECT_LT(separating, elastic);
    EXPECT_LE(relError(separating, elastic - dashpot*speed), 1e-12);
}

// A dashpot cannot pull: exactly zero, never negative
TEST(HertzNormal, ClampedAtZeroWhenSeparatingFast)
{
    const double delta = 1e-5, speed = 1;
    const contactParameters p = makeParameters(0.5);
    const double unclamped =
        hertzElastic(grainEstar, pairRstar, delta)
      - hertzDashpot(p.dampingRatio, grainEstar, pairRstar, pairMstar, delta)
       *speed;
    ASSERT_LT(unclamped, 0);

    grainPair pr = stackedPair(grainR, grainR, delta);
    pr.i.velocity = {0, 0, speed};
    EXPECT_EQ(hertzNormal(pairGeometry(pr.i, pr.j), p), 0);
}


// ************************************************************************* //
