/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "PileProfile.H"
#include "Pstream.H"
#include "startTimeFile.H"
#include "mathematicalConstants.H"

#include <limits>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::PileProfile<CloudType>::checkCoeffs() const
{
    const dictionary& dict = this->coeffDict();
    auto bad = [&dict](const word& key, const string& why)
    {
        FatalIOErrorInFunction(dict)
            << "Entry " << key << " in " << dict.name() << ' ' << why.c_str()
            << nl << exit(FatalIOError);
    };

    if (radius_ <= 0) bad("radius", "must be positive");
    if (binWidth_ <= 0 || binWidth_ > radius_)
    {
        bad("binWidth", "must be positive and at most the radius");
    }
    if (nSectors_ < 1) bad("nSectors", "must be at least 1");
    if (flank_.x() < 0 || flank_.y() > 1 || flank_.x() >= flank_.y())
    {
        bad("flank", "must be (lo hi) with 0 <= lo < hi <= 1");
    }
    if (interval_ < 1) bad("interval", "must be at least 1");
    if (dict.found("baseHeight") && baseHeight_ <= 0)
    {
        bad("baseHeight", "must be positive");
    }
    if (dict.found("slumpFrom") && slumpFrom_ < 0)
    {
        bad("slumpFrom", "must not be negative");
    }
    if (dict.found("maxSpeed") && maxSpeed_ <= 0)
    {
        bad("maxSpeed", "must be positive");
    }
    if (dict.found("runOut") && !(runOut_ > 0 && runOut_ < 1))
    {
        bad("runOut", "must be a mass fraction between 0 and 1 (exclusive)");
    }
    const scalar firstRing = 0.5*binWidth_, lastRing = radius_ - 0.5*binWidth_;
    if
    (
        dict.found("flankRadius")
     && !(flankRadius_ >= firstRing && flankRadius_ <= lastRing)
    )
    {
        bad
        (
            "flankRadius",
            "must lie between the first and the last ring centre ("
          + Foam::name(firstRing) + " to " + Foam::name(lastRing) + " m)"
        );
    }
    if
    (
        dict.found("upperSlope")
     && !(
            upperSlope_.x() >= firstRing && upperSlope_.y() <= lastRing
         && upperSlope_.x() < upperSlope_.y()
        )
    )
    {
        bad
        (
            "upperSlope",
            "must be (r1 r2) with r1 < r2, both between the first and the"
            " last ring centre (" + Foam::name(firstRing) + " to "
          + Foam::name(lastRing) + " m)"
        );
    }
}


template<class CloudType>
Foam::scalarList Foam::PileProfile<CloudType>::profile
(
    label& nParticles,
    scalar& dMax
) const
{
    const vector g(this->owner().g().value());
    if (mag(g) < VSMALL)
    {
        FatalErrorInFunction
            << "pileProfile " << this->modelName() << " needs gravity to "
            << "tell up from down; constant/g is zero" << exit(FatalError);
    }
    const vector up(-g/mag(g));

    // A fixed reference direction in the plate for the sectors
    vector e1(up ^ vector(1, 0, 0));
    if (mag(e1) < 0.5) e1 = up ^ vector(0, 0, 1);
    e1 /= mag(e1);
    const vector e2(up ^ e1);

    const label nRings = label(radius_/binWidth_ + 0.5);
    scalarList top(nRings*nSectors_, Zero);
    nParticles = 0;
    dMax = 0;

    for (const typename CloudType::parcelType& p : this->owner())
    {
        if (maxSpeed_ > 0 && magSqr(p.U()) > sqr(maxSpeed_)) continue;

        const vector dx(p.position() - axis_);
        const scalar z = (dx & up) + 0.5*p.d();
        const vector radial(dx - (dx & up)*up);
        const scalar r = mag(radial);
        const label ring = label(r/binWidth_);
        if (ring >= nRings) continue;

        const scalar phi =
            atan2(radial & e2, radial & e1) + constant::mathematical::pi;
        const label sector = min
        (
            label(phi/constant::mathematical::twoPi*nSectors_),
            nSectors_ - 1
        );
        scalar& t = top[ring*nSectors_ + sector];
        t = max(t, z);
        ++nParticles;
        dMax = max(dMax, p.d());
    }

    Pstream::listCombineGather(top, maxEqOp<scalar>());
    Pstream::listCombineScatter(top);
    reduce(nParticles, sumOp<label>());
    reduce(dMax, maxOp<scalar>());

    scalarList h(nRings, Zero);
    forAll(h, ring)
    {
        for (label s = 0; s < nSectors_; ++s)
        {
            h[ring] += top[ring*nSectors_ + s];
        }
        h[ring] /= nSectors_;
    }
    return h;
}


