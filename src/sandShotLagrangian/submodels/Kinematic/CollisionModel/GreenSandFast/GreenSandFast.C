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
    wallBinSize_(0),
    wallBinOrigin_(Zero),
    wallBinsX_(0),
    wallBinsY_(0),
    wallBinsZ_(0),
    wallBinsBuilt_(false),
    nReal_(0),
    listBuilt_(false),
    rebuilds_(0),
    steps_(0)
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
    wall_(cm.wall_)
{
    NotImplemented;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::GreenSandFast<CloudType>::addWallFace
(
    const pointField& points,
    const label facei,
    const label patchi
)
{
    const face f(identity(points.size()));
    const vector normal(normalised(f.areaNormal(points)));
    const point centre(f.centre(points));
    const scalar size = boundBox(points, false).mag();

    // The largest distance of a point from the centre and from the plane
    // of centre and normal; planar when every point lies on that plane to
    // within 1e-9 of the face's size
    scalar radius = 0;
    scalar offPlane = 0;
    for (const point& pt : points)
    {
        radius = max(radius, mag(pt - centre));
        offPlane = max(offPlane, mag((pt - centre) & normal));
    }
    const bool planar = offPlane < 1e-9*size;

    wallPoints_.push_back(points);
    wallLocalFace_.push_back(f);
    wallNormal_.push_back(normal);
    wallCentre_.push_back(centre);
    wallRadius_.push_back(radius);
    wallOffPlane_.push_back(offPlane);
    wallU_.push_back(Zero);
    wallPlanar_.push_back(planar);
    wallFace_.push_back(facei);
    wallPatch_.push_back(patchi);
    wallCoefficientPatch_.push_back(patchi);
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::buildWallBins()
{
    const polyMesh& mesh = this->owner().mesh();

    // A particle within its radius of a face, having moved at most half the
    // skin since the last rebuild, was within reach of it then; a particle
    // may also have left its processor's mesh by a little within the fluid
    // step (one more diameter)
    const scalar reach = 0.5*maxInteractionDistance_ + skin_;
    const scalar margin = reach + maxInteractionDistance_;
    wallBinSize_ = maxInteractionDistance_ + skin_;

    for (const polyPatch& patch : mesh.boundaryMesh())
    {
        if (isA<wallPolyPatch>(patch))
        {
            forAll(patch, patchFacei)
            {
                const label facei = patch.start() + patchFacei;
                addWallFace
                (
                    mesh.faces()[facei].points(mesh.points()),
                    facei,
                    patch.index()
                );
            }
        }
    }
    const label nOwn = label(wallPoints_.size());

    const boundBox meshBox(mesh.points(), false);

    if (Pstream::parRun())
    {
        // Each processor's box; copies of the wall faces in reach of another
        // processor's particles go to it, once
        procBoxes_.setSize(Pstream::nProcs());
        procBoxes_[Pstream::myProcNo()] = meshBox;
        Pstream::gatherList(procBoxes_);
        Pstream::scatterList(procBoxes_);

        wallSent_.assign(Pstream::nProcs(), std::vector<label>());
        wallReceived_.assign(Pstream::nProcs(), std::vector<label>());

        PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        for (label proc = 0; proc < Pstream::nProcs(); ++proc)
        {
            if (proc == Pstream::myProcNo()) continue;
            boundBox box(procBoxes_[proc]);
            box.min() -= margin*vector::one;
            box.max() += margin*vector::one;
            DynamicList<pointField> sent;
            DynamicList<label> sentPatches;
            for (label w = 0; w < nOwn; ++w)
            {
                if (box.overlaps(boundBox(wallPoints_[w], false)))
                {
                    wallSent_[proc].push_back(w);
                    sent.append(wallPoints_[w]);
                    sentPatches.append(wallPatch_[w]);
                }
            }
            UOPstream toProc(proc, buffers);
            toProc << List<pointField>(sent) << labelList(sentPatches);
        }
        buffers.finishedSends();
        for (label proc = 0; proc < Pstream::nProcs(); ++proc)
        {
            if (proc == Pstream::myProcNo()) continue;
            UIPstream fromProc(proc, buffers);
            List<pointField> faces(fromProc);
            labelList patches(fromProc);
            forAll(faces, q)
            {
                wallReceived_[proc].push_back(label(wallPoints_.size()));
                addWallFace(faces[q], -1, -1);
                // The patch numbering is the same on every processor: the
                // copy keeps its patch's coefficients (a vent's own)
                wallCoefficientPatch_.back() = patches[q];
            }
        }
    }

    wallBinOrigin_ = meshBox.min() - margin*vector::one;
    const vector span(meshBox.span() + 2*margin*vector::one);
    wallBinsX_ = max(label(std::ceil(span.x()/wallBinSize_)), 1);
    wallBinsY_ = max(label(std::ceil(span.y()/wallBinSize_)), 1);
    wallBinsZ_ = max(label(std::ceil(span.z()/wallBinSize_)), 1);

    std::unordered_map<label, DynamicList<label>> bins;
    const label nFaces = label(wallPoints_.size());
    for (label w = 0; w < nFaces; ++w)
    {
        const boundBox faceBox(wallPoints_[w], false);
        const point lo(faceBox.min() - reach*vector::one - wallBinOrigin_);
        const point hi(faceBox.max() + reach*vector::one - wallBinOrigin_);
        const label i0 = max(label(lo.x()/wallBinSize_), 0);
        const label j0 = max(label(lo.y()/wallBinSize_), 0);
        const label k0 = max(label(lo.z()/wallBinSize_), 0);
        const label i1 = min(label(hi.x()/wallBinSize_), wallBinsX_ - 1);
        const label j1 = min(label(hi.y()/wallBinSize_), wallBinsY_ - 1);
        const label k1 = min(label(hi.z()/wallBinSize_), wallBinsZ_ - 1);
        for (label k = k0; k <= k1; ++k)
        {
            for (label j = j0; j <= j1; ++j)
            {
                for (label i = i0; i <= i1; ++i)
                {
                    bins[i + wallBinsX_*(j + wallBinsY_*k)].append(w);
                }
            }
        }
    }

    for (auto& bin : bins)
    {
        wallBinFaces_[bin.first].transfer(bin.second);
    }
    wallBinsBuilt_ = true;

    Info<< "    greenSandFast: "
        << returnReduce(nOwn, sumOp<label>()) << " wall faces"
        << (Pstream::parRun() ? " (and the copies in reach)" : "")
        << ", in bins of " << wallBinSize_ << " m" << endl;
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::refreshWallVelocities()
{
    const polyBoundaryMesh& patches = this->owner().mesh().boundaryMesh();
    const volVectorField::Boundary& Uwall = this->owner().U().boundaryField();

    const label nFaces = label(wallPoints_.size());
    for (label w = 0; w < nFaces; ++w)
    {
        const label patchi = wallPatch_[w];
        if (patchi >= 0)
        {
            // A vent's U is the air crossing it, not a wall motion
            wallU_[w] =
                Uwall[patchi].type() == "ventVelocity"
              ? Zero
              : Uwall[patchi][wallFace_[w] - patches[patchi].start()];
        }
    }

    if (Pstream::parRun())
    {
        PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        for (label proc = 0; proc < Pstream::nProcs(); ++proc)
        {
            if (proc == Pstream::myProcNo()) continue;
            vectorField U(label(wallSent_[proc].size()));
            forAll(U, q)
            {
                U[q] = wallU_[wallSent_[proc][q]];
            }
            UOPstream toProc(proc, buffers);
            toProc << U;
        }
        buffers.finishedSends();
        for (label proc = 0; proc < Pstream::nProcs(); ++proc)
        {
            if (proc == Pstream::myProcNo()) continue;
            UIPstream fromProc(proc, buffers);
            const vectorField U(fromProc);
            forAll(U, q)
            {
                wallU_[wallReceived_[proc][q]] = U[q];
            }
        }
    }
}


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
    if (!Pstream::parRun())
    {
        return;
    }

    const label nProcs = Pstream::nProcs();
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == Pstream::myProcNo()) continue;
        const std::vector<label>& sent = haloSent_[proc];
        vectorField vectors(3*label(sent.size()));
        forAll(sent, q)
        {
            vectors[3*q] = toFoam(x_[sent[q]]);
            vectors[3*q + 1] = toFoam(U_[sent[q]]);
            vectors[3*q + 2] = toFoam(L_[sent[q]]);
        }
        UOPstream toProc(proc, buffers);
        toProc << vectors;
    }
    buffers.finishedSends();
    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == Pstream::myProcNo()) continue;
        UIPstream fromProc(proc, buffers);
        const vectorField vectors(fromProc);
        const label start = haloStart_[proc];
        for (label q = 0; q < haloSize_[proc]; ++q)
        {
            x_[start + q] = toContact(vectors[3*q]);
            U_[start + q] = toContact(vectors[3*q + 1]);
            L_[start + q] = toContact(vectors[3*q + 2]);
        }
    }
}


