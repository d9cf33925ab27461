/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "GreenSandFast.H"
#include "greenSandContact.H"
#include "contactLawConversion.H"
#include "wallPolyPatch.H"
#include "cyclicPolyPatch.H"
#include "subCycleTime.H"
#include "ListOps.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::GreenSandFast<CloudType>::GreenSandFast
(
    const dictionary& dict,
    CloudType& owner
)
:
    CollisionModel<CloudType>(dict, owner, typeName),
    pair_(this->coeffDict(), owner),
    wall_(this->coeffDict(), owner),
    maxInteractionDistance_
    (
        this->coeffDict().template get<scalar>("maxInteractionDistance")
    ),
    skin_
    (
        this->coeffDict().template getOrDefault<scalar>("skin", 0.25)
       *maxInteractionDistance_
    ),
    partialRebuild_
    (
        this->coeffDict().getOrDefault("partialRebuild", false)
    ),
    checkNeighbourList_
    (
        this->coeffDict().getOrDefault("checkNeighbourList", false)
    ),
    skipFacesBehindFlatSites_
    (
        this->coeffDict().getOrDefault("skipFacesBehindFlatSites", true)
    ),
    facesBehindFlatSites_(0),
    facesClearOfBoundary_(0),
    skipWallsOutOfReach_
    (
        this->coeffDict().getOrDefault("skipWallsOutOfReach", true)
    ),
    analyticEvaluated_(0),
    analyticAll_(0),
    wallBinSize_(0),
    wallBinOrigin_(Zero),
    wallBinsX_(0),
    wallBinsY_(0),
    wallBinsZ_(0),
    wallBinRun_(0),
    wallBinsBuilt_(false),
    nReal_(0),
    uniformPairs_(false),
    analyticInReachCount_(0),
    analyticReachRebuilds_(-1),
    analyticReachRenumberings_(-1),
    listBuilt_(false),
    pairRecordsHeld_(true),
    mixedBuilds_(false),
    rebuilds_(0),
    partialRebuilds_(0),
    crossedHistories_(0),
    renumberings_(0),
    steps_(0),
    tetTransforms_
    (
        owner.mesh(),
        this->coeffDict().getOrDefault("keepTetTransforms", true)
    )
{
    const dictionary& coeffs = this->coeffDict();

    if (maxInteractionDistance_ <= 0)
    {
        FatalIOErrorInFunction(coeffs)
            << "maxInteractionDistance = " << maxInteractionDistance_
            << " in dictionary " << coeffs.name() << " must be positive"
            << " (the largest particle diameter)" << nl
            << exit(FatalIOError);
    }
    if (skin_ <= 0 || skin_ > maxInteractionDistance_)
    {
        FatalIOErrorInFunction(coeffs)
            << "skin = " << skin_/maxInteractionDistance_
            << " in dictionary " << coeffs.name() << " must be in (0, 1]"
            << " (a fraction of maxInteractionDistance)" << nl
            << exit(FatalIOError);
    }
    if
    (
        coeffs.subDict(pair_.type() + "Coeffs").found("forceRampTime")
    )
    {
        FatalIOErrorInFunction(coeffs)
            << "forceRampTime in " << coeffs.name() << '.'
            << pair_.type() << "Coeffs is not supported by " << typeName
            << " (use pairCollision)" << nl << exit(FatalIOError);
    }
}


