/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
File
    validation/unit/restitutionDampingTest.C

Description
    GoogleTest unit tests of the contact-law kernel (src/contactLaw): the
    restitution damping: the damping ratio that gives the prescribed
    restitution to the no-tension clamped Hertz dashpot, and why the
    classic closure does not.
    Every check states its tolerance and why (contactTestData.H: the
    reference grains and helpers).

\*---------------------------------------------------------------------------*/

#include "contactTestData.H"

using namespace contactLaw;
using namespace contactTest;


// * * * * * * * * * * * * * * Restitution damping  * * * * * * * * * * * * * //

// The bisection stops at 1e-10 relative in beta, far below 1e-6 in e
TEST(RestitutionDamping, DampingRatioInvertsRestitution)
{
    for (double e : {0.1, 0.3, 0.6, 0.9})
    {
        SCOPED_TRACE(e);
        EXPECT_NEAR(hertzRestitution(hertzDampingRatio(e)), e, 1e-6);
    }
}

// Independent of the default RK4 step: a ten times finer step must give the
// same e. Measured discretisation error of the default step: <= 5.5e-7.
TEST(RestitutionDamping, DampingRatioConvergedInStep)
{
    for (double e : {0.1, 0.3, 0.6, 0.9})
    {
        SCOPED_TRACE(e);
        EXPECT_NEAR(hertzRestitution(hertzDampingRatio(e), 2e-5), e, 1e-6);
    }
}

// Elastic: no damping, and the undamped ODE rebounds at 1 (RK4 error 3e-12)
TEST(RestitutionDamping, ElasticHasNoDamping)
{
    EXPECT_EQ(hertzDampingRatio(1), 0);
    EXPECT_NEAR(hertzRestitution(0), 1, 1e-9);
}

// The linear closure beta = -ln e/sqrt(pi^2 + ln^2 e) is exact for the
// Hertz dashpot whose force may turn attractive (unclamped, the contact
// ending when the overlap is gone): 1e-6, above the integration's error
// (measured at most 4e-8 at the step 2e-5 used here, 7e-7 at the default
// 2e-4)
TEST(RestitutionDamping, LinearClosureExactWithoutClamp)
{
    for (double e : {0.1, 0.3, 0.6, 0.9})
    {
        SCOPED_TRACE(e);
        const double unclamped =
            hertzRestitution(linearSpringDampingRatio(e), 2e-5, false);
        std::cout
            << "[ measured ] linear closure, unclamped Hertz dashpot, e = "
            << e << ": rebound " << unclamped << " (error "
            << unclamped - e << ")" << std::endl;
        EXPECT_NEAR(unclamped, e, 1e-6);
    }
}

// The no-tension clamp is what shifts it: with the kernel's clamped law
// the same beta rebounds faster, to the digits restitutionDamping.H states
// (0.40, 0.63, 0.902); and the beta derived for the clamped law is larger
// than the closure's
TEST(RestitutionDamping, ClampRaisesRestitutionOfLinearClosure)
{
    EXPECT_NEAR(hertzRestitution(linearSpringDampingRatio(0.3)), 0.40, 5e-3);
    EXPECT_NEAR(hertzRestitution(linearSpringDampingRatio(0.6)), 0.63, 5e-3);
    EXPECT_NEAR(hertzRestitution(linearSpringDampingRatio(0.9)), 0.902, 5e-4);
    for (double e : {0.1, 0.3, 0.6, 0.9})
    {
        SCOPED_TRACE(e);
        EXPECT_GT(hertzDampingRatio(e), linearSpringDampingRatio(e));
    }
}


// ************************************************************************* //
