/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
File
    validation/unit/contactTestData.H

Description
    What the contact-law unit tests share: the reference grains of the sand
    shot (R = 1 mm, rho = 2500 kg/m^3, E = 5 MPa, nu = 0.3), hand-computed
    effective moduli, helpers that build a pair of grains, and a small
    velocity-Verlet integrator of head-on impacts with Hertz's analytic
    duration and largest overlap.

\*---------------------------------------------------------------------------*/

#ifndef contactTestData_H
#define contactTestData_H

#include "greenSandContact.H"
#include "greenSandContactBatch.H"
#include "rayleighTime.H"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <string>

using namespace contactLaw;

namespace contactTest
{

// * * * * * * * * * * * * * * * Reference data  * * * * * * * * * * * * * * //

constexpr double pi = 3.14159265358979323846;

constexpr double grainE = 5e6;       // [Pa]
constexpr double grainNu = 0.3;      // [-]
constexpr double grainR = 1e-3;      // [m]
constexpr double grainRho = 2500;    // [kg/m^3]

// Hand-computed effective moduli of two equal grains:
//   E* = E/(2 (1 - nu^2))          = 5e6/1.82
//   G* = E/(4 (2 - nu)(1 + nu))    = 5e6/8.84
constexpr double grainEstar = 2747252.7472527473;   // [Pa]
constexpr double grainGstar = 565610.85972850679;   // [Pa]

const materialCoefficients sand{grainE, grainNu};
const materialCoefficients steelWall{2e11, 0.3};


// * * * * * * * * * * * * * * * * Helpers * * * * * * * * * * * * * * * * * //

inline double sphereMass(double radius)
{
    return grainRho*4.0/3.0*pi*radius*radius*radius;
}

inline double sphereInertia(double radius)
{
    return 0.4*sphereMass(radius)*radius*radius;
}

inline body makeBody
(
    const vec3& position,
    double radius,
    const vec3& velocity = vec3(),
    const vec3& omega = vec3()
)
{
    body b;
    b.position = position;
    b.velocity = velocity;
    b.omega = omega;
    b.radius = radius;
    b.mass = sphereMass(radius);
    return b;
}

//- Grain-grain (or grain-wall) parameters for the given coefficients
inline contactParameters makeParameters
(
    double restitution,
    double staticFriction = 0,
    double rollingResistance = 0,
    double cohesionEnergy = 0,
    const materialCoefficients& other = sand
)
{
    contactCoefficients c;
    c.restitution = restitution;
    c.staticFriction = staticFriction;
    c.rollingResistance = rollingResistance;
    c.cohesionEnergy = cohesionEnergy;
    return makeContactParameters(sand, other, c);
}

inline vec3 unit(const vec3& a)
{
    return (1.0/mag(a))*a;
}

//- A pair of grains j (at the origin) and i (above it along z) overlapping
//  by delta: n = +z exactly
struct grainPair
{
    body i, j;
};

inline grainPair stackedPair(double Ri, double Rj, double delta)
{
    return {makeBody({0, 0, Ri + Rj - delta}, Ri), makeBody({0, 0, 0}, Rj)};
}

//- Hertz elastic force 4/3 E* sqrt(R*) delta^1.5
inline double hertzElastic(double Estar, double Rstar, double delta)
{
    return 4.0/3.0*Estar*std::sqrt(Rstar)*std::pow(delta, 1.5);
}

//- Normal dashpot 2 sqrt(5/6) beta sqrt(2 E* sqrt(R* delta) m*)
inline double hertzDashpot
(
    double beta,
    double Estar,
    double Rstar,
    double mstar,
    double delta
)
{
    return
        2*std::sqrt(5.0/6.0)*beta
       *std::sqrt(2*Estar*std::sqrt(Rstar*delta)*mstar);
}

inline double relError(double value, double reference)
{
    return std::abs(value - reference)/std::abs(reference);
}

inline ::testing::AssertionResult vecNear(const vec3& a, const vec3& b, double tol)
{
    const double d = mag(a - b);
    if (d <= tol)
    {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
        << "(" << a.x << ", " << a.y << ", " << a.z << ") vs ("
        << b.x << ", " << b.y << ", " << b.z << "): |difference| " << d
        << " > " << tol;
}


// * * * * * * * * * * * * * * * Impact integrator * * * * * * * * * * * * * //

struct impactResult
{
    double duration = 0;       // first to last instant of overlap [s]
    double maxOverlap = 0;     // [m]
    double reboundSpeed = 0;   // relative normal speed after the contact
    bool separated = false;
};

//- Head-on impact along z at relative speed v, of two equal grains or of a
//  grain on the wall z = 0, integrated with velocity Verlet at step dt.
//  The dashpot needs the end-of-step velocity, which is predicted from the
//  half-step one with the previous acceleration. The instants the overlap
//  crosses zero are interpolated linearly within the step.
inline impactResult normalImpact
(
    const contactParameters& p,
    double v,
    double dt,
    bool wall
)
{
    const double gap = 5*v*dt;   // a few steps of free flight first
    body i =
        wall
      ? makeBody({0, 0, grainR + gap}, grainR, {0, 0, -v})
      : makeBody({0, 0, 2*grainR + gap}, grainR, {0, 0, -0.5*v});
    body j = makeBody({0, 0, 0}, grainR, {0, 0, 0.5*v});
    vec3 history;

    auto geometry = [wall](const body& a, const body& b)
    {
        return
            wall
          ? wallGeometry(a, {a.position.x, a.position.y, 0}, vec3())
          : pairGeometry(a, b);
    };

    impactResult r;
    vec3 accelI, accelJ;
    double overlap = geometry(i, j).overlap;
    double t = 0;
    bool started = false;

    for (long step = 0; step < 1000000L; ++step)
    {
        i.velocity += 0.5*dt*accelI;
        j.velocity += 0.5*dt*accelJ;
        i.position += dt*i.velocity;
        if (!wall) j.position += dt*j.velocity;

        body iPred = i, jPred = j;
        iPred.velocity += 0.5*dt*accelI;
        jPred.velocity += 0.5*dt*accelJ;

        const contactGeometry g = geometry(iPred, jPred);
        const contactForces f = greenSandContact(g, p, history, dt);
        accelI = (1.0/i.mass)*f.forceOnI;
        accelJ = wall ? vec3() : (-1.0/j.mass)*f.forceOnI;

        i.velocity += 0.5*dt*accelI;
        j.velocity += 0.5*dt*accelJ;

        const double tNew = t + dt;
        if (overlap <= 0 && g.overlap > 0)
        {
            r.duration = -(t + dt*overlap/(overlap - g.overlap));
            started = true;
        }
        if (g.overlap > r.maxOverlap) r.maxOverlap = g.overlap;
        if (started && overlap > 0 && g.overlap <= 0)
        {
            r.duration += t + dt*overlap/(overlap - g.overlap);
            r.reboundSpeed = (i.velocity - (wall ? vec3() : j.velocity)).z;
            r.separated = true;
            return r;
        }
        overlap = g.overlap;
        t = tNew;
    }
    return r;
}

//- Hertz contact duration 2.868 (m*^2/(R* E*^2 v))^(1/5)
inline double hertzDuration(double mstar, double Rstar, double Estar, double v)
{
    return 2.868*std::pow(mstar*mstar/(Rstar*Estar*Estar*v), 0.2);
}

//- Hertz maximum overlap (15 m* v^2/(16 sqrt(R*) E*))^(2/5)
inline double hertzMaxOverlap(double mstar, double Rstar, double Estar, double v)
{
    return std::pow(15*mstar*v*v/(16*std::sqrt(Rstar)*Estar), 0.4);
}

// Effective quantities of the impacts, by hand
const double pairMstar = 0.5*sphereMass(grainR);
const double pairRstar = 0.5*grainR;
const double wallEstar =
    1/((1 - 0.3*0.3)/grainE + (1 - 0.3*0.3)/2e11);

} // End namespace contactTest

#endif
