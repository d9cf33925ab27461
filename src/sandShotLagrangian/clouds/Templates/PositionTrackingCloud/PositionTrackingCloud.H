/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::PositionTrackingCloud

Description
    The cloud as the fast engine's one tracking a fluid step sees it: a
    reference to the cloud, whose type selects a tracking that only moves
    the parcels to where the engine has put them.

    Cloud::move hands its cloud argument's type down to each parcel's move.
    KinematicParcel::move calls the parcel's calc at every face it meets
    (the cell values, the dispersion, the forces and the velocity's
    integration): work the engine has already done over its sub-steps, and
    which changes nothing here, as the engine takes the forces out and
    gives each parcel its own velocity back after the tracking. A move for
    this type without that call (sandShotCloudTracking.H, for the solver's
    cloud) tracks to the same faces in the same order: the same positions,
    patch hits, processor transfers and function-object calls, to the bit.

\*---------------------------------------------------------------------------*/

#ifndef PositionTrackingCloud_H
#define PositionTrackingCloud_H

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class PositionTrackingCloud
{
    //- The cloud tracked
    CloudType& cloud_;


public:

    typedef typename CloudType::parcelType parcelType;


    // Constructors

        explicit PositionTrackingCloud(CloudType& cloud)
        :
            cloud_(cloud)
        {}


    // Member Functions

        CloudType& cloud()
        {
            return cloud_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
