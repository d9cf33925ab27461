/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "GreenSandWall.H"
#include "greenSandCoefficients.H"
#include "greenSandContact.H"
#include "contactLawConversion.H"
#include "collisionHistories.H"
#include "ventSettings.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::GreenSandWall<CloudType>::GreenSandWall
(
    const dictionary& dict,
    CloudType& cloud
)
:
    WallModel<CloudType>(dict, cloud, typeName),
    params_
    (
        contactLaw::makeContactParameters
        (
            greenSandCoefficients::readMaterial(cloud.constProps().dict()),
            greenSandCoefficients::readMaterial(this->coeffDict()),
            greenSandCoefficients::readContact(this->coeffDict())
        )
    ),
    sharpParams_(params_),
    ventParams_(),
    ventSharpParams_(),
    patchSet_(cloud.mesh().boundaryMesh().size(), -1),
    ventPatch_(cloud.mesh().boundaryMesh().size(), false),
    analyticWallsFound_(false),
    analyticWalls_(),
    flatVelocities_(),
    sharpVelocities_(),
    flatPatches_(),
    sharpPatches_(),
    overlap_(contactOverlap::New(cloud))
{
    sharpParams_.cohesionEnergy = 0;

    // A vent's U is the air crossing it, not a wall motion: its insert
    // stands still (found once, not at every site of every sub-step)
    const volVectorField::Boundary& Ub = cloud.U().boundaryField();
    forAll(Ub, patchi)
    {
        ventPatch_[patchi] = Ub[patchi].type() == "ventVelocity";
    }

    greenSandCoefficients::report("particle-wall", params_);

    readVentCoefficients();
}


// * * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * //

template<class CloudType>
bool Foam::GreenSandWall<CloudType>::touch
(
    typename CloudType::parcelType& p,
    const contactLaw::body& b,
    const point& site,
    const vector& wallVelocity,
    const contactLaw::contactParameters& params,
    const scalar dt,
    vector& force,
    vector& torque
) const
{
    const contactLaw::contactGeometry g =
        contactLaw::wallGeometry(b, toContact(site), toContact(wallVelocity));

    if (!g.touching())
    {
        return false;
    }

    vector* rollingRecord;
    vector& record =
        collisionHistories::wallHistories
        (
            p.collisionRecords(),
            site - toFoam(b.position),
            b.radius,
            contactLaw::rollingSpring(params),
            rollingRecord
        );

    contactLaw::vec3 history = toContact(record);
    contactLaw::vec3 rollingHistory =
        rollingRecord ? toContact(*rollingRecord) : contactLaw::vec3();

    const contactLaw::contactForces f =
        contactLaw::greenSandContact(g, params, history, rollingHistory, dt);

    record = toFoam(history);
    if (rollingRecord)
    {
        *rollingRecord = toFoam(rollingHistory);
    }
    overlap_.add(g.overlap/g.minRadius);

    force = toFoam(f.forceOnI);
    torque = toFoam(f.torqueOnI);
    return true;
}


template<class CloudType>
const Foam::List
<
    typename Foam::GreenSandWall<CloudType>::analyticWallsType*
>&
Foam::GreenSandWall<CloudType>::analyticWallSets() const
{
    if (!analyticWallsFound_)
    {
        // The function objects are the cloud's; the walls they own are
        // moved by them and loaded here
        auto& functions = const_cast<CloudType&>(this->owner()).functions();
        DynamicList<analyticWallsType*> sets;
        forAll(functions, i)
        {
            analyticWallsType* s =
                dynamic_cast<analyticWallsType*>(&functions[i]);
            if (s)
            {
                sets.append(s);
            }
        }
        analyticWalls_.transfer(sets);
        analyticWallsFound_ = true;
    }
    return analyticWalls_;
}


template<class CloudType>
contactLaw::contactParameters Foam::GreenSandWall<CloudType>::overlaid
(
    const dictionary& overrides
) const
{
    dictionary coeffs(this->coeffDict());
    coeffs.merge(overrides);
    return contactLaw::makeContactParameters
    (
        greenSandCoefficients::readMaterial(this->owner().constProps().dict()),
        greenSandCoefficients::readMaterial(coeffs),
        greenSandCoefficients::readContact(coeffs)
    );
}


template<class CloudType>
void Foam::GreenSandWall<CloudType>::readVentCoefficients()
{
    const fvMesh& mesh = this->owner().mesh();
    if
    (
        !IOobject
        (
            "ventSettings",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        ).typeHeaderOk<IOdictionary>(true)
    )
    {
        return;
    }

    const ventSettings& vents = ventSettings::New(mesh);
    const dictionary& groups = vents.dict().subDict("groups");
    DynamicList<contactLaw::contactParameters> flat, sharp;
    for (const ventSettings::ventGroup& group : vents.groups())
    {
        const dictionary& gDict = groups.subDict(group.name);
        if (!gDict.found("particleWall"))
        {
            continue;
        }
        flat.append(overlaid(gDict.subDict("particleWall")));
        sharp.append(flat.last());
        sharp.last().cohesionEnergy = 0;
        for (const label patchi : group.patchIDs)
        {
            patchSet_[patchi] = flat.size() - 1;
        }
        greenSandCoefficients::report
        (
            "particle-wall, vent group " + group.name,
            flat.last()
        );
    }
    ventParams_.transfer(flat);
    ventSharpParams_.transfer(sharp);
}


