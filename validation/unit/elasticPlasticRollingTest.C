/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
File
    validation/unit/elasticPlasticRollingTest.C

Description
    GoogleTest unit tests of the contact-law kernel (src/contactLaw): the
    elastic-plastic rolling spring (rollingModel elasticPlastic), against
    the spring's own closed forms, and the static state it has and the
    constant torque has not.
    Every check states its tolerance and why (contactTestData.H: the
    reference grains and helpers).

\*---------------------------------------------------------------------------*/

#include "contactTestData.H"

using namespace contactLaw;
using namespace contactTest;


// * * * * * * * * * * * * * * * Rolling spring  * * * * * * * * * * * * * * //

namespace
{
    // Unequal grains, so that R* is not that of a pair of equal ones
    constexpr double springRi = 1e-3, springRj = 0.6e-3, springDelta = 1e-5;
    const double springRstar = springRi*springRj/(springRi + springRj);

    contactParameters springParameters(const double muR)
    {
        contactParameters p = makeParameters(1, 0, muR);
        p.rollingModel = rollingResistanceModel::elasticPlastic;
        return p;
    }

    // i turning at wi on j, held still (of a mass that makes 1/I_j nil)
    contactGeometry turningPair(const vec3& wi)
    {
        grainPair pr = stackedPair(springRi, springRj, springDelta);
        pr.i.omega = wi;
        pr.j.mass = 1e30;
        return pairGeometry(pr.i, pr.j);
    }

    // k_r = 8 G* sqrt(R* delta) R*^2
    const double springStiffness =
        8*grainGstar*std::sqrt(springRstar*springDelta)
       *springRstar*springRstar;
}


// Below the cap the torque is -k_r times the rolling angle, built up over
// the steps; at the cap it stays at mu_r R* L against the rolling; turned
// back it unloads along the same stiffness from the cap (the hysteresis of
// an elastic-plastic spring). Roundings only: 1e-12
TEST(ElasticPlasticRolling, SpringThenCapThenUnloading)
{
    const double muR = 0.1, load = 2.5e-3, dt = 1e-6;
    const contactParameters p = springParameters(muR);
    const vec3 w(30, -40, 0);   // in the tangent plane (n = +z), |w| 50
    const contactGeometry g = turningPair(w);
    const contactScales s = scalesOf(g);
    ASSERT_NEAR(rollingStiffness(g, p, s), springStiffness,
        1e-12*springStiffness);

    const double cap = muR*springRstar*load;
    const double stepAngle = mag(w)*dt;
    const int stepsToCap = int(cap/(springStiffness*stepAngle));
    ASSERT_GT(stepsToCap, 10);

    vec3 M;
    for (int n = 1; n <= stepsToCap; ++n)
    {
        elasticPlasticRolling(g, p, load, M, dt, s);
    }
    const vec3 elastic = -(springStiffness*stepsToCap*stepAngle)*unit(w);
    EXPECT_TRUE(vecNear(M, elastic, 1e-12*cap));

    for (int n = 0; n < 3*stepsToCap; ++n)
    {
        elasticPlasticRolling(g, p, load, M, dt, s);
    }
    EXPECT_TRUE(vecNear(M, -cap*unit(w), 1e-12*cap));

    // Turned back by a quarter of the angle that loads the spring to its cap
    const contactGeometry back = turningPair(-1.0*w);
    const int unloadSteps = stepsToCap/4;
    for (int n = 0; n < unloadSteps; ++n)
    {
        elasticPlasticRolling(back, p, load, M, dt, s);
    }
    const vec3 unloaded =
        -(cap - springStiffness*unloadSteps*stepAngle)*unit(w);
    EXPECT_TRUE(vecNear(M, unloaded, 1e-12*cap));
}


// The spring resists rolling only: a twist about n builds no torque, and a
// torque held from an older tangent plane is turned into the new one at
// its length. Roundings only
TEST(ElasticPlasticRolling, TwistFreeAndHistoryTurnsWithThePlane)
{
    const double muR = 0.1, load = 2.5e-3, dt = 1e-6;
    const contactParameters p = springParameters(muR);
    const contactGeometry twist = turningPair(vec3(0, 0, 50));
    vec3 M;
    elasticPlasticRolling(twist, p, load, M, dt, scalesOf(twist));
    EXPECT_EQ(mag(M), 0);

    // A torque of half the cap in a plane tilted off the contact's
    const double cap = muR*springRstar*load;
    const vec3 tilted = (0.5*cap)*unit(vec3(1, 0, 0.3));
    const contactGeometry still = turningPair(vec3());
    M = tilted;
    elasticPlasticRolling(still, p, load, M, dt, scalesOf(still));
    EXPECT_NEAR(mag(M), 0.5*cap, 1e-12*cap);
    EXPECT_LE(std::abs(M.z), 1e-12*cap);
    EXPECT_TRUE(vecNear(M, (0.5*cap)*vec3(1, 0, 0), 1e-12*cap));
}


// A grain under an outer torque T below the cap, on a grain held still: the
// spring stops it at a bounded angle (undamped step response: it swings
// between 0 and 2 T/k_r, with the period 2 pi sqrt(I/k_r)); the constant
// torque of the study's law, whose limit only stops w within a step, lets
// it turn on at w = T dt/I for ever. 20000 steps of a hundredth of the
// swing's period; the swing's peak within 0.2 % (the steps sample the
// peak at (pi/100)^2/2 = 5e-4 of it), the constant torque's drift within
// 1e-9 of its closed form, 40 times the spring's peak after 200 periods
// and growing
TEST(ElasticPlasticRolling, HoldsAMomentAtRestWhereTheConstantTorqueCreeps)
{
    const double muR = 0.3, load = 2.5e-3;
    const double cap = muR*springRstar*load;
    const double T = 0.5*cap;
    const double I = sphereInertia(springRi);
    const double period = 2*pi*std::sqrt(I/springStiffness);
    const double dt = period/100;
    const vec3 axis(0, 1, 0);

    auto run = [&](const contactParameters& p, double& peakAngle)
    {
        double w = 0, angle = 0;
        peakAngle = 0;
        vec3 M;
        for (int n = 0; n < 20000; ++n)
        {
            const contactGeometry g = turningPair(w*axis);
            const vec3 rolling =
                rollingSpring(p)
              ? elasticPlasticRolling(g, p, load, M, dt, scalesOf(g))
              : constantTorqueRolling(g, p, load, dt);
            w += dt*(T + dot(rolling, axis))/I;
            angle += w*dt;
            peakAngle = std::max(peakAngle, angle);
        }
        return angle;
    };

    double springPeak = 0, constantPeak = 0;
    run(springParameters(muR), springPeak);
    const double constantAngle = run(makeParameters(1, 0, muR), constantPeak);

    std::cout
        << "[ measured ] under half the cap for " << 20000*dt << " s: spring"
        << " peak angle " << springPeak << " rad (2 T/k_r = "
        << 2*T/springStiffness << "), constant torque " << constantAngle
        << " rad (T dt/I t = " << T*dt/I*20000*dt << ")" << std::endl;

    EXPECT_NEAR(springPeak, 2*T/springStiffness, 0.002*2*T/springStiffness);
    // Creeping at w = T dt/I from the first step on
    EXPECT_NEAR(constantAngle, T*dt/I*20000*dt, 1e-9*constantAngle);
    EXPECT_GT(constantAngle, 30*springPeak);
}


// ************************************************************************* //
