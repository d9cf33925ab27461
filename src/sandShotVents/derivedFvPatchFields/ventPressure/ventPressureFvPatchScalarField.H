/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::ventPressureFvPatchScalarField

Group
    grpOutletBoundaryConditions

Description
    Kinematic pressure at a vent of the mould chamber (constant/ventSettings
    names the vent's group, its resistance and whether it is open).

    Open vent: the air leaves to the ambient pressure through the vent's
    resistance, p_b = (p_amb + R(u) u)/rho with u the superficial air
    velocity through the face, R(u) = A/f + B/f^2 |u|. The condition is
    written as a Robin (mixed) condition in the pressure equation: the
    face flux depends on p_b through the solver's flux predictor, so the
    linear part of the resistance is implicit and exact; only |u| in the
    quadratic part lags by one corrector.

    Closed vent, and the faces of a vent group with plugs that no plug
    covers (ventPlug): a wall for the air; the gradient is set so that no
    air passes (as fixedFluxPressure does). A face a plug covers in part
    passes air through that part (ventSettings::resistance).

    The solver hands over its flux predictor and 1/A before each pressure
    solve with ventPressureFvPatchScalarField::constrainVents().

Usage
    \verbatim
    swingPlateVent
    {
        type    ventPressure;
        value   uniform 0;
    }
    \endverbatim

SourceFiles
    ventPressureFvPatchScalarField.C

\*---------------------------------------------------------------------------*/

#ifndef ventPressureFvPatchScalarField_H
#define ventPressureFvPatchScalarField_H

#include "mixedFvPatchFields.H"
#include "volFieldsFwd.H"
#include "surfaceFieldsFwd.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
               Class ventPressureFvPatchScalarField Declaration
\*---------------------------------------------------------------------------*/

class ventPressureFvPatchScalarField
:
    public mixedFvPatchScalarField
{
    // Private data

        //- Solver's flux predictor on the patch (phiHbyA) [m^3/s]
        scalarField phiHbyA_;

        //- Solver's face 1/A (rAUf) [s]
        scalarField rAUf_;

        //- Air volume fraction on the faces
        scalarField alphaf_;

        //- Face flux of the wall velocity (Sf & U_b) [m^3/s]
        scalarField phiWall_;

        //- Have the solver's coefficients been set?
        bool predictorSet_;

        //- Name of the air face-flux field (interstitial)
        word phiName_;


public:

    //- Runtime type information
    TypeName("ventPressure");


    // Constructors

        ventPressureFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&
        );

        ventPressureFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const dictionary&
        );

        ventPressureFvPatchScalarField
        (
            const ventPressureFvPatchScalarField&,
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const fvPatchFieldMapper&
        );

        ventPressureFvPatchScalarField
        (
            const ventPressureFvPatchScalarField&
        );

        virtual tmp<fvPatchScalarField> clone() const
        {
            return tmp<fvPatchScalarField>
            (
                new ventPressureFvPatchScalarField(*this)
            );
        }

        ventPressureFvPatchScalarField
        (
            const ventPressureFvPatchScalarField&,
            const DimensionedField<scalar, volMesh>&
        );

        virtual tmp<fvPatchScalarField> clone
        (
            const DimensionedField<scalar, volMesh>& iF
        ) const
        {
            return tmp<fvPatchScalarField>
            (
                new ventPressureFvPatchScalarField(*this, iF)
            );
        }


    // Member Functions

        //- Hand over the solver's flux predictor, face 1/A and air volume
        //  fraction before a pressure solve
        void setPredictor
        (
            const scalarField& phiHbyA,
            const scalarField& rAUf,
            const scalarField& alphaf,
            const scalarField& phiWall
        );

        //- Call setPredictor on every ventPressure patch of p
        static void constrainVents
        (
            volScalarField& p,
            const volVectorField& U,
            const surfaceScalarField& phiHbyA,
            const surfaceScalarField& rAUf,
            const surfaceScalarField& alphaf
        );

        //- Superficial air velocity through the faces [m/s] (outward +)
        tmp<scalarField> ventVelocity() const;

        virtual void updateCoeffs();

        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
