/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::ShotSlotInjection

Group
    grpLagrangianIntermediateInjectionSubModels

Description
    Sand entering through the shot slot: particles of one diameter injected
    on a regular lattice over the slot's cross-section (a parallelogram
    spanned by span1 and span2 from origin), layer after layer, each layer
    moving into the chamber at the sand's speed.

    The lattice spacing exceeds the diameter, so injected particles never
    overlap each other: a DEM contact law must not start from an overlap.
    Each particle is moved in the slot plane by a random offset of at most
    jitter*(spacing - diameter)/2 so that the stream is not a crystal (the
    same offsets in serial, parallel and restarted runs; another seed gives
    another realisation of the same shot, for the scatter of repeated runs).

    Four modes (keyword mode):
    - velocity (default): the speed is a Function1 of time (e.g. a table
      from video footage of the shot); one layer enters each time the sand
      has advanced one spacing, so the mass flow follows as
      rho (pi d^3/6) n_lattice speed/spacing;
    - massFlow: speed and massFlowRate [kg/s] are Function1s of time; a
      layer enters each time one layer's mass has flowed. The layers are
      then further apart than the spacing (a mass flow that would pack
      them closer stops the run with an error);
    - pressureDriven: the sand enters with the air. Its speed is the mean
      air velocity across the slot patch (patch) in the injection
      direction, set by the air inlet condition there (e.g.
      uniformTotalPressure with the hopper's shot pressure history), and
      its mass flow is rho_p sandVolumeFraction speed A_slot. The filling
      rate then follows from the pressure and the vents. Needs the coupled
      air;
    - hopperPressure: the machine's drive. The mass flow is the lumped
      sand column's (constant/shotColumn, class shotColumn: the hopper's
      pressure table against the chamber's pressure at the slot), the
      same model that sets the air's inflow (shotInletVelocity). The
      layers enter at the column's sand speed, or faster where the
      lattice is less dense than the column's sand (the stream leaving
      the slot dilates): at least massFlow spacing/layerMass.

    A layer waits while the sand below the slot has not moved on: when a
    particle's centre lies within 1.5 diameters of the slot plane (plus the
    step's advance) over the slot's cross-section, the new layer would be
    placed into it. The step's advance widens the gate: on long steps it
    also holds back layers still in free flight. Setting 1 of the chamber
    (run/disamatic/README.md; its layers enter at up to 6.6 m/s) took
    375.7 g on steps of 180 us, which moved a layer by up to 0.30 d, 398.3
    g on steps of 90 us (0.15 d) and 404 g on 45 us. A step that moves a
    layer by more than maxLayerAdvance diameters (default 0.2) and on
    which the gate holds a layer gets a warning (once) naming
    system/controlDict's deltaT and the step that keeps within it; the log
    gives the largest advance of the shot so far.
    The shot's drive then runs ahead of what the chamber
    can take (the chamber full under the slot at the end of a shot, or
    the stream slowed in the slot), and the layers it would add are held
    back (heldLayers, kept over restarts) instead of injected overlapping;
    the log's "Sand held back at the slot" gives their mass, so that the
    sand injected plus the sand held back is the drive's.
    Without this a full slot took new layers on top of resting sand, with
    overlaps up to 1.97 radii (contactOverlap).

    The plug strikes what lies in its way (plugImpact, default true): a
    particle in the slot's mouth (where the gate looks) that moves into the
    chamber slower than the layers and touches no particle deeper in is
    set moving at the layer speed along the direction, its other
    components kept. The plug is the hopper's sand column coming out of
    the slot, far heavier than a cluster, so a plastic impact leaves the
    cluster with the plug's speed. Without it a cluster thrown back into
    the mouth by a rebound in the stream lingered there, rising and
    falling back under gravity, and kept the whole slot shut meanwhile
    (15-20 ms a time): the chamber's shot at 100 times the sand's modulus
    lost 155-259 g of its 490 g that way (setting 3, 2026-12-22); with
    the plug the slot holds back 57-70 g from E to 100 E. A particle resting on the sand below (the stream backed
    up to the slot, the chamber full under it) is not struck: the layer
    waits. The log gives the strikes and the momentum they gave, as a
    share of the momentum the sand entered with.

    The sand entering displaces air: the part of the next layer that has
    crossed the slot plane (the fraction of the progress past the last
    whole layer) is counted at its lattice sites' cells by
    addPendingVolume, so the particle volume fraction the air sees grows
    smoothly, not by a layer at once.

    Tables of time must increase strictly and hold no negative value;
    otherwise the run stops naming the file and entry.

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
        maxLayerAdvance 0.2;            // of the diameter, a step (default)
        seed            0;              // of the jitter (default 0)
        plugImpact      true;           // strike the mouth's free particles
                                        // (default true)
        speed           table ((0 4) (0.3 4));   // [m/s]

        // mode massFlow: also
        massFlowRate    table ((0 0.5) (0.3 0.5));   // [kg/s]

        // mode pressureDriven: instead of speed
        patch              shotSlot;    // the air inlet patch of the slot
        sandVolumeFraction 0.3;         // sand volume / stream volume

        // mode hopperPressure: no speed; constant/shotColumn drives it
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
public:

    //- How the sand's speed and mass flow are set
    enum class shotMode { velocity, massFlow, pressureDriven, hopperPressure };


