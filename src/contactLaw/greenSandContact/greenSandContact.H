/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Function
    contactLaw::greenSandContact

Description
    The green-sand contact law of Hovad et al. (eqs. 1-7; E. Hovad,
    P. Larsen, J. Spangenberg, J.H. Walther, J. Thorborg, J.H. Hattel,
    "Cavity prediction in sand mould production applying the DISAMATIC
    process", Powder Technology 321 (2017); doc/physics.md), composed from
    its parts: the statement of the law that every path uses or is held
    to (greenSandContactBatch takes the same steps for a block of contacts
    side by side; the unit tests hold the two to the same results). Pure:
    it knows the two bodies' state (contactGeometry), the coefficients of
    the contact type and the contact's two histories (the tangential
    spring's stretch, the rolling spring's torque), nothing of the mesh.

        F_n   = hertzNormal + constantCohesion             (along n)
        L     = frictionLoad(hertzNormal, constantCohesion)
        F_t   = mindlinTangential(L)                       (capped: mu_s L)
        T_rol = constantTorqueRolling(L)       (rollingModel constantTorque)
              | elasticPlasticRolling(L)       (rollingModel elasticPlastic)
        force on i  = F_n n + F_t,           force on j = -force on i
        torque on i = -R_i n x F_t + T_rol
        torque on j = -R_j n x F_t - T_rol

    L is the load of the friction and the rolling torque: by default
    |F_n + 2 F_c| = F_Hertz + F_c, the sliding criterion of adhesive
    contacts (Thornton 1991; Marshall 2009), or the net |F_n| (frictionLoad
    net); frictionLoad.H. Outside contact the histories are cleared and
    nothing is returned. The rolling history is the spring's torque on i
    (elasticPlastic); the constant torque neither reads nor writes it.

    The parts are written once, each in its header, in a branch-free form
    (selections, safe operands): greenSandContactTouching is the law of a
    touching contact, and greenSandContactBatch calls it for a block of
    contacts side by side, so that a change to a part is a change to both.

\*---------------------------------------------------------------------------*/

#ifndef contactLaw_greenSandContact_H
#define contactLaw_greenSandContact_H

#include "hertzNormal.H"
#include "constantCohesion.H"
#include "mindlinTangential.H"
#include "constantTorqueRolling.H"
#include "elasticPlasticRolling.H"
#include "frictionLoad.H"

namespace contactLaw
{

struct contactForces
{
    vec3 forceOnI;
    vec3 torqueOnI;
    vec3 torqueOnJ;
    double normalForce = 0;   // signed, along n (> 0 repulsive)
};


//- The law for a touching contact (overlap > 0), the rolling model fixed
//  at compile time (the batch's loop is not split by a test per contact).
//  Branch-free, every part included: greenSandContactBatch calls this
//  same function for a block of contacts side by side
template<bool RollingSpring>
inline contactForces greenSandContactTouching
(
    const contactGeometry& g,
    const contactParameters& p,
    vec3& tangentialHistory,
    vec3& rollingHistory,
    double dt
)
{
    contactForces f;
    const contactScales s = scalesOf(g);

    const double hertz = hertzNormal(g, p, s);
    const double cohesion = constantCohesion(g, p);
    f.normalForce = hertz + cohesion;

    const double load = frictionLoad(p, hertz, cohesion);
    const vec3 tangential =
        mindlinTangential(g, p, load, tangentialHistory, dt, s);
    const vec3 rolling =
        RollingSpring
      ? elasticPlasticRolling(g, p, load, rollingHistory, dt, s)
      : constantTorqueRolling(g, p, load, dt);

    const vec3 nCrossFt = cross(g.normal, tangential);
    f.forceOnI = f.normalForce*g.normal + tangential;
    f.torqueOnI = -g.armI*nCrossFt + rolling;
    f.torqueOnJ = -g.armJ*nCrossFt - rolling;
    return f;
}


//- The law for any contact: outside it the histories are cleared and
//  nothing is returned
inline contactForces greenSandContact
(
    const contactGeometry& g,
    const contactParameters& p,
    vec3& tangentialHistory,
    vec3& rollingHistory,
    double dt
)
{
    if (!g.touching())
    {
        tangentialHistory = vec3();
        rollingHistory = vec3();
        return contactForces();
    }
    return
        rollingSpring(p)
      ? greenSandContactTouching<true>
        (
            g, p, tangentialHistory, rollingHistory, dt
        )
      : greenSandContactTouching<false>
        (
            g, p, tangentialHistory, rollingHistory, dt
        );
}


//- The law without a rolling history, for the constant torque (which
//  needs none): given an elasticPlastic set, the spring would start from
//  zero at every call
inline contactForces greenSandContact
(
    const contactGeometry& g,
    const contactParameters& p,
    vec3& tangentialHistory,
    double dt
)
{
    vec3 rollingHistory;
    return greenSandContact(g, p, tangentialHistory, rollingHistory, dt);
}

} // End namespace contactLaw

#endif
