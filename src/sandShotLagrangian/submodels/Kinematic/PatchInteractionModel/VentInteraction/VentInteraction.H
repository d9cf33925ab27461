/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::VentInteraction

Group
    grpLagrangianIntermediatePatchInteractionSubModels

Description
    Patch interaction of the sand with a mould chamber. Vent patches (the
    patches of the vent groups of constant/ventSettings, open or closed)
    are walls: steel inserts the sand rests against with the particle-wall
    law of the collision model, while the air crosses them through their
    resistance. A particle whose centre still reaches a wall or vent face
    (the wall law did not stop it within a step) is reflected with
    wallRestitution and wallFriction, and so are those reaching the
    patches named in reflectPatches (e.g. the shot slot, backed by the sand
    column in the hopper: sand cannot go back up); any other patch lets the
    particle leave the domain (escaped).

    Retained sand is the sand resting against a vent now: each time step a
    particle whose centre lies within restingGap radii of a vent face's
    plane, over that face (its cell owns the face), counts at that face's
    group; with clogging on, its projected area (times coverageFactor)
    covers that face, and the face's open fraction follows the covered
    area (not a tally: sand that rolls off uncovers the vent again).

    The totals of sand escaped are kept in the cloud's output properties,
    so they survive a restart.

Usage
    \verbatim
    patchInteractionModel ventInteraction;

    ventInteractionCoeffs
    {
        wallRestitution 1;   // mirror: the wall model did the contact
        wallFriction    0;
        restingGap      1.01; // centre within 1.01 radii of a vent face
        reflectPatches  (shotSlot);  // optional: open for the air, not the sand;
                                     // each name must match a patch
    }
    \endverbatim

SourceFiles
    VentInteraction.C

\*---------------------------------------------------------------------------*/

#ifndef VentInteraction_H
#define VentInteraction_H

#include "PatchInteractionModel.H"
#include "ventSettings.H"
#include "HashSet.H"
#include <unordered_map>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class VentInteraction Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class VentInteraction
:
    public PatchInteractionModel<CloudType>
{
    // Private data

        //- The vents of the mesh
        const ventSettings& vents_;

        scalar wallRestitution_;
        scalar wallFriction_;

        //- Largest centre distance from a vent face, in radii, of sand
        //  that rests against it
        scalar restingGap_;

        //- The vent faces each cell owns (mesh face indices), built on
        //  first use
        mutable bool ventCellsBuilt_;
        mutable std::unordered_map<label, std::vector<label>> ventFacesOfCell_;

        //- Patches the sand bounces off as off a wall (not vents)
        labelHashSet reflectPatches_;

        //- Mass [kg] resting against each vent group on this processor
        //  (the last census), and the hits of particle centres on each
        //  group's faces since the start of this run
        scalarList massRetained_;
        labelList nHits_;

        //- Mass [kg] that left through open (non-vent, non-wall) patches
        //  on this processor since the start of this run
        scalar massEscaped_;

        //- Totals of previous runs (from the output properties), all
        //  processors
        labelList nHits0_;
        scalar massEscaped0_;


    // Private Member Functions

        //- The sand resting against the vents now: the retained mass of
        //  each group and, with clogging, the vents' covered area
        void census();


public:

    //- Runtime type information
    TypeName("ventInteraction");


    // Constructors

        VentInteraction(const dictionary& dict, CloudType& cloud);

        VentInteraction(const VentInteraction<CloudType>& pim);

        virtual autoPtr<PatchInteractionModel<CloudType>> clone() const
        {
            return autoPtr<PatchInteractionModel<CloudType>>
            (
                new VentInteraction<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~VentInteraction() = default;


    // Member Functions

        const ventSettings& vents() const
        {
            return vents_;
        }

        //- Mass [kg] resting against each vent group, all processors
        scalarList massRetained() const;

        //- The mass resting against each vent group and the particle
        //  centres that reached its faces, all processors, from one
        //  reduction
        void groupTotals(scalarList& mass, labelList& hits) const;

        //- Mass [kg] that left the domain through open patches, all
        //  processors, since the start of the shot
        scalar massEscaped() const;

        //- Apply the interaction; return true if the particle was handled
        virtual bool correct
        (
            typename CloudType::parcelType& p,
            const polyPatch& pp,
            bool& keepParticle
        );

        //- Write the totals to the log and the output properties
        virtual void info(Ostream& os);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "VentInteraction.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
