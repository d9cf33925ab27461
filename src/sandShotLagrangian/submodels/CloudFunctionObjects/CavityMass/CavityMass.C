/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "CavityMass.H"
#include "Pstream.H"
#include "startTimeFile.H"
#include "volumeType.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::CavityMass<CloudType>::readCavities()
{
    const dictionary& cavitiesDict = this->coeffDict().subDict("cavities");
    names_ = cavitiesDict.toc();
    if (names_.empty())
    {
        FatalIOErrorInFunction(cavitiesDict)
            << "No cavity in " << cavitiesDict.name()
            << ": give each as name { min (x y z); max (x y z); } or as "
            << "name { surface \"name.stl\"; }" << nl << exit(FatalIOError);
    }

    const fvMesh& mesh = this->owner().mesh();
    boxes_.setSize(names_.size());
    surfaces_.setSize(names_.size());
    volumes_.setSize(names_.size());
    forAll(names_, i)
    {
        const dictionary& d = cavitiesDict.subDict(names_[i]);
        if (d.found("surface"))
        {
            // A closed surface in constant/triSurface (searchableSurface's
            // triSurfaceMesh, with its optional scale: 0.001 for mm)
            const fileName file(d.get<fileName>("surface"));
            const IOobject io
            (
                file,
                mesh.time().constant(),
                triSurfaceMesh::meshSubDir,
                mesh.time(),
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            );
            const fileName path
            (
                mesh.time().globalPath()/mesh.time().constant()
               /triSurfaceMesh::meshSubDir/file
            );
            if (!isFile(path))
            {
                FatalIOErrorInFunction(d)
                    << "Cavity " << names_[i] << ": no surface file "
                    << path << " (surface in " << d.name() << ")" << nl
                    << exit(FatalIOError);
            }
            surfaces_.set(i, new triSurfaceMesh(io, d));
            const triSurfaceMesh& s = surfaces_[i];
            if (!s.hasVolumeType())
            {
                FatalIOErrorInFunction(d)
                    << "Cavity " << names_[i] << ": surface " << file
                    << " is not closed, so it has no inside (close the "
                    << "recess over its mouth), in " << d.name() << nl
                    << exit(FatalIOError);
            }
            boxes_[i] = s.bounds();

            // Its volume from the divergence theorem over its triangles
            scalar volume = 0;
            const triSurface& tris = s;
            const pointField& points = tris.points();
            for (const labelledTri& t : tris)
            {
                volume +=
                    (points[t[0]] & (points[t[1]] ^ points[t[2]]))/6;
            }
            volumes_[i] = mag(volume);
        }
        else
        {
            boxes_[i] = boundBox(d.get<point>("min"), d.get<point>("max"));
            volumes_[i] = boxes_[i].volume();
        }
        if (volumes_[i] <= 0)
        {
            FatalIOErrorInFunction(d)
                << "Cavity " << names_[i] << " in " << d.name()
                << " has no volume: min " << boxes_[i].min() << ", max "
                << boxes_[i].max() << nl << exit(FatalIOError);
        }
    }

    if (packedSolidFraction_ <= 0 || packedSolidFraction_ > 1)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "packedSolidFraction = " << packedSolidFraction_ << " in "
            << this->coeffDict().name() << " must be in (0, 1]" << nl
            << exit(FatalIOError);
    }
    if (unfilledThreshold_ < 0 || unfilledThreshold_ > 1)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "unfilledThreshold = " << unfilledThreshold_ << " in "
            << this->coeffDict().name() << " must be in [0, 1]" << nl
            << exit(FatalIOError);
    }

    // The air cells of each cavity, by centre
    cavityCells_.setSize(names_.size());
    forAll(names_, i)
    {
        const boolList in(inside(i, mesh.cellCentres()));
        DynamicList<label> cells;
        forAll(in, celli)
        {
            if (in[celli])
            {
                cells.append(celli);
            }
        }
        cavityCells_[i].transfer(cells);
    }
    lastUnfilled_.setSize(names_.size(), 1);
}


template<class CloudType>
Foam::boolList Foam::CavityMass<CloudType>::inside
(
    const label i,
    const pointField& points
) const
{
    boolList in(points.size(), false);
    if (!surfaces_.set(i))
    {
        forAll(points, k)
        {
            in[k] = boxes_[i].contains(points[k]);
        }
        return in;
    }

    // The points in the surface's box, asked of the surface at once
    DynamicList<label> candidates;
    forAll(points, k)
    {
        if (boxes_[i].contains(points[k]))
        {
            candidates.append(k);
        }
    }
    List<volumeType> type;
    surfaces_[i].getVolumeType(pointField(points, candidates), type);
    forAll(candidates, k)
    {
        in[candidates[k]] = (type[k] == volumeType::INSIDE);
    }
    return in;
}


template<class CloudType>
void Foam::CavityMass<CloudType>::localUnfilled
(
    scalarList& volume,
    scalarList& unfilled
) const
{
    const fvMesh& mesh = this->owner().mesh();

    // The cloud's own solid fraction of each cell
    const tmp<volScalarField> ttheta(this->owner().theta());
    const scalarField& theta = ttheta().primitiveField();

    unfilled = scalarList(names_.size(), Zero);
    volume = scalarList(names_.size(), Zero);
    forAll(cavityCells_, i)
    {
        for (const label celli : cavityCells_[i])
        {
            const scalar V = mesh.V()[celli];
            volume[i] += V;
            if (theta[celli] < unfilledThreshold_*packedSolidFraction_)
            {
                unfilled[i] += V;
            }
        }
    }
}


