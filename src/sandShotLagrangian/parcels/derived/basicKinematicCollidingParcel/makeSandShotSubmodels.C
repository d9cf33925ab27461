/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Description
    Adds the project's sub-models to the run-time selection tables of
    OpenFOAM's basicKinematicCollidingCloud: the green-sand contact law for
    particle-particle (greenSandPair) and particle-wall (greenSandWall)
    contacts, the fast collision engine on the same law (greenSandFast), the
    shot-slot injection (shotSlotInjection), the vents'
    patch interaction (ventInteraction) and the particleHistory, cavityMass,
    fillTime, pileProfile, analyticWalls and ringShear cloud function
    objects.

\*---------------------------------------------------------------------------*/

#include "basicKinematicCollidingCloud.H"

#include "CavityMass.H"
#include "FillTime.H"
#include "GreenSandFast.H"
#include "GreenSandPair.H"
#include "GreenSandWall.H"
#include "ParticleHistory.H"
#include "PileProfile.H"
#include "AnalyticWalls.H"
#include "RingShear.H"
#include "ShotSlotInjection.H"
#include "VentInteraction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makeCollisionModelType(GreenSandFast, basicKinematicCollidingCloud);
makePairModelType(GreenSandPair, basicKinematicCollidingCloud);
makeWallModelType(GreenSandWall, basicKinematicCollidingCloud);
makeCloudFunctionObjectType(ParticleHistory, basicKinematicCollidingCloud);
makeCloudFunctionObjectType(CavityMass, basicKinematicCollidingCloud);
makeCloudFunctionObjectType(FillTime, basicKinematicCollidingCloud);
makeCloudFunctionObjectType(PileProfile, basicKinematicCollidingCloud);
makeCloudFunctionObjectType(AnalyticWalls, basicKinematicCollidingCloud);
makeCloudFunctionObjectType(RingShear, basicKinematicCollidingCloud);
makeInjectionModelType(ShotSlotInjection, basicKinematicCollidingCloud);
makePatchInteractionModelType(VentInteraction, basicKinematicCollidingCloud);

// ************************************************************************* //
