/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "FillTime.H"
#include "zeroGradientFvPatchFields.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::FillTime<CloudType>::readPositive(const word& key) const
{
    const scalar value = this->coeffDict().template get<scalar>(key);
    if (value <= 0)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << key << " = " << value << " must be positive in "
            << this->coeffDict().name() << nl << exit(FatalIOError);
    }
    return value;
}


template<class CloudType>
void Foam::FillTime<CloudType>::createFields()
{
    const fvMesh& mesh = this->owner().mesh();
    const word timeName(mesh.time().timeName());

    auto field = [&](const word& name, const dimensionSet& dims,
        const scalar value, const IOobject::readOption r)
    {
        return autoPtr<volScalarField>::New
        (
            IOobject(name, timeName, mesh, r, IOobject::AUTO_WRITE),
            mesh,
            dimensionedScalar(name, dims, value),
            zeroGradientFvPatchScalarField::typeName
        );
    };
    sandBulkDensity_ =
        field("sandBulkDensity", dimDensity, 0, IOobject::NO_READ);
    fillFraction_ = field("fillFraction", dimless, 0, IOobject::NO_READ);

    // fillTime carries on over a restart: read where the run starts
    IOobject io("fillTime", timeName, mesh, IOobject::MUST_READ);
    if (io.typeHeaderOk<volScalarField>(true))
    {
        fillTime_ = autoPtr<volScalarField>::New
        (
            IOobject
            (
                "fillTime", timeName, mesh,
                IOobject::MUST_READ, IOobject::AUTO_WRITE
            ),
            mesh
        );
    }
    else
    {
        fillTime_ = field("fillTime", dimTime, -1, IOobject::NO_READ);
    }
}


template<class CloudType>
void Foam::FillTime<CloudType>::write()
{}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::FillTime<CloudType>::FillTime
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
    bulkDensity_(readPositive("bulkDensity")),
    fillThreshold_(readPositive("fillThreshold")),
    sandBulkDensity_(),
    fillFraction_(),
    fillTime_()
{
    // At the start time, so that a restart reads its fill times
    createFields();
}


template<class CloudType>
Foam::FillTime<CloudType>::FillTime(const FillTime<CloudType>& ft)
:
    CloudFunctionObject<CloudType>(ft),
    bulkDensity_(ft.bulkDensity_),
    fillThreshold_(ft.fillThreshold_),
    sandBulkDensity_(),
    fillFraction_(),
    fillTime_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::FillTime<CloudType>::postEvolve()
{
    if (!fillTime_.valid())
    {
        // A copy of the function object: its fields are the original's
        return;
    }
    const fvMesh& mesh = this->owner().mesh();

    // The cloud's own effective density: its particles' mass over each
    // cell's volume
    scalarField& rhoBulk = sandBulkDensity_->primitiveFieldRef();
    rhoBulk = this->owner().rhoEff()().primitiveField();
    sandBulkDensity_->correctBoundaryConditions();

    fillFraction_->primitiveFieldRef() = rhoBulk/bulkDensity_;
    fillFraction_->correctBoundaryConditions();

    const scalar t = mesh.time().value();
    scalarField& tFill = fillTime_->primitiveFieldRef();
    const scalarField& fill = fillFraction_->primitiveField();
    forAll(tFill, celli)
    {
        if (tFill[celli] < 0 && fill[celli] >= fillThreshold_)
        {
            tFill[celli] = t;
        }
    }
    fillTime_->correctBoundaryConditions();

    CloudFunctionObject<CloudType>::postEvolve();
}


// ************************************************************************* //
