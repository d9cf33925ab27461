/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
File
    validation/unit/contactBatchTest.C

Description
    GoogleTest unit tests of the contact-law kernel (src/contactLaw): the
    batch (vectorised) form of the law against the scalar one, pair by
    pair.
    Every check states its tolerance and why (contactTestData.H: the
    reference grains and helpers).

\*---------------------------------------------------------------------------*/

#include "contactTestData.H"

using namespace contactLaw;
using namespace contactTest;


// * * * * * * * * * * * * * * * * Batch form  * * * * * * * * * * * * * * * //

// greenSandContactBatch against greenSandContact, contact by contact, over
// random touching pairs of unequal grains: overlaps from 1e-8 to 2 % of the
// radius, velocities of mm/s and spins of rad/s, histories from none to
// twice the contact's slip length (so that the Coulomb cap acts in some and
// not in others), rolling on (spin in the tangent plane or whole, the
// constant torque or the spring with torques from none to twice its cap)
// and off. The
// two differ only where the compiler fuses or orders a multiply-add
// differently: 1e-12 of each quantity's largest magnitude over the sample
// (a wrong term, a wrong sign or a missed cap is of order 1).
void expectBatchMatchesScalar(const contactParameters& p, unsigned seed)
{
    constexpr int n = 200;
    const double dt = 1e-6;
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unitRandom(-1, 1);
    auto randomVector = [&](double scale)
    {
        return vec3(scale*unitRandom(random), scale*unitRandom(random),
            scale*unitRandom(random));
    };

    contactBatch<n> b;
    contactForces scalar[n];
    vec3 scalarHistory[n], scalarRolling[n];
    int slipping = 0, rollingCapped = 0;
    for (int c = 0; c < n; ++c)
    {
        const double Ri = grainR*(1 + 0.5*unitRandom(random));
        const double Rj = grainR*(1 + 0.5*unitRandom(random));
        const double delta =
            std::pow(10.0, -8 + 6.3*(1 + unitRandom(random))/2)*grainR;
        const vec3 n0 = unit(randomVector(1));
        const body i = makeBody
        (
            (Ri + Rj - delta)*n0, Ri, randomVector(1e-3), randomVector(1)
        );
        const body j =
            makeBody(vec3(), Rj, randomVector(1e-3), randomVector(1));
        // The slip length mu |F_n|/k_t of this contact
        const pairConstants k = pairConstantsOf(i, j);
        const contactGeometry g = pairGeometry(i, j, k);
        const double slip =
            p.staticFriction
           *frictionLoad(p, hertzNormal(g, p), constantCohesion(g, p))
           /(8*p.effectiveShearModulus*std::sqrt(g.effectiveRadius*delta));
        // In the tangent plane, so that only the cap can change it
        const vec3 t = randomVector(1);
        vec3 history =
            c % 5 == 0
          ? vec3()
          : (slip*(1 + unitRandom(random)))*unit(t - dot(t, n0)*n0);

        // The rolling spring's torque, in the tangent plane, about its cap
        const double rollingCap =
            p.rollingResistance*g.effectiveRadius
           *frictionLoad(p, hertzNormal(g, p), constantCohesion(g, p));
        const vec3 tr = randomVector(1);
        // (the constant torque is given none: it must write none)
        vec3 rolling =
            c % 7 == 0 || !rollingSpring(p)
          ? vec3()
          : (rollingCap*(1 + unitRandom(random)))*unit(tr - dot(tr, n0)*n0);

        b.set
        (
            c, i.position - j.position, i.velocity - j.velocity, i.omega,
            j.omega, Ri, Rj, k, history, rolling
        );

        const vec3 before = history;
        scalar[c] = greenSandContact(g, p, history, rolling, dt);
        scalarHistory[c] = history;
        scalarRolling[c] = rolling;
        rollingCapped += mag(rolling) > (1 - 1e-12)*rollingCap;
        const vec3 elastic = before + dt*g.tangentialVelocity;
        slipping += mag(history - elastic) > 1e-6*mag(elastic);
    }

    greenSandContactBatch(b, p, dt, n);

    auto largest = [&](auto get)
    {
        double m = 0;
        for (int c = 0; c < n; ++c) m = std::max(m, mag(get(c)));
        return m;
    };
    const double fMax = largest([&](int c) { return scalar[c].forceOnI; });
    const double tiMax = largest([&](int c) { return scalar[c].torqueOnI; });
    const double tjMax = largest([&](int c) { return scalar[c].torqueOnJ; });
    const double hMax = largest([&](int c) { return scalarHistory[c]; });
    const double mMax = largest([&](int c) { return scalarRolling[c]; });
    double fErr = 0, tiErr = 0, tjErr = 0, hErr = 0, mErr = 0;
    for (int c = 0; c < n; ++c)
    {
        fErr = std::max(fErr,
            mag(scalar[c].forceOnI - b.forceOnI(c))/fMax);
        tiErr = std::max(tiErr,
            mag(scalar[c].torqueOnI - b.torqueOnI(c))/tiMax);
        tjErr = std::max(tjErr,
            mag(scalar[c].torqueOnJ - b.torqueOnJ(c))/tjMax);
        hErr = std::max(hErr, mag(scalarHistory[c] - b.history(c))/hMax);
        if (mMax > 0)
        {
            mErr = std::max(mErr,
                mag(scalarRolling[c] - b.rollingHistory(c))/mMax);
        }
    }
    std::cout
        << "[ measured ] batch against scalar (" << slipping << " of " << n
        << " slipping): force " << fErr << ", torque i " << tiErr
        << ", torque j " << tjErr << ", history " << hErr
        << ", rolling history " << mErr << " (" << rollingCapped
        << " at the rolling cap)" << std::endl;

    // The sample holds both regimes, or it tests one only
    EXPECT_GT(slipping, n/10);
    EXPECT_LT(slipping, n - n/10);
    EXPECT_LE(fErr, 1e-12);
    EXPECT_LE(tiErr, 1e-12);
    EXPECT_LE(tjErr, 1e-12);
    EXPECT_LE(hErr, 1e-12);
    EXPECT_LE(mErr, 1e-12);
    if (rollingSpring(p))
    {
        // The spring's two regimes, as the friction's
        EXPECT_GT(rollingCapped, n/10);
        EXPECT_LT(rollingCapped, n - n/10);
    }
    else
    {
        // The constant torque writes no history
        EXPECT_EQ(mMax, 0);
    }
}

