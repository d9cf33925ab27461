/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
File
    validation/unit/frictionLoadTest.C

Description
    GoogleTest unit tests of the contact-law kernel (src/contactLaw): the
    load the Coulomb cap and the rolling torque take (frictionLoad adhesive
    or net): what a cohesive contact at rest can hold.
    Every check states its tolerance and why (contactTestData.H: the
    reference grains and helpers).

\*---------------------------------------------------------------------------*/

#include "contactTestData.H"

using namespace contactLaw;
using namespace contactTest;


// * * * * * * * * * * * * * * * * Friction load  * * * * * * * * * * * * * * //

namespace
{
    // Two equal grains with cohesion, no external normal load: at rest at
    // the overlap where the Hertz force equals the pull-off force,
    // 4/3 E* sqrt(R*) delta0^1.5 = F_c = 1.5 pi R W (net normal force 0)
    constexpr double adhesionW = 0.05, adhesionMuS = 0.6, adhesionMuR = 0.3;

    double pullOffForce()
    {
        return 1.5*pi*grainR*adhesionW;
    }

    double equilibriumOverlap()
    {
        return std::pow
        (
            pullOffForce()/(4.0/3.0*grainEstar*std::sqrt(pairRstar)),
            2.0/3.0
        );
    }

    contactParameters adhesionParameters(frictionLoadModel load)
    {
        contactParameters p =
            makeParameters(0.3, adhesionMuS, adhesionMuR, adhesionW);
        p.frictionLoad = load;
        return p;
    }

    // One contact's forces from the two grains and the history, through the
    // scalar law or through a block of one in the batch kernel
    using pairLaw = contactForces (*)
    (
        const body&, const body&, const contactParameters&, vec3&, double
    );

    contactForces scalarLaw
    (
        const body& i,
        const body& j,
        const contactParameters& p,
        vec3& history,
        double dt
    )
    {
        return greenSandContact(pairGeometry(i, j), p, history, dt);
    }

    contactForces batchLaw
    (
        const body& i,
        const body& j,
        const contactParameters& p,
        vec3& history,
        double dt
    )
    {
        contactBatch<1> b;
        b.set
        (
            0, i.position - j.position, i.velocity - j.velocity, i.omega,
            j.omega, i.radius, j.radius, pairConstantsOf(i, j), history,
            vec3()
        );
        greenSandContactBatch(b, p, dt, 1);
        history = b.history(0);
        contactForces f;
        f.forceOnI = b.forceOnI(0);
        f.torqueOnI = b.torqueOnI(0);
        f.torqueOnJ = b.torqueOnJ(0);
        return f;
    }

    struct slideResult
    {
        double peakTangentialForce = 0;   // largest |F_t| the contact held
        double slideLoad = -1;    // load when i has moved 2 slip lengths
        double stuckMoveMax = 0;  // largest |x_t| while load < 0.99 limit
        double slipLength = 0;    // limit/K_t at delta0
    };

    // Grain j held still, grain i free to translate (both kept from
    // spinning, so that the contact can only stick or slide), starting at
    // rest at delta0. A tangential load along x on i grows linearly from 0
    // to 1.25 times the predicted limit over 500 periods of the tangential
    // spring (quasi-static), integrated with semi-implicit Euler at 1/200
    // of that period; stops once i has slid 20 slip lengths.
    slideResult slideUnderGrowingLoad
    (
        pairLaw law,
        const contactParameters& p,
        double limit
    )
    {
        const double delta0 = equilibriumOverlap();
        grainPair pr = stackedPair(grainR, grainR, delta0);
        const vec3 start = pr.i.position;

        const double Kt = 8*grainGstar*std::sqrt(pairRstar*delta0);
        const double period = 2*pi*std::sqrt(pr.i.mass/Kt);
        const double dt = period/200, loadTime = 500*period;
        const double loadRate = 1.25*limit/loadTime;

        slideResult r;
        r.slipLength = limit/Kt;
        vec3 history;
        for (long n = 0; n*dt < loadTime; ++n)
        {
            const double load = loadRate*n*dt;
            const contactForces f = law(pr.i, pr.j, p, history, dt);
            const vec3 n0 = unit(pr.i.position - pr.j.position);
            const vec3 Ft = f.forceOnI - dot(f.forceOnI, n0)*n0;
            r.peakTangentialForce = std::max(r.peakTangentialForce, mag(Ft));

            pr.i.velocity += (dt/pr.i.mass)*(f.forceOnI + vec3(load, 0, 0));
            pr.i.position += dt*pr.i.velocity;

            const double moved = std::abs(pr.i.position.x - start.x);
            if (load < 0.99*limit)
            {
                r.stuckMoveMax = std::max(r.stuckMoveMax, moved);
            }
            if (r.slideLoad < 0 && moved > 2*r.slipLength)
            {
                r.slideLoad = load;
            }
            if (moved > 20*r.slipLength)
            {
                break;
            }
        }
        return r;
    }
}