template<class CloudType>
Foam::label Foam::GreenSandFast<CloudType>::wallBin(const point& x) const
{
    const vector rel((x - wallBinOrigin_)/wallBinSize_);
    if (rel.x() < 0 || rel.y() < 0 || rel.z() < 0)
    {
        return -1;
    }
    const label i = label(rel.x());
    const label j = label(rel.y());
    const label k = label(rel.z());
    if (i >= wallBinsX_ || j >= wallBinsY_ || k >= wallBinsZ_)
    {
        return -1;
    }
    return i + wallBinsX_*(j + wallBinsY_*k);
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
void Foam::GreenSandFast<CloudType>::resizeEntries(const label n)
{
    x_.resize(n); U_.resize(n); L_.resize(n); F_.resize(n); T_.resize(n);
    r_.resize(n); m_.resize(n); invI_.resize(n);
    realOf_.resize(n); shift_.resize(n); identity_.resize(n);
    origProc_.resize(n); origId_.resize(n);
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


template<class CloudType>
void Foam::GreenSandFast<CloudType>::buildNeighbours
(
    const historySource source
)
{
    using contactLaw::vec3;

    double rMax = 0;
    for (label i = 0; i < nReal_; ++i)
    {
        rMax = std::max(rMax, r_[i]);
    }

    // The images of this build; the old list's entries are matched by
    // identity, as the images are numbered anew
    if (Pstream::parRun())
    {
        reduce(rMax, maxOp<double>());
    }
    const std::vector<int64_t> oldIdentity(identity_);

    // The last fluid step's particles by (origProc, origId): the real ones'
    // rows of the list not yet rebuilt
    std::unordered_map<uint64_t, label> lastRow;
    if (source == historySource::lastStep)
    {
        const label nLast = label(nbrStart_.size()) - 1;
        lastRow.reserve(nLast);
        for (label i = 0; i < nLast; ++i)
        {
            lastRow[identityKey(lastOrigProc_[i], lastOrigId_[i])] = i;
        }
    }
    buildGhosts(2*rMax + skin_);
    exchangeHalo(2*rMax + skin_);
    const label n = label(x_.size());

    // Uniform grid of cells at least one cut-off wide over the particles
    vec3 lo = n ? x_[0] : vec3();
    vec3 hi = lo;
    for (label i = 0; i < n; ++i)
    {
        lo = vec3(std::min(lo.x, x_[i].x), std::min(lo.y, x_[i].y),
            std::min(lo.z, x_[i].z));
        hi = vec3(std::max(hi.x, x_[i].x), std::max(hi.y, x_[i].y),
            std::max(hi.z, x_[i].z));
    }
    double cell = 2*rMax + skin_;
    auto count = [&](double c, double extent)
    {
        return label(extent/c) + 1;
    };
    label nx = count(cell, hi.x - lo.x);
    label ny = count(cell, hi.y - lo.y);
    label nz = count(cell, hi.z - lo.z);
    while (double(nx)*ny*nz > 8.0*n + 64)
    {
        // A dilute cloud: fewer, larger cells
        cell *= 1.26;
        nx = count(cell, hi.x - lo.x);
        ny = count(cell, hi.y - lo.y);
        nz = count(cell, hi.z - lo.z);
    }

    std::vector<label> cellOf(n);
    std::vector<label> cellStart(nx*ny*nz + 1, 0);
    for (label i = 0; i < n; ++i)
    {
        const label ci = label((x_[i].x - lo.x)/cell);
        const label cj = label((x_[i].y - lo.y)/cell);
        const label ck = label((x_[i].z - lo.z)/cell);
        cellOf[i] = ci + nx*(cj + ny*ck);
        ++cellStart[cellOf[i] + 1];
    }
    for (label c = 0; c < nx*ny*nz; ++c)
    {
        cellStart[c + 1] += cellStart[c];
    }
    // The particles by cell, with a copy of their positions and radii in
    // that order: the search below reads these in runs, not at random
    std::vector<label> cellItems(n);
    std::vector<vec3> cellX(n);
    std::vector<double> cellR(n);
    {
        std::vector<label> fill(cellStart.begin(), cellStart.end() - 1);
        for (label i = 0; i < n; ++i)
        {
            const label q = fill[cellOf[i]]++;
            cellItems[q] = i;
            cellX[q] = x_[i];
            cellR[q] = r_[i];
        }
    }

    // The most particles one row of three cells holds: a bound on the
    // candidates a particle adds to the list before they are tested
    label rowMax = 0;
    for (label c = 0; c < nx*ny*nz; ++c)
    {
        const label c0 = c - (c % nx > 0);
        const label c1 = c + (c % nx < nx - 1);
        rowMax = std::max(rowMax, cellStart[c1 + 1] - cellStart[c0]);
    }

    std::vector<label> start(nReal_ + 1, 0);
    // The histories zeroed once, beside the list (each slot serves one
    // pair, so a pair with no history carried over keeps its zero)
    std::vector<label> nbr(nbr_.size() + n + 9*rowMax);
    std::vector<vec3> history(nbr.size());
    label nPairs = 0;

    for (label i = 0; i < nReal_; ++i)
    {
        if (nPairs + 9*rowMax > label(nbr.size()))
        {
            nbr.resize(2*nbr.size() + 9*rowMax);
            history.resize(nbr.size());
        }

        const vec3 xi = x_[i];
        const double ri = r_[i];
        const label c = cellOf[i];
        const label ci = c % nx;
        const label cj = (c/nx) % ny;
        const label ck = c/(nx*ny);
        const label i0 = std::max(ci - 1, label(0));
        const label i1 = std::min(ci + 1, nx - 1);

        for (label dk = -1; dk <= 1; ++dk)
        {
            const label k = ck + dk;
            if (k < 0 || k >= nz) continue;
            for (label dj = -1; dj <= 1; ++dj)
            {
                const label j = cj + dj;
                if (j < 0 || j >= ny) continue;

                // The row's three cells are one run of the cell list. Each
                // candidate is written, and kept (the count moves on) if it
                // is listed: no branch on the test, whose outcome a
                // processor cannot guess
                const label row = nx*(j + ny*k);
                const label q1 = cellStart[i1 + row + 1];
                for (label q = cellStart[i0 + row]; q < q1; ++q)
                {
                    const label other = cellItems[q];
                    const vec3 d = xi - cellX[q];
                    const double reach = ri + cellR[q] + skin_;
                    nbr[nPairs] = other;
                    nPairs += (other > i) & (dot(d, d) < reach*reach);
                }
            }
        }
        start[i + 1] = nPairs;

        // Carry the histories over: the rows are short, the search is per
        // rebuild, not per pair and sub-step
        if (source == historySource::records)
        {
            const auto& records = parcels_[i]->collisionRecords().pairRecords();
            if (records.size())
            {
                for (label k = start[i]; k < start[i + 1]; ++k)
                {
                    const label j = nbr[k];
                    for (const auto& rec : records)
                    {
                        if
                        (
                            rec.origIdOfOther() == origId_[j]
                         && rec.origProcOfOther() == origProc_[j]
                        )
                        {
                            history[k] = toContact(rec.collisionData());
                            break;
                        }
                    }
                }
            }
        }
        else if (source == historySource::subStep)
        {
            for (label k = start[i]; k < start[i + 1]; ++k)
            {
                for (label q = nbrStart_[i]; q < nbrStart_[i + 1]; ++q)
                {
                    if (oldIdentity[nbr_[q]] == identity_[nbr[k]])
                    {
                        history[k] = history_[q];
                        break;
                    }
                }
            }
        }
        else
        {
            // The pair was listed from either end (a particle that came in
            // from another processor is numbered after those already here;
            // an image goes by its particle's origProc and origId)
            auto lastHistory = [&](const label a, const label b, vec3& h)
            {
                const auto iter =
                    lastRow.find(identityKey(origProc_[a], origId_[a]));
                if (iter == lastRow.end()) return false;
                const label row = iter->second;
                for (label q = nbrStart_[row]; q < nbrStart_[row + 1]; ++q)
                {
                    const label other = nbr_[q];
                    if
                    (
                        lastOrigId_[other] == origId_[b]
                     && lastOrigProc_[other] == origProc_[b]
                    )
                    {
                        h = history_[q];
                        return true;
                    }
                }
                return false;
            };
            for (label k = start[i]; k < start[i + 1]; ++k)
            {
                const label j = nbr[k];
                vec3 h;
                if (lastHistory(i, j, h))
                {
                    history[k] = h;
                }
                else if (lastHistory(j, i, h))
                {
                    history[k] = -h;
                }
            }
        }
    }

    nbr.resize(nPairs);
    history.resize(nPairs);
    nbrStart_.swap(start);
    nbr_.swap(nbr);
    history_.swap(history);

    // The same expressions as pairGeometry's own, once a rebuild
    auto massBody = [&](const label i)
    {
        contactLaw::body b;
        b.radius = r_[i];
        b.mass = m_[i];
        return b;
    };
    pairConstants_.resize(nbr_.size());
    for (label i = 0; i < nReal_; ++i)
    {
        const contactLaw::body bi = massBody(i);
        for (label k = nbrStart_[i]; k < nbrStart_[i + 1]; ++k)
        {
            pairConstants_[k] =
                contactLaw::pairConstantsOf(bi, massBody(nbr_[k]));
        }
    }

    xBuild_.assign(x_.begin(), x_.begin() + nReal_);
    wallCandidateStart_.assign(nReal_ + 1, 0);
    wallCandidates_.clear();
    for (label i = 0; i < nReal_; ++i)
    {
        const label bin = wallBin(toFoam(x_[i]));
        const auto iter =
            bin < 0 ? wallBinFaces_.end() : wallBinFaces_.find(bin);
        if (iter != wallBinFaces_.end())
        {
            wallCandidates_.insert
            (
                wallCandidates_.end(),
                iter->second.begin(),
                iter->second.end()
            );
        }
        wallCandidateStart_[i + 1] = label(wallCandidates_.size());
    }

    ++rebuilds_;
}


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

    const label n = nReal_;
    const contactLaw::contactParameters& params = pair_.parameters();

    std::fill(F_.begin(), F_.end(), vec3());
    std::fill(T_.begin(), T_.end(), vec3());

    // The spins of this sub-step, once for every pair
    const label nAll = label(x_.size());
    W_.resize(nAll);
    for (label i = 0; i < nAll; ++i)
    {
        W_[i] = invI_[i]*L_[i];
    }

    // Particle-particle: the touching pairs of the list gathered a block at
    // a time, the law on the block side by side (greenSandContactBatch),
    // then the forces summed into the particles in the list's order, so
    // each particle's sum is the one a pair-by-pair loop makes
    contactLaw::contactBatch<contactBatchSize> batch;
    label pairOf[contactBatchSize];
    label firstOf[contactBatchSize];
    int m = 0;
    contactOverlap& overlap = pair_.overlap();

    auto flush = [&]()
    {
        contactLaw::greenSandContactBatch(batch, params, h, m);
        for (int c = 0; c < m; ++c)
        {
            overlap.add(batch.overlapRatio[c]);
            const label k = pairOf[c];
            const label i = firstOf[c];
            const label j = nbr_[k];
            history_[k] = batch.history(c);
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
        for (label k = k0; k < k1; ++k)
        {
            const label j = nbr_[k];
            const vec3 d = xi - x_[j];
            const double touch = ri + r_[j];
            const double dSqr = dot(d, d);
            // Apart, or at one centre (no normal): no contact
            if (dSqr >= touch*touch || dSqr <= 0)
            {
                history_[k] = vec3();
                continue;
            }

            batch.set
            (
                m, d, Ui - U_[j], Wi, W_[j], ri, r_[j], pairConstants_[k],
                history_[k]
            );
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

    // Particle-wall: mesh sites as PairCollision classifies them, and the
    // walls given by formula, all through greenSandWall
    const bool analytic = wall_.analyticWallSets().size() > 0;

    // As OpenFOAM's PairCollision
    const scalar cosPhiMinFlatWall = 1 - SMALL;
    const scalar flatWallDuplicateExclusion = Foam::sqrt(1 - cosPhiMinFlatWall);

    DynamicList<point> flatPoints, otherPoints, sharpPoints;
    DynamicList<vector> flatU, otherU, sharpU;
    DynamicList<label> flatPatch, otherPatch, sharpPatch;
    DynamicList<scalar> flatExclusion, otherDistances, sharpExclusion;

    auto duplicate = [](const UList<point>& list, const point& x,
        const UList<scalar>& tolSqr)
    {
        forAll(list, i)
        {
            if (magSqr(list[i] - x) < tolSqr[i]) return true;
        }
        return false;
    };

    for (label i = 0; i < n; ++i)
    {
        const label w0 = wallCandidateStart_[i];
        const label w1 = wallCandidateStart_[i + 1];
        if (w0 == w1 && !analytic)
        {
            if (!last && wallTouchedSince(i, s - 1))
            {
                // Drop the records no contact touched, as after a
                // pairCollision sub-step
                parcels_[i]->collisionRecords().update();
            }
            continue;
        }

        const point pos(toFoam(x_[i]));
        const scalar r = r_[i];
        flatPoints.clear(); flatU.clear(); flatExclusion.clear();
        otherPoints.clear(); otherU.clear(); otherDistances.clear();
        sharpPoints.clear(); sharpU.clear(); sharpExclusion.clear();
        flatPatch.clear(); otherPatch.clear(); sharpPatch.clear();

        for (label q = w0; q < w1; ++q)
        {
            const label w = wallCandidates_[q];
            // Apart from the face's plane by a radius: no contact
            const vector& normal = wallNormal_[w];
            const scalar height = (pos - wallCentre_[w]) & normal;
            if (mag(height) >= r)
            {
                continue;
            }

            // A lower bound on the distance to any point of the face, from
            // the circle round its points (radius) and how far they stand
            // off its plane: beyond a radius, no contact. Most faces beside
            // the one under a particle go here rather than to nearestPoint
            // below. The margin (1e-6) leaves every face near the bound to
            // the exact test, so the contacts are unchanged
            {
                const vector inPlane(pos - wallCentre_[w] - height*normal);
                const scalar across = max(mag(inPlane) - wallRadius_[w], 0);
                const scalar off = max(mag(height) - wallOffPlane_[w], 0);
                if (sqr(across) + sqr(off) > sqr(r)*(1 + 1e-6))
                {
                    continue;
                }
            }

            const face& f = wallLocalFace_[w];
            const pointField& points = wallPoints_[w];

            // A planar face: the projection, when inside every edge, is
            // the nearest point; else (an edge or corner) OpenFOAM's
            pointHit nearest(false, pos, GREAT, false);
            bool inside = wallPlanar_[w];
            const point projection(pos - height*normal);
            for (label e = 0; inside && e < f.size(); ++e)
            {
                const point& a = points[f[e]];
                const point& b = points[f.nextLabel(e)];
                inside = (((b - a) ^ (projection - a)) & normal) >= 0;
            }
            if (inside)
            {
                nearest = pointHit(true, projection, mag(height), false);
            }
            else
            {
                nearest = f.nearestPoint(pos, points);
            }
            if (nearest.distance() >= r)
            {
                continue;
            }
            const point& nearPt = nearest.rawPoint();
            const vector toWall(normalised(nearPt - pos));
            const scalar alignment = normal & toWall;
            const vector& Uw = wallU_[w];

            if (alignment > cosPhiMinFlatWall)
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
                    flatU.append(Uw);
                    flatPatch.append(wallCoefficientPatch_[w]);
                    flatExclusion.append(sqr(r) - sqr(nearest.distance()));
                }
            }
            else
            {
                otherPoints.append(nearPt);
                otherU.append(Uw);
                otherPatch.append(wallCoefficientPatch_[w]);
                otherDistances.append(nearest.distance());
            }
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

        if (flatPoints.size() || sharpPoints.size() || analytic)
        {
            vector force, torque;
            wall_.evaluateSites
            (
                *parcels_[i],
                bodyOf(i),
                flatPoints,
                flatU,
                flatPatch,
                sharpPoints,
                sharpU,
                sharpPatch,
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
    for (label i = 0; pairHistories && i < n; ++i)
    {
        parcelType& pi = *parcels_[i];
        for (label k = nbrStart_[i]; k < nbrStart_[i + 1]; ++k)
        {
            const contactLaw::vec3& h = history_[k];
            if (h.x == 0 && h.y == 0 && h.z == 0)
            {
                continue;
            }
            const label j = nbr_[k];
            pi.collisionRecords().matchPairRecord
            (
                origProc_[j],
                origId_[j]
            ).collisionData() = toFoam(h);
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
        }
    }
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
void Foam::GreenSandFast<CloudType>::advance
(
    TrackCloudType& cloud,
    typename parcelType::trackingData& td
)
{
    using contactLaw::vec3;

    const Time& time = this->owner().db().time();
    const polyMesh& mesh = this->owner().mesh();
    const scalar deltaT = time.deltaTValue();
    const bool writing = time.writeTime();

    if (!wallBinsBuilt_)
    {
        buildWallBins();
        findCyclics();
        if (Pstream::parRun() && returnReduce(cyclicPoint_.size(), sumOp<label>()))
        {
            FatalIOErrorInFunction(this->coeffDict())
                << typeName << " does not take cyclic patches in a parallel"
                << " run; select pairCollision as collisionModel in "
                << this->dict().name() << " or run serially" << nl
                << exit(FatalIOError);
        }
    }
    refreshWallVelocities();

    // Gather. The last step's list holds for the same particles in the
    // same order (its images and their entries stay; the drift check below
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
        reduce(sameParticles, andOp<bool>());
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
    aCoupled_.resize(n); aNonCoupled_.resize(n); dUTrans_.resize(n);
    bCoupled_.resize(n); massEff_.resize(n);
    wallTouched_.assign(n, 0);

    const auto& forces = cloud.forces();
    scalar minRayleighTime = VGREAT;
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
        massEff_[i] = forces.massEff(p, td, m_[i]);
        aCoupled_[i] = (Fcp.Sp()*td.Uc() + Fcp.Su())/massEff_[i];
        bCoupled_[i] = Fcp.Sp()/massEff_[i];
        aNonCoupled_[i] = Fncp.Su()/massEff_[i];
        dUTrans_[i] = Zero;
    }

    // The sub-steps from the smallest Rayleigh time, taken in this walk
    // rather than one of its own (GreenSandPair::minRayleighTime)
    const label nSub =
        pair_.nSubCycles(returnReduce(minRayleighTime, minOp<scalar>()));
    const scalar h = deltaT/nSub;

    const label rebuilds0 = rebuilds_;
    if (!sameParticles)
    {
        buildNeighbours
        (
            listBuilt_ ? historySource::lastStep : historySource::records
        );
        listBuilt_ = true;
    }

    // The sub-steps, on the arrays
    const auto& integrator = cloud.UIntegrator();
    const double halfSkinSqr = 0.25*skin_*skin_;

    auto subStep = [&](const label s)
    {
        double maxMoveSqr = 0;
        for (label i = 0; i < n; ++i)
        {
            if (held_[i])
            {
                // At rest, but the air still drags on it and loses that
                // momentum, as on the pairCollision path
                const vector dU =
                    integrator.delta
                    (
                        vector::zero,
                        h,
                        aCoupled_[i] + aNonCoupled_[i],
                        bCoupled_[i]
                    );
                dUTrans_[i] -= massEff_[i]*(dU - aNonCoupled_[i]*h);
                continue;
            }
            const double halfKick = 0.5*h/m_[i];
            U_[i] = U_[i] + halfKick*F_[i];
            L_[i] = L_[i] + 0.5*h*T_[i];

            const vector U(toFoam(U_[i]));
            const vector dU =
                integrator.delta
                (
                    U,
                    h,
                    aCoupled_[i] + aNonCoupled_[i],
                    bCoupled_[i]
                );
            dUTrans_[i] -= massEff_[i]*(dU - aNonCoupled_[i]*h);
            U_[i] = U_[i] + toContact(dU);

            x_[i] = x_[i] + h*U_[i];
            const vec3 moved = x_[i] - xBuild_[i];
            maxMoveSqr = std::max(maxMoveSqr, dot(moved, moved));
        }

        if (Pstream::parRun())
        {
            // One list for all: the lent images change at a rebuild
            reduce(maxMoveSqr, maxOp<double>());
        }
        if (maxMoveSqr > halfSkinSqr)
        {
            buildNeighbours(historySource::subStep);
        }
        else
        {
            moveGhosts();
            updateHalo();
        }

        contactForces(time.value(), h, s, s == nSub);

        for (label i = 0; i < n; ++i)
        {
            if (held_[i])
            {
                continue;
            }
            U_[i] = U_[i] + (0.5*h/m_[i])*F_[i];
            L_[i] = L_[i] + 0.5*h*T_[i];
        }
    };

    if (nSub > 1)
    {
        subCycleTime subCycle(const_cast<Time&>(time), nSub);
        label s = 0;
        while (!(++subCycle).end())
        {
            subStep(++s);
        }
        subCycle.endSubCycle();
    }
    else
    {
        subStep(1);
    }

    // The pair histories go to the records for the fields written this
    // step; in between they live in the list
    writeRecords(writing, nSub);

    // Scatter; the air's momentum into the cell of the start of the step
    const bool coupled = cloud.solution().coupled();
    for (label i = 0; i < n; ++i)
    {
        parcelType& p = *parcels_[i];
        p.angularMomentum() = toFoam(L_[i]);
        p.f() = toFoam(F_[i]);
        p.torque() = toFoam(T_[i]);

        if (coupled)
        {
            cloud.UTrans()[p.cell()] += p.nParticle()*dUTrans_[i];
            cloud.UCoeff()[p.cell()] +=
                p.nParticle()*bCoupled_[i]*massEff_[i]*deltaT;
        }

        // Tracked once, at the velocity that lands it where the arrays have
        // it; its own velocity is given back after
        p.U() = toFoam((1.0/deltaT)*(x_[i] - x0_[i]));
    }

    // Track with the air's forces off: they are in the velocity already
    {
        PtrList<ParticleForce<typename CloudType::kinematicCloudType>> saved;
        saved.transfer(cloud.forces());
        td.part() = parcelType::trackingData::tpLinearTrack;
        Cloud<parcelType>& base = cloud;
        base.move(cloud, td, deltaT);
        cloud.forces().transfer(saved);
    }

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
        List<labelList> keys(Pstream::nProcs());
        List<vectorField> velocities(Pstream::nProcs());
        DynamicList<label> ownKeys;
        DynamicList<vector> ownU;
        for (label i = 0; i < n; ++i)
        {
            if (!given[i])
            {
                ownKeys.append(origProc_[i]);
                ownKeys.append(origId_[i]);
                ownU.append(toFoam(U_[i]));
            }
        }
        keys[Pstream::myProcNo()] = ownKeys;
        velocities[Pstream::myProcNo()] = ownU;
        Pstream::gatherList(keys);
        Pstream::scatterList(keys);
        Pstream::gatherList(velocities);
        Pstream::scatterList(velocities);

        std::unordered_map<uint64_t, vector> left;
        forAll(keys, proc)
        {
            for (label q = 0; q < velocities[proc].size(); ++q)
            {
                left[identityKey(keys[proc][2*q], keys[proc][2*q + 1])] =
                    velocities[proc][q];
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

    if (mesh.nSolutionD() < 3)
    {
        for (parcelType& p : cloud)
        {
            meshTools::constrainDirection(mesh, mesh.solutionD(), p.U());
        }
    }

    ++steps_;
    Info<< "    greenSandFast: " << nSub << " sub-steps, "
        << returnReduce(n, sumOp<label>()) << " particles, "
        << returnReduce(label(nbr_.size()), sumOp<label>())
        << " listed pairs, " << rebuilds_ - rebuilds0 << " list rebuilds"
        << (sameParticles ? " (list kept from the last step)" : "") << endl;
}


// ************************************************************************* //
