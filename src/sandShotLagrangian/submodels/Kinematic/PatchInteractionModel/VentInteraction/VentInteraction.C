/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "VentInteraction.H"
#include "wallPolyPatch.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::VentInteraction<CloudType>::VentInteraction
(
    const dictionary& dict,
    CloudType& cloud
)
:
    PatchInteractionModel<CloudType>(dict, cloud, typeName),
    vents_(ventSettings::New(cloud.mesh())),
    wallRestitution_
    (
        this->coeffDict().template getOrDefault<scalar>("wallRestitution", 1)
    ),
    wallFriction_
    (
        this->coeffDict().template getOrDefault<scalar>("wallFriction", 0)
    ),
    restingGap_
    (
        this->coeffDict().template getOrDefault<scalar>("restingGap", 1.01)
    ),
    ventCellsBuilt_(false),
    ventFacesOfCell_(),
    reflectPatches_
    (
        cloud.mesh().boundaryMesh().patchSet
        (
            this->coeffDict().template getOrDefault<wordRes>
            (
                "reflectPatches",
                wordRes()
            )
        )
    ),
    massRetained_(vents_.groups().size(), Zero),
    nHits_(vents_.groups().size(), Zero),
    massEscaped_(0),
    nHits0_(vents_.groups().size(), Zero),
    massEscaped0_(this->template getModelProperty<scalar>("massEscaped"))
{
    if (restingGap_ < 1)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "restingGap = " << restingGap_ << " must be at least 1 (a "
            << "particle's centre rests one radius from the face, less "
            << "its overlap) in " << this->coeffDict().name() << nl
            << exit(FatalIOError);
    }

    if
    (
        wallRestitution_ < 0 || wallRestitution_ > 1
     || wallFriction_ < 0 || wallFriction_ > 1
    )
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "wallRestitution and wallFriction must be in [0, 1] in "
            << this->coeffDict().name() << nl << exit(FatalIOError);
    }

    // Every reflectPatches name must match a patch: a misspelt slot would
    // otherwise let the sand escape through it unnoticed
    const wordRes reflectNames
    (
        this->coeffDict().template getOrDefault<wordRes>
        (
            "reflectPatches",
            wordRes()
        )
    );
    for (const wordRe& name : reflectNames)
    {
        if (cloud.mesh().boundaryMesh().patchSet(wordRes(1, name), false).empty())
        {
            FatalIOErrorInFunction(this->coeffDict())
                << "reflectPatches entry " << name << " in "
                << this->coeffDict().name() << " matches no patch; patches: "
                << cloud.mesh().boundaryMesh().names() << nl
                << exit(FatalIOError);
        }
    }

    // Totals of the run this one restarts from
    this->getModelProperty("nHits", nHits0_);
    if (nHits0_.size() != vents_.groups().size())
    {
        nHits0_.setSize(vents_.groups().size(), Zero);
    }
}


