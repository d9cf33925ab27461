/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    contactLaw::body, contactLaw::contactGeometry

Description
    The kinematics of one contact, seen from body i: unit normal n from j to
    i, overlap delta, relative velocity of i's surface against j's at the
    contact point, relative spin, and the effective radius, mass and inverse
    moments of inertia (solid spheres, I = 2/5 m R^2).

    Pair (i, j):  n = (r_i - r_j)/|r_i - r_j|,  delta = R_i + R_j - |r_i - r_j|
                  v_c = v_i - v_j - (R_i w_i + R_j w_j) x n
                  R* = R_i R_j/(R_i + R_j),  m* = m_i m_j/(m_i + m_j)
    Wall:         j is the wall site (nearest wall point) moving at U_w,
                  with infinite radius and mass and no spin:
                  R* = R_i, m* = m_i, lever arm and 1/I of the wall zero.

\*---------------------------------------------------------------------------*/

#ifndef contactLaw_contactGeometry_H
#define contactLaw_contactGeometry_H

#include "contactVector.H"

namespace contactLaw
{

//- A spherical body as the kernel sees it
struct body
{
    vec3 position;
    vec3 velocity;
    vec3 omega;
    double radius = 0;
    double mass = 0;
};


struct contactGeometry
{
    vec3 normal;                 // unit, from j to i
    double overlap = 0;          // > 0 in contact
    vec3 contactVelocity;        // of i's surface relative to j's
    double normalSpeed = 0;      // contactVelocity & n (< 0 approaching)
    vec3 tangentialVelocity;     // contactVelocity minus its normal part
    vec3 relativeSpin;           // w_i - w_j
    double effectiveRadius = 0;  // R*
    double effectiveMass = 0;    // m*
    double minRadius = 0;        // R_min
    double armI = 0;             // lever arm of i (R_i)
    double armJ = 0;             // lever arm of j (R_j; 0 for a wall)
    double inverseInertiaSum = 0;// 1/I_i + 1/I_j

    bool touching() const { return overlap > 0; }
};


//- A contact history (a tangential stretch, a rolling torque) kept from the
//  last step, turned into the tangent plane of normal n at its old length
//  (the contact plane turns as the bodies roll round each other).
//  Branch-free: selections, safe operands
inline vec3 rotatedIntoTangentPlane(const vec3& history, const vec3& n)
{
    const double oldMagSqr = dot(history, history);
    vec3 v = history - dot(history, n)*n;
    const double newMagSqr = dot(v, v);
    const double rescale =
        std::sqrt(oldMagSqr/(newMagSqr > 0 ? newMagSqr : 1.0));
    v *= oldMagSqr > 0 ? (newMagSqr > 0 ? rescale : 1.0) : 0.0;
    return v;
}


//- The two square roots the normal and tangential parts share
struct contactScales
{
    double sqrtRadiusOverlap = 0;   // sqrt(R* delta)
    double sqrtMassStiffness = 0;   // sqrt(m* sqrt(R* delta))
};


inline contactScales scalesOf(const contactGeometry& g)
{
    contactScales s;
    s.sqrtRadiusOverlap = std::sqrt(g.effectiveRadius*g.overlap);
    s.sqrtMassStiffness = std::sqrt(g.effectiveMass*s.sqrtRadiusOverlap);
    return s;
}


namespace detail
{
    inline void completeVelocities(contactGeometry& g)
    {
        g.normalSpeed = dot(g.contactVelocity, g.normal);
        g.tangentialVelocity = g.contactVelocity - g.normalSpeed*g.normal;
    }
}


//- What a pair's geometry takes from the two bodies' sizes and masses
//  alone: fixed for a listed pair, so that an engine may keep it with the
//  pair instead of dividing anew at every sub-step
struct pairConstants
{
    double effectiveRadius = 0;   // R*
    double effectiveMass = 0;     // m*
    double minRadius = 0;         // R_min
    double inverseInertiaSum = 0; // 1/I_i + 1/I_j
};


inline pairConstants pairConstantsOf(const body& i, const body& j)
{
    pairConstants c;
    c.effectiveRadius = i.radius*j.radius/(i.radius + j.radius);
    c.effectiveMass = i.mass*j.mass/(i.mass + j.mass);
    c.minRadius = i.radius < j.radius ? i.radius : j.radius;
    // 1/I_i + 1/I_j with one division
    const double inertiaI = 0.4*i.mass*i.radius*i.radius;
    const double inertiaJ = 0.4*j.mass*j.radius*j.radius;
    c.inverseInertiaSum = (inertiaI + inertiaJ)/(inertiaI*inertiaJ);
    return c;
}


//- A touching pair's geometry from r_i - r_j at distance dist > 0,
//  v_i - v_j, the spins, the radii and the pair's constants: pairGeometry's
//  and greenSandContactBatch's one statement of it (no branch)
inline contactGeometry touchingPairGeometry
(
    const vec3& rij,
    const double dist,
    const vec3& vij,
    const vec3& wi,
    const vec3& wj,
    const double Ri,
    const double Rj,
    const pairConstants& c
)
{
    contactGeometry g;
    g.overlap = Ri + Rj - dist;
    g.normal = (1.0/dist)*rij;
    g.armI = Ri;
    g.armJ = Rj;
    g.contactVelocity = vij - cross(Ri*wi + Rj*wj, g.normal);
    detail::completeVelocities(g);
    g.relativeSpin = wi - wj;
    g.effectiveRadius = c.effectiveRadius;
    g.effectiveMass = c.effectiveMass;
    g.minRadius = c.minRadius;
    g.inverseInertiaSum = c.inverseInertiaSum;
    return g;
}


//- A pair's geometry with its constants (pairConstantsOf(i, j))
inline contactGeometry pairGeometry
(
    const body& i,
    const body& j,
    const pairConstants& c
)
{
    const vec3 rij = i.position - j.position;
    const double dist = mag(rij);

    if (i.radius + j.radius - dist <= 0 || dist <= 0)
    {
        contactGeometry g;
        g.overlap = i.radius + j.radius - dist;
        return g;
    }

    return touchingPairGeometry
    (
        rij, dist, i.velocity - j.velocity, i.omega, j.omega,
        i.radius, j.radius, c
    );
}


//- Geometry of the contact between two particles
inline contactGeometry pairGeometry(const body& i, const body& j)
{
    return pairGeometry(i, j, pairConstantsOf(i, j));
}


//- Geometry of the contact between a particle and a wall site
inline contactGeometry wallGeometry
(
    const body& i,
    const vec3& wallPoint,
    const vec3& wallVelocity
)
{
    contactGeometry g;

    const vec3 riw = i.position - wallPoint;
    const double dist = mag(riw);

    g.overlap = i.radius - dist;
    if (!g.touching() || dist <= 0)
    {
        return g;
    }

    g.normal = (1.0/dist)*riw;
    g.armI = i.radius;
    g.armJ = 0;
    g.contactVelocity =
        i.velocity - wallVelocity - cross(i.radius*i.omega, g.normal);
    detail::completeVelocities(g);
    g.relativeSpin = i.omega;
    g.effectiveRadius = i.radius;
    g.effectiveMass = i.mass;
    g.minRadius = i.radius;
    g.inverseInertiaSum = 1.0/(0.4*i.mass*i.radius*i.radius);

    return g;
}

} // End namespace contactLaw

#endif