template<class CloudType>
Foam::scalar Foam::PileProfile<CloudType>::runOutRadius() const
{
    const vector g(this->owner().g().value());
    const vector up(-g/mag(g));

    // Mass in bins of binWidth/20, the last bin beyond radius
    const label perRing = 20;
    const scalar width = binWidth_/perRing;
    const label nBins = label(radius_/width + 0.5);
    scalarList mass(nBins + 1, Zero);
    for (const typename CloudType::parcelType& p : this->owner())
    {
        if (maxSpeed_ > 0 && magSqr(p.U()) > sqr(maxSpeed_)) continue;

        const vector dx(p.position() - axis_);
        const scalar r = mag(dx - (dx & up)*up);
        mass[min(label(r/width), nBins)] += p.nParticle()*p.mass();
    }
    Pstream::listCombineGather(mass, plusEqOp<scalar>());
    Pstream::listCombineScatter(mass);

    const scalar total = sum(mass);
    if (total <= 0)
    {
        return 0;
    }
    const scalar target = runOut_*total;
    scalar below = 0;
    for (label bin = 0; bin < nBins; ++bin)
    {
        if (mass[bin] > 0 && below + mass[bin] >= target)
        {
            return (bin + (target - below)/mass[bin])*width;
        }
        below += mass[bin];
    }
    return radius_;
}


template<class CloudType>
typename Foam::PileProfile<CloudType>::pileShape
Foam::PileProfile<CloudType>::shape
(
    const scalarList& h,
    const label nParticles,
    const scalar dMax
) const
{
    pileShape s{nParticles, 0, 0, std::numeric_limits<scalar>::quiet_NaN()};

    // The apex: the first highest ring (the innermost rings hold few
    // particles, so a pile may dip at the axis)
    label apex = 0;
    forAll(h, ring)
    {
        if (h[ring] > s.height)
        {
            s.height = h[ring];
            apex = ring;
        }
    }

    const scalar hBase = baseHeight_ > 0 ? baseHeight_ : 1.5*dMax;
    label nBase = apex;
    while (nBase < h.size() && h[nBase] > hBase) ++nBase;

    // Where the profile crosses hBase, linear between the centres of the
    // last ring above it and the next: rings of a cluster are coarse
    s.baseRadius = nBase*binWidth_;
    if (nBase > apex && nBase < h.size())
    {
        const scalar above = h[nBase - 1], below = h[nBase];
        s.baseRadius =
            (nBase - 0.5 + (above - hBase)/(above - below))*binWidth_;
    }

    // Least squares h = a + b r over the flank: rings outward of the apex
    scalar n = 0, sr = 0, sh = 0, srr = 0, srh = 0;
    for (label ring = apex + 1; ring < nBase; ++ring)
    {
        if
        (
            h[ring] >= flank_.x()*s.height
         && h[ring] <= flank_.y()*s.height
        )
        {
            const scalar r = (ring + 0.5)*binWidth_;
            n += 1;
            sr += r;
            sh += h[ring];
            srr += r*r;
            srh += r*h[ring];
        }
    }
    const scalar det = n*srr - sr*sr;
    if (n >= 2 && det > 0)
    {
        const scalar slope = (n*srh - sr*sh)/det;
        s.angle = radToDeg(atan(-slope));
    }
    return s;
}