private:

    // Private data

        shotMode mode_;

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

        //- Seed of the jitter (another seed: a statistically equal shot)
        label seed_;

        //- Injection speed against time (relative to SOI); velocity and
        //  massFlow modes
        autoPtr<Function1<scalar>> speed_;

        //- Mass flow against time (relative to SOI); massFlow mode
        autoPtr<Function1<scalar>> massFlowRate_;

        //- Air inlet patch and sand volume fraction; pressureDriven mode
        label patchi_;
        scalar sandVolumeFraction_;

        //- Speed of the layers entering this step; hopperPressure mode
        scalar layerSpeed_;

        //- Cell of each lattice site's first position (-1: not on this
        //  processor), found on first use
        mutable labelList siteCells_;

        //- Lattice points in the slot plane
        List<vector> lattice_;

        //- Progress (layers, real) and travel distance since SOI at the
        //  start and end of the current step
        scalar layers0_, layers1_;
        scalar distance0_, distance1_;

        //- Time (from SOI) up to which the pressure-driven state is
        //  integrated, and that state
        scalar stateTime_;
        scalar stateLayers_;
        scalar stateDistance_;

        //- Layers the drive gave that the slot held back (its sand had not
        //  moved on), taken off the progress
        scalar heldLayers_;

        //- The largest a step has moved a layer, over the diameter (kept
        //  over restarts), and the most allowed (maxLayerAdvance)
        scalar largestAdvance_;
        scalar maxLayerAdvance_;
        bool warnedLongStep_;

        //- Whether the plug strikes the free particles in the slot's mouth
        //  (plugImpact, default on); the strikes, the momentum they gave
        //  and the momentum the sand entered with [kg m/s] (kept over
        //  restarts)
        bool plugImpact_;
        label struckParticles_;
        scalar plugMomentum_;
        scalar enteringMomentum_;

        //- This processor's entering momentum since the last info
        scalar pendingMomentum_;


    // Private Member Functions

        //- Check a Function1 entry given as a table: time strictly
        //  increasing, no negative value
        void checkTable(const word& key) const;

        //- Mass of one lattice layer [kg]
        scalar layerMass() const;

        //- Mean air speed across the slot patch into the chamber [m/s]
        scalar airSpeed() const;

        //- Progress (layers) and distance since SOI at time t (from SOI)
        void progress(const scalar t, scalar& layers, scalar& distance);

        //- Build the lattice of the slot cross-section
        void makeLattice();

        //- The gate held a layer on a step whose advance (over the
        //  diameter) is above maxLayerAdvance: warn, once
        void warnLongStep(const scalar time1, const scalar advance);

        //- Speed of the layers entering at time t (from SOI) [m/s]
        scalar layerSpeed(const scalar t) const;

        //- How deep below the slot plane a new layer's particles reach
        //  into the sand below: 1.5 d plus the step's advance
        scalar gateReach() const;

        //- Whether a position lies in the slot's mouth: above depth reach
        //  (and less than a diameter above the plane), over the slot's
        //  cross-section widened by margin on each side
        bool inMouth
        (
            const vector& position,
            const scalar reach,
            const scalar margin
        ) const;

        //- The plug strikes the particles in the mouth that are slower
        //  than it and touch no particle deeper in: they leave at the
        //  layer speed (all processors' particles looked at). Returns
        //  whether a particle (any processor) lies in the mouth, as
        //  slotOccupied
        bool strikeFreeParticles(const scalar t);

        //- Whether a particle (any processor) lies where the next layer
        //  would be placed
        bool slotOccupied() const;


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

        //- Write the injection info; keeps the pressure-driven state in
        //  the output properties for a restart
        virtual void info(Ostream& os);

        //- Add the volume [m^3] of the next layer that has entered the
        //  chamber by now to the cells of its lattice sites
        void addPendingVolume(scalarField& cellVolume) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "ShotSlotInjection.C"
#endif

#endif

// ************************************************************************* //
