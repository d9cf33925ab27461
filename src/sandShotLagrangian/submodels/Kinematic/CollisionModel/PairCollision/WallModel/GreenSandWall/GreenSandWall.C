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
    sharpParams_(params_)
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

    const contactLaw::contactGeometry g =
        contactLaw::wallGeometry
        (
            contactBody(p),
            toContact(site),
            toContact(UwallTangential)
        );

    if (!g.touching())
    {
        return;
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

    p.f() += toFoam(f.forceOnI);
    p.torque() += toFoam(f.torqueOnI);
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
}


// ************************************************************************* //
