/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "greenSandCoefficients.H"
#include "IOstreams.H"
#include "error.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::scalar Foam::greenSandCoefficients::read
(
    const dictionary& dict,
    const word& keyword
)
{
    if (!dict.found(keyword, keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Missing green-sand contact coefficient '" << keyword
            << "' in dictionary " << dict.name() << nl
            << exit(FatalIOError);
    }

    // A malformed entry is reported by OpenFOAM's own reader
    const scalar value = dict.get<scalar>(keyword, keyType::LITERAL);

    const std::string why = contactLaw::coefficientError(keyword, value);
    if (!why.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Invalid green-sand contact coefficient in dictionary "
            << dict.name() << ": " << why.c_str() << nl
            << exit(FatalIOError);
    }

    return value;
}


contactLaw::materialCoefficients Foam::greenSandCoefficients::readMaterial
(
    const dictionary& dict
)
{
    contactLaw::materialCoefficients m;
    m.youngsModulus = read(dict, "youngsModulus");
    m.poissonsRatio = read(dict, "poissonsRatio");
    return m;
}


contactLaw::contactCoefficients Foam::greenSandCoefficients::readContact
(
    const dictionary& dict
)
{
    contactLaw::contactCoefficients c;
    c.restitution = read(dict, "restitution");
    c.staticFriction = read(dict, "staticFriction");
    c.rollingResistance = read(dict, "rollingResistance");
    c.cohesionEnergy = read(dict, "cohesionEnergy");

    // Model choice, not a coefficient: which spin the rolling torque opposes
    const word spin =
        dict.getOrDefault<word>("rollingSpin", "relative", keyType::LITERAL);
    if (spin != "relative" && spin != "tangential")
    {
        FatalIOErrorInFunction(dict)
            << "rollingSpin " << spin << " in dictionary " << dict.name()
            << " is neither relative (w_i - w_j, the default) nor tangential"
            << " (w_i - w_j without its twist about the contact normal)"
            << nl << exit(FatalIOError);
    }
    c.rollingSpinTangential = (spin == "tangential");

    // Model choice: the load of the Coulomb cap and the rolling torque
    const word load =
        dict.getOrDefault<word>("frictionLoad", "adhesive", keyType::LITERAL);
    if (load != "adhesive" && load != "net")
    {
        FatalIOErrorInFunction(dict)
            << "frictionLoad " << load << " in dictionary " << dict.name()
            << " is neither adhesive (F_Hertz + F_c = |F_n + 2 F_c|, the"
            << " default) nor net (|F_n| = |F_Hertz - F_c|)"
            << nl << exit(FatalIOError);
    }
    c.frictionLoad =
        load == "net"
      ? contactLaw::frictionLoadModel::net
      : contactLaw::frictionLoadModel::adhesive;

    // Model choice: the rolling resistance's law
    const word rolling =
        dict.getOrDefault<word>
        (
            "rollingModel", "constantTorque", keyType::LITERAL
        );
    if (rolling != "constantTorque" && rolling != "elasticPlastic")
    {
        FatalIOErrorInFunction(dict)
            << "rollingModel " << rolling << " in dictionary " << dict.name()
            << " is neither constantTorque (-(w/|w|) mu_r R L, the default)"
            << " nor elasticPlastic (a spring k_r = K_t R^2 capped at"
            << " mu_r R L)" << nl << exit(FatalIOError);
    }
    if (rolling == "elasticPlastic")
    {
        // The spring turns with the tangent plane: it resists rolling only
        if (spin == "relative" && dict.found("rollingSpin", keyType::LITERAL))
        {
            FatalIOErrorInFunction(dict)
                << "rollingSpin relative in dictionary " << dict.name()
                << " with rollingModel elasticPlastic: the spring resists"
                << " the rolling (the spin without its twist about the"
                << " contact normal) only; remove rollingSpin or set it"
                << " tangential" << nl << exit(FatalIOError);
        }
        c.rollingModel = contactLaw::rollingResistanceModel::elasticPlastic;
        c.rollingSpinTangential = true;
    }
    return c;
}


void Foam::greenSandCoefficients::report
(
    const word& contactType,
    const contactLaw::contactParameters& p
)
{
    Info<< "    green-sand contact law, " << contactType << ": E* = "
        << p.effectiveYoungsModulus << " Pa, G* = "
        << p.effectiveShearModulus << " Pa, damping ratio = "
        << p.dampingRatio << ", mu_s = " << p.staticFriction
        << ", mu_r = " << p.rollingResistance
        << (contactLaw::rollingSpring(p) ? " (elasticPlastic spring)" : "")
        << (p.rollingSpinTangential ? " (against the tangential spin)" : "")
        << ", W = " << p.cohesionEnergy << " J/m^2, frictionLoad "
        << (p.frictionLoad == contactLaw::frictionLoadModel::net
            ? "net" : "adhesive")
        << endl;
}

// ************************************************************************* //