template<class CloudType>
const contactLaw::contactParameters&
Foam::GreenSandWall<CloudType>::parameters(testerWall& wall) const
{
    if (!wall.parametersSet())
    {
        if (wall.particleWall().empty())
        {
            wall.setParameters(params_);
        }
        else
        {
            wall.setParameters(overlaid(wall.particleWall()));
            greenSandCoefficients::report
            (
                "particle-wall " + wall.name(),
                wall.parameters()
            );
        }
    }
    return wall.parameters();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::GreenSandWall<CloudType>::pREff
(
    const typename CloudType::parcelType& p
) const
{
    return 0.5*p.d();
}


template<class CloudType>
bool Foam::GreenSandWall<CloudType>::controlsTimestep() const
{
    return false;
}


template<class CloudType>
Foam::label Foam::GreenSandWall<CloudType>::nSubCycles() const
{
    return 1;
}


template<class CloudType>
void Foam::GreenSandWall<CloudType>::evaluateSites
(
    typename CloudType::parcelType& p,
    const contactLaw::body& b,
    const UList<point>& flatSitePoints,
    const UList<vector>& flatSiteVelocities,
    const UList<label>& flatSitePatches,
    const UList<point>& sharpSitePoints,
    const UList<vector>& sharpSiteVelocities,
    const UList<label>& sharpSitePatches,
    const scalar t,
    const scalar dt,
    vector& force,
    vector& torque
) const
{
    force = Zero;
    torque = Zero;
    vector f, tau;

    // The mesh does not move, so a normal component of the wall's U is air
    // passing a porous wall (a distributor, a screen), not wall motion:
    // only the tangential part moves the contact (e.g. a turning ring)
    const point x(toFoam(b.position));
    auto meshSite = [&]
    (
        const point& site,
        const vector& Uwall,
        const contactLaw::contactParameters& params
    )
    {
        const vector toSite(site - x);
        const vector n(toSite/max(mag(toSite), VSMALL));
        if (touch(p, b, site, Uwall - (Uwall & n)*n, params, dt, f, tau))
        {
            force += f;
            torque += tau;
        }
    };

    // A vent group's own coefficients where it has them
    auto setOf = [this](const label patchi)
    {
        return patchi >= 0 && patchi < patchSet_.size() ? patchSet_[patchi] : -1;
    };
    forAll(flatSitePoints, sitei)
    {
        const label set = setOf(flatSitePatches[sitei]);
        meshSite
        (
            flatSitePoints[sitei],
            flatSiteVelocities[sitei],
            set < 0 ? params_ : ventParams_[set]
        );
    }
    forAll(sharpSitePoints, sitei)
    {
        const label set = setOf(sharpSitePatches[sitei]);
        meshSite
        (
            sharpSitePoints[sitei],
            sharpSiteVelocities[sitei],
            set < 0 ? sharpParams_ : ventSharpParams_[set]
        );
    }

    const List<analyticWallsType*>& sets = analyticWallSets();
    FixedList<point, testerWall::maxSites> points;
    FixedList<vector, testerWall::maxSites> velocities;
    for (analyticWallsType* set : sets)
    {
        set->noteSubStep(t);
        for (testerWall& wall : set->walls())
        {
            const label nSites =
                wall.sites(x, b.radius, t, points, velocities);
            for (label sitei = 0; sitei < nSites; ++sitei)
            {
                // A wall given by formula really moves: all of its
                // velocity counts
                if
                (
                    touch
                    (
                        p,
                        b,
                        points[sitei],
                        velocities[sitei],
                        parameters(wall),
                        dt,
                        f,
                        tau
                    )
                )
                {
                    force += f;
                    torque += tau;
                    wall.addContact(x, f, tau);
                }
            }
        }
    }
}


template<class CloudType>
void Foam::GreenSandWall<CloudType>::evaluateWall
(
    typename CloudType::parcelType& p,
    const List<point>& flatSitePoints,
    const List<WallSiteData<vector>>& flatSiteData,
    const List<point>& sharpSitePoints,
    const List<WallSiteData<vector>>& sharpSiteData
) const
{
    // The sites' wall velocities, in buffers kept between calls (this runs
    // for every particle at every sub-step)
    auto wallVelocities = [this]
    (
        const List<WallSiteData<vector>>& data,
        DynamicList<vector>& U,
        DynamicList<label>& patches
    ) -> const UList<vector>&
    {
        U.clear();
        patches.clear();
        for (const WallSiteData<vector>& site : data)
        {
            U.append
            (
                ventPatch_[site.patchIndex()] ? Zero : site.wallData()
            );
            patches.append(site.patchIndex());
        }
        return U;
    };

    // Within the collision sub-cycle the time is the sub-step's
    const Time& time = this->owner().mesh().time();
    vector force, torque;
    evaluateSites
    (
        p,
        contactBody(p),
        flatSitePoints,
        wallVelocities(flatSiteData, flatVelocities_, flatPatches_),
        flatPatches_,
        sharpSitePoints,
        wallVelocities(sharpSiteData, sharpVelocities_, sharpPatches_),
        sharpPatches_,
        time.value(),
        time.deltaTValue(),
        force,
        torque
    );
    p.f() += force;
    p.torque() += torque;
}


// ************************************************************************* //