template<class CloudType>
Foam::scalar Foam::PileProfile<CloudType>::heightAt
(
    const scalarList& h,
    const scalar r
) const
{
    if (h.size() < 2)
    {
        return h.empty() ? 0 : h[0];
    }
    // Ring k's centre is at (k + 1/2) binWidth
    const scalar at = r/binWidth_ - 0.5;
    const label k = min(max(label(std::floor(at)), 0), h.size() - 2);
    const scalar f = at - k;
    return (1 - f)*h[k] + f*h[k + 1];
}


template<class CloudType>
Foam::scalar Foam::PileProfile<CloudType>::upperSlopeAngle
(
    const scalarList& h
) const
{
    const scalar rise =
        heightAt(h, upperSlope_.x()) - heightAt(h, upperSlope_.y());
    return radToDeg(std::atan2(rise, upperSlope_.y() - upperSlope_.x()));
}


template<class CloudType>
void Foam::PileProfile<CloudType>::openFile()
{
    if (!Pstream::master() || filePtr_.valid())
    {
        return;
    }

    filePtr_ = startTimeFile(*this, "pileProfile.dat", 8);
    OFstream& os = filePtr_();
    os  << "# pileProfile of cloud " << this->owner().name()
        << ": axis " << axis_ << ", rings of " << binWidth_ << " m to "
        << radius_ << " m, " << nSectors_ << " sectors, flank fit between "
        << flank_.x() << " and " << flank_.y() << " of the height";
    if (maxSpeed_ > 0)
    {
        os  << ", particles slower than " << maxSpeed_ << " m/s";
    }
    if (slumpFrom_ >= 0)
    {
        os  << "; slump test, the mould lifted at " << slumpFrom_ << " s";
    }
    os  << nl
        << "# t particles height_m baseRadius_m angleOfRepose_deg";
    if (slumpFrom_ >= 0)
    {
        os  << " slump_m spread_m";
    }
    if (runOut_ > 0)
    {
        os  << " runOut" << 100*runOut_ << "_m";
    }
    if (flankRadius_ > 0)
    {
        os  << " flankHeight_m";
    }
    if (upperSlope_.x() >= 0)
    {
        os  << " upperSlope_deg";
    }
    os  << nl;
}


