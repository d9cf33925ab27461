/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
File
    validation/unit/cohesionTest.C

Description
    GoogleTest unit tests of the contact-law kernel (src/contactLaw): the
    constant (JKR-type) cohesion: its size, and only in contact.
    Every check states its tolerance and why (contactTestData.H: the
    reference grains and helpers).

\*---------------------------------------------------------------------------*/

#include "contactTestData.H"

using namespace contactLaw;
using namespace contactTest;


// * * * * * * * * * * * * * * * * * Cohesion * * * * * * * * * * * * * * * * //

// -1.5 pi R_min W with R_min the smaller radius, from either side; round-off
TEST(ConstantCohesion, UsesSmallerRadius)
{
    const double W = 0.2, Rsmall = 0.4e-3;
    const grainPair pr = stackedPair(grainR, Rsmall, 1e-6);
    const contactParameters p = makeParameters(1, 0, 0, W);
    const double reference = -1.5*pi*Rsmall*W;

    const double ij = constantCohesion(pairGeometry(pr.i, pr.j), p);
    const double ji = constantCohesion(pairGeometry(pr.j, pr.i), p);
    EXPECT_LE(relError(ij, reference), 1e-14);
    EXPECT_LE(relError(ji, reference), 1e-14);
}

// In contact the normal force is Hertz plus cohesion (net attractive at this
// small overlap); apart there is no force at all and the history is cleared
TEST(GreenSandContact, CohesionOnlyInContact)
{
    const double W = 0.2, delta = 1e-6;
    const contactParameters p = makeParameters(1, 0.5, 0, W);
    const double cohesion = -1.5*pi*grainR*W;

    grainPair pr = stackedPair(grainR, grainR, delta);
    vec3 history;
    const contactForces touching =
        greenSandContact(pairGeometry(pr.i, pr.j), p, history, 1e-6);
    const double reference =
        hertzElastic(grainEstar, pairRstar, delta) + cohesion;
    ASSERT_LT(reference, 0);
    // 1e-11: the overlap from 2 mm positions keeps ~1e-12 of 1 um
    EXPECT_LE(relError(touching.normalForce, reference), 1e-11);
    EXPECT_TRUE
    (
        vecNear(touching.forceOnI, {0, 0, reference}, 1e-11*std::abs(reference))
    );

    pr = stackedPair(grainR, grainR, -delta);   // 1 um apart
    history = {1e-9, 2e-9, 0};
    const contactForces apart =
        greenSandContact(pairGeometry(pr.i, pr.j), p, history, 1e-6);
    EXPECT_EQ(apart.normalForce, 0);
    EXPECT_EQ(mag(apart.forceOnI), 0);
    EXPECT_EQ(mag(apart.torqueOnI), 0);
    EXPECT_EQ(mag(apart.torqueOnJ), 0);
    EXPECT_EQ(mag(history), 0);
}


// ************************************************************************* //
