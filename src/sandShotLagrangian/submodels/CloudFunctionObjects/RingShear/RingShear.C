/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "RingShear.H"
#include "Pstream.H"
#include "startTimeFile.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::RingShear<CloudType>::checkCoeffs() const
{
    const dictionary& dict = this->coeffDict();
    auto bad = [&dict](const word& key, const string& why)
    {
        FatalIOErrorInFunction(dict)
            << "Entry " << key << " in " << dict.name() << ' ' << why.c_str()
            << nl << exit(FatalIOError);
    };

    if (innerRadius_ < 0) bad("innerRadius", "must not be negative");
    if (outerRadius_ <= innerRadius_)
    {
        bad("outerRadius", "must be larger than innerRadius");
    }
    if (stages_.empty()) bad("stages", "must list at least one (start end)");
    forAll(stages_, i)
    {
        if (stages_[i].y() <= stages_[i].x())
        {
            bad("stages", "must be windows (start end) with end > start");
        }
    }
    forAll(failure_, i)
    {
        if (failure_[i].y() <= failure_[i].x())
        {
            bad("failure", "must be windows (start end) with end > start");
        }
    }
    if (failure_.size() && failureBlock_ <= 0)
    {
        bad("failureBlock", "must be positive");
    }
    if (interval_ < 1) bad("interval", "must be at least 1");
    if (steadyLidTravel_ < 0)
    {
        bad("steadyLidTravel", "must not be negative");
    }
}


template<class CloudType>
void Foam::RingShear<CloudType>::checkSteady() const
{
    if (steadyLidTravel_ <= 0)
    {
        return;
    }
    forAll(stages_, i)
    {
        // Either way is unsteady: a sample that sinks is still compacting,
        // one that rises still dilating (a cohesive sand loosening to its
        // steady density)
        const scalar travel = lidTravel(i);
        if (stageSteps_[i] > 0 && mag(travel) > steadyLidTravel_)
        {
            WarningInFunction
                << "ringShear " << this->modelName() << ": the lid "
                << (travel > 0 ? "sank " : "rose ") << mag(travel)
                << " m over stage " << i
                << " (" << stages_[i].x() << ' ' << stages_[i].y()
                << "), more than steadyLidTravel " << steadyLidTravel_
                << " m: the sand was still "
                << (travel > 0 ? "compacting" : "dilating")
                << ", not in steady flow;"
                << " lengthen the shear before the stage" << endl;
        }
    }
}


template<class CloudType>
void Foam::RingShear<CloudType>::addToFailure
(
    const scalar t,
    const scalar sigma,
    const scalar tau
)
{
    forAll(failure_, i)
    {
        const scalar t0 = failure_[i].x(), t1 = failure_[i].y();
        if (t <= t0)
        {
            continue;
        }
        // The block of this step; a step past the window closes its last
        const scalar block =
            t > t1 ? -1 : std::ceil((t - t0)/failureBlock_ - 1e-9) - 1;
        if (blockSteps_[i] > 0 && block != blockIndex_[i])
        {
            const scalar meanTau = blockTauSum_[i]/blockSteps_[i];
            if (meanTau > peakTau_[i])
            {
                peakTau_[i] = meanTau;
                peakSigma_[i] = blockSigmaSum_[i]/blockSteps_[i];
                peakTime_[i] =
                    min(t0 + (blockIndex_[i] + 1)*failureBlock_, t1);
            }
            blockSigmaSum_[i] = blockTauSum_[i] = blockSteps_[i] = 0;
        }
        if (block >= 0)
        {
            blockIndex_[i] = block;
            blockSigmaSum_[i] += sigma;
            blockTauSum_[i] += tau;
            blockSteps_[i] += 1;
        }
    }
}


template<class CloudType>
void Foam::RingShear<CloudType>::findLid()
{
    if (walls_)
    {
        return;
    }

    auto& functions = this->owner().functions();
    label self = -1, found = -1;
    forAll(functions, i)
    {
        if (&functions[i] == this) self = i;
        if
        (
            functions[i].modelName() == wallsName_
         && dynamic_cast<AnalyticWalls<CloudType>*>(&functions[i])
        )
        {
            found = i;
        }
    }
    if (found < 0 || found > self)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "Entry walls " << wallsName_ << " in "
            << this->coeffDict().name() << " must name an analyticWalls "
            << "cloud function object listed before " << this->modelName()
            << nl << exit(FatalIOError);
    }
    walls_ = dynamic_cast<AnalyticWalls<CloudType>*>(&functions[found]);
    lid_ = walls_->wallIndex(lidName_, this->coeffDict());
}