template<class CloudType>
void Foam::PileProfile<CloudType>::write()
{
    label nParticles = 0;
    scalar dMax = 0;
    const scalarList h(profile(nParticles, dMax));

    if (Pstream::master())
    {
        const fileName dir = this->writeTimeDir();
        mkDir(dir);
        OFstream os(dir/"profile.dat");
        os.precision(8);
        os  << "# pile surface height against radius, time "
            << this->owner().time().timeName() << nl
            << "# r_m h_m" << nl;
        forAll(h, ring)
        {
            os  << (ring + 0.5)*binWidth_ << ' ' << h[ring] << nl;
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::PileProfile<CloudType>::PileProfile
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
    axis_(this->coeffDict().template get<point>("axis")),
    radius_(this->coeffDict().template get<scalar>("radius")),
    binWidth_(this->coeffDict().template get<scalar>("binWidth")),
    nSectors_(this->coeffDict().template getOrDefault<label>("nSectors", 8)),
    flank_
    (
        this->coeffDict().template getOrDefault<Vector2D<scalar>>
        (
            "flank",
            Vector2D<scalar>(0.2, 0.8)
        )
    ),
    baseHeight_
    (
        this->coeffDict().template getOrDefault<scalar>("baseHeight", -1)
    ),
    maxSpeed_(this->coeffDict().template getOrDefault<scalar>("maxSpeed", -1)),
    interval_(this->coeffDict().template getOrDefault<label>("interval", 100)),
    stepsSinceLine_(0),
    slumpFrom_
    (
        this->coeffDict().template getOrDefault<scalar>("slumpFrom", -1)
    ),
    initialHeight_(this->template getModelProperty<scalar>("initialHeight", -1)),
    runOut_(this->coeffDict().template getOrDefault<scalar>("runOut", -1)),
    flankRadius_
    (
        this->coeffDict().template getOrDefault<scalar>("flankRadius", -1)
    ),
    upperSlope_
    (
        this->coeffDict().template getOrDefault<Vector2D<scalar>>
        (
            "upperSlope",
            Vector2D<scalar>(-1, -1)
        )
    ),
    filePtr_()
{
    checkCoeffs();
}


template<class CloudType>
Foam::PileProfile<CloudType>::PileProfile(const PileProfile<CloudType>& pp)
:
    CloudFunctionObject<CloudType>(pp),
    axis_(pp.axis_),
    radius_(pp.radius_),
    binWidth_(pp.binWidth_),
    nSectors_(pp.nSectors_),
    flank_(pp.flank_),
    baseHeight_(pp.baseHeight_),
    maxSpeed_(pp.maxSpeed_),
    interval_(pp.interval_),
    stepsSinceLine_(0),
    slumpFrom_(pp.slumpFrom_),
    initialHeight_(pp.initialHeight_),
    runOut_(pp.runOut_),
    flankRadius_(pp.flankRadius_),
    upperSlope_(pp.upperSlope_),
    filePtr_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::PileProfile<CloudType>::postEvolve()
{
    const Time& time = this->owner().time();
    const bool last =
        time.value() + 0.5*time.deltaTValue() >= time.endTime().value();

    // The slump test's initial height: the filled mould as it lifts
    const bool slumpStarts =
        slumpFrom_ >= 0 && initialHeight_ < 0
     && time.value() + 0.5*time.deltaTValue() >= slumpFrom_;

    if (++stepsSinceLine_ >= interval_ || last || slumpStarts)
    {
        stepsSinceLine_ = 0;

        label nParticles = 0;
        scalar dMax = 0;
        const scalarList h(profile(nParticles, dMax));
        const pileShape s(shape(h, nParticles, dMax));
        const scalar runOut = runOut_ > 0 ? runOutRadius() : 0;
        const scalar flank = flankRadius_ > 0 ? heightAt(h, flankRadius_) : 0;
        const bool hasUpperSlope = upperSlope_.x() >= 0;
        const scalar upperSlope = hasUpperSlope ? upperSlopeAngle(h) : 0;

        if (slumpStarts)
        {
            initialHeight_ = s.height;
            this->setModelProperty("initialHeight", initialHeight_);
        }
        const bool slumping = slumpFrom_ >= 0 && initialHeight_ >= 0;

        Info<< "pileProfile: t = " << time.value() << " s, particles = "
            << s.particles << ", height = " << s.height
            << " m, base radius = " << s.baseRadius
            << " m, angle of repose = " << s.angle << " deg";
        if (slumping)
        {
            Info<< ", slump = " << initialHeight_ - s.height
                << " m, spread = " << 2*s.baseRadius << " m";
        }
        if (runOut_ > 0)
        {
            Info<< ", run-out (" << 100*runOut_ << " % of the mass) = "
                << runOut << " m";
        }
        if (flankRadius_ > 0)
        {
            Info<< ", flank height at " << flankRadius_ << " m = " << flank
                << " m";
        }
        if (hasUpperSlope)
        {
            Info<< ", upper slope (" << upperSlope_.x() << " to "
                << upperSlope_.y() << " m) = " << upperSlope << " deg";
        }
        Info<< endl;

        if (Pstream::master())
        {
            openFile();
            OFstream& os = filePtr_();
            os  << time.value() << ' ' << s.particles << ' ' << s.height
                << ' ' << s.baseRadius << ' ' << s.angle;
            if (slumpFrom_ >= 0)
            {
                os  << ' ' << (slumping ? initialHeight_ - s.height : 0)
                    << ' ' << 2*s.baseRadius;
            }
            if (runOut_ > 0)
            {
                os  << ' ' << runOut;
            }
            if (flankRadius_ > 0)
            {
                os  << ' ' << flank;
            }
            if (hasUpperSlope)
            {
                os  << ' ' << upperSlope;
            }
            os  << nl;
            os.flush();
        }
    }

    CloudFunctionObject<CloudType>::postEvolve();
}


// ************************************************************************* //
