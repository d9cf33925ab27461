/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives

Description
    GreenSandFast: the wall faces near the sand: binned once, their
    velocities refreshed each step, and the bin of a point.
    Included by GreenSandFast.H (template definitions).
\*---------------------------------------------------------------------------*/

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

    // Every corner turning the same way about the normal
    bool convex = planar;
    forAll(f, e)
    {
        const point& a = points[f[e]];
        const point& b = points[f.nextLabel(e)];
        const point& c = points[f.nextLabel(f.fcIndex(e))];
        convex = convex && (((b - a) ^ (c - b)) & normal) > 0;
    }

    wallPoints_.push_back(points);
    wallLocalFace_.push_back(f);
    wallNormal_.push_back(normal);
    wallCentre_.push_back(centre);
    wallRadius_.push_back(radius);
    wallOffPlane_.push_back(offPlane);
    wallU_.push_back(Zero);
    wallPlanar_.push_back(planar);
    wallConvex_.push_back(convex);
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

    // Each bin's faces in the order they were binned (the candidates'
    // order, which the sites' classification follows)
    wallBinRun_ = identityTable(label(bins.size()));
    wallBinStart_.assign(1, 0);
    wallBinFaces_.clear();
    for (const auto& bin : bins)
    {
        wallBinRun_.insert
        (
            uint64_t(bin.first), label(wallBinStart_.size()) - 1
        );
        wallBinFaces_.insert
        (
            wallBinFaces_.end(), bin.second.begin(), bin.second.end()
        );
        wallBinStart_.push_back(label(wallBinFaces_.size()));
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


// ************************************************************************* //
