/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
\*---------------------------------------------------------------------------*/

#include "ShotSlotInjection.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::ShotSlotInjection<CloudType>::distance
(
    const scalar t
) const
{
    return t > 0 ? speed_->integrate(0, min(t, duration_)) : 0;
}


template<class CloudType>
Foam::label Foam::ShotSlotInjection<CloudType>::layers(const scalar t) const
{
    return label(std::floor(distance(t)/spacing_));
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
    duration_(this->coeffDict().template get<scalar>("duration")),
    origin_(this->coeffDict().template get<vector>("origin")),
    span1_(this->coeffDict().template get<vector>("span1")),
    span2_(this->coeffDict().template get<vector>("span2")),
    direction_(this->coeffDict().template get<vector>("direction")),
    diameter_(this->coeffDict().template get<scalar>("diameter")),
    spacing_(this->coeffDict().template get<scalar>("spacing")),
    jitter_(this->coeffDict().template getOrDefault<scalar>("jitter", 0)),
    speed_(Function1<scalar>::New("speed", this->coeffDict())),
    lattice_(),
    firstNewLayer_(0),
    distance_(0)
{
    const dictionary& d = this->coeffDict();

    if (duration_ <= 0)
    {
        FatalIOErrorInFunction(d)
            << "duration = " << duration_ << " must be positive in "
            << d.name() << nl << exit(FatalIOError);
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

    this->volumeTotal_ =
        layers(duration_)*lattice_.size()
       *constant::mathematical::pi/6*pow3(diameter_);

    Info<< "    shotSlotInjection: " << lattice_.size() << " particles a "
        << "layer, " << layers(duration_)*lattice_.size()
        << " in the shot" << endl;
}


template<class CloudType>
Foam::ShotSlotInjection<CloudType>::ShotSlotInjection
(
    const ShotSlotInjection<CloudType>& im
)
:
    InjectionModel<CloudType>(im),
    duration_(im.duration_),
    origin_(im.origin_),
    span1_(im.span1_),
    span2_(im.span2_),
    direction_(im.direction_),
    diameter_(im.diameter_),
    spacing_(im.spacing_),
    jitter_(im.jitter_),
    speed_(im.speed_.clone()),
    lattice_(im.lattice_),
    firstNewLayer_(im.firstNewLayer_),
    distance_(im.distance_)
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
    firstNewLayer_ = layers(time0) + 1;
    distance_ = distance(time1);

    return (layers(time1) - layers(time0))*lattice_.size();
}


template<class CloudType>
Foam::scalar Foam::ShotSlotInjection<CloudType>::volumeToInject
(
    const scalar time0,
    const scalar time1
)
{
    return
        (layers(time1) - layers(time0))*lattice_.size()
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
    const label layer = firstNewLayer_ + parcelI/lattice_.size();
    const vector& site = lattice_[parcelI % lattice_.size()];

    // In-plane random offset, small enough that neighbours never overlap
    Random& rnd = this->owner().rndGen();
    const scalar maxShift = 0.5*jitter_*(spacing_ - diameter_);
    vector shift
    (
        rnd.sample01<scalar>() - 0.5,
        rnd.sample01<scalar>() - 0.5,
        rnd.sample01<scalar>() - 0.5
    );
    shift -= (shift & direction_)*direction_;
    shift *= 2*maxShift/max(mag(shift), SMALL)*rnd.sample01<scalar>();

    // A layer that crossed the slot plane earlier in the step has advanced
    position =
        site + shift
      + (0.5*diameter_ + max(distance_ - layer*spacing_, 0))*direction_;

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
    parcel.U() = speed_->value(time - this->SOI_)*direction_;
    parcel.d() = diameter_;
}


// ************************************************************************* //