template<class CloudType>
void Foam::CavityMass<CloudType>::openFile()
{
    if (!Pstream::master() || filePtr_.valid())
    {
        return;
    }

    filePtr_ = startTimeFile(*this, "cavityMass.dat", 10);
    OFstream& os = filePtr_();
    os  << "# cavityMass of cloud " << this->owner().name()
        << ": sand mass [kg] and fill fraction (solid volume over cavity"
        << " volume x " << packedSolidFraction_ << ") of each cavity, then"
        << " the unfilled part of its volume (air cells filled below "
        << unfilledThreshold_ << ")" << nl;
    forAll(names_, i)
    {
        os  << "# " << names_[i] << ": ";
        if (surfaces_.set(i))
        {
            os  << "surface " << surfaces_[i].searchableSurface::name()
                << ", ";
        }
        os  << "box " << boxes_[i].min() << ' ' << boxes_[i].max()
            << ", volume " << volumes_[i] << " m^3, "
            << cavityCells_[i].size() << " air cells" << nl;
    }
    os  << "# t";
    for (const word& name : names_)
    {
        os  << ' ' << name << "_mass " << name << "_fill";
    }
    for (const word& name : names_)
    {
        os  << ' ' << name << "_unfilled";
    }
    os  << nl;
}


template<class CloudType>
void Foam::CavityMass<CloudType>::write()
{
    Info<< "cavityFill: t = " << this->owner().time().value() << " s";
    forAll(names_, i)
    {
        Info<< ", " << names_[i] << ' '
            << (lastUnfilled_[i] > 0 ? "unfilled" : "filled") << " ("
            << 100*lastUnfilled_[i] << " % of its volume below "
            << unfilledThreshold_ << " of the packed fill)";
    }
    Info<< endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::CavityMass<CloudType>::CavityMass
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
    names_(),
    boxes_(),
    surfaces_(),
    volumes_(),
    packedSolidFraction_
    (
        this->coeffDict().template get<scalar>("packedSolidFraction")
    ),
    unfilledThreshold_
    (
        this->coeffDict().template getOrDefault<scalar>
        (
            "unfilledThreshold",
            0.5
        )
    ),
    cavityCells_(),
    lastUnfilled_(),
    filePtr_()
{
    readCavities();
}


template<class CloudType>
Foam::CavityMass<CloudType>::CavityMass(const CavityMass<CloudType>& cm)
:
    CloudFunctionObject<CloudType>(cm),
    names_(cm.names_),
    boxes_(cm.boxes_),
    surfaces_(),
    volumes_(cm.volumes_),
    packedSolidFraction_(cm.packedSolidFraction_),
    unfilledThreshold_(cm.unfilledThreshold_),
    cavityCells_(cm.cavityCells_),
    lastUnfilled_(cm.lastUnfilled_),
    filePtr_()
{
    // The surfaces are read again (a triSurfaceMesh is not copied)
    readCavities();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::scalarList Foam::CavityMass<CloudType>::localMasses() const
{
    scalarList mass(boxes_.size(), Zero);
    const label n = this->owner().size();
    pointField positions(n);
    scalarField particleMass(n);
    label k = 0;
    for (const typename CloudType::parcelType& p : this->owner())
    {
        positions[k] = p.position();
        particleMass[k] = p.nParticle()*p.mass();
        ++k;
    }
    forAll(boxes_, i)
    {
        const boolList in(inside(i, positions));
        forAll(in, k)
        {
            if (in[k])
            {
                mass[i] += particleMass[k];
            }
        }
    }
    return mass;
}


template<class CloudType>
void Foam::CavityMass<CloudType>::postEvolve()
{
    // The masses, the cavities' air volumes and their unfilled parts in one
    // gather and scatter over the processors
    const label nCavities = names_.size();
    scalarList volume, unfilled;
    localUnfilled(volume, unfilled);
    scalarList all(localMasses());
    all.append(volume);
    all.append(unfilled);
    Pstream::listCombineGather(all, plusEqOp<scalar>());
    Pstream::listCombineScatter(all);
    const scalarList mass(SubList<scalar>(all, nCavities));
    lastUnfilled_.setSize(nCavities);
    forAll(lastUnfilled_, i)
    {
        // A cavity smaller than a cell holds no cell centre: its fill
        // alone says whether it filled
        const scalar V = all[nCavities + i];
        lastUnfilled_[i] = V > 0 ? all[2*nCavities + i]/V : 0;
    }
    const scalar rhoSand = this->owner().constProps().rho0();
    const scalar t = this->owner().time().value();

    Info<< "cavityMass: t = " << t << " s";
    forAll(names_, i)
    {
        const scalar fill =
            mass[i]/(rhoSand*volumes_[i]*packedSolidFraction_);
        Info<< ", " << names_[i] << " = " << mass[i] << " kg (fill "
            << fill << ")";
    }
    Info<< endl;

    if (Pstream::master())
    {
        openFile();
        OFstream& os = filePtr_();
        os  << t;
        forAll(names_, i)
        {
            os  << ' ' << mass[i] << ' '
                << mass[i]/(rhoSand*volumes_[i]*packedSolidFraction_);
        }
        forAll(names_, i)
        {
            os  << ' ' << lastUnfilled_[i];
        }
        os  << nl;
        os.flush();
    }

    CloudFunctionObject<CloudType>::postEvolve();
}


// ************************************************************************* //
