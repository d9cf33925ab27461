/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::GreenSandWall

Group
    grpLagrangianIntermediateCollisionWallSubModels

Description
    Particle-wall contacts of the green-sand contact law, with their own
    coefficient set (mu_s,p-w, mu_r,p-w, W_p-w, restitution) and the wall's
    elastic constants, evaluated by the pure kernel
    contactLaw::greenSandContact against each wall site that PairCollision
    finds within a particle radius. The wall moves with the tangential part
    of the carrier-phase velocity U on its patch (a moving wall is a U
    boundary condition; the normal part is air through a porous wall). The
    tangential overlap is kept in the parcel's wall collision records.

    A vent insert (a patch of a vent group of constant/ventSettings) is a
    wall too, with the coefficients here unless its group gives its own
    (entries of particleWall in the group's dictionary overlay these).

    Beside the mesh walls it touches the moving walls given by formula of
    any analyticWalls cloud function object (the testers' lids, rings and
    moulds), each with the coefficients here or its own particleWall
    overrides; their reactions go back to the walls' loads.

    Sharp sites (edges, corners) get no cohesion, as in OpenFOAM's
    WallSpringSliderDashpot, so that a particle on an edge is not glued
    twice. The particle material is read from constantProperties.

Usage
    \verbatim
    wallModel greenSandWall;

    greenSandWallCoeffs
    {
        youngsModulus     2e11;   // wall material [Pa]
        poissonsRatio     0.3;    // wall material
        restitution       0.3;
        staticFriction    0.5;    // mu_s,p-w
        rollingResistance 0.1;    // mu_r,p-w
        cohesionEnergy    0;      // W_p-w [J/m^2]
        frictionLoad      net;    // optional: net | adhesive (GreenSandPair)
    }
    \endverbatim

SourceFiles
    GreenSandWall.C

\*---------------------------------------------------------------------------*/

#ifndef GreenSandWall_H
#define GreenSandWall_H

#include "WallModel.H"
#include "contactCoefficients.H"
#include "contactGeometry.H"
#include "contactOverlap.H"
#include "AnalyticWalls.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class GreenSandWall
:
    public WallModel<CloudType>
{
    // Private data

        //- Effective particle-wall parameters for the kernel
        contactLaw::contactParameters params_;

        //- The same without cohesion, for sharp (edge) sites
        contactLaw::contactParameters sharpParams_;

        //- Vent inserts with coefficients of their own (a vent group's
        //  particleWall in constant/ventSettings): the flat and sharp
        //  parameters of each such group, and the set of each mesh patch
        //  (-1: the walls' params_)
        List<contactLaw::contactParameters> ventParams_;
        List<contactLaw::contactParameters> ventSharpParams_;
        labelList patchSet_;

        //- Patches whose U is the air crossing a vent (ventVelocity), not
        //  a wall motion: their sites stand still
        boolList ventPatch_;

        typedef AnalyticWalls<typename CloudType::kinematicCloudType>
            analyticWallsType;

        //- The cloud's analyticWalls function objects, found on first use
        mutable bool analyticWallsFound_;
        mutable List<analyticWallsType*> analyticWalls_;

        //- Buffers of evaluateWall: the wall velocities of the sites
        mutable DynamicList<vector> flatVelocities_;
        mutable DynamicList<vector> sharpVelocities_;
        mutable DynamicList<label> flatPatches_;
        mutable DynamicList<label> sharpPatches_;

        //- The cloud's overlap monitor (contactOverlap), each contact added
        contactOverlap& overlap_;


    // Private Member Functions

        //- Touch one site with the kernel: the tangential record is the
        //  parcel's, the body (its state) the caller's; false when apart
        bool touch
        (
            typename CloudType::parcelType& p,
            const contactLaw::body& b,
            const point& site,
            const vector& wallVelocity,
            const contactLaw::contactParameters& params,
            const scalar dt,
            vector& force,
            vector& torque
        ) const;

        //- The parameters from the coefficients here overlaid by others
        contactLaw::contactParameters overlaid
        (
            const dictionary& overrides
        ) const;

        //- The vent groups' own coefficients (constant/ventSettings)
        void readVentCoefficients();

        //- The parameters of an analytic wall (its own overrides)
        const contactLaw::contactParameters& parameters
        (
            testerWall& wall
        ) const;


public:

    //- Runtime type information
    TypeName("greenSandWall");


    // Constructors

        //- Construct from dictionary
        GreenSandWall(const dictionary& dict, CloudType& cloud);


    //- Destructor
    virtual ~GreenSandWall() = default;


    // Member Functions

        //- The analytic wall sets (the cloud's analyticWalls function
        //  objects), found once
        const List<analyticWallsType*>& analyticWallSets() const;

        //- Effective contact radius of a particle
        virtual scalar pREff(const typename CloudType::parcelType& p) const;

        //- The pair model sets the sub-step (Rayleigh time of the particle)
        virtual bool controlsTimestep() const;

        //- Number of sub-steps this model asks for
        virtual label nSubCycles() const;

        //- Calculate the wall interaction for a parcel
        virtual void evaluateWall
        (
            typename CloudType::parcelType& p,
            const List<point>& flatSitePoints,
            const List<WallSiteData<vector>>& flatSiteData,
            const List<point>& sharpSitePoints,
            const List<WallSiteData<vector>>& sharpSiteData
        ) const;

        //- The contacts of a body standing for parcel p, its state given by
        //  the caller (the fast engine's arrays): the mesh sites, flat and
        //  sharp, with the wall velocity of each, then every analytic wall
        //  at time t. Returns the summed force and torque on the body; p
        //  keeps the tangential records
        void evaluateSites
        (
            typename CloudType::parcelType& p,
            const contactLaw::body& b,
            const UList<point>& flatSitePoints,
            const UList<vector>& flatSiteVelocities,
            const UList<label>& flatSitePatches,
            const UList<point>& sharpSitePoints,
            const UList<vector>& sharpSiteVelocities,
            const UList<label>& sharpSitePatches,
            const scalar t,
            const scalar dt,
            vector& force,
            vector& torque
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "GreenSandWall.C"
#endif

#endif

// ************************************************************************* //
