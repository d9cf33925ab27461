/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
File
    validation/unit/constantTorqueRollingTest.C

Description
    GoogleTest unit tests of the contact-law kernel (src/contactLaw): the
    constant-torque rolling resistance.
    Every check states its tolerance and why (contactTestData.H: the
    reference grains and helpers).

\*---------------------------------------------------------------------------*/

#include "contactTestData.H"

using namespace contactLaw;
using namespace contactTest;


// * * * * * * * * * * * * * * Constant-torque rolling  * * * * * * * * * * * //

namespace
{
    // Unequal grains, so that R* and 1/I_i + 1/I_j are not those of a pair
    // of equal ones
    constexpr double rollRi = 1e-3, rollRj = 0.6e-3, rollDelta = 1e-5;
    const double rollRstar = rollRi*rollRj/(rollRi + rollRj);
    const double rollInvInertia =
        1/sphereInertia(rollRi) + 1/sphereInertia(rollRj);

    contactGeometry spinningPair(const vec3& wi, const vec3& wj)
    {
        grainPair pr = stackedPair(rollRi, rollRj, rollDelta);
        pr.i.omega = wi;
        pr.j.omega = wj;
        return pairGeometry(pr.i, pr.j);
    }
}

// -mu_r R* |F_n| along w_rel; roundings only
TEST(ConstantTorqueRolling, OpposesRelativeSpin)
{
    const double muR = 0.1, Fn = 2.5e-3, dt = 1e-7;
    const vec3 wi(0, 20, 5), wj(3, -10, 0), wRel = wi - wj;
    const contactGeometry g = spinningPair(wi, wj);
    const contactParameters p = makeParameters(1, 0, muR);

    const double magnitude = muR*rollRstar*Fn;
    ASSERT_LT(magnitude, mag(wRel)/(dt*rollInvInertia));   // not limited

    const vec3 T = constantTorqueRolling(g, p, Fn, dt);
    EXPECT_TRUE(vecNear(T, -magnitude*unit(wRel), 1e-12*magnitude));
}

// With a long step the torque is what stops w_rel in that step, no more;
// roundings only
TEST(ConstantTorqueRolling, LimitedToStopSpinInOneStep)
{
    const double muR = 0.1, Fn = 2.5e-3, dt = 1;
    const vec3 wi(0, 20, 5), wj(3, -10, 0), wRel = wi - wj;
    const contactGeometry g = spinningPair(wi, wj);
    const contactParameters p = makeParameters(1, 0, muR);

    const double stopping = mag(wRel)/(dt*rollInvInertia);
    ASSERT_LT(stopping, muR*rollRstar*Fn);   // limited

    const vec3 T = constantTorqueRolling(g, p, Fn, dt);
    EXPECT_TRUE(vecNear(T, -stopping*unit(wRel), 1e-12*stopping));

    // T on i and -T on j for dt bring w_rel to zero
    const vec3 wRelAfter =
        wRel + dt*(1/sphereInertia(rollRi))*T + dt*(1/sphereInertia(rollRj))*T;
    EXPECT_LE(mag(wRelAfter), 1e-12*mag(wRel));
}

TEST(ConstantTorqueRolling, ZeroForZeroRelativeSpin)
{
    const vec3 w(1, 2, 3);
    const contactGeometry g = spinningPair(w, w);
    const contactParameters p = makeParameters(1, 0, 0.1);
    EXPECT_EQ(mag(constantTorqueRolling(g, p, 2.5e-3, 1e-7)), 0);
}


// rollingSpin tangential: the torque opposes w_rel less its twist about n
// (as LIGGGHTS' cdt); a pure twist meets no torque, and in the default
// (relative) mode the full one; roundings only
TEST(ConstantTorqueRolling, TangentialSpinIgnoresTwist)
{
    const double muR = 0.1, Fn = 2.5e-3, dt = 1e-7;
    const vec3 wi(0, 20, 5), wj(3, -10, 0), wRel = wi - wj;
    const contactGeometry g = spinningPair(wi, wj);
    contactParameters p = makeParameters(1, 0, muR);
    p.rollingSpinTangential = true;

    const vec3 wTan = wRel - dot(wRel, g.normal)*g.normal;
    ASSERT_GT(std::abs(dot(wRel, g.normal)), 0.1*mag(wRel));  // has twist
    const double magnitude = muR*rollRstar*Fn;
    const vec3 T = constantTorqueRolling(g, p, Fn, dt);
    EXPECT_TRUE(vecNear(T, -magnitude*unit(wTan), 1e-12*magnitude));
    EXPECT_LE(std::abs(dot(T, g.normal)), 1e-12*magnitude);

    // A pure twist about n
    const vec3 twist = 7.0*g.normal;
    const contactGeometry gTwist = spinningPair(twist, vec3());
    EXPECT_EQ(mag(constantTorqueRolling(gTwist, p, Fn, dt)), 0);
    p.rollingSpinTangential = false;
    const vec3 Trelative = constantTorqueRolling(gTwist, p, Fn, dt);
    EXPECT_TRUE(vecNear(Trelative, -magnitude*unit(twist), 1e-12*magnitude));
}


// ************************************************************************* //
