/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::ventSettings

Description
    The vents of a mould chamber, read from constant/ventSettings: named
    groups of vent patches, the flow resistance of each group, which groups
    are open (the vent setting) and the optional clogging of vents by the
    sand resting on them. Vent patches are walls (the sand rests against
    the insert with the particle-wall law; VentInteraction counts it).

    One object per mesh (a MeshObject): the vent boundary conditions of p
    and U (ventPressure, ventVelocity) and the cloud's ventInteraction
    patch-interaction model all read the same settings.

    Pressure drop over a vent, with u the superficial air velocity through
    the vent face (outward positive) and f the open fraction left by
    clogging (1 for a clean vent):

        dp = A/f u + B/f^2 |u| u

    A group's plugs (ventPlug) make only the parts of its faces they cover
    vents: a face covered by a fraction c passes air at u/c through the
    plug, so its f is c times the clean fraction; an uncovered face is a
    wall to the air too.

    Resistance of a group, either given directly

        resistance { type coefficients; linear A; quadratic B; }

    ([A] = Pa s/m, [B] = kg/m^3), or from the vent's physical description,
    a vent insert with parallel slots

        resistance
        {
            type             slots;
            openAreaFraction phi;   // slot area / vent face area
            slotWidth        w;     // m, gap between the slot walls
            slotDepth        L;     // m, flow length through the insert
            lossCoefficient  K;     // entry + exit loss, default 1.5
        }

    giving A = 12 mu L/(w^2 phi) (laminar plane Poiseuille flow in the
    slot at the slot velocity u/phi; White, Fluid Mechanics, 7th ed.,
    sec. 6.8) and B = K rho/(2 phi^2) (sharp-edged entry K = 0.5 plus exit
    K = 1.0 at the slot velocity; White, sec. 6.9, table 6.5).

    Dictionary (constant/ventSettings):
    \verbatim
    openGroups      (swingPlate roof);  // the vent setting: others closed
    ambientPressure 0;                  // Pa, gauge, outside every vent
    clogging        false;              // vent clogging model switch
    cloggingCoeffs
    {
        coverageFactor  1;    // blocked area / projected particle area
        minOpenFraction 0.05; // a clogged vent never closes completely
    }
    groups
    {
        swingPlate { patches (swingPlateVent); resistance {...} }
        pocketPlugs                         // plugs set into a wall patch
        {
            patches (pressurePlate);
            resistance {...}
            plugs { plug1 { centre (0.05 0.03 0.048); diameter 0.008; } }
        }
        ...
    }
    \endverbatim

    The air density and viscosity come from constant/transportProperties
    (rhoInf, nu).

SourceFiles
    ventSettings.C

\*---------------------------------------------------------------------------*/

#ifndef ventSettings_H
#define ventSettings_H

#include "MeshObject.H"
#include "fvMesh.H"
#include "IOdictionary.H"
#include "volFields.H"
#include "wordRes.H"
#include "ventPlug.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class ventSettings Declaration
\*---------------------------------------------------------------------------*/

