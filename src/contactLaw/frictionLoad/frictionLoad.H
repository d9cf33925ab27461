/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
-------------------------------------------------------------------------------
Function
    contactLaw::frictionLoad

Description
    The normal load L that caps the Coulomb friction and sets the rolling
    torque (mindlinTangential: |F_t| <= mu_s L; constantTorqueRolling:
    |T_rol| = mu_r R* L), from the law's two normal parts, the Hertz force
    F_H >= 0 (hertzNormal, dashpot included) and the cohesion -F_c
    (constantCohesion, F_c = 1.5 pi R_min W the pull-off force):

        frictionLoad adhesive  (default):
            L = |F_n + 2 F_c| = F_H + F_c,     F_n = F_H - F_c
        frictionLoad net:
            L = |F_n|         = |F_H - F_c|

    adhesive is the sliding criterion of adhesive (JKR) contacts: Thornton
    (1991) finds that an adhesive contact slides when the tangential force
    reaches mu (P + 2 P_c), P the net normal load and P_c the pull-off
    force, and Marshall (2009) writes it mu_s |F_ne + 2 F_c| with F_ne the
    normal force with its adhesive part, and scales the rolling moment with
    F_c as well. With the constant cohesion of this law F_n + 2 F_c =
    F_H + F_c: the adhesion adds to the load the contact can carry in shear
    and in rolling. An unloaded contact at rest (F_H = F_c, F_n = 0) holds
    a tangential force up to 2 mu_s F_c, as Thornton's; in tension
    (0 < F_H < F_c) its strength falls towards mu_s F_c at pull-off.

    net is the literal reading of "the normal force" (Hovad et al. 2017,
    eq. 5): the same contact at rest holds nothing, and one in tension
    gains strength from the tension, the reverse of adhesive contact
    mechanics; a ring shear test then hardly responds to the friction
    coefficient once the cohesion is comparable with the clusters' weight
    (run/calibration/README.md). Kept as an option, to compare with the
    study's form. Without cohesion (W = 0) the two are the same load, F_H.

    The dashpot is part of F_H in both, as in the Coulomb cap of the net
    load; Marshall's F_ne leaves it out. At rest, the criterion the unit
    tests check, the two readings agree.

    Branch-free (a selection on the coefficient set), so that the batch
    kernel evaluates it for a block of contacts side by side.

    References:
    \verbatim
        Thornton, C. (1991).
        Interparticle sliding in the presence of adhesion.
        Journal of Physics D: Applied Physics, 24(11), 1942-1946.

        Thornton, C., Yin, K. K. (1991).
        Impact of elastic spheres with and without adhesion.
        Powder Technology, 65, 153-166.

        Marshall, J. S. (2009).
        Discrete-element modeling of particulate aerosol flows.
        Journal of Computational Physics, 228(5), 1541-1561.
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef contactLaw_frictionLoad_H
#define contactLaw_frictionLoad_H

#include "contactCoefficients.H"

#include <cmath>

namespace contactLaw
{

//- The load of the Coulomb cap and the rolling torque, from the Hertz
//  force (>= 0) and the cohesion (<= 0, along n)
inline double frictionLoad
(
    const contactParameters& p,
    const double hertz,
    const double cohesion
)
{
    return
        p.frictionLoad == frictionLoadModel::adhesive
      ? hertz - cohesion
      : std::abs(hertz + cohesion);
}

} // End namespace contactLaw

#endif
