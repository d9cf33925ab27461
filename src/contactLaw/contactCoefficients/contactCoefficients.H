/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    contactLaw::materialCoefficients, contactLaw::contactCoefficients,
    contactLaw::contactParameters

Description
    The coefficients of the green-sand contact law and the one place their
    admissible ranges are stated:

        youngsModulus      E     [Pa]     > 0
        poissonsRatio      nu    [-]      in (-1, 0.5)
        restitution        e     [-]      in (0, 1]
        staticFriction     mu_s  [-]      >= 0
        rollingResistance  mu_r  [-]      >= 0
        cohesionEnergy     W     [J/m^2]  >= 0

    and three model choices: rollingModel, the rolling resistance,
    constantTorque (Hovad et al. 2017, eq. 4; constantTorqueRolling.H, the
    default) or elasticPlastic (a spring capped at the same torque, which
    holds a moment at rest; elasticPlasticRolling.H); rollingSpin, which
    spin the rolling torque opposes, the relative spin w_i - w_j (relative,
    Hovad et al. 2017, eq. 4, the default) or only its part normal to the
    contact normal (tangential: no torque against twisting, as LIGGGHTS'
    rolling_friction cdt); and
    frictionLoad, the load that caps the friction and sets the rolling
    torque, adhesive (the default: the cohesion adds to it, as in adhesive
    contact mechanics) or net (the net normal force; frictionLoad.H).

    contactParameters holds the effective quantities of one contact type
    (particle-particle or particle-wall), computed once from the two
    materials (closures of doc/physics.md, section 2; Di Renzo & Di Maio,
    Chem. Eng. Sci. 59 (2004) 525; the same as OpenFOAM's
    PairSpringSliderDashpot for equal materials):

        1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j
        1/G* = 2 (2 - nu_i)(1 + nu_i)/E_i + 2 (2 - nu_j)(1 + nu_j)/E_j

    and the damping ratio beta that reproduces the restitution e exactly for
    a Hertz impact (restitutionDamping.H).

\*---------------------------------------------------------------------------*/

#ifndef contactLaw_contactCoefficients_H
#define contactLaw_contactCoefficients_H