template<class CloudType>
Foam::GreenSandFast<CloudType>::GreenSandFast
(
    const GreenSandFast<CloudType>& cm
)
:
    CollisionModel<CloudType>(cm),
    pair_(cm.pair_),
    wall_(cm.wall_),
    wallBinRun_(0),
    tetTransforms_(cm.owner().mesh(), false)
{
    NotImplemented;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::GreenSandFast<CloudType>::nSubCycles() const
{
    return pair_.nSubCycles();
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::collide()
{
    FatalErrorInFunction
        << typeName << " moves the particles itself, once per fluid step;"
        << " it needs the cloud of sandShotFoam (sandShotCloud), which"
        << " calls its advance(). Use pairCollision with this solver."
        << nl << exit(FatalError);
}


template<class CloudType>
template<class TrackCloudType>
bool Foam::GreenSandFast<CloudType>::gather
(
    TrackCloudType& cloud,
    typename parcelType::trackingData& td,
    const scalar deltaT,
    scalar& minRayleighTime
)
{
    using contactLaw::vec3;

    // The last step's list holds for the same particles in the
    // same order (its images and their entries stay; a sub-step's drift check
    // rebuilds it when one has moved half the skin since it was built)
    parcels_.clear();
    bool sameParticles = listBuilt_;
    for (parcelType& p : cloud)
    {
        const label i = label(parcels_.size());
        sameParticles =
            sameParticles
         && i < nReal_
         && p.origId() == origId_[i]
         && p.origProc() == origProc_[i];
        parcels_.push_back(&p);
    }
    const label n = label(parcels_.size());
    sameParticles = sameParticles && n == nReal_;
    if (Pstream::parRun())
    {
        // The lent images are one list for all
        sameParticles = rankReductions::all(sameParticles);
    }
    if (!sameParticles)
    {
        lastOrigProc_.swap(origProc_);
        lastOrigId_.swap(origId_);
        resizeEntries(n);
        identity_.assign(n, -1);
    }
    nReal_ = n;
    x0_.resize(n);
    held_.assign(n, 0);
    coupled_ = cloud.solution().coupled();
    aAir_.resize(n); bCoupled_.resize(n);
    // The air's momentum and what it is summed from: a coupled run's only
    // (56 bytes a particle)
    const label nCoupled = coupled_ ? n : 0;
    aNonCoupled_.resize(nCoupled); dUTrans_.resize(nCoupled);
    massEff_.resize(nCoupled);
    wallTouched_.assign(n, 0);

    const auto& forces = cloud.forces();
    minRayleighTime = VGREAT;
    scalar lastD = -1, lastRho = -1;
    for (label i = 0; i < n; ++i)
    {
        parcelType& p = *parcels_[i];
        if (p.d() != lastD || p.rho() != lastRho)
        {
            // A square root and two divisions: once for each run of equal
            // sizes and densities (all of a one-size shot)
            lastD = p.d();
            lastRho = p.rho();
            minRayleighTime = min(minRayleighTime, pair_.rayleighTime(p));
        }
        x_[i] = toContact(p.position());
        x0_[i] = x_[i];
        U_[i] = toContact(p.U());
        L_[i] = toContact(p.angularMomentum());
        F_[i] = toContact(p.f());
        T_[i] = toContact(p.torque());
        r_[i] = 0.5*p.d();
        m_[i] = p.mass();
        invI_[i] = 1/p.momentOfInertia();
        origProc_[i] = p.origProc();
        origId_[i] = p.origId();
        if (!p.active())
        {
            held_[i] = 1;
            U_[i] = vec3();
            L_[i] = vec3();
        }

        if (p.d() > maxInteractionDistance_*(1 + 1e-9))
        {
            FatalIOErrorInFunction(this->coeffDict())
                << "A particle of diameter " << p.d() << " m is larger than"
                << " maxInteractionDistance = " << maxInteractionDistance_
                << " m in " << this->coeffDict().name() << nl
                << exit(FatalIOError);
        }

        // The air's force at the start of the step, held over it
        p.setCellValues(cloud, td);
        const scalar Re = p.Re(td);
        const forceSuSp Fcp =
            forces.calcCoupled(p, td, deltaT, m_[i], Re, td.muc());
        const forceSuSp Fncp =
            forces.calcNonCoupled(p, td, deltaT, m_[i], Re, td.muc());
        const scalar massEff = forces.massEff(p, td, m_[i]);
        const vector aNonCoupled = Fncp.Su()/massEff;
        bCoupled_[i] = Fcp.Sp()/massEff;
        aAir_[i] = (Fcp.Sp()*td.Uc() + Fcp.Su())/massEff + aNonCoupled;
        if (coupled_)
        {
            massEff_[i] = massEff;
            aNonCoupled_[i] = aNonCoupled;
            dUTrans_[i] = Zero;
        }
    }

    return sameParticles;
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::subStep
(
    const integrationScheme& integrator,
    const scalar t,
    const scalar h,
    const label s,
    const label nSub
)
{
    using contactLaw::vec3;

    const label n = nReal_;
    const double halfSkinSqr = 0.25*skin_*skin_;

    double maxMoveSqr = 0;
    for (label i = 0; i < n; ++i)
    {
        if (held_[i])
        {
            // At rest, but the air still drags on it and loses that
            // momentum, as on the pairCollision path
            if (coupled_)
            {
                const vector dU =
                    velocityDelta(integrator, vector::zero, h, i);
                dUTrans_[i] -= massEff_[i]*(dU - aNonCoupled_[i]*h);
            }
            continue;
        }
        const double halfKick = 0.5*h/m_[i];
        U_[i] = U_[i] + halfKick*F_[i];
        L_[i] = L_[i] + 0.5*h*T_[i];

        const vector dU = velocityDelta(integrator, toFoam(U_[i]), h, i);
        if (coupled_)
        {
            dUTrans_[i] -= massEff_[i]*(dU - aNonCoupled_[i]*h);
        }
        U_[i] = U_[i] + toContact(dU);

        x_[i] = x_[i] + h*U_[i];
        const vec3 moved = x_[i] - xBuild_[i];
        maxMoveSqr = std::max(maxMoveSqr, dot(moved, moved));
    }

    if (Pstream::parRun())
    {
        // One list for all: the lent images change at a rebuild
        maxMoveSqr = rankReductions::max(maxMoveSqr);
    }
    if (partialRebuild_ && !Pstream::parRun() && cyclicPoint_.empty())
    {
        // A pair not listed was last searched when the later of its two
        // rows was built; since then that particle has moved at most the
        // largest move D, the other D and, had its row been kept at a
        // partial rebuild, also the fifth of the skin it may have moved
        // by then. So: rebuilt at half the skin while all rows are of one
        // build (2 D <= skin), at 0.4 once some are kept (2 D + skin/5 <=
        // skin), the rows of those moved a fifth renewed; a quarter of
        // the particles or more: the whole list, whose one search is then
        // cheaper than the rows' copy and search
        const double limit = mixedBuilds_ ? 0.4 : 0.5;
        if (maxMoveSqr > sqr(limit*skin_))
        {
            const double moverSqr = sqr(0.2*skin_);
            movers_.clear();
            for (label i = 0; i < n; ++i)
            {
                const vec3 moved = x_[i] - xBuild_[i];
                if (dot(moved, moved) > moverSqr)
                {
                    movers_.push_back(i);
                }
            }
            if (4*label(movers_.size()) > n)
            {
                buildNeighbours(historySource::subStep);
            }
            else
            {
                rebuildMoved();
            }
        }
    }
    else if (maxMoveSqr > halfSkinSqr)
    {
        buildNeighbours(historySource::subStep);
    }
    else
    {
        moveGhosts();
        updateHalo();
    }
    if (checkNeighbourList_)
    {
        checkList();
    }

    contactForces(t, h, s, s == nSub);

    for (label i = 0; i < n; ++i)
    {
        if (held_[i])
        {
            continue;
        }
        U_[i] = U_[i] + (0.5*h/m_[i])*F_[i];
        L_[i] = L_[i] + 0.5*h*T_[i];
    }
}


template<class CloudType>
template<class TrackCloudType>
void Foam::GreenSandFast<CloudType>::scatter
(
    TrackCloudType& cloud,
    const scalar deltaT
)
{
    const label n = nReal_;
    // The air's momentum into the cell of the start of the step (summed,
    // and its arrays sized, only when gather found the air coupled)
    for (label i = 0; i < n; ++i)
    {
        parcelType& p = *parcels_[i];
        p.angularMomentum() = toFoam(L_[i]);
        p.f() = toFoam(F_[i]);
        p.torque() = toFoam(T_[i]);

        if (coupled_)
        {
            cloud.UTrans()[p.cell()] += p.nParticle()*dUTrans_[i];
            cloud.UCoeff()[p.cell()] +=
                p.nParticle()*bCoupled_[i]*massEff_[i]*deltaT;
        }

        // Tracked once, at the velocity that lands it where the arrays have
        // it; its own velocity is given back after
        p.U() = toFoam((1.0/deltaT)*(x_[i] - x0_[i]));
    }
}


template<class CloudType>
template<class TrackCloudType>
void Foam::GreenSandFast<CloudType>::track
(
    TrackCloudType& cloud,
    typename parcelType::trackingData& td,
    const scalar deltaT
)
{
    // Only to where the arrays have them: the air's forces are in the
    // velocity already, and each parcel's own velocity is given back after
    // (PositionTrackingCloud: the move without the force update)
    td.part() = parcelType::trackingData::tpLinearTrack;
    if (this->owner().mesh().topoChanging())
    {
        tetTransforms_.reset();
    }
    PositionTrackingCloud<TrackCloudType> tracking
    (
        cloud, parcels_, x0_, origProc_, origId_, tetTransforms_, deltaT
    );
    Cloud<parcelType>& base = cloud;
    base.move(tracking, td, deltaT);
}


template<class CloudType>
template<class TrackCloudType>
void Foam::GreenSandFast<CloudType>::restoreVelocities(TrackCloudType& cloud)
{
    const label n = nReal_;

    // Its own velocity back to each parcel. Those still here come in the
    // order they were gathered (Cloud::move deletes in place and appends
    // the arrivals), so a walk finds them; should the order ever differ,
    // a search by (origProc, origId) does. One that has changed processor
    // finds its velocity in what the others could not give back
    std::vector<char> given(n, 0);
    std::unordered_map<uint64_t, label> byKey;
    DynamicList<parcelType*> arrived;
    label next = 0;
    for (parcelType& p : cloud)
    {
        while (next < n && parcels_[next] != &p)
        {
            ++next;
        }
        label i = -1;
        if
        (
            next < n
         && origId_[next] == p.origId() && origProc_[next] == p.origProc()
        )
        {
            i = next++;
        }
        else
        {
            if (byKey.empty())
            {
                for (label q = 0; q < n; ++q)
                {
                    byKey[identityKey(origProc_[q], origId_[q])] = q;
                }
            }
            const auto iter = byKey.find(identityKey(p.origProc(), p.origId()));
            if (iter != byKey.end() && !given[iter->second])
            {
                i = iter->second;
            }
        }
        if (i >= 0)
        {
            p.U() = toFoam(U_[i]);
            given[i] = 1;
        }
        else
        {
            arrived.append(&p);
        }
    }
    if (Pstream::parRun())
    {
        // Each left particle's identity and velocity as five scalars
        // (exact), in one gather and scatter for all
        List<scalarList> leftState(Pstream::nProcs());
        DynamicList<scalar> own;
        for (label i = 0; i < n; ++i)
        {
            if (!given[i])
            {
                own.append(origProc_[i]);
                own.append(origId_[i]);
                own.append(U_[i].x);
                own.append(U_[i].y);
                own.append(U_[i].z);
            }
        }
        leftState[Pstream::myProcNo()] = own;
        Pstream::gatherList(leftState);
        Pstream::scatterList(leftState);

        std::unordered_map<uint64_t, vector> left;
        for (const scalarList& state : leftState)
        {
            for (label q = 0; q < state.size()/5; ++q)
            {
                const scalar* s = &state[5*q];
                left[identityKey(label(s[0]), label(s[1]))] =
                    vector(s[2], s[3], s[4]);
            }
        }
        for (parcelType* pPtr : arrived)
        {
            const auto iter =
                left.find(identityKey(pPtr->origProc(), pPtr->origId()));
            if (iter != left.end())
            {
                pPtr->U() = iter->second;
            }
        }
    }

    const polyMesh& mesh = this->owner().mesh();
    if (mesh.nSolutionD() < 3)
    {
        for (parcelType& p : cloud)
        {
            meshTools::constrainDirection(mesh, mesh.solutionD(), p.U());
        }
    }
}


template<class CloudType>
template<class TrackCloudType>
void Foam::GreenSandFast<CloudType>::advance
(
    TrackCloudType& cloud,
    typename parcelType::trackingData& td
)
{
    const Time& time = this->owner().db().time();
    const scalar deltaT = time.deltaTValue();

    if (!wallBinsBuilt_)
    {
        buildWallBins();
        findCyclics();
        if
        (
            Pstream::parRun()
         && returnReduce(cyclicPoint_.size(), sumOp<label>())
        )
        {
            FatalIOErrorInFunction(this->coeffDict())
                << typeName << " does not take cyclic patches in a parallel"
                << " run; select pairCollision as collisionModel in "
                << this->dict().name() << " or run serially" << nl
                << exit(FatalIOError);
        }
    }
    refreshWallVelocities();

    scalar minRayleighTime = VGREAT;
    const bool sameParticles = gather(cloud, td, deltaT, minRayleighTime);

    // The sub-steps from the smallest Rayleigh time, taken in the gather
    // rather than a walk of its own (GreenSandPair::minRayleighTime)
    const label nSub =
        pair_.nSubCycles(returnReduce(minRayleighTime, minOp<scalar>()));
    const scalar h = deltaT/nSub;

    const label rebuilds0 = rebuilds_;
    const label partialRebuilds0 = partialRebuilds_;
    const label crossed0 = crossedHistories_;
    const label renumberings0 = renumberings_;
    if (!sameParticles)
    {
        buildNeighbours
        (
            listBuilt_ ? historySource::lastStep : historySource::records
        );
        listBuilt_ = true;
    }
    if (pairRecordsHeld_)
    {
        dropPairRecords();
    }

    const integrationScheme& integrator = cloud.UIntegrator();
    if (nSub > 1)
    {
        subCycleTime subCycle(const_cast<Time&>(time), nSub);
        label s = 0;
        while (!(++subCycle).end())
        {
            ++s;
            subStep(integrator, time.value(), h, s, nSub);
        }
        subCycle.endSubCycle();
    }
    else
    {
        subStep(integrator, time.value(), h, 1, nSub);
    }

    // The pair histories go to the records for the fields written this
    // step; in between they live in the list
    writeRecords(time.writeTime(), nSub);

    scatter(cloud, deltaT);
    track(cloud, td, deltaT);
    restoreVelocities(cloud);

    ++steps_;

    // The line's counts in two reductions
    label particles = nReal_;
    label pairs = label(nbr_.size());
    label images = label(x_.size()) - nReal_;
    label crossed = crossedHistories_ - crossed0;
    rankReductions::sum(particles, pairs);
    if (Pstream::parRun())
    {
        rankReductions::sum(images, crossed);
    }
    Info<< "    greenSandFast: " << nSub << " sub-steps, "
        << particles << " particles, " << pairs << " listed pairs, "
        << rebuilds_ - rebuilds0 << " list rebuilds";
    if (partialRebuild_)
    {
        Info<< " (" << partialRebuilds_ - partialRebuilds0
            << " of the moved rows)";
    }
    Info<< (sameParticles ? " (list kept from the last step)" : "");
    if (renumberings_ != renumberings0)
    {
        Info<< " (list kept through the crossings, renumbered)";
    }
    if (Pstream::parRun())
    {
        // The halo: images of other processors' particles held here, whose
        // state crosses at every sub-step (the parallel runs' traffic)
        Info<< ", " << images << " images lent, " << crossed
            << " pair histories from another processor";
    }
    if (time.writeTime() && tetTransforms_.valid())
    {
        // The tracking's segments since the start that ended in the tet
        // they began in, from the kept transforms
        Info<< ", segments within their tet "
            << returnReduce(scalar(tetTransforms_.nWithinTet()), sumOp<scalar>())
            << " of "
            << returnReduce(scalar(tetTransforms_.nSegments()), sumOp<scalar>());
    }
    if (time.writeTime() && skipFacesBehindFlatSites_)
    {
        // The wall faces since the start passed over behind a flat site
        Info<< ", wall faces behind a flat site "
            << returnReduce(facesBehindFlatSites_, sumOp<scalar>())
            << " of "
            << returnReduce(facesClearOfBoundary_, sumOp<scalar>())
            << " clear of their boundary";
    }
    if
    (
        time.writeTime()
     && skipWallsOutOfReach_
     && wall_.analyticWallSets().size()
    )
    {
        // The particle-sub-steps since the start that met the walls by
        // formula, of all
        vector2D counts(analyticEvaluated_, analyticAll_);
        reduce(counts, sumOp<vector2D>());
        Info<< ", particle-sub-steps in reach of the walls by formula "
            << counts.x() << " of " << counts.y();
    }
    Info<< endl;
}


// ************************************************************************* //
