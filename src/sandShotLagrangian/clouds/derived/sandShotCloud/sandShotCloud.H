/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Typedef
    Foam::sandShotCloud

Description
    The sand cloud of sandShotFoam: SandShotCloud over OpenFOAM's
    basicKinematicCollidingCloud (whose sub-model tables it uses).

\*---------------------------------------------------------------------------*/

#ifndef sandShotCloud_H
#define sandShotCloud_H

#include "basicKinematicCollidingCloud.H"
#include "SandShotCloud.H"

namespace Foam
{
    typedef SandShotCloud<basicKinematicCollidingCloud> sandShotCloud;
}

// The engine's tracking of it: the parcels' move without the force update
#include "sandShotCloudTracking.H"

#endif

// ************************************************************************* //