class ventSettings
:
    public MeshObject<fvMesh, TopologicalMeshObject, ventSettings>
{
public:

    //- One named group of vent patches
    struct ventGroup
    {
        word name;
        labelList patchIDs;
        bool open;

        //- Linear resistance coefficient A of a clean vent [Pa s/m]
        scalar linear;

        //- Quadratic resistance coefficient B of a clean vent [kg/m^3]
        scalar quadratic;

        //- Open area over the vent face (the air's speed in the insert
        //  is the face's superficial speed over it; 1 when not given)
        scalar openAreaFraction;

        //- The group's plugs; none: its patches are vent faces whole
        List<ventPlug> plugs;
    };


private:

    // Private data

        //- The settings file
        IOdictionary dict_;

        //- Air density [kg/m^3] and dynamic viscosity [Pa s]
        scalar rhoAir_;
        scalar muAir_;

        //- Ambient (gauge) pressure outside the vents [Pa]
        scalar ambientPressure_;

        //- Clogging model switch and coefficients
        bool clogging_;
        scalar coverageFactor_;
        scalar minOpenFraction_;

        List<ventGroup> groups_;

        //- Group index of each mesh patch (-1: not a vent)
        labelList patchGroup_;

        //- Open fraction of each vent face (1 = clean); written with the
        //  results so that clogging survives a restart
        mutable volScalarField openFraction_;

        //- Fraction of each vent face its group's plugs cover (1 for the
        //  faces of a group without plugs); written for ParaView
        volScalarField coverage_;


    // Private Member Functions

        //- Read one group's resistance coefficients
        void readResistance(const dictionary& groupDict, ventGroup& group);

        //- Read a group's plugs and map them onto its patches' faces
        //  (coverage_); FatalIOError for a plug that lies off every face
        void mapPlugs(const dictionary& groupDict, ventGroup& group);

        //- Non-negative scalar entry; FatalIOError naming file and keyword
        static scalar readNonNegative
        (
            const dictionary& dict,
            const word& key
        );


public:

    //- Runtime type information
    TypeName("ventSettings");


    // Constructors

        //- Read constant/ventSettings of the mesh
        explicit ventSettings(const fvMesh& mesh);


    //- Destructor
    virtual ~ventSettings() = default;


    // Member Functions

        //- The settings dictionary
        const dictionary& dict() const
        {
            return dict_;
        }

        const List<ventGroup>& groups() const
        {
            return groups_;
        }

        //- Group index of patch patchi, -1 when it is not a vent
        label groupOfPatch(const label patchi) const
        {
            return patchGroup_[patchi];
        }

        //- Stop with an error unless patch patchi is in a vent group
        //  (called by the vent boundary conditions of field fieldName)
        void requireVent
        (
            const label patchi,
            const word& fieldName,
            const word& conditionType
        ) const;

        //- Is patch patchi an open vent?
        bool isOpen(const label patchi) const
        {
            return patchGroup_[patchi] >= 0 && groups_[patchGroup_[patchi]].open;
        }

        //- Fraction of each face of vent patch patchi a plug covers
        const scalarField& coverage(const label patchi) const
        {
            return coverage_.boundaryField()[patchi];
        }

        //- Does face facei of patch patchi pass air now (an open vent,
        //  covered by a plug where its group has plugs)?
        bool passesAir(const label patchi, const label facei) const
        {
            return isOpen(patchi) && coverage(patchi)[facei] > 0;
        }

        //- The part of face facei of vent patch patchi that passes air:
        //  the plugs' cover times the clogging open fraction (the insert's
        //  own openAreaFraction apart; 0 on a face no plug covers)
        scalar passFraction(const label patchi, const label facei) const
        {
            return
                openFraction_.boundaryField()[patchi][facei]
               *coverage_.boundaryField()[patchi][facei];
        }

        //- Open face area [m^2] of group groupi (plugs' covered area, or
        //  the patches' area), summed over processors
        scalar openArea(const label groupi) const;

        scalar rhoAir() const
        {
            return rhoAir_;
        }

        scalar ambientPressure() const
        {
            return ambientPressure_;
        }

        bool clogging() const
        {
            return clogging_;
        }

        //- Open fraction of the faces of patch patchi (1 = clean)
        const scalarField& openFraction(const label patchi) const
        {
            return openFraction_.boundaryField()[patchi];
        }

        //- Resistance dp/u [Pa s/m] of face facei of vent patch patchi at
        //  superficial speed magU [m/s] (over the whole face; a plug that
        //  covers a fraction c of it sees u/c), for faces that pass air
        scalar resistance
        (
            const label patchi,
            const label facei,
            const scalar magU
        ) const;

        //- The sand resting on the faces of vent patch patchi covers area
        //  [m^2] of each: sets their open fraction when clogging is on
        void setCoveredArea
        (
            const label patchi,
            const scalarField& area
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
