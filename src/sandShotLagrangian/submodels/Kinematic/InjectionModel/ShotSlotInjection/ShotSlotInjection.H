/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
-------------------------------------------------------------------------------
Class
    Foam::ShotSlotInjection

Group
    grpLagrangianIntermediateInjectionSubModels

Description
    Sand entering through the shot slot: particles of one diameter injected
    on a regular lattice over the slot's cross-section (a parallelogram
    spanned by span1 and span2 from origin), one lattice layer each time the
    sand has advanced one lattice spacing at the prescribed speed, a
    Function1 of time (e.g. a table from video footage of the shot).

    The lattice spacing exceeds the diameter, so injected particles never
    overlap each other: a DEM contact law must not start from an overlap.
    Each particle is moved in the slot plane by a random offset of at most
    jitter*(spacing - diameter)/2 so that the stream is not a crystal.

    The mass flow follows as rho (pi d^3/6) n_lattice speed/spacing.

Usage
    \verbatim
    shot
    {
        type            shotSlotInjection;
        SOI             0;              // start of the shot [s]
        duration        0.3;            // [s]
        massTotal       0;              // unused: one particle per parcel
        parcelBasisType fixed;
        nParticle       1;
        origin          (0.08 0.158 0.002);  // slot corner, inside [m]
        span1           (0.04 0 0);     // slot length [m]
        span2           (0 0 0.008);    // slot width [m]
        direction       (0 -1 0);       // into the chamber
        diameter        0.004;          // [m]
        spacing         0.0045;         // lattice spacing, > diameter [m]
        jitter          0.5;            // in [0, 1]
        speed           table ((0 4) (0.3 4));   // [m/s]
    }
    \endverbatim

SourceFiles
    ShotSlotInjection.C

\*---------------------------------------------------------------------------*/

#ifndef ShotSlotInjection_H
#define ShotSlotInjection_H

#include "InjectionModel.H"
#include "Function1.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class ShotSlotInjection
:
    public InjectionModel<CloudType>
{
    // Private data

        //- Injection duration [s]
        scalar duration_;

        //- Corner of the slot cross-section
        vector origin_;

        //- Edges of the slot cross-section
        vector span1_, span2_;

        //- Unit injection direction
        vector direction_;

        //- Particle diameter and lattice spacing
        scalar diameter_, spacing_;

        //- Relative random in-plane offset
        scalar jitter_;

        //- Injection speed against time (relative to SOI)
        autoPtr<Function1<scalar>> speed_;

        //- Lattice points in the slot plane
        List<vector> lattice_;

        //- First new layer and travel distance of the current injection
        label firstNewLayer_;
        scalar distance_;


    // Private Member Functions

        //- Distance travelled since SOI at time t (relative to SOI)
        scalar distance(const scalar t) const;

        //- Layers injected up to time t (relative to SOI)
        label layers(const scalar t) const;

        //- Build the lattice of the slot cross-section
        void makeLattice();


public:

    //- Runtime type information
    TypeName("shotSlotInjection");


    // Constructors

        //- Construct from dictionary
        ShotSlotInjection
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy
        ShotSlotInjection(const ShotSlotInjection<CloudType>& im);

        //- Construct and return a clone
        virtual autoPtr<InjectionModel<CloudType>> clone() const
        {
            return autoPtr<InjectionModel<CloudType>>
            (
                new ShotSlotInjection<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~ShotSlotInjection() = default;


    // Member Functions

        //- End time of injection
        virtual scalar timeEnd() const;

        //- Number of parcels to introduce in [time0, time1] (from SOI)
        virtual label parcelsToInject(const scalar time0, const scalar time1);

        //- Volume of parcels to introduce in [time0, time1] (from SOI)
        virtual scalar volumeToInject(const scalar time0, const scalar time1);

        //- Position and owner cell of a new parcel
        virtual void setPositionAndCell
        (
            const label parcelI,
            const label nParcels,
            const scalar time,
            vector& position,
            label& cellOwner,
            label& tetFacei,
            label& tetPti
        );

        //- Velocity and diameter of a new parcel
        virtual void setProperties
        (
            const label parcelI,
            const label nParcels,
            const scalar time,
            typename CloudType::parcelType& parcel
        );

        //- Parcel properties are not fully described by the model
        virtual bool fullyDescribed() const
        {
            return false;
        }

        //- Every parcel is injected
        virtual bool validInjection(const label)
        {
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "ShotSlotInjection.C"
#endif

#endif

// ************************************************************************* //
