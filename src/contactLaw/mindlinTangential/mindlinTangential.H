/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
-------------------------------------------------------------------------------
Function
    contactLaw::mindlinTangential

Description
    Mindlin (no-slip) tangential spring on the accumulated tangential
    overlap xi, with non-linear damping and the Coulomb cap (seed paper
    eqs. 3 and 5; closures of ../shared/design/physics.md):

        xi  <- xi rotated into the current tangent plane + v_t dt
        K_t = 8 G* sqrt(R* delta)
        N_t = 2 sqrt(5/6) beta sqrt(K_t m*)
        F_t = -K_t xi - N_t v_t,   capped:  |F_t| <= mu_s |F_n|

    When the cap acts the force keeps its direction at magnitude mu_s |F_n|
    and the history is rescaled, xi = -F_t/K_t, so that the spring holds
    exactly the sliding force and unloading starts from it without a jump.

\*---------------------------------------------------------------------------*/

#ifndef contactLaw_mindlinTangential_H
#define contactLaw_mindlinTangential_H

#include "contactGeometry.H"
#include "contactCoefficients.H"

namespace contactLaw
{

inline vec3 mindlinTangential
(
    const contactGeometry& g,
    const contactParameters& p,
    double normalForceMag,
    vec3& history,
    double dt
)
{
    // Keep the stored overlap in the tangent plane as the contact rotates
    const double oldMag = mag(history);
    vec3 xi = history - dot(history, g.normal)*g.normal;
    const double newMag = mag(xi);
    if (newMag > 0)
    {
        xi *= oldMag/newMag;
    }
    xi += dt*g.tangentialVelocity;

    const double stiffness =
        8*p.effectiveShearModulus*std::sqrt(g.effectiveRadius*g.overlap);
    const double damping =
        2*std::sqrt(5.0/6.0)*p.dampingRatio
       *std::sqrt(stiffness*g.effectiveMass);

    vec3 force = -stiffness*xi - damping*g.tangentialVelocity;

    const double limit = p.staticFriction*normalForceMag;
    const double forceMag = mag(force);
    if (forceMag > limit)
    {
        force *= (forceMag > 0 ? limit/forceMag : 0);
        xi = (stiffness > 0 ? -1.0/stiffness : 0)*force;
    }

    history = xi;
    return force;
}

} // End namespace contactLaw

#endif
