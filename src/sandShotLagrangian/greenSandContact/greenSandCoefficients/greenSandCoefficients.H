/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Namespace
    Foam::greenSandCoefficients

Description
    Reads the coefficients of the green-sand contact law from OpenFOAM
    dictionaries and checks each against the admissible range stated in
    contactLaw/contactCoefficients. A missing, malformed, negative or
    out-of-range value stops the run with a FatalIOError that names the
    dictionary (file and line) and the keyword.

    Material (particle: constantProperties; wall: greenSandWallCoeffs):
        youngsModulus, poissonsRatio
    Contact (greenSandPairCoeffs, greenSandWallCoeffs):
        restitution, staticFriction, rollingResistance, cohesionEnergy;
        optional model choices rollingSpin (relative | tangential) and
        frictionLoad (net | adhesive; contactLaw/frictionLoad), a word that
        is neither stopping the run with a FatalIOError

SourceFiles
    greenSandCoefficients.C

\*---------------------------------------------------------------------------*/

#ifndef greenSandCoefficients_H
#define greenSandCoefficients_H

#include "dictionary.H"
#include "contactCoefficients.H"

namespace Foam
{
namespace greenSandCoefficients
{

//- Read one coefficient and check its range
scalar read(const dictionary& dict, const word& keyword);

//- Read youngsModulus and poissonsRatio
contactLaw::materialCoefficients readMaterial(const dictionary& dict);

//- Read restitution, staticFriction, rollingResistance, cohesionEnergy
contactLaw::contactCoefficients readContact(const dictionary& dict);

//- Write the effective parameters of a contact type to Info
void report
(
    const word& contactType,
    const contactLaw::contactParameters& params
);

} // End namespace greenSandCoefficients
} // End namespace Foam

#endif
