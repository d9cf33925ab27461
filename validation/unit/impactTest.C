/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
File
    validation/unit/impactTest.C

Description
    GoogleTest unit tests of the contact-law kernel (src/contactLaw): whole
    impacts, integrated with velocity Verlet: the elastic pair against
    Hertz, pair and wall rebounds at the prescribed restitution.
    Every check states its tolerance and why (contactTestData.H: the
    reference grains and helpers).

\*---------------------------------------------------------------------------*/

#include "contactTestData.H"

using namespace contactLaw;
using namespace contactTest;


// * * * * * * * * * * * * * * * * Impacts  * * * * * * * * * * * * * * * * * //

// Elastic head-on impact of two grains at 1 m/s: duration and maximum
// overlap of Hertz's solution, rebound at the approach speed. 0.5%: the
// 2.868 prefactor is good to 1e-4, dt = t_c/2000 resolves the rest.
TEST(Impact, ElasticPairMatchesHertz)
{
    const double v = 1;
    const double tc = hertzDuration(pairMstar, pairRstar, grainEstar, v);
    const double deltaMax =
        hertzMaxOverlap(pairMstar, pairRstar, grainEstar, v);

    const impactResult r = normalImpact(makeParameters(1), v, tc/2000, false);
    ASSERT_TRUE(r.separated);

    std::cout
        << "[ measured ] elastic pair: t_c " << r.duration << " s (error "
        << relError(r.duration, tc) << "), delta_max " << r.maxOverlap
        << " m (error " << relError(r.maxOverlap, deltaMax)
        << "), rebound " << r.reboundSpeed/v << std::endl;

    EXPECT_LE(relError(r.duration, tc), 5e-3);
    EXPECT_LE(relError(r.maxOverlap, deltaMax), 5e-3);
    EXPECT_LE(relError(r.reboundSpeed, v), 5e-3);
}

// Damped impacts rebound at e v; 0.5% as above
TEST(Impact, PairReboundsAtRestitution)
{
    const double v = 1;
    const double dt =
        hertzDuration(pairMstar, pairRstar, grainEstar, v)/2000;

    for (double e : {0.3, 0.6, 0.9})
    {
        SCOPED_TRACE(e);
        const impactResult r = normalImpact(makeParameters(e), v, dt, false);
        ASSERT_TRUE(r.separated);
        std::cout
            << "[ measured ] pair e = " << e << ": rebound "
            << r.reboundSpeed/v << " (error "
            << relError(r.reboundSpeed, e*v) << ")" << std::endl;
        EXPECT_LE(relError(r.reboundSpeed, e*v), 5e-3);
    }
}

// A grain on a steel wall: R* = R, m* = m, E* from both materials
TEST(Impact, WallReboundsAtRestitution)
{
    const double v = 1, m = sphereMass(grainR);
    const double dt = hertzDuration(m, grainR, wallEstar, v)/2000;

    for (double e : {0.3, 0.6, 0.9})
    {
        SCOPED_TRACE(e);
        const contactParameters p = makeParameters(e, 0, 0, 0, steelWall);
        EXPECT_LE(relError(p.effectiveYoungsModulus, wallEstar), 1e-14);

        const impactResult r = normalImpact(p, v, dt, true);
        ASSERT_TRUE(r.separated);
        std::cout
            << "[ measured ] wall e = " << e << ": rebound "
            << r.reboundSpeed/v << " (error "
            << relError(r.reboundSpeed, e*v) << ")" << std::endl;
        EXPECT_LE(relError(r.reboundSpeed, e*v), 5e-3);
    }
}


// ************************************************************************* //
