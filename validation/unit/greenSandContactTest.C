/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
File
    validation/unit/greenSandContactTest.C

Description
    GoogleTest unit tests of the contact-law kernel (src/contactLaw): the
    composed contact law against the symmetries of a pair: action and
    reaction, lever arms, angular momentum.
    Every check states its tolerance and why (contactTestData.H: the
    reference grains and helpers).

\*---------------------------------------------------------------------------*/

#include "contactTestData.H"

using namespace contactLaw;
using namespace contactTest;


// * * * * * * * * * * * * * * Composed contact law * * * * * * * * * * * * * //

namespace
{
    // Unequal grains in an oblique contact with arbitrary velocities and
    // spins, every coefficient on
    constexpr double obliqueRi = 1e-3, obliqueRj = 0.7e-3, obliqueDelta = 2e-5;
    const vec3 obliqueN = unit({0.3, -0.5, 0.8});

    // At full speed the contact slides (the tangential dashpot alone
    // exceeds mu_s |F_n|); at a hundredth of it the contact sticks
    grainPair obliquePair(double speed = 1)
    {
        const vec3 rj(0.1e-3, -0.2e-3, 0.3e-3);
        return
        {
            makeBody
            (
                rj + (obliqueRi + obliqueRj - obliqueDelta)*obliqueN,
                obliqueRi, speed*vec3(0.3, -0.2, -0.5),
                speed*vec3(100, -50, 30)
            ),
            makeBody
            (
                rj, obliqueRj, speed*vec3(-0.1, 0.4, 0.2),
                speed*vec3(-20, 80, 10)
            )
        };
    }

    const contactParameters obliqueParameters =
        makeParameters(0.5, 0.4, 0.05, 0.1);
}

// F_ij = -F_ji, and each side's torque is the other's seen from there, with
// fresh histories, sticking and sliding.
// 1e-12 of |F|: the swapped evaluation differs by roundings at most.
TEST(GreenSandContact, PairSymmetry)
{
    const contactParameters& p = obliqueParameters;
    const double dt = 1e-6;

    for (double speed : {0.01, 1.0})
    {
        SCOPED_TRACE(speed);
        const grainPair pr = obliquePair(speed);
        vec3 hij, hji;
        const contactForces fij =
            greenSandContact(pairGeometry(pr.i, pr.j), p, hij, dt);
        const contactForces fji =
            greenSandContact(pairGeometry(pr.j, pr.i), p, hji, dt);

        const double F = mag(fij.forceOnI);
        const double T = mag(fij.torqueOnI) + mag(fij.torqueOnJ);
        ASSERT_GT(F, 0);

        // Both branches of the Coulomb cap are exercised
        const contactGeometry g = pairGeometry(pr.i, pr.j);
        const double load =
            frictionLoad(p, hertzNormal(g, p), constantCohesion(g, p));
        const vec3 Ft = fij.forceOnI - fij.normalForce*obliqueN;
        const bool sliding =
            relError(mag(Ft), p.staticFriction*load) < 1e-9;
        EXPECT_EQ(sliding, speed == 1.0);

        EXPECT_LE(relError(fji.normalForce, fij.normalForce), 1e-12);
        EXPECT_TRUE(vecNear(fji.forceOnI, -fij.forceOnI, 1e-12*F));
        EXPECT_TRUE(vecNear(fji.torqueOnI, fij.torqueOnJ, 1e-12*T));
        EXPECT_TRUE(vecNear(fji.torqueOnJ, fij.torqueOnI, 1e-12*T));
        EXPECT_TRUE(vecNear(hji, -hij, 1e-12*mag(hij)));
    }
}

// Without rolling resistance the torques are those of F_t at the lever arms
// R_i and R_j: T_i = -R_i n x F_t, T_j = -R_j n x F_t; with it the rolling
// torque comes on top, equal and opposite. F_t is taken from the returned
// force; 1e-12 of R |F| covers the projection's roundings.
TEST(GreenSandContact, TorquesFromTangentialForce)
{
    const grainPair pr = obliquePair();
    const double dt = 1e-6;

    contactParameters p = obliqueParameters;
    p.rollingResistance = 0;
    vec3 history;
    const contactForces f =
        greenSandContact(pairGeometry(pr.i, pr.j), p, history, dt);

    const vec3 Ft = f.forceOnI - dot(f.forceOnI, obliqueN)*obliqueN;
    const double tol = 1e-12*obliqueRi*mag(f.forceOnI);
    ASSERT_GT(mag(Ft), 1e3*tol);
    EXPECT_TRUE(vecNear(f.torqueOnI, -obliqueRi*cross(obliqueN, Ft), tol));
    EXPECT_TRUE(vecNear(f.torqueOnJ, -obliqueRj*cross(obliqueN, Ft), tol));

    history = vec3();
    const contactForces fr =
        greenSandContact
        (
            pairGeometry(pr.i, pr.j), obliqueParameters, history, dt
        );
    const vec3 Ti = fr.torqueOnI + obliqueRi*cross(obliqueN, Ft);
    const vec3 Tj = fr.torqueOnJ + obliqueRj*cross(obliqueN, Ft);
    ASSERT_GT(mag(Ti), 1e3*tol);
    EXPECT_TRUE(vecNear(Ti, -Tj, tol));
}

// Net force is zero, so the angular momentum exchanged by the pair is the
// same about any point: r_i x F + r_j x (-F) + T_i + T_j. Because the
// kernel's lever arms are the radii R_i, R_j (as its header states) and
// not the distances to the contact point (which sum to R_i + R_j - delta),
// this is not zero to round-off but exactly -delta n x F_t: a relative
// defect delta/(R_i + R_j), also for equal grains. Asserted to round-off so
// that a change of the arms shows up here; the rolling torques cancel.
TEST(GreenSandContact, AngularMomentumBalanceAboutAPoint)
{
    for (double Rj : {obliqueRi, obliqueRj})
    {
        SCOPED_TRACE(Rj);
        grainPair pr = obliquePair();
        pr.j = makeBody(pr.j.position, Rj, pr.j.velocity, pr.j.omega);
        pr.i.position =
            pr.j.position + (obliqueRi + Rj - obliqueDelta)*obliqueN;

        vec3 history;
        const contactForces f =
            greenSandContact
            (
                pairGeometry(pr.i, pr.j), obliqueParameters, history, 1e-6
            );
        const vec3 Ft = f.forceOnI - dot(f.forceOnI, obliqueN)*obliqueN;

        for (const vec3& origin : {vec3(), vec3(0.05, -0.02, 0.1)})
        {
            const vec3 residual =
                cross(pr.i.position - origin, f.forceOnI)
              + cross(pr.j.position - origin, -f.forceOnI)
              + f.torqueOnI + f.torqueOnJ;
            const vec3 defect = -obliqueDelta*cross(obliqueN, Ft);

            // Round-off of r x F with |r| up to 0.1 m
            const double tol =
                1e-14*(mag(origin) + obliqueRi + Rj)*mag(f.forceOnI);
            ASSERT_GT(mag(defect), 1e3*tol);
            EXPECT_TRUE(vecNear(residual, defect, tol));
        }
    }
}


// ************************************************************************* //