template<class CloudType>
Foam::VentInteraction<CloudType>::VentInteraction
(
    const VentInteraction<CloudType>& pim
)
:
    PatchInteractionModel<CloudType>(pim),
    vents_(pim.vents_),
    wallRestitution_(pim.wallRestitution_),
    wallFriction_(pim.wallFriction_),
    restingGap_(pim.restingGap_),
    ventCellsBuilt_(false),
    ventFacesOfCell_(),
    reflectPatches_(pim.reflectPatches_),
    massRetained_(pim.massRetained_),
    nHits_(pim.nHits_),
    massEscaped_(pim.massEscaped_),
    nHits0_(pim.nHits0_),
    massEscaped0_(pim.massEscaped0_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::VentInteraction<CloudType>::groupTotals
(
    scalarList& mass,
    labelList& hits
) const
{
    // Both in one gather and scatter (the counts exact as scalars)
    const label nGroups = massRetained_.size();
    scalarList total(2*nGroups);
    forAll(massRetained_, i)
    {
        total[i] = massRetained_[i];
        total[nGroups + i] = nHits_[i];
    }
    Pstream::listCombineGather(total, plusEqOp<scalar>());
    Pstream::listCombineScatter(total);
    mass = SubList<scalar>(total, nGroups);
    hits.setSize(nGroups);
    forAll(hits, i)
    {
        hits[i] = label(total[nGroups + i]) + nHits0_[i];
    }
}


template<class CloudType>
Foam::scalarList Foam::VentInteraction<CloudType>::massRetained() const
{
    scalarList mass;
    labelList hits;
    groupTotals(mass, hits);
    return mass;
}


template<class CloudType>
Foam::scalar Foam::VentInteraction<CloudType>::massEscaped() const
{
    return massEscaped0_ + returnReduce(massEscaped_, sumOp<scalar>());
}


template<class CloudType>
bool Foam::VentInteraction<CloudType>::correct
(
    typename CloudType::parcelType& p,
    const polyPatch& pp,
    bool& keepParticle
)
{
    const label groupi = vents_.groupOfPatch(pp.index());
    const bool isWall =
        isA<wallPolyPatch>(pp) || reflectPatches_.found(pp.index());

    if (groupi < 0 && !isWall)
    {
        // An open boundary (e.g. the shot slot): the particle leaves
        if (!polyPatch::constraintType(pp.type()))
        {
            massEscaped_ += p.nParticle()*p.mass();
        }
        return false;
    }

    // A vent is a wall: its centre should not have reached the face (the
    // wall law holds the sand one radius off); if it did, reflect it
    vector& U = p.U();
    const scalar e = wallRestitution_;
    const scalar mu = wallFriction_;
    if (groupi >= 0)
    {
        ++nHits_[groupi];
    }

    keepParticle = true;
    p.active(true);

    vector nw;
    vector Up;
    this->owner().patchData(p, pp, nw, Up);

    // Reflect the motion relative to the patch
    U -= Up;
    const scalar Un = U & nw;
    const vector Ut = U - Un*nw;
    if (Un > 0)
    {
        U -= (1 + e)*Un*nw;
    }
    U -= mu*Ut;
    U += Up;

    return true;
}


template<class CloudType>
void Foam::VentInteraction<CloudType>::census()
{
    const fvMesh& mesh = this->owner().mesh();
    const polyBoundaryMesh& patches = mesh.boundaryMesh();

    if (!ventCellsBuilt_)
    {
        forAll(patches, patchi)
        {
            if (vents_.groupOfPatch(patchi) < 0)
            {
                continue;
            }
            // The faces that vent (with plugs: those a plug covers)
            const polyPatch& pp = patches[patchi];
            const scalarField& coverage = vents_.coverage(patchi);
            forAll(pp, i)
            {
                if (coverage[i] > 0)
                {
                    ventFacesOfCell_[pp.faceCells()[i]].push_back
                    (
                        pp.start() + i
                    );
                }
            }
        }
        ventCellsBuilt_ = true;
    }

    massRetained_ = Zero;
    List<scalarField> covered(patches.size());
    forAll(patches, patchi)
    {
        if (vents_.groupOfPatch(patchi) >= 0)
        {
            covered[patchi].setSize(patches[patchi].size(), Zero);
        }
    }

    const vectorField& Cf = mesh.faceCentres();
    const vectorField& Sf = mesh.faceAreas();
    for (const auto& p : this->owner())
    {
        const auto it = ventFacesOfCell_.find(p.cell());
        if (it == ventFacesOfCell_.end())
        {
            continue;
        }
        const point x(p.position());
        const scalar r = 0.5*p.d();

        // The nearest vent face whose plane the sand touches
        label nearest = -1;
        scalar hNearest = GREAT;
        for (const label facei : it->second)
        {
            const scalar h = (Cf[facei] - x) & (Sf[facei]/mag(Sf[facei]));
            if (h < restingGap_*r && h < hNearest)
            {
                nearest = facei;
                hNearest = h;
            }
        }
        if (nearest < 0)
        {
            continue;
        }
        const label patchi = patches.whichPatch(nearest);
        massRetained_[vents_.groupOfPatch(patchi)] += p.nParticle()*p.mass();
        covered[patchi][nearest - patches[patchi].start()] +=
            p.nParticle()*constant::mathematical::pi*sqr(r);
    }

    forAll(patches, patchi)
    {
        if (vents_.groupOfPatch(patchi) >= 0)
        {
            vents_.setCoveredArea(patchi, covered[patchi]);
        }
    }
}


template<class CloudType>
void Foam::VentInteraction<CloudType>::info(Ostream& os)
{
    PatchInteractionModel<CloudType>::info(os);

    // Every time step (the cloud's info is): the sand at the vents now
    census();

    scalarList mass;
    labelList hits;
    groupTotals(mass, hits);

    forAll(vents_.groups(), groupi)
    {
        os  << "    Vent group " << vents_.groups()[groupi].name
            << ": centre hits = " << hits[groupi] << ", mass resting = "
            << mass[groupi] << nl;
    }

    const scalar escaped = massEscaped();
    os  << "    Mass escaped through open patches = " << escaped << nl;

    if (this->writeTime())
    {
        this->setModelProperty("nHits", hits);
        this->setModelProperty("massEscaped", escaped);
    }
}


// ************************************************************************* //