// frictionLoad adhesive: the load is F_Hertz + F_c = |F_n + 2 F_c|
// (Thornton 1991, Marshall 2009), so a cohesive pair at rest (F_n = 0)
// holds a tangential force up to mu_s 2 F_c and then slides; for both the
// scalar and the batch kernel. Tolerances: the peak force 0.5 % (the
// overlap moves from delta0 only by the tilt of the contact as i shifts by
// a slip length, x^2/(4 R) ~ 1e-9 m against 2e-6 m, and by the ramp's
// small oscillation); the sliding load 2 % (i needs a little more than the
// limit to run two slip lengths within the ramp).
TEST(FrictionLoad, AdhesivePairHoldsToTwiceThePullOffForce)
{
    const double limit = adhesionMuS*2*pullOffForce();
    const contactParameters p = adhesionParameters(frictionLoadModel::adhesive);

    for (pairLaw law : {scalarLaw, batchLaw})
    {
        SCOPED_TRACE(law == scalarLaw ? "scalar" : "batch");
        const slideResult r = slideUnderGrowingLoad(law, p, limit);
        std::cout
            << "[ measured ] adhesive pair at rest, "
            << (law == scalarLaw ? "scalar" : "batch") << ": peak F_t "
            << r.peakTangentialForce << " N against mu_s 2 F_c " << limit
            << " N (error " << relError(r.peakTangentialForce, limit)
            << "), sliding at " << r.slideLoad/limit << " of it, stuck"
            << " below 0.99 of it (moved at most " << r.stuckMoveMax
            /r.slipLength << " slip lengths)" << std::endl;

        EXPECT_LE(relError(r.peakTangentialForce, limit), 5e-3);
        ASSERT_GT(r.slideLoad, 0);   // it slid
        EXPECT_GE(r.slideLoad, limit);
        EXPECT_LE(r.slideLoad, 1.02*limit);
        EXPECT_LT(r.stuckMoveMax, r.slipLength);   // the spring held it
    }
}

// frictionLoad net: the load is |F_n| = |F_Hertz - F_c|, zero at rest, so
// the same pair slides under the first load. The peak force 1 % of the
// adhesive limit (measured 8e-4: the overlap, hence F_n, moves by the
// contact's tilt as i slides its 20 slip lengths); the load at which i
// has run two of them 2 % (1.2 %: the time the tiny ramp takes to push it
// there, not a strength)
TEST(FrictionLoad, NetPairAtRestHasNoStrength)
{
    const double adhesiveLimit = adhesionMuS*2*pullOffForce();
    const contactParameters p = adhesionParameters(frictionLoadModel::net);

    for (pairLaw law : {scalarLaw, batchLaw})
    {
        SCOPED_TRACE(law == scalarLaw ? "scalar" : "batch");
        const slideResult r = slideUnderGrowingLoad(law, p, adhesiveLimit);
        std::cout
            << "[ measured ] net pair at rest, "
            << (law == scalarLaw ? "scalar" : "batch") << ": peak F_t "
            << r.peakTangentialForce/adhesiveLimit << " of mu_s 2 F_c, "
            << "sliding at " << r.slideLoad/adhesiveLimit << " of it"
            << std::endl;
        EXPECT_LE(r.peakTangentialForce, 1e-2*adhesiveLimit);
        ASSERT_GT(r.slideLoad, 0);
        EXPECT_LE(r.slideLoad, 2e-2*adhesiveLimit);
    }
}

// The rolling torque takes the same load: mu_r R* 2 F_c at rest (adhesive),
// nothing (net); without cohesion both are mu_r R* F_Hertz. Roundings only
// (the overlap delta0 from positions at 2 mm: 1e-13 m of 2e-6 m, relative
// 1e-7 in F_Hertz, hence 1e-6)
TEST(FrictionLoad, RollingTorqueTakesTheSameLoad)
{
    const double delta0 = equilibriumOverlap(), dt = 1e-7;
    grainPair pr = stackedPair(grainR, grainR, delta0);
    pr.i.omega = vec3(0, 50, 0);
    const contactGeometry g = pairGeometry(pr.i, pr.j);

    const double adhesive = adhesionMuR*pairRstar*2*pullOffForce();
    const contactParameters pAdhesive =
        adhesionParameters(frictionLoadModel::adhesive);
    const double load =
        frictionLoad
        (
            pAdhesive, hertzNormal(g, pAdhesive),
            constantCohesion(g, pAdhesive)
        );
    const vec3 Ta = constantTorqueRolling(g, pAdhesive, load, dt);
    EXPECT_LE(relError(mag(Ta), adhesive), 1e-6);

    vec3 history;
    const contactForces fa =
        greenSandContact(g, pAdhesive, history, dt);
    EXPECT_LE(relError(mag(fa.torqueOnI - fa.torqueOnJ), 2*adhesive), 1e-6);

    history = vec3();
    const contactForces fn =
        greenSandContact
        (
            g, adhesionParameters(frictionLoadModel::net), history, dt
        );
    EXPECT_LE(mag(fn.torqueOnI - fn.torqueOnJ), 1e-6*2*adhesive);

    // Without cohesion the two loads are one
    contactParameters pa = makeParameters(0.3, adhesionMuS, adhesionMuR, 0);
    contactParameters pn = pa;
    pn.frictionLoad = frictionLoadModel::net;
    const double hertz = hertzNormal(g, pa);
    EXPECT_EQ(frictionLoad(pa, hertz, 0), frictionLoad(pn, hertz, 0));
}


// ************************************************************************* //
