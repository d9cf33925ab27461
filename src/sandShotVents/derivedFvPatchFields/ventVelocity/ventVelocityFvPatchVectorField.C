/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "ventVelocityFvPatchVectorField.H"
#include "ventSettings.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ventVelocityFvPatchVectorField::ventVelocityFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    mixedFvPatchVectorField(p, iF),
    phiName_("phi")
{
    refValue() = Zero;
    refGrad() = Zero;
    valueFraction() = 0;
}


Foam::ventVelocityFvPatchVectorField::ventVelocityFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    mixedFvPatchVectorField(p, iF),
    phiName_(dict.getOrDefault<word>("phi", "phi"))
{
    if (dict.found("value"))
    {
        fvPatchVectorField::operator=(vectorField("value", dict, p.size()));
    }
    else
    {
        fvPatchVectorField::operator=(patchInternalField());
    }
    refValue() = Zero;
    refGrad() = Zero;
    valueFraction() = 0;
}


Foam::ventVelocityFvPatchVectorField::ventVelocityFvPatchVectorField
(
    const ventVelocityFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    mixedFvPatchVectorField(ptf, p, iF, mapper),
    phiName_(ptf.phiName_)
{}


Foam::ventVelocityFvPatchVectorField::ventVelocityFvPatchVectorField
(
    const ventVelocityFvPatchVectorField& ptf
)
:
    mixedFvPatchVectorField(ptf),
    phiName_(ptf.phiName_)
{}


Foam::ventVelocityFvPatchVectorField::ventVelocityFvPatchVectorField
(
    const ventVelocityFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    mixedFvPatchVectorField(ptf, iF),
    phiName_(ptf.phiName_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::ventVelocityFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const fvMesh& mesh = patch().boundaryMesh().mesh();
    const ventSettings& vents = ventSettings::New(mesh);

    vents.requireVent(patch().index(), internalField().name(), typeName);

    if (!vents.isOpen(patch().index()))
    {
        refValue() = Zero;
        valueFraction() = 1;
    }
    else if (db().foundObject<surfaceScalarField>(phiName_))
    {
        const scalarField& phip =
            patch().lookupPatchField<surfaceScalarField, scalar>(phiName_);
        const vectorField n(patch().nf());

        refValue() = n*phip/patch().magSf();
        valueFraction() = 1 - pos0(phip);

        // Faces beside a group's plugs are walls to the air
        const label patchi = patch().index();
        forAll(phip, facei)
        {
            if (!vents.passesAir(patchi, facei))
            {
                refValue()[facei] = Zero;
                valueFraction()[facei] = 1;
            }
        }
    }
    else
    {
        refValue() = Zero;
        valueFraction() = 0;
    }

    mixedFvPatchVectorField::updateCoeffs();
}


void Foam::ventVelocityFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    os.writeEntryIfDifferent<word>("phi", "phi", phiName_);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        ventVelocityFvPatchVectorField
    );
}

// ************************************************************************* //
