/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::PositionTrackingCloud

Description
    The cloud as the fast engine's one tracking a fluid step sees it: a
    reference to the cloud, whose type selects a tracking that only moves
    the parcels to where the engine has put them, and where each parcel
    starts the step.

    Cloud::move hands its cloud argument's type down to each parcel's move.
    KinematicParcel::move splits a parcel's step into parts of at most
    maxCo (0.3) of it and calls the parcel's calc after each and at every
    face (the cell values, the dispersion, the forces and the velocity's
    integration): work the engine has already done over its sub-steps,
    and which it overrides, as it gives each parcel its own velocity back
    after the tracking. A move for this type without that call, along the
    step's straight line in one segment to each face
    (sandShotCloudTracking.H, for the solver's cloud), meets the same faces
    in the same order: the same patch hits and processor transfers, the
    positions to round-off; the cloud function objects' postMove sees a
    segment for each face met instead of each part.

    The start of a parcel's first segment (the cloud function objects'
    postMove takes it) is the position the engine gathered it at, the
    same bits as the parcel's own position: Cloud::move walks the parcels
    in the order they were gathered, so a cursor finds each one (by its
    address and its origProc and origId, so that a parcel that took a
    deleted one's memory does not take its start); any
    other (a later segment, an arrival from another processor) works its
    position out from the mesh, as KinematicParcel::move does.

    It also carries the step's time and the mesh's kept tet transforms
    (stationaryTetTransforms), with which a parcel's segment that ends in
    the tet it starts in is tracked without working them out again.

\*---------------------------------------------------------------------------*/

#ifndef PositionTrackingCloud_H
#define PositionTrackingCloud_H

#include "point.H"
#include "contactVector.H"
#include "stationaryTetTransforms.H"

#include <algorithm>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class PositionTrackingCloud
{
public:

    typedef typename CloudType::parcelType parcelType;


private:

    //- The cloud tracked
    CloudType& cloud_;

    //- The parcels in the order gathered, and where each starts the step
    const std::vector<parcelType*>& order_;
    const std::vector<contactLaw::vec3>& start_;
    const std::vector<label>& origProc_;
    const std::vector<label>& origId_;

    //- The next of them the walk is expected to reach
    size_t next_;

    //- The mesh's tet transforms, kept from step to step
    stationaryTetTransforms& tetTransforms_;

    //- The step's time
    const scalar trackTime_;


public:

    // Constructors

        PositionTrackingCloud
        (
            CloudType& cloud,
            const std::vector<parcelType*>& order,
            const std::vector<contactLaw::vec3>& start,
            const std::vector<label>& origProc,
            const std::vector<label>& origId,
            stationaryTetTransforms& tetTransforms,
            const scalar trackTime
        )
        :
            cloud_(cloud),
            order_(order),
            start_(start),
            origProc_(origProc),
            origId_(origId),
            next_(0),
            tetTransforms_(tetTransforms),
            trackTime_(trackTime)
        {}


    // Member Functions

        CloudType& cloud()
        {
            return cloud_;
        }

        stationaryTetTransforms& tetTransforms()
        {
            return tetTransforms_;
        }

        scalar trackTime() const
        {
            return trackTime_;
        }

        //- Where the parcel's segment starts: its position
        point segmentStart(const parcelType& p)
        {
            if (p.stepFraction() == 0)
            {
                // Not yet moved this step: at its gathered position. A
                // segment that did not move it finds it again
                if (next_ > 0 && gathered(next_ - 1, p))
                {
                    return toPoint(start_[next_ - 1]);
                }
                // The walk's next parcel is the next gathered one; a few
                // further on should one be missing
                const size_t end = std::min(order_.size(), next_ + 8);
                for (size_t k = next_; k < end; ++k)
                {
                    if (gathered(k, p))
                    {
                        next_ = k + 1;
                        return toPoint(start_[k]);
                    }
                }
            }
            return p.position();
        }


private:

        //- Whether the k-th parcel gathered is this one
        bool gathered(const size_t k, const parcelType& p) const
        {
            return
                order_[k] == &p
             && origId_[k] == p.origId() && origProc_[k] == p.origProc();
        }

        static point toPoint(const contactLaw::vec3& x)
        {
            return point(x.x, x.y, x.z);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
