/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "GreenSandPair.H"
#include "greenSandCoefficients.H"
#include "greenSandContact.H"
#include "contactLawConversion.H"
#include "collisionHistories.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::GreenSandPair<CloudType>::GreenSandPair
(
    const dictionary& dict,
    CloudType& cloud
)
:
    PairModel<CloudType>(dict, cloud, typeName),
    particle_
    (
        greenSandCoefficients::readMaterial(cloud.constProps().dict())
    ),
    params_
    (
        contactLaw::makeContactParameters
        (
            particle_,
            particle_,
            greenSandCoefficients::readContact(this->coeffDict())
        )
    ),
    rayleighTimeFraction_
    (
        this->coeffDict().template getOrDefault<scalar>
        (
            "rayleighTimeFraction",
            0.2
        )
    ),
    nSubCycles_
    (
        this->coeffDict().template getOrDefault<label>("nSubCycles", 0)
    ),
    reportedSubCycles_(-1),
    overlap_(contactOverlap::New(cloud))
{
    overlap_.readWarningRatio(this->coeffDict());

    // The density enters the Rayleigh time's square root and every mass
    const dictionary& constProps = cloud.constProps().dict();
    const scalar rho0 = constProps.get<scalar>("rho0");
    if (rho0 <= 0)
    {
        FatalIOErrorInFunction(constProps)
            << "rho0 = " << rho0 << " in dictionary " << constProps.name()
            << " must be positive (the particle density [kg/m^3])" << nl
            << exit(FatalIOError);
    }
    if (rayleighTimeFraction_ <= 0 || rayleighTimeFraction_ > 1)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "rayleighTimeFraction = " << rayleighTimeFraction_
            << " in dictionary " << this->coeffDict().name()
            << " must be in (0, 1]" << nl << exit(FatalIOError);
    }
    if (this->coeffDict().found("nSubCycles") && nSubCycles_ < 1)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "nSubCycles = " << nSubCycles_ << " in dictionary "
            << this->coeffDict().name() << " must be at least 1" << nl
            << exit(FatalIOError);
    }

    greenSandCoefficients::report("particle-particle", params_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::GreenSandPair<CloudType>::checkInteractionDistance() const
{
    scalar dMax = 0;

    for (const typename CloudType::parcelType& p : this->owner())
    {
        dMax = max(dMax, p.d());
    }

    // PairCollision finds only the pairs within maxInteractionDistance: a
    // wider particle would pass through its neighbours unseen
    const scalar reach =
        this->dict().template get<scalar>("maxInteractionDistance");
    reduce(dMax, maxOp<scalar>());
    if (dMax > reach*(1 + 1e-9))
    {
        FatalIOErrorInFunction(this->dict())
            << "A particle of diameter " << dMax << " m is larger than"
            << " maxInteractionDistance = " << reach << " m in "
            << this->dict().name() << " (set it to the largest particle"
            << " diameter)" << nl << exit(FatalIOError);
    }
}


template<class CloudType>
Foam::scalar Foam::GreenSandPair<CloudType>::minRayleighTime() const
{
    scalar tR = VGREAT;

    for (const typename CloudType::parcelType& p : this->owner())
    {
        tR = min(tR, rayleighTime(p));
    }

    return returnReduce(tR, minOp<scalar>());
}


template<class CloudType>
bool Foam::GreenSandPair<CloudType>::controlsTimestep() const
{
    return true;
}


template<class CloudType>
Foam::label Foam::GreenSandPair<CloudType>::nSubCycles() const
{
    checkInteractionDistance();
    return nSubCycles(minRayleighTime());
}


template<class CloudType>
Foam::label Foam::GreenSandPair<CloudType>::nSubCycles
(
    const scalar tR
) const
{
    if (tR >= VGREAT)
    {
        return max(nSubCycles_, 1);
    }

    const scalar deltaT = this->owner().time().deltaTValue();
    const scalar safeStep = rayleighTimeFraction_*tR;

    label n = nSubCycles_;
    if (n > 0)
    {
        if (deltaT/n > safeStep)
        {
            FatalIOErrorInFunction(this->coeffDict())
                << "Unsafe collision sub-step: deltaT/nSubCycles = "
                << deltaT << "/" << n << " = " << deltaT/n << " s exceeds "
                << "rayleighTimeFraction*t_R = " << rayleighTimeFraction_
                << "*" << tR << " = " << safeStep << " s" << nl
                << "    (t_R: Rayleigh time of the smallest particle)." << nl
                << "    Set nSubCycles to at least "
                << label(std::ceil(deltaT/safeStep)) << " in " 
                << this->coeffDict().name()
                << ", or reduce deltaT in system/controlDict" << nl
                << exit(FatalIOError);
        }
    }
    else
    {
        n = max(label(std::ceil(deltaT/safeStep - 1e-9)), 1);
    }

    if (n != reportedSubCycles_)
    {
        Info<< "    greenSandPair: " << n << " collision sub-steps of "
            << deltaT/n << " s (Rayleigh time " << tR << " s)" << endl;
        reportedSubCycles_ = n;
    }

    return n;
}


template<class CloudType>
void Foam::GreenSandPair<CloudType>::evaluatePair
(
    typename CloudType::parcelType& pA,
    typename CloudType::parcelType& pB
) const
{
    const contactLaw::contactGeometry g =
        contactLaw::pairGeometry(contactBody(pA), contactBody(pB));

    if (!g.touching())
    {
        return;
    }

    // The rolling spring's torque on A, -it on B (collisionHistories.H)
    const bool rolling = contactLaw::rollingSpring(params_);
    contactLaw::vec3 rollingHistory;
    // Read (and created) before the tangential records are taken: an
    // appended record may move the list the references point into
    if (rolling)
    {
        collisionHistories::pairRolling
        (
            pB.collisionRecords(), pA.origProc(), pA.origId()
        );
        rollingHistory =
            toContact
            (
                collisionHistories::pairRolling
                (
                    pA.collisionRecords(), pB.origProc(), pB.origId()
                )
            );
    }

    vector& historyA =
        pA.collisionRecords().matchPairRecord
        (
            pB.origProc(),
            pB.origId()
        ).collisionData();

    vector& historyB =
        pB.collisionRecords().matchPairRecord
        (
            pA.origProc(),
            pA.origId()
        ).collisionData();

    contactLaw::vec3 history = toContact(historyA);

    const contactLaw::contactForces f =
        contactLaw::greenSandContact
        (
            g,
            params_,
            history,
            rollingHistory,
            this->owner().mesh().time().deltaTValue()
        );

    historyA = toFoam(history);
    overlap_.add(g.overlap/g.minRadius);
    historyB = -historyA;
    if (rolling)
    {
        collisionHistories::pairRolling
        (
            pA.collisionRecords(), pB.origProc(), pB.origId()
        ) = toFoam(rollingHistory);
        collisionHistories::pairRolling
        (
            pB.collisionRecords(), pA.origProc(), pA.origId()
        ) = -toFoam(rollingHistory);
    }

    const scalar ramp = this->forceCoeff(pA, pB);

    pA.f() += ramp*toFoam(f.forceOnI);
    pB.f() -= ramp*toFoam(f.forceOnI);
    pA.torque() += ramp*toFoam(f.torqueOnI);
    pB.torque() += ramp*toFoam(f.torqueOnJ);
}


// ************************************************************************* //