template<class CloudType>
void Foam::RingShear<CloudType>::writeYieldLocus() const
{
    // Least squares tau = c + sigma tan(phi) over the failure points, or
    // without failure windows over the stages' steady means
    DynamicList<scalar> sigma, tau;
    DynamicList<label> point;
    const bool toFailure = failure_.size();
    const label nPoints = toFailure ? failure_.size() : stages_.size();
    for (label i = 0; i < nPoints; ++i)
    {
        if (toFailure && peakTau_[i] >= 0)
        {
            sigma.append(peakSigma_[i]);
            tau.append(peakTau_[i]);
            point.append(i);
        }
        else if (!toFailure && stageSteps_[i] > 0)
        {
            sigma.append(sigmaSum_[i]/stageSteps_[i]);
            tau.append(tauSum_[i]/stageSteps_[i]);
            point.append(i);
        }
    }

    scalar n = sigma.size(), sx = 0, sy = 0, sxx = 0, sxy = 0;
    forAll(sigma, i)
    {
        sx += sigma[i];
        sy += tau[i];
        sxx += sqr(sigma[i]);
        sxy += sigma[i]*tau[i];
    }
    const scalar det = n*sxx - sqr(sx);
    scalar phi = std::numeric_limits<scalar>::quiet_NaN();
    scalar c = phi;
    if (n >= 2 && det > 0)
    {
        const scalar slope = (n*sxy - sx*sy)/det;
        c = (sy - slope*sx)/n;
        phi = radToDeg(atan(slope));
    }

    if (toFailure)
    {
        forAll(point, k)
        {
            const label i = point[k];
            const Vector2D<scalar>& w = failure_[i];
            if (peakTime_[i] > w.y() - 0.5*failureBlock_)
            {
                WarningInFunction
                    << "ringShear " << this->modelName() << ": the shear "
                    << "stress of failure window " << i << " (" << w.x()
                    << ' ' << w.y() << ") was still rising at its end: the "
                    << "sand had not failed; lengthen the window" << endl;
            }
        }
    }

    if (toFailure)
    {
        // A Schulze test's pre-shears reach one steady state: their
        // spread says how far they did
        DynamicList<scalar> pre;
        forAll(stages_, i)
        {
            if (stageSteps_[i] > 0) pre.append(tauSum_[i]/stageSteps_[i]);
        }
        if (pre.size())
        {
            Info<< "ringShear: pre-shear tau " << pre << " Pa, spread "
                << 100*(max(pre) - min(pre))/average(pre)
                << " % of their mean" << endl;
        }
    }
    const word kind(toFailure ? "failure points" : "stages");
    Info<< "ringShear: yield locus from " << sigma.size() << ' ' << kind
        << ": sigma " << sigma << " Pa, tau " << tau
        << " Pa; friction angle = " << phi << " deg, cohesion = " << c
        << " Pa" << endl;

    if (!Pstream::master())
    {
        return;
    }
    autoPtr<OFstream> file = startTimeFile(*this, "yieldLocus.dat", 8);
    OFstream& os = file();
    os  << "# ringShear " << this->modelName() << ": "
        << (toFailure
            ? "peak shear stress of each shear to failure"
            : "steady shear stress of each stage")
        << " and the yield locus tau = c + sigma tan(phi)" << nl
        << "# frictionAngle_deg " << phi << nl
        << "# cohesion_Pa " << c << nl
        << (toFailure
            ? "# point start_s end_s sigma_Pa tau_Pa peak_s"
            : "# stage start_s end_s sigma_Pa tau_Pa lidTravel_m") << nl;
    forAll(point, k)
    {
        const label i = point[k];
        const Vector2D<scalar>& w = toFailure ? failure_[i] : stages_[i];
        os  << i << ' ' << w.x() << ' ' << w.y() << ' ' << sigma[k] << ' '
            << tau[k];
        os  << ' ' << (toFailure ? peakTime_[i] : lidTravel(i)) << nl;
    }

    if (toFailure)
    {
        autoPtr<OFstream> pre = startTimeFile(*this, "preShear.dat", 8);
        pre()
            << "# ringShear " << this->modelName() << ": steady shear "
            << "stress of each pre-shear stage" << nl
            << "# stage start_s end_s sigma_Pa tau_Pa lidTravel_m" << nl;
        forAll(stages_, i)
        {
            if (stageSteps_[i] > 0)
            {
                pre()
                    << i << ' ' << stages_[i].x() << ' ' << stages_[i].y()
                    << ' ' << sigmaSum_[i]/stageSteps_[i] << ' '
                    << tauSum_[i]/stageSteps_[i] << ' ' << lidTravel(i) << nl;
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::RingShear<CloudType>::RingShear
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
    wallsName_(this->coeffDict().template get<word>("walls")),
    lidName_(this->coeffDict().template get<word>("lid")),
    innerRadius_(this->coeffDict().template get<scalar>("innerRadius")),
    outerRadius_(this->coeffDict().template get<scalar>("outerRadius")),
    stages_
    (
        this->coeffDict().template get<List<Vector2D<scalar>>>("stages")
    ),
    failure_
    (
        this->coeffDict().template getOrDefault<List<Vector2D<scalar>>>
        (
            "failure",
            List<Vector2D<scalar>>()
        )
    ),
    failureBlock_
    (
        failure_.size()
      ? this->coeffDict().template get<scalar>("failureBlock")
      : 0
    ),
    steadyLidTravel_
    (
        this->coeffDict().template getOrDefault<scalar>("steadyLidTravel", 0)
    ),
    interval_(this->coeffDict().template getOrDefault<label>("interval", 10)),
    stepsSinceLine_(0),
    sigmaSum_(stages_.size(), Zero),
    tauSum_(stages_.size(), Zero),
    stageSteps_(stages_.size(), Zero),
    lidStart_(stages_.size(), Zero),
    lidEnd_(stages_.size(), Zero),
    blockSigmaSum_(failure_.size(), Zero),
    blockTauSum_(failure_.size(), Zero),
    blockSteps_(failure_.size(), Zero),
    blockIndex_(failure_.size(), scalar(-1)),
    peakSigma_(failure_.size(), Zero),
    peakTau_(failure_.size(), scalar(-1)),
    peakTime_(failure_.size(), Zero),
    walls_(nullptr),
    lid_(-1),
    filePtr_()
{
    checkCoeffs();
    this->getModelProperty("sigmaSum", sigmaSum_);
    this->getModelProperty("tauSum", tauSum_);
    this->getModelProperty("stageSteps", stageSteps_);
    if (sigmaSum_.size() != stages_.size())
    {
        // The stages changed since the run was written: start them afresh
        sigmaSum_ = scalarList(stages_.size(), Zero);
        tauSum_ = scalarList(stages_.size(), Zero);
        stageSteps_ = scalarList(stages_.size(), Zero);
    }
    auto readLid = [this](const word& key, scalarList& lid)
    {
        scalarList stored;
        this->getModelProperty(key, stored);
        forAll(lid, i)
        {
            // A run written without them: a stage begun has no travel
            lid[i] =
                stored.size() == lid.size() ? stored[i]
              : stageSteps_[i] > 0 ? std::numeric_limits<scalar>::quiet_NaN()
              : 0;
        }
    };
    readLid("lidStart", lidStart_);
    readLid("lidEnd", lidEnd_);
    const wordList failureState
    ({
        "blockSigmaSum", "blockTauSum", "blockSteps", "blockIndex",
        "peakSigma", "peakTau", "peakTime"
    });
    scalarList* failureLists[] =
    {
        &blockSigmaSum_, &blockTauSum_, &blockSteps_, &blockIndex_,
        &peakSigma_, &peakTau_, &peakTime_
    };
    forAll(failureState, k)
    {
        scalarList stored;
        this->getModelProperty(failureState[k], stored);
        // Kept only if the windows are the run's own
        if (stored.size() == failure_.size())
        {
            *failureLists[k] = stored;
        }
    }
}


template<class CloudType>
Foam::RingShear<CloudType>::RingShear(const RingShear<CloudType>& rs)
:
    CloudFunctionObject<CloudType>(rs),
    wallsName_(rs.wallsName_),
    lidName_(rs.lidName_),
    innerRadius_(rs.innerRadius_),
    outerRadius_(rs.outerRadius_),
    stages_(rs.stages_),
    failure_(rs.failure_),
    failureBlock_(rs.failureBlock_),
    steadyLidTravel_(rs.steadyLidTravel_),
    interval_(rs.interval_),
    stepsSinceLine_(0),
    sigmaSum_(rs.sigmaSum_),
    tauSum_(rs.tauSum_),
    stageSteps_(rs.stageSteps_),
    lidStart_(rs.lidStart_),
    lidEnd_(rs.lidEnd_),
    blockSigmaSum_(rs.blockSigmaSum_),
    blockTauSum_(rs.blockTauSum_),
    blockSteps_(rs.blockSteps_),
    blockIndex_(rs.blockIndex_),
    peakSigma_(rs.peakSigma_),
    peakTau_(rs.peakTau_),
    peakTime_(rs.peakTime_),
    walls_(nullptr),
    lid_(-1),
    filePtr_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::RingShear<CloudType>::postEvolve()
{
    findLid();

    const Time& time = this->owner().time();
    const scalar t = time.value();
    const bool last = t + 0.5*time.deltaTValue() >= time.endTime().value();

    const typename AnalyticWalls<CloudType>::wallLoads& l =
        walls_->stepLoads(lid_);
    const scalar pi = constant::mathematical::pi;
    const scalar sigma =
        l.load/(pi*(sqr(outerRadius_) - sqr(innerRadius_)));
    const scalar tau =
        3*mag(l.torque)/(2*pi*(pow3(outerRadius_) - pow3(innerRadius_)));

    // The lid's displacement along its normal, into the sample
    const scalar lid = walls_->walls()[lid_].displacement(t);
    forAll(stages_, i)
    {
        if (t > stages_[i].x() && t <= stages_[i].y())
        {
            if (stageSteps_[i] == 0)
            {
                lidStart_[i] = lid;
            }
            lidEnd_[i] = lid;
            sigmaSum_[i] += sigma;
            tauSum_[i] += tau;
            stageSteps_[i] += 1;
        }
    }
    this->setModelProperty("sigmaSum", sigmaSum_);
    this->setModelProperty("tauSum", tauSum_);
    this->setModelProperty("stageSteps", stageSteps_);
    this->setModelProperty("lidStart", lidStart_);
    this->setModelProperty("lidEnd", lidEnd_);
    if (failure_.size())
    {
        addToFailure(t, sigma, tau);
        if (last)
        {
            // The run ends: close the blocks still open
            addToFailure(VGREAT, 0, 0);
        }
        this->setModelProperty("blockSigmaSum", blockSigmaSum_);
        this->setModelProperty("blockTauSum", blockTauSum_);
        this->setModelProperty("blockSteps", blockSteps_);
        this->setModelProperty("blockIndex", blockIndex_);
        this->setModelProperty("peakSigma", peakSigma_);
        this->setModelProperty("peakTau", peakTau_);
        this->setModelProperty("peakTime", peakTime_);
    }

    if (++stepsSinceLine_ >= interval_ || last)
    {
        stepsSinceLine_ = 0;
        if (Pstream::master())
        {
            if (!filePtr_.valid())
            {
                filePtr_ = startTimeFile(*this, "ringShear.dat", 8);
                filePtr_()
                    << "# ringShear " << this->modelName() << ": lid "
                    << lidName_ << " of " << wallsName_ << ", annulus "
                    << innerRadius_ << " to " << outerRadius_ << " m" << nl
                    << "# t sigma_Pa tau_Pa" << nl;
            }
            filePtr_() << t << ' ' << sigma << ' ' << tau << nl;
            filePtr_().flush();
        }
    }

    if (last)
    {
        checkSteady();
        writeYieldLocus();
    }

    CloudFunctionObject<CloudType>::postEvolve();
}


// ************************************************************************* //
