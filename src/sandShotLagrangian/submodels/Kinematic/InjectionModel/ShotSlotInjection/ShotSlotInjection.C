/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "ShotSlotInjection.H"
#include "mathematicalConstants.H"
#include "Tuple2.H"
#include "shotColumn.H"
#include "rankReductions.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::ShotSlotInjection<CloudType>::checkTable(const word& key) const
{
    const dictionary& d = this->coeffDict();
    // Read a copy: the entry's own stream is read again by Function1::New
    ITstream is(d.lookup(key));
    is.rewind();
    const token first(is);
    if (!first.isWord() || first.wordToken() != "table")
    {
        return;
    }

    const List<Tuple2<scalar, scalar>> table(is);
    if (table.empty())
    {
        FatalIOErrorInFunction(d)
            << "Table " << key << " is empty in " << d.name() << nl
            << exit(FatalIOError);
    }
    forAll(table, i)
    {
        if (i && table[i].first() <= table[i - 1].first())
        {
            FatalIOErrorInFunction(d)
                << "Table " << key << " is not increasing in time: t = "
                << table[i].first() << " follows t = "
                << table[i - 1].first() << " (row " << i << ") in "
                << d.name() << nl << exit(FatalIOError);
        }
        if (table[i].second() < 0)
        {
            FatalIOErrorInFunction(d)
                << "Table " << key << " has the negative value "
                << table[i].second() << " at t = " << table[i].first()
                << " in " << d.name() << nl << exit(FatalIOError);
        }
    }
}


template<class CloudType>
Foam::scalar Foam::ShotSlotInjection<CloudType>::layerMass() const
{
    return
        lattice_.size()*this->owner().constProps().rho0()
       *constant::mathematical::pi/6*pow3(diameter_);
}


template<class CloudType>
Foam::scalar Foam::ShotSlotInjection<CloudType>::airSpeed() const
{
    const fvPatchVectorField& Up = this->owner().U().boundaryField()[patchi_];
    const scalarField& magSf = Up.patch().magSf();
    const scalar area = gSum(magSf);
    return max(gSum((Up & direction_)*magSf)/max(area, VSMALL), 0);
}


template<class CloudType>
void Foam::ShotSlotInjection<CloudType>::progress
(
    const scalar t,
    scalar& layers,
    scalar& distance
)
{
    const scalar tEnd = min(max(t, 0), duration_);

    // (v1912's table integration fails on an empty interval)
    if (tEnd <= 0)
    {
        layers = 0;
        distance = 0;
        return;
    }

    switch (mode_)
    {
        case shotMode::velocity:
        {
            distance = speed_->integrate(0, tEnd);
            layers = distance/spacing_;
            break;
        }
        case shotMode::massFlow:
        {
            distance = speed_->integrate(0, tEnd);
            layers = massFlowRate_->integrate(0, tEnd)/layerMass();
            break;
        }
        case shotMode::pressureDriven:
        {
            // Integrated step by step with the air speed of the step
            if (tEnd > stateTime_)
            {
                const scalar u = airSpeed();
                const scalar dt = tEnd - stateTime_;
                const scalar area = mag(span1_ ^ span2_);
                const scalar rhoP = this->owner().constProps().rho0();
                stateDistance_ += u*dt;
                stateLayers_ +=
                    rhoP*sandVolumeFraction_*u*area*dt/layerMass();
                stateTime_ = tEnd;
            }
            distance = stateDistance_;
            layers = stateLayers_;
            break;
        }
        case shotMode::hopperPressure:
        {
            if (tEnd > stateTime_)
            {
                const shotColumn::flows& f =
                    shotColumn::New(this->owner().mesh()).current();
                const scalar dt = tEnd - stateTime_;
                layerSpeed_ =
                    max(f.sandSpeed, f.sandMassFlow*spacing_/layerMass());
                stateDistance_ += layerSpeed_*dt;
                stateLayers_ += f.sandMassFlow*dt/layerMass();
                stateTime_ = tEnd;
            }
            distance = stateDistance_;
            layers = stateLayers_;
            break;
        }
    }
    layers -= heldLayers_;
}