#include "restitutionDamping.H"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace contactLaw
{

//- The load of the Coulomb cap and the rolling torque (frictionLoad.H)
enum class frictionLoadModel
{
    adhesive,   // |F_n + 2 F_c| = F_Hertz + F_c
    net         // |F_n| = |F_Hertz - F_c|
};

//- The rolling resistance (constantTorqueRolling.H, elasticPlasticRolling.H)
enum class rollingResistanceModel
{
    constantTorque,   // -(w/|w|) mu_r R L, stopped at w = 0
    elasticPlastic    // a spring k_r = K_t R^2 capped at mu_r R L
};


//- Elastic constants of one material (particle or wall)
struct materialCoefficients
{
    double youngsModulus = 0;
    double poissonsRatio = 0;
};

//- Dissipative and adhesive coefficients of one contact type
struct contactCoefficients
{
    double restitution = 1;
    double staticFriction = 0;
    double rollingResistance = 0;
    double cohesionEnergy = 0;
    bool rollingSpinTangential = false;  // rollingSpin tangential
    frictionLoadModel frictionLoad = frictionLoadModel::adhesive;
    rollingResistanceModel rollingModel =
        rollingResistanceModel::constantTorque;
};


//- Admissible range of one coefficient keyword
struct coefficientRange
{
    double lower;
    bool lowerIncluded;
    double upper;
    bool upperIncluded;
};


//- The range of a known keyword; false if the keyword is not a coefficient
inline bool rangeOf(const std::string& keyword, coefficientRange& range)
{
    const double inf = std::numeric_limits<double>::infinity();

    if (keyword == "youngsModulus") range = {0, false, inf, false};
    else if (keyword == "poissonsRatio") range = {-1, false, 0.5, false};
    else if (keyword == "restitution") range = {0, false, 1, true};
    else if
    (
        keyword == "staticFriction"
     || keyword == "rollingResistance"
     || keyword == "cohesionEnergy"
    )
    {
        range = {0, true, inf, false};
    }
    else return false;

    return true;
}


//- Why a value is not admissible for a keyword; empty when it is
inline std::string coefficientError(const std::string& keyword, double value)
{
    coefficientRange r;
    if (!rangeOf(keyword, r))
    {
        return "unknown contact-law coefficient '" + keyword + "'";
    }

    const bool aboveLower = r.lowerIncluded ? value >= r.lower : value > r.lower;
    const bool belowUpper = r.upperIncluded ? value <= r.upper : value < r.upper;

    if (std::isfinite(value) && aboveLower && belowUpper)
    {
        return std::string();
    }

    std::ostringstream os;
    os  << keyword << " = " << value << " is outside its admissible range "
        << (r.lowerIncluded ? '[' : '(') << r.lower << ", ";
    if (std::isinf(r.upper)) os << "inf";
    else os << r.upper;
    os  << (r.upperIncluded ? ']' : ')');
    return os.str();
}


//- Effective parameters of one contact type, ready for the kernel
struct contactParameters
{
    double effectiveYoungsModulus = 0;   // E*
    double effectiveShearModulus = 0;    // G*
    double dampingRatio = 0;             // beta
    double staticFriction = 0;           // mu_s
    double rollingResistance = 0;        // mu_r
    double cohesionEnergy = 0;           // W
    bool rollingSpinTangential = false;  // oppose w_rel without twist
    frictionLoadModel frictionLoad = frictionLoadModel::adhesive;
    rollingResistanceModel rollingModel =
        rollingResistanceModel::constantTorque;

    // Derived once here, not per contact (the kernel's square roots):
    // N_n = normalDampingFactor sqrt(m* sqrt(R* delta)),
    // N_t = tangentialDampingFactor sqrt(m* sqrt(R* delta))
    double normalDampingFactor = 0;      // 2 sqrt(5/6) beta sqrt(2 E*)
    double tangentialDampingFactor = 0;  // 2 sqrt(5/6) beta sqrt(8 G*)
};


//- Whether the contact type's rolling resistance is the spring, which
//  keeps a rolling history per contact
inline bool rollingSpring(const contactParameters& p)
{
    return p.rollingModel == rollingResistanceModel::elasticPlastic;
}


//- Combine two materials and the contact coefficients
inline contactParameters makeContactParameters
(
    const materialCoefficients& i,
    const materialCoefficients& j,
    const contactCoefficients& c
)
{
    contactParameters p;

    p.effectiveYoungsModulus =
        1.0
       /(
            (1 - i.poissonsRatio*i.poissonsRatio)/i.youngsModulus
          + (1 - j.poissonsRatio*j.poissonsRatio)/j.youngsModulus
        );

    p.effectiveShearModulus =
        1.0
       /(
            2*(2 - i.poissonsRatio)*(1 + i.poissonsRatio)/i.youngsModulus
          + 2*(2 - j.poissonsRatio)*(1 + j.poissonsRatio)/j.youngsModulus
        );

    p.dampingRatio = hertzDampingRatio(c.restitution);
    p.staticFriction = c.staticFriction;
    p.rollingResistance = c.rollingResistance;
    p.cohesionEnergy = c.cohesionEnergy;
    p.rollingSpinTangential = c.rollingSpinTangential;
    p.frictionLoad = c.frictionLoad;
    p.rollingModel = c.rollingModel;

    const double dampingScale = 2*std::sqrt(5.0/6.0)*p.dampingRatio;
    p.normalDampingFactor =
        dampingScale*std::sqrt(2*p.effectiveYoungsModulus);
    p.tangentialDampingFactor =
        dampingScale*std::sqrt(8*p.effectiveShearModulus);

    return p;
}

} // End namespace contactLaw

#endif
