/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Application
    sandShotFoam

Group
    grpLagrangianSolvers

Description
    Transient solver for the sand shot of green-sand moulding machines: a
    cloud of colliding sand particles (DEM, green-sand contact law:
    greenSandPair / greenSandWall) blown into a mould chamber by air that
    escapes through vents (ventPressure / ventVelocity patches, grouped and
    opened in constant/ventSettings; walls to the sand). With
    constant/shotColumn the shot is driven by the hopper pressure
    (shotColumn: the air's inflow, shotInletVelocity, and the sand's mass
    flow, shotSlotInjection mode hopperPressure, from the pressure
    difference across the sand column).

    The cloud's solution dictionary decides the coupling:
    - coupled true: the air is incompressible with the continuous-phase
      fraction alpha_c = 1 - theta and the cloud's momentum source, solved
      with PIMPLE each time step after the cloud has advanced (DPMFoam's
      scheme: UEqn.H, pEqn.H);
    - coupled false: DEM only; the air is not solved and stays as read
      (at rest), and the wall velocities come from the U boundary
      conditions.

    Each write time holds the standard Lagrangian output (positions, d, U,
    angularMomentum, ...), the spin "omega", alphac and, coupled, p, U and
    phi. The log reports the sand mass balance every step; the mass balance
    and the air flows are also written as time series to
    postProcessing/sandShot/<startTime>/.

Usage
    sandShotFoam [-cloud sandCloud] [-parallel]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "cpuTime.H"
#include "airPhase.H"
#include "ventPressureFvPatchScalarField.H"
#include "zeroGradientFvPatchFields.H"
#include "sandShotCloud.H"
#include "writeParticleSpin.H"
#include "sandShotReport.H"
#include "bufferedLog.H"

#include <chrono>
#include <cstdio>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

// A value's smallest and largest over the ranks, written "min-max"
template<class Type>
struct rankRange
{
    Type lo, hi;

    explicit rankRange(const Type& value)
    :
        lo(Foam::returnReduce(value, Foam::minOp<Type>())),
        hi(Foam::returnReduce(value, Foam::maxOp<Type>()))
    {}
};

template<class Type>
Foam::Ostream& operator<<(Foam::Ostream& os, const rankRange<Type>& r)
{
    return os << r.lo << '-' << r.hi;
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Sand shot of green-sand moulding machines:"
        " DEM with the green-sand contact law, coupled to the air"
        " that escapes through the vents"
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

    // The log is written out a few times a second, not at every endl
    // (bufferedLog.H: under mpirun each write takes a core from a rank)
    bufferedLog log
    (
        runTime.controlDict().lookupOrDefault<scalar>("logFlushInterval", 0.5)
    );

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    if (Pstream::parRun())
    {
        // The sand's share of each rank as the run starts (sandShotBalance
        // predicts it when it re-balances a run)
        Info<< "Particles a rank at the start: "
            << rankRange<label>(sandCloud.size()) << nl;
    }

    Info<< "\nStarting time loop\n" << endl;

    // Where the time goes: the cloud (injection, collisions, tracking) and
    // the air (alpha_c, the flow solve, the coupling sources' use)
    scalar sandSeconds = 0;
    scalar airSeconds = 0;
    cpuTime stepTimer;

    // A wall clock with microseconds for the rates of benchmarks (the
    // ExecutionTime line's CPU seconds are printed to 10 ms at 100 s)
    const auto wallStart = std::chrono::steady_clock::now();

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        stepTimer.cpuTimeIncrement();
        sandCloud.evolve();
        sandSeconds += stepTimer.cpuTimeIncrement();

        // The air is solved at every sandStepsPerAirStep-th of the sand's
        // steps, over their sum: it gets the sand's momentum of all of them
        // and the sand's displacement since its last step
        const bool airStep = air.solvesThisStep();
        air.keepSandSources(sandCloud);
        if (airStep)
        {
            air.correctAlphac(sandCloud);
        }

        if (air.coupled() && airStep)
        {
            // The air's step spans the sand's steps since its last solve
            const scalar sandDeltaT = runTime.deltaTValue();
            const label sandSteps = air.sandStepsPerAirStep();
            if (sandSteps > 1)
            {
                runTime.setDeltaT(sandSteps*sandDeltaT, false);
            }

            // The air's fields (airPhase creates them for coupled runs)
            volVectorField& U = air.U();
            volScalarField& p = air.p();
            surfaceScalarField& phi = air.phi();
            surfaceScalarField& alphaPhi = air.alphaPhi();
            const volScalarField& alphac = air.alphac();
            const surfaceScalarField& alphacf = air.alphacf();
            const volScalarField& rho = air.rho();
            pimpleControl& pimple = air.pimple();

            air.correctViscosity();

            // The cloud's momentum source: the implicit part stays in the
            // matrix, the explicit part is a body force in the flux
            fvVectorMatrix cloudSU(sandCloud.SU(U));
            volVectorField cloudVolSUSu
            (
                IOobject("cloudVolSUSu", runTime.timeName(), mesh),
                mesh,
                dimensionedVector(cloudSU.dimensions()/dimVolume, Zero),
                zeroGradientFvPatchVectorField::typeName
            );
            cloudVolSUSu.primitiveFieldRef() = -cloudSU.source()/mesh.V();
            cloudVolSUSu.correctBoundaryConditions();
            cloudSU.source() = Zero;

            // Pressure-velocity PIMPLE corrector loop
            while (pimple.loop())
            {
                #include "UEqn.H"

                // --- Pressure corrector loop
                while (pimple.correct())
                {
                    #include "pEqn.H"
                }

                alphaPhi = alphacf*phi;

                if (pimple.turbCorr())
                {
                    air.turbulence().correct();
                }
            }

            if (sandSteps > 1)
            {
                runTime.setDeltaT(sandDeltaT, false);
            }
            air.checkCourant();
        }
        airSeconds += stepTimer.cpuTimeIncrement();

        runTime.write();

        if (runTime.writeTime())
        {
            writeParticleSpin(sandCloud);
        }

        report.write();

        runTime.printExecutionTime(Info);

        char clock[64];
        std::snprintf
        (
            clock, sizeof(clock), "stepClock: wall %.6f s",
            std::chrono::duration<double>
            (
                std::chrono::steady_clock::now() - wallStart
            ).count()
        );
        Info<< clock << nl << endl;

        log.endStep();
    }

    report.summary();

    Info<< "timeSplit: sand " << sandSeconds << " s, air " << airSeconds
        << " s (CPU, this process)" << nl << endl;
    if (Pstream::parRun())
    {
        // The ranks' shares: a rank waiting for another counts the wait as
        // CPU (MPI polls), so the spread of the sand's time and of the
        // particles says how well the sand is balanced
        const rankRange<scalar> sandRange(sandSeconds);
        const rankRange<scalar> airRange(airSeconds);
        const rankRange<label> particleRange(sandCloud.size());
        Info<< "timeSplit ranks: sand " << sandRange << " s, air "
            << airRange << " s, particles " << particleRange << nl << endl;
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