template<class CloudType>
void Foam::ShotSlotInjection<CloudType>::makeLattice()
{
    const scalar len1 = mag(span1_), len2 = mag(span2_);
    const label n1 = label(std::floor(len1/spacing_));
    const label n2 = label(std::floor(len2/spacing_));

    if (n1 < 1 || n2 < 1)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "The slot " << len1 << " x " << len2 << " m holds no lattice "
            << "point at spacing " << spacing_ << " m: make span1 and span2 "
            << "at least one spacing long in " << this->coeffDict().name()
            << nl << exit(FatalIOError);
    }

    const vector e1 = span1_/len1, e2 = span2_/len2;
    const scalar pad1 = 0.5*(len1 - (n1 - 1)*spacing_);
    const scalar pad2 = 0.5*(len2 - (n2 - 1)*spacing_);

    lattice_.setSize(n1*n2);
    label k = 0;
    for (label j = 0; j < n2; ++j)
    {
        for (label i = 0; i < n1; ++i)
        {
            lattice_[k++] =
                origin_ + (pad1 + i*spacing_)*e1 + (pad2 + j*spacing_)*e2;
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::ShotSlotInjection<CloudType>::ShotSlotInjection
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    InjectionModel<CloudType>(dict, owner, modelName, typeName),
    mode_(shotMode::velocity),
    duration_(this->coeffDict().template get<scalar>("duration")),
    origin_(this->coeffDict().template get<vector>("origin")),
    span1_(this->coeffDict().template get<vector>("span1")),
    span2_(this->coeffDict().template get<vector>("span2")),
    direction_(this->coeffDict().template get<vector>("direction")),
    diameter_(this->coeffDict().template get<scalar>("diameter")),
    spacing_(this->coeffDict().template get<scalar>("spacing")),
    jitter_(this->coeffDict().template getOrDefault<scalar>("jitter", 0)),
    seed_(this->coeffDict().template getOrDefault<label>("seed", 0)),
    speed_(),
    massFlowRate_(),
    patchi_(-1),
    sandVolumeFraction_(0),
    layerSpeed_(0),
    siteCells_(),
    lattice_(),
    layers0_(0),
    layers1_(0),
    distance0_(0),
    distance1_(0),
    stateTime_(0),
    stateLayers_(0),
    stateDistance_(0),
    heldLayers_(this->template getModelProperty<scalar>("heldLayers")),
    largestAdvance_
    (
        this->template getModelProperty<scalar>("largestAdvance")
    ),
    maxLayerAdvance_
    (
        this->coeffDict().template getOrDefault<scalar>
        (
            "maxLayerAdvance",
            0.2
        )
    ),
    warnedLongStep_(false),
    plugImpact_(this->coeffDict().getOrDefault("plugImpact", true)),
    struckParticles_
    (
        this->template getModelProperty<label>("struckParticles")
    ),
    plugMomentum_(this->template getModelProperty<scalar>("plugMomentum")),
    enteringMomentum_
    (
        this->template getModelProperty<scalar>("enteringMomentum")
    ),
    pendingMomentum_(0)
{
    const dictionary& d = this->coeffDict();

    const word mode(d.getOrDefault<word>("mode", "velocity"));
    if (mode == "velocity")
    {
        mode_ = shotMode::velocity;
    }
    else if (mode == "massFlow")
    {
        mode_ = shotMode::massFlow;
    }
    else if (mode == "pressureDriven")
    {
        mode_ = shotMode::pressureDriven;
    }
    else if (mode == "hopperPressure")
    {
        mode_ = shotMode::hopperPressure;
    }
    else
    {
        FatalIOErrorInFunction(d)
            << "mode " << mode << " is not one of (velocity massFlow "
            << "pressureDriven hopperPressure) in " << d.name() << nl
            << exit(FatalIOError);
    }

    if (duration_ <= 0)
    {
        FatalIOErrorInFunction(d)
            << "duration = " << duration_ << " must be positive in "
            << d.name() << nl << exit(FatalIOError);
    }
    if (maxLayerAdvance_ <= 0)
    {
        FatalIOErrorInFunction(d)
            << "maxLayerAdvance = " << maxLayerAdvance_ << " must be "
            << "positive in " << d.name() << nl << exit(FatalIOError);
    }
    if (diameter_ <= 0 || spacing_ <= diameter_)
    {
        FatalIOErrorInFunction(d)
            << "Need 0 < diameter < spacing (no overlap between injected "
            << "particles); got diameter = " << diameter_ << ", spacing = "
            << spacing_ << " in " << d.name() << nl << exit(FatalIOError);
    }
    if (jitter_ < 0 || jitter_ > 1)
    {
        FatalIOErrorInFunction(d)
            << "jitter = " << jitter_ << " must be in [0, 1] in " << d.name()
            << nl << exit(FatalIOError);
    }
    if (mag(direction_) < SMALL)
    {
        FatalIOErrorInFunction(d)
            << "direction must not be zero in " << d.name() << nl
            << exit(FatalIOError);
    }
    direction_ /= mag(direction_);

    makeLattice();

    if (mode_ == shotMode::pressureDriven)
    {
        const word patchName(d.get<word>("patch"));
        patchi_ = owner.mesh().boundaryMesh().findPatchID(patchName);
        if (patchi_ < 0)
        {
            FatalIOErrorInFunction(d)
                << "patch " << patchName << " is not a patch of the mesh in "
                << d.name() << nl << "Patches: "
                << owner.mesh().boundaryMesh().names() << nl
                << exit(FatalIOError);
        }
        sandVolumeFraction_ = d.get<scalar>("sandVolumeFraction");
        if (sandVolumeFraction_ <= 0 || sandVolumeFraction_ >= 1)
        {
            FatalIOErrorInFunction(d)
                << "sandVolumeFraction = " << sandVolumeFraction_
                << " must be in (0, 1) in " << d.name() << nl
                << exit(FatalIOError);
        }
    }
    else if (mode_ == shotMode::hopperPressure)
    {
        if (!shotColumn::present(owner.mesh()))
        {
            FatalIOErrorInFunction(d)
                << "mode hopperPressure needs the shot column's dictionary "
                << "constant/shotColumn, which the case does not have ("
                << d.name() << ")" << nl << exit(FatalIOError);
        }
        shotColumn::New(owner.mesh());
    }
    if
    (
        mode_ == shotMode::pressureDriven
     || mode_ == shotMode::hopperPressure
    )
    {
        stateTime_ = this->template getModelProperty<scalar>("stateTime");
        stateLayers_ = this->template getModelProperty<scalar>("stateLayers");
        stateDistance_ =
            this->template getModelProperty<scalar>("stateDistance");
    }
    else
    {
        checkTable("speed");
        speed_ = Function1<scalar>::New("speed", d);
    }

    if (mode_ == shotMode::massFlow)
    {
        checkTable("massFlowRate");
        massFlowRate_ = Function1<scalar>::New("massFlowRate", d);

        // The layers must not come closer than the lattice spacing
        const label nSample = 1000;
        for (label i = 0; i <= nSample; ++i)
        {
            const scalar t = duration_*i/nSample;
            const scalar mDot = massFlowRate_->value(t);
            const scalar mDotMax = layerMass()*speed_->value(t)/spacing_;
            if (mDot > mDotMax*(1 + 1e-9))
            {
                FatalIOErrorInFunction(d)
                    << "massFlowRate " << mDot << " kg/s at t = " << t
                    << " s exceeds " << mDotMax << " kg/s, the most this "
                    << "lattice carries at speed " << speed_->value(t)
                    << " m/s without overlaps, in " << d.name() << nl
                    << exit(FatalIOError);
            }
        }
    }

    // Volume of the whole shot (pressure-driven: not known in advance)
    const bool known =
        mode_ == shotMode::velocity || mode_ == shotMode::massFlow;
    scalar layersTotal = 0, distanceTotal = 0;
    if (known)
    {
        progress(duration_, layersTotal, distanceTotal);
    }
    this->volumeTotal_ =
        std::floor(layersTotal)*lattice_.size()
       *constant::mathematical::pi/6*pow3(diameter_);

    Info<< "    shotSlotInjection (" << mode << "): " << lattice_.size()
        << " particles a layer";
    if (known)
    {
        Info<< ", " << label(std::floor(layersTotal))*lattice_.size()
            << " in the shot";
    }
    Info<< endl;
}


template<class CloudType>
Foam::ShotSlotInjection<CloudType>::ShotSlotInjection
(
    const ShotSlotInjection<CloudType>& im
)
:
    InjectionModel<CloudType>(im),
    mode_(im.mode_),
    duration_(im.duration_),
    origin_(im.origin_),
    span1_(im.span1_),
    span2_(im.span2_),
    direction_(im.direction_),
    diameter_(im.diameter_),
    spacing_(im.spacing_),
    jitter_(im.jitter_),
    seed_(im.seed_),
    // Re-read rather than clone the tables: a v1912 TableBase copy hands
    // over its interpolator, which still points at the original's samples
    speed_
    (
        im.speed_.valid()
      ? Function1<scalar>::New("speed", im.coeffDict())
      : nullptr
    ),
    massFlowRate_
    (
        im.massFlowRate_.valid()
      ? Function1<scalar>::New("massFlowRate", im.coeffDict())
      : nullptr
    ),
    patchi_(im.patchi_),
    sandVolumeFraction_(im.sandVolumeFraction_),
    layerSpeed_(im.layerSpeed_),
    siteCells_(im.siteCells_),
    lattice_(im.lattice_),
    layers0_(im.layers0_),
    layers1_(im.layers1_),
    distance0_(im.distance0_),
    distance1_(im.distance1_),
    stateTime_(im.stateTime_),
    stateLayers_(im.stateLayers_),
    stateDistance_(im.stateDistance_),
    heldLayers_(im.heldLayers_),
    largestAdvance_(im.largestAdvance_),
    maxLayerAdvance_(im.maxLayerAdvance_),
    warnedLongStep_(false),
    plugImpact_(im.plugImpact_),
    struckParticles_(im.struckParticles_),
    plugMomentum_(im.plugMomentum_),
    enteringMomentum_(im.enteringMomentum_),
    pendingMomentum_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::ShotSlotInjection<CloudType>::timeEnd() const
{
    return this->SOI_ + duration_;
}


template<class CloudType>
Foam::label Foam::ShotSlotInjection<CloudType>::parcelsToInject
(
    const scalar time0,
    const scalar time1
)
{
    progress(time0, layers0_, distance0_);
    progress(time1, layers1_, distance1_);
    const scalar advance = (distance1_ - distance0_)/diameter_;
    largestAdvance_ = max(largestAdvance_, advance);

    // The strike's walk of the cloud also finds whether the mouth is
    // occupied (it moves no particle): the gate then needs no walk of its
    // own
    const bool striking = plugImpact_ && distance1_ > distance0_;
    const bool occupied = striking ? strikeFreeParticles(time1) : false;

    label newLayers =
        label(std::floor(layers1_)) - label(std::floor(layers0_));
    if (newLayers > 0 && (striking ? occupied : slotOccupied()))
    {
        warnLongStep(time1, advance);
        // The sand below the slot has not moved on: this step's progress
        // is held back, the layer waits
        heldLayers_ += layers1_ - layers0_;
        layers1_ = layers0_;
        newLayers = 0;
    }
    return max(newLayers, 0)*lattice_.size();
}


template<class CloudType>
Foam::scalar Foam::ShotSlotInjection<CloudType>::volumeToInject
(
    const scalar time0,
    const scalar time1
)
{
    const label newLayers =
        label(std::floor(layers1_)) - label(std::floor(layers0_));
    return
        max(newLayers, 0)*lattice_.size()
       *constant::mathematical::pi/6*pow3(diameter_);
}


template<class CloudType>
void Foam::ShotSlotInjection<CloudType>::setPositionAndCell
(
    const label parcelI,
    const label,
    const scalar,
    vector& position,
    label& cellOwner,
    label& tetFacei,
    label& tetPti
)
{
    const label layer =
        label(std::floor(layers0_)) + 1 + parcelI/lattice_.size();
    const vector& site = lattice_[parcelI % lattice_.size()];

    // In-plane random offset, small enough that neighbours never overlap.
    // Seeded by the particle's layer and site, so that every processor
    // (each tries the position; the one holding it keeps it) and a
    // restarted run draw the same offset
    // A stream of its own per (seed, layer, site): reproducible across
    // ranks and restarts; another seed gives another realisation
    Random rnd
    (
        1 + 7919*seed_ + layer*lattice_.size() + parcelI % lattice_.size()
    );
    const scalar maxShift = 0.5*jitter_*(spacing_ - diameter_);
    vector shift
    (
        rnd.sample01<scalar>() - 0.5,
        rnd.sample01<scalar>() - 0.5,
        rnd.sample01<scalar>() - 0.5
    );
    shift -= (shift & direction_)*direction_;
    shift *= 2*maxShift/max(mag(shift), SMALL)*rnd.sample01<scalar>();

    // The layer crossed the slot plane during the step, when the progress
    // reached it: it has advanced since by the distance travelled after
    // (progress and distance interpolated linearly within the step)
    const scalar fraction =
        layers1_ > layers0_
      ? min(max((layer - layers0_)/(layers1_ - layers0_), 0), 1)
      : 1;
    const scalar advanced = (1 - fraction)*(distance1_ - distance0_);

    position = site + shift + (0.5*diameter_ + advanced)*direction_;

    this->findCellAtPosition(cellOwner, tetFacei, tetPti, position);
}


template<class CloudType>
void Foam::ShotSlotInjection<CloudType>::setProperties
(
    const label,
    const label,
    const scalar time,
    typename CloudType::parcelType& parcel
)
{
    const scalar speed = layerSpeed(time - this->SOI_);
    parcel.U() = speed*direction_;
    pendingMomentum_ +=
        this->owner().constProps().rho0()
       *constant::mathematical::pi/6*pow3(diameter_)*speed;
    parcel.d() = diameter_;
}


template<class CloudType>
void Foam::ShotSlotInjection<CloudType>::info(Ostream& os)
{
    InjectionModel<CloudType>::info(os);

    enteringMomentum_ += returnReduce(pendingMomentum_, sumOp<scalar>());
    pendingMomentum_ = 0;

    // The drive's sand the slot has held back so far (its layers waited
    // for the sand below to move on): injected + held = the drive's
    os  << "    Sand held back at the slot      = "
        << heldLayers_*layerMass() << nl
        << "    Largest layer advance a step    = " << largestAdvance_
        << " diameters (maxLayerAdvance " << maxLayerAdvance_ << ")" << nl
        << "    Particles struck by the plug    = " << struckParticles_
        << ", momentum given " << plugMomentum_ << " kg m/s ("
        << 100*plugMomentum_/max(enteringMomentum_, VSMALL)
        << " % of the sand's entering)" << nl;

    if
    (
        (
            mode_ == shotMode::pressureDriven
         || mode_ == shotMode::hopperPressure
        )
     && this->writeTime()
    )
    {
        this->setModelProperty("stateTime", stateTime_);
        this->setModelProperty("stateLayers", stateLayers_);
        this->setModelProperty("stateDistance", stateDistance_);
    }
    if (this->writeTime())
    {
        this->setModelProperty("heldLayers", heldLayers_);
        this->setModelProperty("largestAdvance", largestAdvance_);
        this->setModelProperty("struckParticles", struckParticles_);
        this->setModelProperty("plugMomentum", plugMomentum_);
        this->setModelProperty("enteringMomentum", enteringMomentum_);
    }
}


template<class CloudType>
void Foam::ShotSlotInjection<CloudType>::warnLongStep
(
    const scalar time1,
    const scalar advance
)
{
    if (advance <= maxLayerAdvance_ || warnedLongStep_)
    {
        return;
    }
    warnedLongStep_ = true;
    const scalar deltaT = this->owner().db().time().deltaTValue();
    WarningInFunction
        << "At t = " << time1 << " s the slot held back a layer on a step "
        << "(system/controlDict deltaT = " << deltaT << " s) that moved "
        << "the layers by " << advance << " diameters, more than "
        << "maxLayerAdvance = " << maxLayerAdvance_ << " in "
        << this->coeffDict().name() << ". The gate widens with the step's "
        << "advance and may be holding back sand still in flight: the "
        << "chamber's shot took 376 g on steps of up to 0.30 diameters, "
        << "398 g on 0.15 and 404 g on 0.075. Shorten deltaT: the advance "
        << "is proportional to it (this step would have kept within at "
        << deltaT*maxLayerAdvance_/advance << " s; faster sand needs "
        << "less). Warned once" << endl;
}


template<class CloudType>
Foam::scalar Foam::ShotSlotInjection<CloudType>::layerSpeed
(
    const scalar t
) const
{
    switch (mode_)
    {
        case shotMode::pressureDriven: return airSpeed();
        case shotMode::hopperPressure: return layerSpeed_;
        default: return speed_->value(t);
    }
}


template<class CloudType>
Foam::scalar Foam::ShotSlotInjection<CloudType>::gateReach() const
{
    // A new particle sits 0.5 d + its advance (at most the step's) below
    // the slot plane: one closer than a diameter below it would overlap.
    // (Taking the sand where it will be at the step's end instead lets the
    // layers in closer: the stream under the slot packs and jams, 296 g
    // a shot on 180 us steps and 388 g on 90 us, against 376 and 398 g.)
    return 1.5*diameter_ + max(distance1_ - distance0_, 0);
}


template<class CloudType>
bool Foam::ShotSlotInjection<CloudType>::inMouth
(
    const vector& position,
    const scalar reach,
    const scalar margin
) const
{
    const vector r(position - origin_);
    const scalar depth = r & direction_;
    if (depth >= reach || depth <= -diameter_)
    {
        return false;
    }
    const scalar length1 = mag(span1_), length2 = mag(span2_);
    const scalar a = r & (span1_/length1);
    const scalar b = r & (span2_/length2);
    return
        a > -margin && a < length1 + margin
     && b > -margin && b < length2 + margin;
}


template<class CloudType>
bool Foam::ShotSlotInjection<CloudType>::strikeFreeParticles(const scalar t)
{
    const scalar speed = layerSpeed(t);
    if (speed <= 0)
    {
        return slotOccupied();
    }
    const scalar reach = gateReach();
    const scalar margin = 0.5*diameter_;

    // The particles a struck one could touch: the mouth and a diameter
    // around it, from every processor (a few layers' worth)
    // Each as its centre and radius, four scalars, in one gather and
    // scatter for all
    DynamicList<scalar> local;
    DynamicList<typename CloudType::parcelType*> candidates;
    bool occupied = false;
    for (typename CloudType::parcelType& p : this->owner())
    {
        const vector x(p.position());
        if (!inMouth(x, reach + diameter_, margin + diameter_))
        {
            continue;
        }
        local.append(x.x());
        local.append(x.y());
        local.append(x.z());
        local.append(0.5*p.d());
        if (inMouth(x, reach, margin))
        {
            occupied = true;
            if ((p.U() & direction_) < speed)
            {
                candidates.append(&p);
            }
        }
    }
    List<scalarList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = local;
    Pstream::gatherList(all);
    Pstream::scatterList(all);

    label struck = 0;
    scalar momentum = 0;
    for (typename CloudType::parcelType* pp : candidates)
    {
        typename CloudType::parcelType& p = *pp;
        const vector x(p.position());
        const scalar r = 0.5*p.d();

        // Resting on the sand below (touching a particle deeper in): the
        // stream is backed up to the slot, the plug cannot drive it on
        bool supported = false;
        for (const scalarList& near : all)
        {
            for (label k = 0; k < near.size()/4; ++k)
            {
                const vector dx
                (
                    vector(near[4*k], near[4*k + 1], near[4*k + 2]) - x
                );
                if
                (
                    (dx & direction_) > SMALL*diameter_
                 && magSqr(dx) < sqr(r + near[4*k + 3])
                )
                {
                    supported = true;
                    break;
                }
            }
            if (supported)
            {
                break;
            }
        }
        if (!supported)
        {
            // The plug, the hopper's sand column, outweighs a cluster: a
            // plastic impact leaves the cluster with the plug's speed
            const scalar kick = speed - (p.U() & direction_);
            p.U() += kick*direction_;
            momentum += p.nParticle()*p.mass()*kick;
            ++struck;
        }
    }
    label anyOccupied = occupied ? 1 : 0;
    rankReductions::sum(struck, anyOccupied);
    struckParticles_ += struck;
    plugMomentum_ += returnReduce(momentum, sumOp<scalar>());
    return anyOccupied > 0;
}


template<class CloudType>
bool Foam::ShotSlotInjection<CloudType>::slotOccupied() const
{
    const scalar reach = gateReach();
    const scalar margin = 0.5*diameter_;

    bool occupied = false;
    for (const typename CloudType::parcelType& p : this->owner())
    {
        if (inMouth(p.position(), reach, margin))
        {
            occupied = true;
            break;
        }
    }
    return rankReductions::any(occupied);
}


template<class CloudType>
void Foam::ShotSlotInjection<CloudType>::addPendingVolume
(
    scalarField& cellVolume
) const
{
    const scalar tNow = this->owner().db().time().value() - this->SOI_;
    if (tNow <= 0 || tNow > duration_)
    {
        return;
    }

    if (siteCells_.size() != lattice_.size())
    {
        siteCells_.setSize(lattice_.size());
        forAll(lattice_, i)
        {
            siteCells_[i] = this->owner().mesh().findCell
            (
                lattice_[i] + 0.5*diameter_*direction_
            );
        }
    }

    // layers1_: the progress at the end of this step, set by
    // parcelsToInject; its fraction is the next layer's part inside
    const scalar fraction = layers1_ - std::floor(layers1_);
    const scalar v =
        fraction*constant::mathematical::pi/6*pow3(diameter_);
    forAll(siteCells_, i)
    {
        if (siteCells_[i] >= 0)
        {
            cellVolume[siteCells_[i]] += v;
        }
    }
}


// ************************************************************************* //
