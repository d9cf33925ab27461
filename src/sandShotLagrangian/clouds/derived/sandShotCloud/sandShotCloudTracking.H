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
    default chamber's shot). Each segment then is as OpenFOAM's (an
    explicit specialisation of particle::trackToAndHitFace): trackToFace,
    the age, the cloud function objects' postFace and postMove (the first
    segment's start from the engine's gathered position,
    PositionTrackingCloud::segmentStart), and hitFace with the cloud
    itself, so that patches, walls and processor faces act as before. A
    segment that ends in the tet it starts in (97-99.7 % of them) takes
    the tet's kept transform (stationaryTetTransforms) instead of
    trackToFace working it out again: the same bits.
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

// One segment of a parcel's step: its track to the next face or to the
// step's end, the cloud function objects, and the hit of the face met.
// direction is the step's whole displacement (hitFace takes it, as in
// KinematicParcel::move), fraction the part of the step still to go.
// A member of particle, so that a track that ends in the tet it starts in
// sets the coordinates from the kept transform (stationaryTetTransforms):
// trackToStationaryTri's no-hit branch, the same operations on the same
// numbers. A track that would meet a tet face is left to trackToFace,
// from the same state, as is every track on a moving mesh. The same bits
// need the same roundings: no fused multiply-adds here (-march=native
// allows them; OpenFOAM's library is built without)
#pragma GCC push_options
#pragma GCC optimize ("fp-contract=off")
template<>
inline void particle::trackToAndHitFace
(
    const vector& direction,
    const scalar fraction,
    PositionTrackingCloud<sandShotCloud>& tracking,
    trackingData& td
)
{
    typedef sandShotCloud::parcelType parcelType;

    sandShotCloud& cloud = tracking.cloud();
    parcelType& p = static_cast<parcelType&>(*this);
    parcelType::trackingData& ttd =
        static_cast<parcelType::trackingData&>(td);

    const point start = tracking.segmentStart(p);
    const scalar sfrac = stepFraction_;

    if (p.active())
    {
        const vector displacement =
            fraction*direction - deviationFromMeshCentre();

        bool withinTet = false;
        stationaryTetTransforms& tets = tracking.tetTransforms();
        if (tets.valid())
        {
            scalar* slot = tets.slot(celli_, tetFacei_, tetPti_);
            if (slot[0] == 0)
            {
                vector centre;
                scalar detA;
                barycentricTensor T;
                stationaryTetReverseTransform(centre, detA, T);
                stationaryTetTransforms::store(slot, detA, T);
            }

            // A positive, normal determinant: trackToStationaryTri's
            // displacement factor is 1 and its first hit fraction 1/detA
            const scalar detA = slot[0];
            if (detA > 0)
            {
                const barycentric y0 = coordinates_;
                const barycentric Tx1
                (
                    displacement & stationaryTetTransforms::tensor(slot)
                );
                const scalar muH = 1/detA;

                withinTet = true;
                for (label i = 0; i < 4; ++ i)
                {
                    if (std::isnormal(Tx1[i]) && Tx1[i] < 0)
                    {
                        const scalar mu = - y0[i]/Tx1[i];
                        if (0 <= mu && mu < muH)
                        {
                            withinTet = false;
                        }
                    }
                }

                if (withinTet)
                {
                    barycentric yH = y0 + muH*Tx1;
                    for (label i = 0; i < 4; ++ i)
                    {
                        yH.replace(i, max(scalar(0), yH[i]));
                    }
                    yH /= cmptSum(yH);

                    coordinates_ = yH;
                    facei_ = -1;
                    stepFraction_ += fraction*muH*detA;
                }
            }
        }

        tets.count(withinTet);
        if (!withinTet)
        {
            trackToFace(displacement, fraction);
        }
    }
    else
    {
        // Stuck to a wall: it stays, its time goes on
        stepFraction_ += fraction;
    }

    const scalar dt = (stepFraction_ - sfrac)*tracking.trackTime();
    p.age() += dt;

    if (p.active() && onFace())
    {
        cloud.functions().postFace(p, ttd.keepParticle);
    }

    cloud.functions().postMove(p, dt, start, ttd.keepParticle);

    if (p.active() && onFace() && ttd.keepParticle)
    {
        hitFace(direction, cloud, ttd);
    }
}
#pragma GCC pop_options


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

    parcelType& p = static_cast<parcelType&>(*this);
    parcelType::trackingData& ttd =
        static_cast<parcelType::trackingData&>(td);

    ttd.switchProcessor = false;
    ttd.keepParticle = true;

    // The rest of the step in one segment to the next face: maxCo splits
    // a step so that calc integrates the forces in short parts, and there
    // is no calc here. The velocity is read again after each face (a
    // patch's interaction may have changed it)
    while (ttd.keepParticle && !ttd.switchProcessor && p.stepFraction() < 1)
    {
        p.trackToAndHitFace(trackTime*U_, 1 - p.stepFraction(), tracking, ttd);
    }

    return ttd.keepParticle;
}

} // End namespace Foam

#endif

// ************************************************************************* //