// The block of one size and mass (uniformPair: the radius and constants
// given once) against the same contacts each given its own copy: the same
// arithmetic on the same numbers, so the same results to the last bit
void expectUniformMatchesGeneral(const contactParameters& p, unsigned seed)
{
    constexpr int n = 64;
    const double dt = 1e-6;
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unitRandom(-1, 1);
    auto randomVector = [&](double scale)
    {
        return vec3(scale*unitRandom(random), scale*unitRandom(random),
            scale*unitRandom(random));
    };
    contactBatch<n> general, uniform;
    const body one = makeBody(vec3(), grainR, vec3(), vec3());
    const uniformPair u{grainR, pairConstantsOf(one, one)};
    for (int c = 0; c < n; ++c)
    {
        const double delta =
            std::pow(10.0, -8 + 6.3*(1 + unitRandom(random))/2)*grainR;
        const vec3 r = (2*grainR - delta)*unit(randomVector(1));
        const vec3 v = randomVector(1e-3);
        const vec3 wi = randomVector(1), wj = randomVector(1);
        const vec3 h = randomVector(1e-6);
        const vec3 M = rollingSpring(p) ? randomVector(1e-9) : vec3();
        general.set(c, r, v, wi, wj, grainR, grainR, u.k, h, M);
        uniform.setState(c, r, v, wi, wj, h, M);
    }
    greenSandContactBatch(general, p, dt, n);
    greenSandContactBatch(uniform, p, dt, n, u);
    auto same = [](const vec3& a, const vec3& b)
    {
        return a.x == b.x && a.y == b.y && a.z == b.z;
    };
    int differ = 0;
    for (int c = 0; c < n; ++c)
    {
        differ +=
            !same(general.forceOnI(c), uniform.forceOnI(c))
         || !same(general.torqueOnI(c), uniform.torqueOnI(c))
         || !same(general.torqueOnJ(c), uniform.torqueOnJ(c))
         || !same(general.history(c), uniform.history(c))
         || !same(general.rollingHistory(c), uniform.rollingHistory(c))
         || general.overlapRatio[c] != uniform.overlapRatio[c];
    }
    EXPECT_EQ(differ, 0) << differ << " of " << n << " contacts differ";
}

TEST(GreenSandContactBatch, UniformPairMatchesGeneral)
{
    expectUniformMatchesGeneral(makeParameters(0.3, 0.6, 0.3, 0.5), 5);
    contactParameters p = makeParameters(0.3, 0.6, 0.3, 0.5);
    p.rollingModel = rollingResistanceModel::elasticPlastic;
    expectUniformMatchesGeneral(p, 6);
}

TEST(GreenSandContactBatch, MatchesScalarWithCohesionAndRolling)
{
    expectBatchMatchesScalar(makeParameters(0.3, 0.6, 0.3, 0.5), 1);
}

TEST(GreenSandContactBatch, MatchesScalarWithTangentialRollingOnly)
{
    contactParameters p = makeParameters(0.3, 0.6, 0.3, 0.5);
    p.rollingSpinTangential = true;
    expectBatchMatchesScalar(p, 2);
}

TEST(GreenSandContactBatch, MatchesScalarWithRollingSpring)
{
    contactParameters p = makeParameters(0.3, 0.6, 0.3, 0.5);
    p.rollingModel = rollingResistanceModel::elasticPlastic;
    expectBatchMatchesScalar(p, 4);
}

TEST(GreenSandContactBatch, MatchesScalarWithoutRollingOrCohesion)
{
    expectBatchMatchesScalar(makeParameters(0.5, 0.4), 3);
}


// ************************************************************************* //
