/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives

Description
    GreenSandFast: the halo: particles within reach of another processor
    lent as images (Pstream), the pair histories of the particles that
    change processor, and the ghosts across cyclic patches.
    Included by GreenSandFast.H (template definitions).
\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::GreenSandFast<CloudType>::exchangeHalo(const double reach)
{
    using contactLaw::vec3;

    if (!Pstream::parRun())
    {
        return;
    }

    const label nProcs = Pstream::nProcs();
    haloSent_.assign(nProcs, std::vector<label>());
    haloStart_.assign(nProcs, 0);
    haloSize_.assign(nProcs, 0);

    // Within reach of a processor's box, with a diameter's margin for its
    // particles that have left its mesh by a little within the fluid step
    const scalar margin = reach + maxInteractionDistance_;

    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == Pstream::myProcNo()) continue;
        const point lo(procBoxes_[proc].min() - margin*vector::one);
        const point hi(procBoxes_[proc].max() + margin*vector::one);
        DynamicList<label> ids;
        DynamicList<scalar> scalars;
        DynamicList<vector> vectors;
        for (label i = 0; i < nReal_; ++i)
        {
            const vec3& x = x_[i];
            if
            (
                x.x < lo.x() || x.y < lo.y() || x.z < lo.z()
             || x.x > hi.x() || x.y > hi.y() || x.z > hi.z()
            )
            {
                continue;
            }
            haloSent_[proc].push_back(i);
            ids.append(origProc_[i]);
            ids.append(origId_[i]);
            scalars.append(r_[i]);
            scalars.append(m_[i]);
            scalars.append(invI_[i]);
            vectors.append(toFoam(x_[i]));
            vectors.append(toFoam(U_[i]));
            vectors.append(toFoam(L_[i]));
        }
        UOPstream toProc(proc, buffers);
        toProc << labelList(ids) << scalarField(scalars)
            << vectorField(vectors);
    }
    buffers.finishedSends();

    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == Pstream::myProcNo()) continue;
        UIPstream fromProc(proc, buffers);
        const labelList ids(fromProc);
        const scalarField scalars(fromProc);
        const vectorField vectors(fromProc);
        const label count = ids.size()/2;
        const label start = label(x_.size());
        haloStart_[proc] = start;
        haloSize_[proc] = count;
        const label n = start + count;
        resizeEntries(n);
        for (label q = 0; q < count; ++q)
        {
            const label g = start + q;
            origProc_[g] = ids[2*q];
            origId_[g] = ids[2*q + 1];
            r_[g] = scalars[3*q];
            m_[g] = scalars[3*q + 1];
            invI_[g] = scalars[3*q + 2];
            x_[g] = toContact(vectors[3*q]);
            U_[g] = toContact(vectors[3*q + 1]);
            L_[g] = toContact(vectors[3*q + 2]);
            realOf_[g] = -1;
            shift_[g] = vec3();
            // Its parcel's identity: the same at every rebuild
            identity_[g] =
                (int64_t(1) << 62)
              | (int64_t(origProc_[g]) << 40) | int64_t(origId_[g]);
        }
    }
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::updateHalo()
{
    using contactLaw::vec3;

    if (!Pstream::parRun())
    {
        return;
    }

    // Every sub-step: the images' sizes are known on both sides since
    // exchangeHalo, so the state goes as raw messages (as a processor
    // patch swaps its field), without PstreamBuffers' all-to-all of sizes
    const label nProcs = Pstream::nProcs();
    haloSendBuffer_.resize(nProcs);
    haloReceiveBuffer_.resize(nProcs);
    const label startOfRequests = Pstream::nRequests();
    for (label proc = 0; proc < nProcs; ++proc)
    {
        std::vector<vec3>& in = haloReceiveBuffer_[proc];
        in.resize(3*haloSize_[proc]);
        if (proc == Pstream::myProcNo() || in.empty()) continue;
        UIPstream::read
        (
            Pstream::commsTypes::nonBlocking,
            proc,
            reinterpret_cast<char*>(in.data()),
            std::streamsize(in.size()*sizeof(vec3))
        );
    }
    for (label proc = 0; proc < nProcs; ++proc)
    {
        const std::vector<label>& sent = haloSent_[proc];
        std::vector<vec3>& out = haloSendBuffer_[proc];
        out.resize(3*sent.size());
        if (proc == Pstream::myProcNo() || out.empty()) continue;
        for (size_t q = 0; q < sent.size(); ++q)
        {
            out[3*q] = x_[sent[q]];
            out[3*q + 1] = U_[sent[q]];
            out[3*q + 2] = L_[sent[q]];
        }
        UOPstream::write
        (
            Pstream::commsTypes::nonBlocking,
            proc,
            reinterpret_cast<const char*>(out.data()),
            std::streamsize(out.size()*sizeof(vec3))
        );
    }
    Pstream::waitRequests(startOfRequests);

    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == Pstream::myProcNo()) continue;
        const std::vector<vec3>& in = haloReceiveBuffer_[proc];
        const label start = haloStart_[proc];
        for (label q = 0; q < haloSize_[proc]; ++q)
        {
            x_[start + q] = in[3*q];
            U_[start + q] = in[3*q + 1];
            L_[start + q] = in[3*q + 2];
        }
    }
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::exchangeCrossedHistories
(
    const std::vector<label>& lastRowOf,
    const identityTable& entryOf,
    crossedPairs& crossed
) const
{
    using contactLaw::isZero;
    using contactLaw::vec3;

    // A pair both of whose particles stayed keeps its history here; one of
    // a particle that left was held in this list only, while on its new
    // processor it was a pair of two images (or of an image and a particle
    // whose row did not hold it), not listed: it goes there, or the new
    // processor would start its spring from zero while the pair's other
    // particle, still here, kept it
    const label nLast = label(nbrStart_.size()) - 1;
    std::vector<char> stayed(nLast, 0);
    for (label a = 0; a < nReal_; ++a)
    {
        if (lastRowOf[a] >= 0) stayed[lastRowOf[a]] = 1;
    }
    const bool rolling =
        !rollingHistory_.empty() && rollingHistory_.size() == history_.size();

    DynamicList<label> ids, leftIds;
    DynamicList<vector> values, leftBuilds;
    for (label i = 0; i < nLast; ++i)
    {
        if (!stayed[i])
        {
            // And where its row was built: the new processor may keep the
            // list if it knows that (renumberRows)
            leftIds.append(lastOrigProc_[i]);
            leftIds.append(lastOrigId_[i]);
            leftBuilds.append(toFoam(xBuild_[i]));
        }
        for (label q = nbrStart_[i]; q < nbrStart_[i + 1]; ++q)
        {
            const label j = nbr_[q];
            const vec3 hr = rolling ? rollingHistory_[q] : vec3();
            if
            (
                (stayed[i] && (j >= nLast || stayed[j]))
             || (isZero(history_[q]) && isZero(hr))
            )
            {
                continue;
            }
            ids.append(lastOrigProc_[i]);
            ids.append(lastOrigId_[i]);
            ids.append(lastOrigProc_[j]);
            ids.append(lastOrigId_[j]);
            values.append(toFoam(history_[q]));
            values.append(toFoam(hr));
        }
    }

    // To every processor, as the halo (where it left to is not known here)
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    for (label proc = 0; proc < Pstream::nProcs(); ++proc)
    {
        if (proc == Pstream::myProcNo()) continue;
        UOPstream toProc(proc, buffers);
        toProc << labelList(ids) << vectorField(values)
            << labelList(leftIds) << vectorField(leftBuilds);
    }
    buffers.finishedSends();

    // Filed under whichever of the pair is a particle here now, from its
    // side (the other's history is the negative)
    auto rowOf = [&](const uint64_t key)
    {
        const label a = entryOf.find(key);
        return a < nReal_ ? a : -1;
    };
    std::vector<label> filedRow;
    std::vector<uint64_t> others;
    std::vector<vec3> histories;
    for (label proc = 0; proc < Pstream::nProcs(); ++proc)
    {
        if (proc == Pstream::myProcNo()) continue;
        UIPstream fromProc(proc, buffers);
        const labelList pairIds(fromProc);
        const vectorField pairValues(fromProc);
        const labelList builtIds(fromProc);
        const vectorField builds(fromProc);
        for (label b = 0; b < builds.size(); ++b)
        {
            const label a =
                rowOf(identityKey(builtIds[2*b], builtIds[2*b + 1]));
            if (a >= 0)
            {
                crossed.builtRow.push_back(a);
                crossed.builtAt.push_back(toContact(builds[b]));
            }
        }
        for (label p = 0; p < pairIds.size()/4; ++p)
        {
            const uint64_t keyA = identityKey(pairIds[4*p], pairIds[4*p+1]);
            const uint64_t keyB =
                identityKey(pairIds[4*p + 2], pairIds[4*p + 3]);
            const label a = rowOf(keyA);
            const label b = rowOf(keyB);
            const vec3 h = toContact(pairValues[2*p]);
            const vec3 hr = toContact(pairValues[2*p + 1]);
            if (a >= 0)
            {
                filedRow.push_back(a);
                others.push_back(keyB);
                histories.push_back(h);
                histories.push_back(hr);
            }
            if (b >= 0)
            {
                filedRow.push_back(b);
                others.push_back(keyA);
                histories.push_back(-h);
                histories.push_back(-hr);
            }
        }
    }
    if (filedRow.empty())
    {
        return;
    }

    // By row: a run of entries for each particle here
    std::vector<label> place;
    sortByRow(filedRow, nReal_, crossed.start, place);
    crossed.other.resize(filedRow.size());
    crossed.history.resize(filedRow.size());
    crossed.rollingHistory.resize(filedRow.size());
    for (size_t f = 0; f < filedRow.size(); ++f)
    {
        crossed.other[place[f]] = others[f];
        crossed.history[place[f]] = histories[2*f];
        crossed.rollingHistory[place[f]] = histories[2*f + 1];
    }
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::findCyclics()
{
    const polyMesh& mesh = this->owner().mesh();
    for (const polyPatch& patch : mesh.boundaryMesh())
    {
        if (!isA<cyclicPolyPatch>(patch) || patch.empty())
        {
            continue;
        }
        const cyclicPolyPatch& cyclic = refCast<const cyclicPolyPatch>(patch);
        const cyclicPolyPatch& other = cyclic.neighbPatch();
        const vector normal(normalised(patch.faceAreas()[0]));
        bool planar = cyclic.parallel();
        forAll(patch, facei)
        {
            planar = planar
             && (vector(normalised(patch.faceAreas()[facei])) & normal)
              > 1 - 1e-9;
        }
        if (!planar)
        {
            FatalIOErrorInFunction(this->coeffDict())
                << typeName << " takes planar, translational cyclic patches;"
                << " patch " << patch.name() << " is not (use pairCollision"
                << " in " << this->dict().name() << ')' << nl
                << exit(FatalIOError);
        }
        cyclicPoint_.push_back(patch.faceCentres()[0]);
        cyclicNormal_.push_back(normal);
        cyclicShift_.push_back
        (
            other.faceCentres()[0] - patch.faceCentres()[0]
        );
    }
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::buildGhosts(const double reach)
{
    using contactLaw::vec3;

    const label nPeriodic = label(cyclicPoint_.size());
    resizeEntries(nReal_);
    for (label i = 0; i < nReal_; ++i)
    {
        realOf_[i] = i;
        shift_[i] = vec3();
        identity_[i] = i;
    }

    // Patch by patch over reals and the images so far: a particle in a
    // corner of two periodic directions gets the diagonal image too
    for (label c = 0; c < nPeriodic; ++c)
    {
        const vec3 point = toContact(cyclicPoint_[c]);
        const vec3 normal = toContact(cyclicNormal_[c]);
        const vec3 shift = toContact(cyclicShift_[c]);
        const label n = label(x_.size());
        for (label i = 0; i < n; ++i)
        {
            const double inside = dot(point - x_[i], normal);
            if (inside < 0 || inside >= reach)
            {
                continue;
            }
            const label g = label(x_.size());
            resizeEntries(g + 1);
            const label real = realOf_[i];
            realOf_[g] = real;
            shift_[g] = shift_[i] + shift;
            identity_[g] =
                real + (((identity_[i] >> 32)*(nPeriodic + 1) + c + 1) << 32);
            origProc_[g] = origProc_[real];
            origId_[g] = origId_[real];
            r_[g] = r_[real];
            m_[g] = m_[real];
            invI_[g] = invI_[real];
            x_[g] = x_[real] + shift_[g];
            U_[g] = U_[real];
            L_[g] = L_[real];
        }
    }
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::moveGhosts()
{
    const label n = label(x_.size());
    for (label g = nReal_; g < n; ++g)
    {
        // Periodic images only: another processor's (-1) come by updateHalo
        const label real = realOf_[g];
        if (real < 0)
        {
            continue;
        }
        x_[g] = x_[real] + shift_[g];
        U_[g] = U_[real];
        L_[g] = L_[real];
    }
}


// ************************************************************************* //
