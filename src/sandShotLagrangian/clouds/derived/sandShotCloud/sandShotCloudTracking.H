/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Description
    The parcels' move for the fast engine's one tracking a fluid step
    (PositionTrackingCloud of the solver's cloud): OpenFOAM v1912's
    KinematicParcel::move without its calc block and without maxCo's
    parts.

    An explicit specialisation of KinematicParcel<particle>::move for that
    cloud type: Cloud::move and CollidingParcel::move are OpenFOAM's, and
    only this tracking, which GreenSandFast::track alone asks for, leaves
    out the cell values, dispersion and force integration at each face
    (6-7 % of a chamber shot's and of the flowing column's samples, perf,
    2026-12-23) and tracks the rest of the step in one segment to the next
    face: maxCo (0.3 by default) splits the step only so that calc
    integrates the forces in short parts, and it cost four or more
    trackToFace calls a parcel a step (48 million segments over the
    default chamber's shot). Each segment then is as OpenFOAM's: trackToFace,
    the age, the cloud function objects' postFace and postMove (the first
    segment's start from the engine's gathered position,
    PositionTrackingCloud::segmentStart), and hitFace with the cloud
    itself, so that patches, walls and processor faces act as before.
    What calc did to the velocity the engine undid after the tracking, as
    it gives each parcel its own velocity back; the straight line is the
    same, its end to round-off.

    Included by sandShotCloud.H, before any use instantiates the move.

\*---------------------------------------------------------------------------*/

#ifndef sandShotCloudTracking_H
#define sandShotCloudTracking_H

#include "PositionTrackingCloud.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<>
template<>
inline bool KinematicParcel<particle>::move
(
    PositionTrackingCloud<sandShotCloud>& tracking,
    trackingData& td,
    const scalar trackTime
)
{
    typedef sandShotCloud::parcelType parcelType;

    sandShotCloud& cloud = tracking.cloud();
    parcelType& p = static_cast<parcelType&>(*this);
    parcelType::trackingData& ttd =
        static_cast<parcelType::trackingData&>(td);

    ttd.switchProcessor = false;
    ttd.keepParticle = true;

    while (ttd.keepParticle && !ttd.switchProcessor && p.stepFraction() < 1)
    {
        const point start = tracking.segmentStart(p);
        const scalar sfrac = p.stepFraction();

        // The step's displacement, the rest of it in one segment: maxCo
        // splits a step so that calc integrates the forces in short parts,
        // and there is no calc here
        const vector s = trackTime*U_;
        const vector d = p.deviationFromMeshCentre();
        const scalar f = 1 - p.stepFraction();

        if (p.active())
        {
            p.trackToFace(f*s - d, f);
        }
        else
        {
            // Stuck to a wall: it stays, its time goes on
            p.stepFraction() += f;
        }

        const scalar dt = (p.stepFraction() - sfrac)*trackTime;
        p.age() += dt;

        if (p.active() && p.onFace())
        {
            cloud.functions().postFace(p, ttd.keepParticle);
        }

        cloud.functions().postMove(p, dt, start, ttd.keepParticle);

        if (p.active() && p.onFace() && ttd.keepParticle)
        {
            p.hitFace(s, cloud, ttd);
        }
    }

    return ttd.keepParticle;
}

} // End namespace Foam

#endif

// ************************************************************************* //
