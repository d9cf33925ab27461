/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives

Description
    GreenSandFast: the contact forces of a sub-step, pairs in batches
    through the kernel (greenSandContactBatch) and walls one by one (their
    sites classified as PairCollision does), and the histories written
    back as collision records.
    Included by GreenSandFast.H (template definitions).
\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::GreenSandFast<CloudType>::contactForces
(
    const scalar t,
    const scalar h,
    const label s,
    const bool last
)
{
    using contactLaw::vec3;

    std::fill(F_.begin(), F_.end(), vec3());
    std::fill(T_.begin(), T_.end(), vec3());

    // The spins of this sub-step, once for every pair
    const label nAll = label(x_.size());
    W_.resize(nAll);
    for (label i = 0; i < nAll; ++i)
    {
        W_[i] = invI_[i]*L_[i];
    }

    pairForces(h);
    wallForces(t, h, s, last);
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::pairForces(const scalar h)
{
    using contactLaw::vec3;

    const label n = nReal_;
    const contactLaw::contactParameters& params = pair_.parameters();

    // Particle-particle: the touching pairs of the list gathered a block at
    // a time, the law on the block side by side (greenSandContactBatch),
    // then the forces summed into the particles in the list's order, so
    // each particle's sum is the one a pair-by-pair loop makes
    contactLaw::contactBatch<contactBatchSize> batch;
    label pairOf[contactBatchSize];
    label firstOf[contactBatchSize];
    int m = 0;
    contactOverlap& overlap = pair_.overlap();
    const bool rolling = contactLaw::rollingSpring(params);

    // One size and mass (the cases' clusters): the radius and the pair's
    // constants given to the block once
    const bool uniform = uniformPairs_ && n > 0;
    const contactLaw::uniformPair shared
    {
        uniform ? r_[0] : 0.0, uniformPairConstants_
    };

    auto flush = [&]()
    {
        if (uniform)
        {
            contactLaw::greenSandContactBatch(batch, params, h, m, shared);
        }
        else
        {
            contactLaw::greenSandContactBatch(batch, params, h, m);
        }
        for (int c = 0; c < m; ++c)
        {
            overlap.add(batch.overlapRatio[c]);
            const label k = pairOf[c];
            const label i = firstOf[c];
            const label j = nbr_[k];
            history_[k] = batch.history(c);
            if (rolling)
            {
                rollingHistory_[k] = batch.rollingHistory(c);
            }
            const vec3 force = batch.forceOnI(c);
            F_[i] = F_[i] + force;
            T_[i] = T_[i] + batch.torqueOnI(c);
            if (j < n)
            {
                // An image's own particle gets its share from its own pair
                F_[j] = F_[j] - force;
                T_[j] = T_[j] + batch.torqueOnJ(c);
            }
        }
        m = 0;
    };

    for (label i = 0; i < n; ++i)
    {
        const label k0 = nbrStart_[i];
        const label k1 = nbrStart_[i + 1];
        if (k0 == k1)
        {
            continue;
        }
        const vec3 xi = x_[i];
        const vec3 Ui = U_[i];
        const vec3 Wi = W_[i];
        const double ri = r_[i];
        const contactLaw::body bi = massBody(i);
        for (label k = k0; k < k1; ++k)
        {
            const label j = nbr_[k];
            const vec3 d = xi - x_[j];
            const double touch = ri + r_[j];
            const double dSqr = dot(d, d);
            // Apart, or at one centre (no normal): no contact
            if (dSqr >= touch*touch || dSqr <= 0)
            {
                // Cleared when the pair parts, not at every sub-step: most
                // listed pairs of a flowing bed are apart and clear, and a
                // write would dirty their lines each time
                if (historyHeld_[k])
                {
                    if (!isZero(history_[k]))
                    {
                        history_[k] = vec3();
                    }
                    if (rolling && !isZero(rollingHistory_[k]))
                    {
                        rollingHistory_[k] = vec3();
                    }
                    historyHeld_[k] = 0;
                }
                continue;
            }
            historyHeld_[k] = 1;

            if (uniform)
            {
                batch.setState
                (
                    m, d, Ui - U_[j], Wi, W_[j], history_[k],
                    rolling ? rollingHistory_[k] : vec3()
                );
            }
            else
            {
                batch.set
                (
                    m, d, Ui - U_[j], Wi, W_[j], ri, r_[j],
                    contactLaw::pairConstantsOf(bi, massBody(j)),
                    history_[k], rolling ? rollingHistory_[k] : vec3()
                );
            }
            pairOf[m] = k;
            firstOf[m] = i;
            if (++m == contactBatchSize)
            {
                flush();
            }
        }
    }
    if (m > 0)
    {
        flush();
    }
}


template<class CloudType>
typename Foam::GreenSandFast<CloudType>::faceSide
Foam::GreenSandFast<CloudType>::sideOfFace
(
    const label w,
    const point& pos,
    const scalar r,
    scalar& height
) const
{
    // Apart from the face's plane by a radius: no contact
    const vector& normal = wallNormal_[w];
    height = (pos - wallCentre_[w]) & normal;
    if (mag(height) >= r)
    {
        return faceSide::beyondReach;
    }

    // A lower bound on the distance to any point of the face, from
    // the circle round its points (radius) and how far they stand
    // off its plane: beyond a radius, no contact. Most faces beside
    // the one under a particle go here rather than to nearestPoint.
    // The margin (1e-6) leaves every face near the bound to the exact
    // test, so the contacts are unchanged (and so is the bound when the
    // square root is left out inside the circle)
    {
        const vector inPlane(pos - wallCentre_[w] - height*normal);
        const scalar across =
            magSqr(inPlane) <= sqr(wallRadius_[w])
          ? 0
          : max(mag(inPlane) - wallRadius_[w], 0);
        const scalar off = max(mag(height) - wallOffPlane_[w], 0);
        if (sqr(across) + sqr(off) > sqr(r)*(1 + 1e-6))
        {
            return faceSide::beyondReach;
        }
    }

    if (!wallPlanar_[w])
    {
        return faceSide::byBoundary;
    }

    // A planar face: the projection, when inside every edge, is the
    // nearest point. Outside an edge of a convex face by more than the
    // margin, the nearest point q is at least that far from the
    // projection, so the direction to q leaves the normal by more than
    // PairCollision's flat-wall angle: q cannot be a flat site
    const face& f = wallLocalFace_[w];
    const pointField& points = wallPoints_[w];
    const point projection(pos - height*normal);
    const scalar margin = 1e-4*r + wallOffPlane_[w];
    bool inside = true;
    for (label e = 0; e < f.size(); ++e)
    {
        const point& a = points[f[e]];
        const point& b = points[f.nextLabel(e)];
        const scalar turn = ((b - a) ^ (projection - a)) & normal;
        if (turn < 0)
        {
            inside = false;
            if (wallConvex_[w] && sqr(turn) >= sqr(margin)*magSqr(b - a))
            {
                return faceSide::clearOfBoundary;
            }
        }
    }
    return inside ? faceSide::over : faceSide::byBoundary;
}


template<class CloudType>
bool Foam::GreenSandFast<CloudType>::behindFlatSite
(
    const label w,
    const wallSites& sites
) const
{
    const pointField& points = wallPoints_[w];
    forAll(sites.flatFace, k)
    {
        const label F = sites.flatFace[k];
        if (F < 0)
        {
            continue;
        }
        const vector& normal = wallNormal_[F];
        const point& centre = wallCentre_[F];
        const scalar height = sites.flatHeight[k];
        bool behind = true;
        forAll(points, p)
        {
            if (height*((points[p] - centre) & normal) > 0)
            {
                behind = false;
                break;
            }
        }
        if (behind)
        {
            return true;
        }
    }
    return false;
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::classifyWallSites
(
    const label i,
    wallSites& sites
) const
{
    // As OpenFOAM's PairCollision
    const scalar cosPhiMinFlatWall = 1 - SMALL;
    const scalar flatWallDuplicateExclusion = Foam::sqrt(1 - cosPhiMinFlatWall);

    auto duplicate = [](const UList<point>& list, const point& x,
        const UList<scalar>& tolSqr)
    {
        forAll(list, i)
        {
            if (magSqr(list[i] - x) < tolSqr[i]) return true;
        }
        return false;
    };

    DynamicList<point>& flatPoints = sites.flatPoints;
    DynamicList<point>& otherPoints = sites.otherPoints;
    DynamicList<point>& sharpPoints = sites.sharpPoints;
    DynamicList<vector>& flatU = sites.flatU;
    DynamicList<vector>& otherU = sites.otherU;
    DynamicList<vector>& sharpU = sites.sharpU;
    DynamicList<label>& flatPatch = sites.flatPatch;
    DynamicList<label>& otherPatch = sites.otherPatch;
    DynamicList<label>& sharpPatch = sites.sharpPatch;
    DynamicList<scalar>& flatExclusion = sites.flatExclusion;
    DynamicList<scalar>& otherDistances = sites.otherDistances;
    DynamicList<scalar>& sharpExclusion = sites.sharpExclusion;

    const point pos(toFoam(x_[i]));
    const scalar r = r_[i];
    flatPoints.clear(); flatU.clear(); flatExclusion.clear();
    otherPoints.clear(); otherU.clear(); otherDistances.clear();
    sharpPoints.clear(); sharpU.clear(); sharpExclusion.clear();
    flatPatch.clear(); otherPatch.clear(); sharpPatch.clear();
    sites.flatFace.clear(); sites.flatHeight.clear();

    const label q0 = wallCandidateStart_[i];
    const label nCandidates = wallCandidateStart_[i + 1] - q0;
    sites.side.resize(nCandidates);
    sites.nearPoint.resize(nCandidates);
    sites.nearDistance.resize(nCandidates);

    // The flat sites first, in the candidates' order, as PairCollision
    // lists them: every face but those clear of their boundary (which
    // cannot give one) is placed now
    for (label c = 0; c < nCandidates; ++c)
    {
        const label w = wallCandidates_[q0 + c];
        scalar height;
        faceSide side = sideOfFace(w, pos, r, height);
        point nearPt(pos);
        scalar distance = GREAT;
        if (side == faceSide::over)
        {
            nearPt = pos - height*wallNormal_[w];
            distance = mag(height);
        }
        else if (side == faceSide::byBoundary)
        {
            const pointHit nearest =
                wallLocalFace_[w].nearestPoint(pos, wallPoints_[w]);
            nearPt = nearest.rawPoint();
            distance = nearest.distance();
            if (!(distance < r))
            {
                side = faceSide::beyondReach;
            }
        }
        if (side == faceSide::over || side == faceSide::byBoundary)
        {
            const vector toWall(normalised(nearPt - pos));
            if ((wallNormal_[w] & toWall) > cosPhiMinFlatWall)
            {
                bool dup = false;
                forAll(flatPoints, q)
                {
                    if
                    (
                        magSqr(flatPoints[q] - nearPt)
                      < sqr(r*flatWallDuplicateExclusion)
                    )
                    {
                        dup = true;
                        break;
                    }
                }
                if (!dup)
                {
                    flatPoints.append(nearPt);
                    flatU.append(wallU_[w]);
                    flatPatch.append(wallCoefficientPatch_[w]);
                    flatExclusion.append(sqr(r) - sqr(distance));
                    sites.flatFace.append(side == faceSide::over ? w : -1);
                    sites.flatHeight.append(height);
                }
                side = faceSide::flat;
            }
        }
        sites.side[c] = side;
        sites.nearPoint[c] = nearPt;
        sites.nearDistance[c] = distance;
    }

    // The other sites in the candidates' order. A face clear of its
    // boundary and wholly behind a flat site's plane would be dropped
    // as that site's duplicate below: it is not worked out
    for (label c = 0; c < nCandidates; ++c)
    {
        const label w = wallCandidates_[q0 + c];
        const faceSide side = sites.side[c];
        if (side == faceSide::beyondReach || side == faceSide::flat)
        {
            continue;
        }
        point nearPt(sites.nearPoint[c]);
        scalar distance = sites.nearDistance[c];
        if (side == faceSide::clearOfBoundary)
        {
            if (skipFacesBehindFlatSites_)
            {
                ++facesClearOfBoundary_;
                if (behindFlatSite(w, sites))
                {
                    ++facesBehindFlatSites_;
                    continue;
                }
            }
            const pointHit nearest =
                wallLocalFace_[w].nearestPoint(pos, wallPoints_[w]);
            if (!(nearest.distance() < r))
            {
                continue;
            }
            nearPt = nearest.rawPoint();
            distance = nearest.distance();
        }
        otherPoints.append(nearPt);
        otherU.append(wallU_[w]);
        otherPatch.append(wallCoefficientPatch_[w]);
        otherDistances.append(distance);
    }

    if (otherPoints.size())
    {
        // Nearest first, so that a group gathers around its closest
        const labelList order(sortedOrder(otherDistances));
        for (const label q : order)
        {
            const point& otherPt = otherPoints[q];
            if
            (
                !duplicate(flatPoints, otherPt, flatExclusion)
             && !duplicate(sharpPoints, otherPt, sharpExclusion)
            )
            {
                sharpPoints.append(otherPt);
                sharpU.append(otherU[q]);
                sharpPatch.append(otherPatch[q]);
                sharpExclusion.append(sqr(r) - sqr(otherDistances[q]));
            }
        }
    }
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::updateAnalyticReach(const scalar t)
{
    if (!skipWallsOutOfReach_)
    {
        // Every particle against every wall
        analyticInReach_.assign(nReal_, 1);
        analyticInReachCount_ = nReal_;
        return;
    }

    const auto& sets = wall_.analyticWallSets();
    const scalar skinSqr = sqr(skin_);

    bool current =
        analyticReachRebuilds_ == rebuilds_
     && analyticReachRenumberings_ == renumberings_
     && label(analyticInReach_.size()) == nReal_;
    label k = 0;
    for (auto* set : sets)
    {
        for (const testerWall& wall : set->walls())
        {
            current =
                current
             && label(analyticReachShift_.size()) > k
             && magSqr(wall.shiftAt(t) - analyticReachShift_[k]) <= skinSqr;
            ++k;
        }
    }
    if (current)
    {
        return;
    }

    analyticInReach_.assign(nReal_, 0);
    analyticReachShift_.resize(k);
    k = 0;
    for (auto* set : sets)
    {
        for (const testerWall& wall : set->walls())
        {
            analyticReachShift_[k++] = wall.shiftAt(t);
            for (label i = 0; i < nReal_; ++i)
            {
                if (wall.clearance(toFoam(x_[i]), r_[i], t) <= 2*skin_)
                {
                    analyticInReach_[i] = 1;
                }
            }
        }
    }
    analyticInReachCount_ =
        label(std::count(analyticInReach_.begin(), analyticInReach_.end(), 1));
    analyticReachRebuilds_ = rebuilds_;
    analyticReachRenumberings_ = renumberings_;
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::wallForces
(
    const scalar t,
    const scalar h,
    const label s,
    const bool last
)
{
    // Particle-wall: mesh sites as PairCollision classifies them, and the
    // walls given by formula, all through greenSandWall
    const bool analytic = wall_.analyticWallSets().size() > 0;
    if (analytic && nReal_ > 0)
    {
        updateAnalyticReach(t);
        analyticEvaluated_ += analyticInReachCount_;
        analyticAll_ += nReal_;
        // The sets count the sub-steps they saw (their loads' mean), also
        // when no particle is in reach of them
        for (auto* set : wall_.analyticWallSets())
        {
            set->noteSubStep(t);
        }
    }

    auto bodyOf = [&](const label i)
    {
        contactLaw::body b;
        b.position = x_[i];
        b.velocity = U_[i];
        b.omega = W_[i];
        b.radius = r_[i];
        b.mass = m_[i];
        return b;
    };

    wallSites sites;

    for (label i = 0; i < nReal_; ++i)
    {
        const label w0 = wallCandidateStart_[i];
        const label w1 = wallCandidateStart_[i + 1];
        const bool reach = analytic && analyticInReach_[i];
        if (w0 == w1 && !reach)
        {
            if (!last && wallTouchedSince(i, s - 1))
            {
                // Drop the records no contact touched, as after a
                // pairCollision sub-step
                parcels_[i]->collisionRecords().update();
            }
            continue;
        }

        classifyWallSites(i, sites);

        if (sites.flatPoints.size() || sites.sharpPoints.size() || reach)
        {
            vector force, torque;
            wall_.evaluateSites
            (
                *parcels_[i],
                bodyOf(i),
                sites.flatPoints,
                sites.flatU,
                sites.flatPatch,
                sites.sharpPoints,
                sites.sharpU,
                sites.sharpPatch,
                t,
                h,
                force,
                torque
            );
            F_[i] = F_[i] + toContact(force);
            T_[i] = T_[i] + toContact(torque);
            wallTouched_[i] = s;
        }

        if (!last && wallTouchedSince(i, s - 1))
        {
            parcels_[i]->collisionRecords().update();
        }
    }
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::writeRecords
(
    const bool pairHistories,
    const label nSub
)
{
    const label n = nReal_;
    const bool rolling = !rollingHistory_.empty();
    using contactLaw::isZero;
    for (label i = 0; pairHistories && i < n; ++i)
    {
        parcelType& pi = *parcels_[i];
        for (label k = nbrStart_[i]; k < nbrStart_[i + 1]; ++k)
        {
            const contactLaw::vec3& h = history_[k];
            const contactLaw::vec3 hr =
                rolling ? rollingHistory_[k] : contactLaw::vec3();
            if (isZero(h) && isZero(hr))
            {
                continue;
            }
            const label j = nbr_[k];
            pi.collisionRecords().matchPairRecord
            (
                origProc_[j],
                origId_[j]
            ).collisionData() = toFoam(h);
            if (rolling)
            {
                collisionHistories::pairRolling
                (
                    pi.collisionRecords(), origProc_[j], origId_[j]
                ) = toFoam(hr);
            }
            if (j >= n)
            {
                // With an image: its particle keeps its own pair's record
                continue;
            }
            parcelType& pj = *parcels_[j];
            pj.collisionRecords().matchPairRecord
            (
                pi.origProc(),
                pi.origId()
            ).collisionData() = -toFoam(h);
            if (rolling)
            {
                collisionHistories::pairRolling
                (
                    pj.collisionRecords(), pi.origProc(), pi.origId()
                ) = -toFoam(hr);
            }
        }
    }

    // As after a pairCollision sub-step: what no contact touched goes.
    // Between write times the pair histories live in the list, not in the
    // records (nothing reads those until the next write time rewrites
    // them), so only the wall records need it: those of the particles a
    // wall touched in the last two sub-steps (the others were dropped at
    // the sub-step after their last touch). With every parcel refreshed,
    // CollisionRecordList::update took 1.9 % of a 2 mm chamber shot's
    // samples, 1.3 % now
    for (label i = 0; i < n; ++i)
    {
        if (pairHistories || wallTouchedSince(i, nSub - 1))
        {
            parcels_[i]->collisionRecords().update();
            compactRecords(parcels_[i]->collisionRecords());
        }
    }
    pairRecordsHeld_ = pairRecordsHeld_ || pairHistories;
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::compactRecords
(
    collisionRecordList& records
)
{
    // Left alone while a few records could still be added without a new
    // allocation: a particle sliding along a wall adds one at each face
    const auto& pairs = records.pairRecords();
    const auto& walls = records.wallRecords();
    if
    (
        pairs.capacity() > pairs.size() + 8
     || walls.capacity() > walls.size() + 8
    )
    {
        collisionRecordList copy(records);
        records = std::move(copy);
    }
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::dropPairRecords()
{
    for (label i = 0; i < nReal_; ++i)
    {
        collisionRecordList& records = parcels_[i]->collisionRecords();
        if (records.pairRecords().empty())
        {
            compactRecords(records);
        }
        else if (records.wallRecords().empty())
        {
            records = collisionRecordList();
        }
        else
        {
            // The fields' constructor appends (16 reserved); its copy
            // holds the walls' own number
            const collisionRecordList walls
            (
                labelField(), labelField(), labelField(), vectorField(),
                records.wallAccessed(), records.wallPRel(),
                records.wallData()
            );
            records = collisionRecordList(walls);
        }
    }
    pairRecordsHeld_ = false;
}


// ************************************************************************* //