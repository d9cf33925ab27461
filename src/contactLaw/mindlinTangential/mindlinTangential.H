/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Function
    contactLaw::mindlinTangential

Description
    Mindlin (no-slip) tangential spring on the accumulated tangential
    overlap xi, with non-linear damping and the Coulomb cap (Hovad et al.
    2017, eqs. 3 and 5; closures and reference: doc/physics.md):

        xi  <- xi rotated into the current tangent plane + v_t dt
        K_t = 8 G* sqrt(R* delta)
        N_t = 2 sqrt(5/6) beta sqrt(K_t m*)
        F_t = -K_t xi - N_t v_t,   capped:  |F_t| <= mu_s L

    with L the normal load of the friction (frictionLoad.H: by default
    F_Hertz + F_c, the cohesion adding to it; or the net |F_n|).
    When the cap acts the force keeps its direction at magnitude mu_s L
    and the history is rescaled, xi = -F_t/K_t, so that the spring holds
    exactly the sliding force and unloading starts from it without a jump.

    Branch-free: the branches are selections and every division and root
    has a safe operand, so that greenSandContactBatch evaluates this same
    function for a block of contacts side by side (all lanes are evaluated;
    OpenFOAM traps floating-point exceptions).

\*---------------------------------------------------------------------------*/

#ifndef contactLaw_mindlinTangential_H
#define contactLaw_mindlinTangential_H

#include "contactGeometry.H"
#include "contactCoefficients.H"

namespace contactLaw
{

//- The Mindlin tangential stiffness K_t = 8 G* sqrt(R* delta) of a contact
inline double tangentialStiffness
(
    const contactParameters& p,
    const contactScales& s
)
{
    return 8*p.effectiveShearModulus*s.sqrtRadiusOverlap;
}


inline vec3 mindlinTangential
(
    const contactGeometry& g,
    const contactParameters& p,
    double load,
    vec3& history,
    double dt,
    const contactScales& s
)
{
    vec3 xi = rotatedIntoTangentPlane(history, g.normal);
    xi += dt*g.tangentialVelocity;

    const double stiffness = tangentialStiffness(p, s);
    const double damping = p.tangentialDampingFactor*s.sqrtMassStiffness;

    vec3 force = -stiffness*xi - damping*g.tangentialVelocity;

    // Capped: the force at mu_s L along itself, the history holding it
    const double limit = p.staticFriction*load;
    const double forceMagSqr = dot(force, force);
    const double forceMag = std::sqrt(forceMagSqr);
    const double capScale =
        forceMag > 0 ? limit/(forceMag > 0 ? forceMag : 1.0) : 0;
    const vec3 capped = capScale*force;
    const double compliance =
        stiffness > 0 ? -1.0/(stiffness > 0 ? stiffness : 1.0) : 0;
    const vec3 slipHistory = compliance*capped;
    const bool slipping = forceMagSqr > limit*limit;
    force.x = slipping ? capped.x : force.x;
    force.y = slipping ? capped.y : force.y;
    force.z = slipping ? capped.z : force.z;
    xi.x = slipping ? slipHistory.x : xi.x;
    xi.y = slipping ? slipHistory.y : xi.y;
    xi.z = slipping ? slipHistory.z : xi.z;

    history = xi;
    return force;
}


inline vec3 mindlinTangential
(
    const contactGeometry& g,
    const contactParameters& p,
    double load,
    vec3& history,
    double dt
)
{
    return mindlinTangential(g, p, load, history, dt, scalesOf(g));
}

} // End namespace contactLaw

#endif
