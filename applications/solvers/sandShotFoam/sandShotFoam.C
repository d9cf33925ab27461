/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
-------------------------------------------------------------------------------
Application
    sandShotFoam

Group
    grpLagrangianSolvers

Description
    Transient solver for the sand shot of green-sand moulding machines: a
    cloud of colliding sand particles (DEM, green-sand contact law:
    greenSandPair / greenSandWall) in a mould chamber.

    This version computes the granular phase only: the air is at rest (the
    carrier fields are read for the cloud, and the wall velocity comes from
    the U boundary conditions). Each write time holds the standard
    Lagrangian output (positions, d, U, angularMomentum, ...) and the spin
    "omega".

Usage
    sandShotFoam [-cloud sandCloud] [-parallel]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "basicKinematicCollidingCloud.H"
#include "writeParticleSpin.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Sand shot of green-sand moulding machines:"
        " DEM with the green-sand contact law"
    );
    argList::addOption
    (
        "cloud",
        "name",
        "Cloud name (default: sandCloud, read from constant/<name>Properties)"
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createFields.H"

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        sandCloud.evolve();

        runTime.write();

        if (runTime.writeTime())
        {
            writeParticleSpin(sandCloud);
        }

        #include "reportProgress.H"

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
