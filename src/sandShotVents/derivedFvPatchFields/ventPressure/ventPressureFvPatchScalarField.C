/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "ventPressureFvPatchScalarField.H"
#include "ventSettings.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ventPressureFvPatchScalarField::ventPressureFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(p, iF),
    phiHbyA_(p.size(), Zero),
    rAUf_(p.size(), Zero),
    alphaf_(p.size(), 1),
    phiWall_(p.size(), Zero),
    predictorSet_(false),
    phiName_("phi")
{
    refValue() = Zero;
    refGrad() = Zero;
    valueFraction() = 1;
}


Foam::ventPressureFvPatchScalarField::ventPressureFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict
)
:
    mixedFvPatchScalarField(p, iF),
    phiHbyA_(p.size(), Zero),
    rAUf_(p.size(), Zero),
    alphaf_(p.size(), 1),
    phiWall_(p.size(), Zero),
    predictorSet_(false),
    phiName_(dict.getOrDefault<word>("phi", "phi"))
{
    if (dict.found("value"))
    {
        fvPatchScalarField::operator=(scalarField("value", dict, p.size()));
    }
    else
    {
        fvPatchScalarField::operator=(patchInternalField());
    }
    refValue() = *this;
    refGrad() = Zero;
    valueFraction() = 1;
}


Foam::ventPressureFvPatchScalarField::ventPressureFvPatchScalarField
(
    const ventPressureFvPatchScalarField& ptf,
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    mixedFvPatchScalarField(ptf, p, iF, mapper),
    phiHbyA_(p.size(), Zero),
    rAUf_(p.size(), Zero),
    alphaf_(p.size(), 1),
    phiWall_(p.size(), Zero),
    predictorSet_(false),
    phiName_(ptf.phiName_)
{}


Foam::ventPressureFvPatchScalarField::ventPressureFvPatchScalarField
(
    const ventPressureFvPatchScalarField& ptf
)
:
    mixedFvPatchScalarField(ptf),
    phiHbyA_(ptf.phiHbyA_),
    rAUf_(ptf.rAUf_),
    alphaf_(ptf.alphaf_),
    phiWall_(ptf.phiWall_),
    predictorSet_(ptf.predictorSet_),
    phiName_(ptf.phiName_)
{}


Foam::ventPressureFvPatchScalarField::ventPressureFvPatchScalarField
(
    const ventPressureFvPatchScalarField& ptf,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(ptf, iF),
    phiHbyA_(ptf.phiHbyA_),
    rAUf_(ptf.rAUf_),
    alphaf_(ptf.alphaf_),
    phiWall_(ptf.phiWall_),
    predictorSet_(ptf.predictorSet_),
    phiName_(ptf.phiName_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::ventPressureFvPatchScalarField::setPredictor
(
    const scalarField& phiHbyA,
    const scalarField& rAUf,
    const scalarField& alphaf,
    const scalarField& phiWall
)
{
    phiHbyA_ = phiHbyA;
    rAUf_ = rAUf;
    alphaf_ = alphaf;
    phiWall_ = phiWall;
    predictorSet_ = true;
}


void Foam::ventPressureFvPatchScalarField::constrainVents
(
    volScalarField& p,
    const volVectorField& U,
    const surfaceScalarField& phiHbyA,
    const surfaceScalarField& rAUf,
    const surfaceScalarField& alphaf
)
{
    const fvMesh& mesh = p.mesh();
    volScalarField::Boundary& pBf = p.boundaryFieldRef();

    forAll(pBf, patchi)
    {
        if (isA<ventPressureFvPatchScalarField>(pBf[patchi]))
        {
            refCast<ventPressureFvPatchScalarField>(pBf[patchi]).setPredictor
            (
                phiHbyA.boundaryField()[patchi],
                rAUf.boundaryField()[patchi],
                alphaf.boundaryField()[patchi],
                mesh.Sf().boundaryField()[patchi] & U.boundaryField()[patchi]
            );
        }
    }
}


Foam::tmp<Foam::scalarField>
Foam::ventPressureFvPatchScalarField::ventVelocity() const
{
    if (!db().foundObject<surfaceScalarField>(phiName_))
    {
        return tmp<scalarField>::New(size(), Zero);
    }
    const scalarField& phip =
        patch().lookupPatchField<surfaceScalarField, scalar>(phiName_);
    return alphaf_*phip/patch().magSf();
}


void Foam::ventPressureFvPatchScalarField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const fvMesh& mesh = patch().boundaryMesh().mesh();
    const ventSettings& vents = ventSettings::New(mesh);
    const label patchi = patch().index();

    vents.requireVent(patch().index(), internalField().name(), typeName);

    const scalarField& magSf = patch().magSf();
    const bool open = vents.isOpen(patchi);
    const scalar rho = vents.rhoAir();
    const scalar pAmbient = vents.ambientPressure()/rho;
    const scalarField u
    (
        open ? ventVelocity() : tmp<scalarField>::New(size(), Zero)
    );
    const scalarField& dc = patch().deltaCoeffs();

    forAll(*this, facei)
    {
        if (!vents.passesAir(patchi, facei))
        {
            // Closed, or beside the group's plugs: no air through the face
            // (fixedFluxPressure's gradient)
            valueFraction()[facei] = 0;
            refValue()[facei] = (*this)[facei];
            refGrad()[facei] =
                predictorSet_
              ? (phiHbyA_[facei] - phiWall_[facei])
               /(magSf[facei]*rAUf_[facei])
              : 0;
            continue;
        }

        // Open: Robin condition p_b = p_amb + R alpha u_n, with the flux
        // u_n = phiHbyA/magSf - rAUf deltaCoeffs (p_b - p_c)
        refGrad()[facei] = 0;
        const scalar R = vents.resistance(patchi, facei, mag(u[facei]))/rho;
        if (predictorSet_)
        {
            const scalar k = R*alphaf_[facei]*rAUf_[facei]*dc[facei];
            valueFraction()[facei] = 1/(1 + k);
            refValue()[facei] =
                pAmbient + R*alphaf_[facei]*phiHbyA_[facei]/magSf[facei];
        }
        else
        {
            valueFraction()[facei] = 1;
            refValue()[facei] = pAmbient + R*u[facei];
        }
    }

    mixedFvPatchScalarField::updateCoeffs();
}


void Foam::ventPressureFvPatchScalarField::write(Ostream& os) const
{
    fvPatchScalarField::write(os);
    os.writeEntryIfDifferent<word>("phi", "phi", phiName_);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchScalarField,
        ventPressureFvPatchScalarField
    );
}

// ************************************************************************* //
