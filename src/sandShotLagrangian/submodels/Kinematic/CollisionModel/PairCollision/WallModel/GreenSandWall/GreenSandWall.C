/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
\*---------------------------------------------------------------------------*/

#include "GreenSandWall.H"
#include "greenSandCoefficients.H"
#include "greenSandContact.H"
#include "contactLawConversion.H"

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
    analyticWallsFound_(false),
    analyticWalls_()
{
    sharpParams_.cohesionEnergy = 0;

    greenSandCoefficients::report("particle-wall", params_);
}


// * * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * //

template<class CloudType>
void Foam::GreenSandWall<CloudType>::evaluateSite
(
    typename CloudType::parcelType& p,
    const point& site,
    const WallSiteData<vector>& data,
    const contactLaw::contactParameters& params
) const
{
    // The mesh does not move, so a normal component of the wall's U is air
    // passing a porous wall (a distributor, a screen), not wall motion:
    // only the tangential part moves the contact (e.g. a turning ring)
    const vector toSite(site - p.position());
    const vector n(toSite/max(mag(toSite), VSMALL));
    const vector& Uwall = data.wallData();
    const vector UwallTangential(Uwall - (Uwall & n)*n);

    touch(p, site, UwallTangential, params);
}


template<class CloudType>
bool Foam::GreenSandWall<CloudType>::touch
(
    typename CloudType::parcelType& p,
    const point& site,
    const vector& wallVelocity,
    const contactLaw::contactParameters& params,
    vector& force,
    vector& torque
) const
{
    const contactLaw::contactGeometry g =
        contactLaw::wallGeometry
        (
            contactBody(p),
            toContact(site),
            toContact(wallVelocity)
        );

    if (!g.touching())
    {
        return false;
    }

    vector& record =
        p.collisionRecords().matchWallRecord
        (
            site - p.position(),
            pREff(p)
        ).collisionData();

    contactLaw::vec3 history = toContact(record);

    const contactLaw::contactForces f =
        contactLaw::greenSandContact
        (
            g,
            params,
            history,
            this->owner().mesh().time().deltaTValue()
        );

    record = toFoam(history);

    force = toFoam(f.forceOnI);
    torque = toFoam(f.torqueOnI);
    p.f() += force;
    p.torque() += torque;
    return true;
}


template<class CloudType>
void Foam::GreenSandWall<CloudType>::touch
(
    typename CloudType::parcelType& p,
    const point& site,
    const vector& wallVelocity,
    const contactLaw::contactParameters& params
) const
{
    vector force, torque;
    touch(p, site, wallVelocity, params, force, torque);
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
void Foam::GreenSandWall<CloudType>::evaluateAnalyticWall
(
    typename CloudType::parcelType& p,
    analyticWall& wall,
    const scalar t
) const
{
    FixedList<point, analyticWall::maxSites> points;
    FixedList<vector, analyticWall::maxSites> velocities;
    const label nSites =
        wall.sites(p.position(), pREff(p), t, points, velocities);
    if (!nSites)
    {
        return;
    }

    if (!wall.parametersSet())
    {
        if (wall.particleWall().empty())
        {
            wall.setParameters(params_);
        }
        else
        {
            dictionary coeffs(this->coeffDict());
            coeffs.merge(wall.particleWall());
            wall.setParameters
            (
                contactLaw::makeContactParameters
                (
                    greenSandCoefficients::readMaterial
                    (
                        this->owner().constProps().dict()
                    ),
                    greenSandCoefficients::readMaterial(coeffs),
                    greenSandCoefficients::readContact(coeffs)
                )
            );
            greenSandCoefficients::report
            (
                "particle-wall " + wall.name(),
                wall.parameters()
            );
        }
    }

    for (label sitei = 0; sitei < nSites; ++sitei)
    {
        // A wall given by formula really moves: all of its velocity counts
        vector force, torque;
        if
        (
            touch
            (
                p,
                points[sitei],
                velocities[sitei],
                wall.parameters(),
                force,
                torque
            )
        )
        {
            wall.addContact(p.position(), force, torque);
        }
    }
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
void Foam::GreenSandWall<CloudType>::evaluateWall
(
    typename CloudType::parcelType& p,
    const List<point>& flatSitePoints,
    const List<WallSiteData<vector>>& flatSiteData,
    const List<point>& sharpSitePoints,
    const List<WallSiteData<vector>>& sharpSiteData
) const
{
    forAll(flatSitePoints, sitei)
    {
        evaluateSite(p, flatSitePoints[sitei], flatSiteData[sitei], params_);
    }

    forAll(sharpSitePoints, sitei)
    {
        evaluateSite
        (
            p,
            sharpSitePoints[sitei],
            sharpSiteData[sitei],
            sharpParams_
        );
    }

    const List<analyticWallsType*>& sets = analyticWallSets();
    if (sets.size())
    {
        // Within the collision sub-cycle the time is the sub-step's
        const scalar t = this->owner().mesh().time().value();
        for (analyticWallsType* set : sets)
        {
            set->noteSubStep(t);
            for (analyticWall& wall : set->walls())
            {
                evaluateAnalyticWall(p, wall, t);
            }
        }
    }
}


// ************************************************************************* //
