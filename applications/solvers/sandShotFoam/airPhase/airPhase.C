/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "airPhase.H"
#include "zeroGradientFvPatchFields.H"
#include "ventPressureFvPatchScalarField.H"
#include "extrapolatedCalculatedFvPatchFields.H"
#include "ShotSlotInjection.H"
#include "rankReductions.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::airPhase::readNonNegative
(
    const word& key,
    const scalar deflt
) const
{
    const scalar value = properties_.getOrDefault<scalar>(key, deflt);
    if (value < 0)
    {
        FatalIOErrorInFunction(properties_)
            << key << " = " << value << " must not be negative in "
            << properties_.name() << nl << exit(FatalIOError);
    }
    return value;
}


Foam::tmp<Foam::volScalarField> Foam::airPhase::theta
(
    const basicKinematicCollidingCloud& cloud,
    const bool entering
) const
{
    tmp<volScalarField> tTheta
    (
        new volScalarField
        (
            IOobject
            (
                "theta",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedScalar(dimless, Zero),
            zeroGradientFvPatchScalarField::typeName
        )
    );
    volScalarField& theta = tTheta.ref();

    for (const auto& p : cloud)
    {
        theta[p.cell()] += p.nParticle()*p.volume();
    }

    // The part of the next layer that has crossed the slot plane: the
    // sand displaces the air as it enters, not a layer at once
    for (const auto& injector : cloud.injectors())
    {
        if (!entering)
        {
            break;
        }
        typedef ShotSlotInjection<basicKinematicCollidingCloud> slotType;
        if (const slotType* slot = dynamic_cast<const slotType*>(&injector))
        {
            slot->addPendingVolume(theta.primitiveFieldRef());
        }
    }
    theta.primitiveFieldRef() /= mesh_.V();
    theta.correctBoundaryConditions();

    if (thetaSmoothingLength_ > 0)
    {
        const dimensionedScalar l2
        (
            "l2",
            dimArea,
            sqr(thetaSmoothingLength_)
        );
        const volScalarField theta0("theta0", theta);

        // Solver controls: fvSolution's "theta" entry if given
        dictionary controls;
        controls.add("solver", "PCG");
        controls.add("preconditioner", "FDIC");
        controls.add("tolerance", 1e-10);
        controls.add("relTol", 0.0);
        const dictionary solvers
        (
            mesh_.solutionDict().subOrEmptyDict("solvers")
        );

        fvScalarMatrix smoothing
        (
            fvm::Sp(dimensionedScalar("one", dimless, 1.0), theta)
          - fvm::laplacian(l2, theta)
         ==
            theta0
        );
        smoothing.solve
        (
            solvers.found("theta") ? solvers.subDict("theta") : controls
        );
        theta.clip(0, 1);
    }

    return tTheta;
}


Foam::tmp<Foam::volVectorField> Foam::airPhase::reconstruct
(
    const tmp<surfaceScalarField>& tssf
) const
{
    const surfaceScalarField& ssf = tssf();
    tmp<volVectorField> tRecon
    (
        new volVectorField
        (
            IOobject
            (
                "volIntegrate(" + ssf.name() + ')',
                ssf.instance(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            reconstructInverse_() & fvc::surfaceSum(SfHat_()*ssf),
            extrapolatedCalculatedFvPatchField<vector>::typeName
        )
    );
    tssf.clear();
    tRecon.ref().correctBoundaryConditions();
    return tRecon;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::airPhase::airPhase(fvMesh& mesh)
:
    mesh_(mesh),
    properties_
    (
        IOobject
        (
            "transportProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    ),
    rhoInf_("rhoInf", dimDensity, properties_),
    nu_("nu", dimViscosity, properties_),
    U_
    (
        IOobject
        (
            "U",
            mesh.time().timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        mesh
    ),
    rho_(IOobject("rho", mesh.time().timeName(), mesh), mesh, rhoInf_),
    mu_(IOobject("mu", mesh.time().timeName(), mesh), mesh, rhoInf_*nu_),
    alphac_(),
    alphacMin_(readNonNegative("alphacMin", 0.36)),
    thetaSmoothingLength_(readNonNegative("thetaSmoothingLength", 0)),
    maxCourant_
    (
        mesh.time().controlDict().getOrDefault<scalar>("maxCourant", 5)
    ),
    sandStepsPerAirStep_
    (
        mesh.time().controlDict().getOrDefault<label>("sandStepsPerAirStep", 1)
    ),
    coupled_(false),
    alphacStarted_(false),
    pRefCell_(0),
    pRefValue_(0)
{
    if (sandStepsPerAirStep_ < 1)
    {
        FatalIOErrorInFunction(mesh.time().controlDict())
            << "sandStepsPerAirStep = " << sandStepsPerAirStep_
            << " must be at least 1 in " << mesh.time().controlDict().name()
            << nl << exit(FatalIOError);
    }
    if (!(maxCourant_ > 0))
    {
        FatalIOErrorInFunction(mesh.time().controlDict())
            << "maxCourant = " << maxCourant_ << " must be positive in "
            << mesh.time().controlDict().name() << nl << exit(FatalIOError);
    }
    IOobject alphacIO
    (
        "alphac",
        mesh.time().timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    );
    if (alphacIO.typeHeaderOk<volScalarField>(true))
    {
        alphac_.reset(new volScalarField(alphacIO, mesh));
    }
    else
    {
        alphacIO.readOpt() = IOobject::NO_READ;
        alphac_.reset
        (
            new volScalarField
            (
                alphacIO,
                mesh,
                dimensionedScalar("one", dimless, 1.0),
                zeroGradientFvPatchScalarField::typeName
            )
        );
    }

    if (rhoInf_.value() <= 0 || nu_.value() <= 0)
    {
        FatalIOErrorInFunction(properties_)
            << "rhoInf and nu must be positive in " << properties_.name()
            << nl << exit(FatalIOError);
    }
    if (alphacMin_ <= 0 || alphacMin_ >= 1)
    {
        FatalIOErrorInFunction(properties_)
            << "alphacMin = " << alphacMin_ << " must be in (0, 1) in "
            << properties_.name() << nl << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::airPhase::couple(const bool coupled)
{
    coupled_ = coupled;
    if (!coupled_)
    {
        Info<< "Air: not solved (cloud coupled false): DEM with the air as "
            << "read" << nl << endl;
        return;
    }

    Info<< "Air: coupled both ways to the cloud, PIMPLE" << nl << endl;

    const Time& runTime = mesh_.time();
    pimple_.reset(new pimpleControl(mesh_));

    Info<< "Reading field p" << endl;
    p_.reset
    (
        new volScalarField
        (
            IOobject
            (
                "p",
                runTime.timeName(),
                mesh_,
                IOobject::MUST_READ,
                IOobject::AUTO_WRITE
            ),
            mesh_
        )
    );

    phi_.reset
    (
        new surfaceScalarField
        (
            IOobject
            (
                "phi",
                runTime.timeName(),
                mesh_,
                IOobject::READ_IF_PRESENT,
                IOobject::AUTO_WRITE
            ),
            fvc::flux(U_)
        )
    );

    SfHat_.reset(new surfaceVectorField("SfHat", mesh_.Sf()/mesh_.magSf()));
    reconstructInverse_.reset
    (
        new volTensorField
        (
            "reconstructInverse",
            inv(fvc::surfaceSum(SfHat_()*mesh_.Sf()))
        )
    );

    setRefCell(p_(), pimple_->dict(), pRefCell_, pRefValue_);
    mesh_.setFluxRequired(p_->name());

    alphacf_.reset
    (
        new surfaceScalarField("alphacf", fvc::interpolate(alphac_()))
    );
    alphaPhi_.reset
    (
        new surfaceScalarField("alphaPhi", alphacf_()*phi_())
    );

    transport_.reset(new singlePhaseTransportModel(U_, phi_()));
    turbulence_ = turbulenceModelType::New
    (
        alphac_(),
        U_,
        alphaPhi_(),
        phi_(),
        transport_()
    );
}


void Foam::airPhase::correctAlphac(const basicKinematicCollidingCloud& cloud)
{
    volScalarField& alphac = alphac_();

    // Keep the old time level from the first call on, so that it holds the
    // previous step's values (not a copy of the new ones) in every step:
    // the sand that entered in this step lowers alpha_c against the old
    // time, and d(alpha_c)/dt pushes the air it displaces to the vents
    alphac.oldTime();

    alphac = max(1 - theta(cloud), alphacMin_);
    alphac.correctBoundaryConditions();

    // The sand a run starts with (a bed injected in place at its first
    // step, or the particles of a restart) is its initial state, not sand
    // entering: it displaces no air
    if
    (
        !alphacStarted_
     && mesh_.time().timeIndex() > mesh_.time().startTimeIndex()
    )
    {
        alphacStarted_ = true;
        alphac.oldTime() = max(1 - theta(cloud, false), alphacMin_);
        alphac.oldTime().correctBoundaryConditions();
    }

    if (coupled_)
    {
        alphacf_() = fvc::interpolate(alphac_());
        alphaPhi_() = alphacf_()*phi_();
    }
}


bool Foam::airPhase::solvesThisStep() const
{
    const Time& runTime = mesh_.time();
    return
        !coupled_
     || (runTime.timeIndex() - runTime.startTimeIndex())
        % sandStepsPerAirStep_ == 0;
}


void Foam::airPhase::keepSandSources(basicKinematicCollidingCloud& cloud)
{
    if (!coupled_ || sandStepsPerAirStep_ == 1)
    {
        return;
    }
    if (UTransKept_.size() != mesh_.nCells())
    {
        UTransKept_.setSize(mesh_.nCells(), Zero);
        UCoeffKept_.setSize(mesh_.nCells(), Zero);
    }
    if (solvesThisStep())
    {
        cloud.UTrans().field() += UTransKept_;
        cloud.UCoeff().field() += UCoeffKept_;
        UTransKept_ = Zero;
        UCoeffKept_ = Zero;
    }
    else
    {
        UTransKept_ += cloud.UTrans().field();
        UCoeffKept_ += cloud.UCoeff().field();
    }
}


void Foam::airPhase::correctViscosity()
{
    transport_->correct();
    mu_ = rho_*transport_->nu();
}


Foam::scalarField Foam::airPhase::patchMassFlow() const
{
    scalarField flow(mesh_.boundaryMesh().size(), Zero);
    if (coupled_)
    {
        forAll(flow, patchi)
        {
            flow[patchi] =
                rhoInf_.value()*gSum(alphaPhi_->boundaryField()[patchi]);
        }
    }
    return flow;
}


Foam::scalar Foam::airPhase::meanPressure() const
{
    if (!coupled_)
    {
        return 0;
    }
    return
        rhoInf_.value()
       *gSum(p_->primitiveField()*mesh_.V())/gSum(mesh_.V());
}


Foam::scalar Foam::airPhase::maxGaugePressure() const
{
    if (!coupled_)
    {
        return 0;
    }
    return rhoInf_.value()*rankReductions::max(max(p_->primitiveField()));
}


Foam::scalar Foam::airPhase::CourantNumber() const
{
    if (!coupled_)
    {
        return 0;
    }
    const scalarField sumPhi
    (
        fvc::surfaceSum(mag(phi_()))().primitiveField()
    );
    return
        0.5*rankReductions::max(max(sumPhi/mesh_.V().field()))
       *sandStepsPerAirStep_*mesh_.time().deltaTValue();
}


void Foam::airPhase::checkCourant() const
{
    const scalar Co = CourantNumber();
    if (Co > maxCourant_)
    {
        const Time& runTime = mesh_.time();
        FatalIOErrorInFunction(runTime.controlDict())
            << "The air's Courant number " << Co << " at t = "
            << runTime.timeName() << " s exceeds maxCourant " << maxCourant_
            << " (" << runTime.controlDict().name() << "): the air is "
            << "diverging. The times written so far are kept. Shorten "
            << "deltaT there, or look for cells much smaller than their "
            << "neighbours where the sand flows in." << nl
            << exit(FatalIOError);
    }
}


// ************************************************************************* //
