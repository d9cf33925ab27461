/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
File
    validation/unit/mindlinTangentialTest.C

Description
    GoogleTest unit tests of the contact-law kernel (src/contactLaw): the
    Mindlin tangential part: spring, dashpot, Coulomb cap, the history
    turned into the tangent plane.
    Every check states its tolerance and why (contactTestData.H: the
    reference grains and helpers).

\*---------------------------------------------------------------------------*/

#include "contactTestData.H"

using namespace contactLaw;
using namespace contactTest;


// * * * * * * * * * * * * * * Mindlin tangential * * * * * * * * * * * * * * //

// Below the cap and without damping F_t = -K_t xi, xi = history + v_t dt,
// K_t = 8 G* sqrt(R* delta); 1e-12 for the 2 mm positions and roundings
TEST(MindlinTangential, SmallDisplacementIsLinearSpring)
{
    const double delta = 1e-5, dt = 1e-6;
    const contactParameters p = makeParameters(1, 0.5);
    grainPair pr = stackedPair(grainR, grainR, delta);
    pr.i.velocity = {1e-3, 0, 0};
    const contactGeometry g = pairGeometry(pr.i, pr.j);

    const double Fn = hertzElastic(grainEstar, pairRstar, delta);
    const double Kt = 8*grainGstar*std::sqrt(pairRstar*delta);
    const vec3 xi = vec3(2e-10, -1e-10, 0) + dt*vec3(1e-3, 0, 0);
    const vec3 reference = -Kt*xi;
    ASSERT_LT(mag(reference), 0.5*Fn);   // not capped

    vec3 history(2e-10, -1e-10, 0);
    const vec3 Ft = mindlinTangential(g, p, Fn, history, dt);
    EXPECT_TRUE(vecNear(Ft, reference, 1e-12*mag(reference)));
    EXPECT_TRUE(vecNear(history, xi, 1e-12*mag(xi)));
}

// The dashpot adds -N_t v_t, N_t = 2 sqrt(5/6) beta sqrt(K_t m*); 1e-12
TEST(MindlinTangential, DampingOpposesSlip)
{
    const double delta = 1e-5, dt = 1e-6;
    const contactParameters p = makeParameters(0.5, 0.5);
    grainPair pr = stackedPair(grainR, grainR, delta);
    const vec3 vt(1e-3, -2e-3, 0);
    pr.i.velocity = vt;
    const contactGeometry g = pairGeometry(pr.i, pr.j);

    const double Fn = hertzElastic(grainEstar, pairRstar, delta);
    const double Kt = 8*grainGstar*std::sqrt(pairRstar*delta);
    const double Nt =
        2*std::sqrt(5.0/6.0)*p.dampingRatio*std::sqrt(Kt*pairMstar);
    const vec3 reference = -Kt*(dt*vt) - Nt*vt;
    ASSERT_LT(mag(reference), 0.5*Fn);

    vec3 history;
    const vec3 Ft = mindlinTangential(g, p, Fn, history, dt);
    EXPECT_TRUE(vecNear(Ft, reference, 1e-12*mag(reference)));
}

// A huge history slides: |F_t| = mu_s |F_n| along the uncapped force, and
// the history holds exactly that force, xi = -F_t/K_t. 1e-12: roundings only
TEST(MindlinTangential, CoulombCapRescalesHistory)
{
    const double delta = 1e-5, dt = 1e-6, muS = 0.3;
    const contactParameters p = makeParameters(0.5, muS);
    grainPair pr = stackedPair(grainR, grainR, delta);
    const vec3 vt(0, 0.01, 0);
    pr.i.velocity = vt;
    const contactGeometry g = pairGeometry(pr.i, pr.j);

    const double Fn = hertzElastic(grainEstar, pairRstar, delta);
    const double Kt = 8*grainGstar*std::sqrt(pairRstar*delta);
    const double Nt =
        2*std::sqrt(5.0/6.0)*p.dampingRatio*std::sqrt(Kt*pairMstar);
    const vec3 history0(1, 0, 0);   // 1 m: far beyond sliding
    const vec3 uncapped = -Kt*(history0 + dt*vt) - Nt*vt;

    vec3 history = history0;
    const vec3 Ft = mindlinTangential(g, p, Fn, history, dt);

    EXPECT_LE(relError(mag(Ft), muS*Fn), 1e-12);
    EXPECT_TRUE(vecNear(unit(Ft), unit(uncapped), 1e-12));
    EXPECT_LE(relError(mag(history), mag(Ft)/Kt), 1e-12);
    EXPECT_TRUE(vecNear(history, (-1.0/Kt)*Ft, 1e-12*mag(history)));
}

// As the contact turns, the history is laid into the new tangent plane at
// unchanged length. Tilted normal; 1e-12 relative to |xi|: roundings only
TEST(MindlinTangential, HistoryRotatedIntoTangentPlaneKeepsMagnitude)
{
    const double delta = 1e-5;
    const vec3 n = unit({1, 2, 2});
    const body j = makeBody({0, 0, 0}, grainR);
    const body i = makeBody((2*grainR - delta)*n, grainR);
    const contactGeometry g = pairGeometry(i, j);
    ASSERT_TRUE(vecNear(g.normal, n, 1e-15));
    const contactParameters p = makeParameters(1, 1);

    const vec3 history0(5e-9, 0, 0);   // one third of it along n
    const vec3 inPlane = history0 - dot(history0, n)*n;
    const vec3 expected = mag(history0)*unit(inPlane);

    vec3 history = history0;
    const double Kt = 8*grainGstar*std::sqrt(pairRstar*delta);
    const vec3 Ft =
        mindlinTangential
        (
            g, p, hertzElastic(grainEstar, pairRstar, delta), history, 1e-6
        );

    EXPECT_LE(relError(mag(history), mag(history0)), 1e-12);
    EXPECT_LE(std::abs(dot(history, n)), 1e-12*mag(history0));
    EXPECT_TRUE(vecNear(history, expected, 1e-12*mag(history0)));
    EXPECT_TRUE(vecNear(Ft, -Kt*expected, 1e-12*Kt*mag(history0)));
}


// ************************************************************************* //
