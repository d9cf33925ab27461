/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Function
    contactLaw::elasticPlasticRolling

Description
    Elastic-plastic spring rolling resistance (rollingModel elasticPlastic;
    Iwashita & Oda 1998; model C of Ai, Chen, Rotter & Ooi 2011 without its
    viscous part, as LIGGGHTS' rolling_friction epsd2): a torque M stored
    per contact, as the tangential history is, grows with the relative
    rolling rotation and is capped at the constant torque of the study's
    law (Hovad et al. 2017, eq. 4):

        w_r = w_rel - (w_rel.n) n           (rolling only: twist is free)
        M  <- M rotated into the current tangent plane - k_r w_r dt
        k_r = K_t R_eq^2,  K_t = 8 G* sqrt(R* delta) (the Mindlin
              stiffness of mindlinTangential; LIGGGHTS' epsd2 takes k_t R^2)
        |M| <= mu_r R_eq L                  (then M rescaled onto the cap)

    with R_eq = R* (R_i for a wall) and L the load of frictionLoad.H. Body i
    receives M, body j -M. Below the cap the contact holds a moment at rest
    (the constant torque of constantTorqueRolling holds one only while the
    contact turns, so a loaded bed of that law creeps: doc/contactLaw.md);
    at the cap it rolls against mu_r R_eq L, the study's torque.

    Branch-free (selections, safe operands), as mindlinTangential, for
    greenSandContactBatch.

    References:
    \verbatim
        Iwashita, K., Oda, M. (1998).
        Rolling resistance at contacts in simulation of shear band
        development by DEM. J. Eng. Mech. 124(3), 285-292.

        Ai, J., Chen, J.-F., Rotter, J.M., Ooi, J.Y. (2011).
        Assessment of rolling resistance models in discrete element
        simulations. Powder Technol. 206, 269-282.
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef contactLaw_elasticPlasticRolling_H
#define contactLaw_elasticPlasticRolling_H

#include "mindlinTangential.H"

namespace contactLaw
{

//- The rolling stiffness k_r = K_t R_eq^2 of a contact
inline double rollingStiffness
(
    const contactGeometry& g,
    const contactParameters& p,
    const contactScales& s
)
{
    return tangentialStiffness(p, s)*g.effectiveRadius*g.effectiveRadius;
}


inline vec3 elasticPlasticRolling
(
    const contactGeometry& g,
    const contactParameters& p,
    double load,
    vec3& history,
    double dt,
    const contactScales& s
)
{
    const vec3 w = g.relativeSpin - dot(g.relativeSpin, g.normal)*g.normal;

    vec3 torque = rotatedIntoTangentPlane(history, g.normal);
    torque -= (rollingStiffness(g, p, s)*dt)*w;

    // Capped: the torque at mu_r R_eq L along itself
    const double limit = p.rollingResistance*g.effectiveRadius*load;
    const double torqueMagSqr = dot(torque, torque);
    const double torqueMag = std::sqrt(torqueMagSqr);
    const double capScale =
        torqueMag > 0 ? limit/(torqueMag > 0 ? torqueMag : 1.0) : 0;
    const bool rolling = torqueMagSqr > limit*limit;
    const double scale = rolling ? capScale : 1.0;
    torque *= scale;

    history = torque;
    return torque;
}

} // End namespace contactLaw

#endif
