/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::sandShotReport

Description
    Progress and mass balance of the sand shot, every time step:
    - the log: simulated time, particles, sand mass injected, in the
      domain, retained at each vent group and escaped, air Courant number
      and mean chamber pressure (coupled), the contacts' largest and mean
      overlap over radius, the wall time left;
    - postProcessing/sandShot/<startTime>/, one file per quantity, each
      with a header:
        sandMass.dat        t injected inDomain retained escaped imbalance
                            and the mass retained at each vent group [kg]
        ventAirMassFlow.dat t and the air mass flow out through each vent
                            group [kg/s] (coupled)
        chamberPressure.dat t and the volume-averaged gauge pressure [Pa]
                            (coupled)
        airBalance.dat      t, the air's volume flow in through the open
                            patches and out through the vents [m^3/s], the
                            air volume in the chamber and the sand volume
                            injected [m^3] (coupled): the volume balance
                            of a shot
        overlap.dat         t, the contacts' largest and mean overlap over
                            radius, contacts counted (contactOverlap)
        shot.dat            t, hopper and chamber-at-slot gauge pressures
                            [Pa], air in [m^3/s], sand in [kg/s] (with
                            constant/shotColumn)

    The incompressible air's validity is checked every step: the largest
    gauge over absolute pressure in the chamber and the largest Mach number
    in the vents' inserts (superficial speed over the open area), with a
    warning the first time either leaves the incompressible range (0.05
    and 0.3) and the run's largest values at each write and at the end.

    injected and escaped are counted where they happen (injectors, open
    patches), retained at the vents and inDomain = mass of the cloud less
    the sand resting on vents; imbalance = injected - inDomain - retained -
    escaped is reported so that a lost particle shows.

SourceFiles
    sandShotReport.C

\*---------------------------------------------------------------------------*/

#ifndef sandShotReport_H
#define sandShotReport_H

#include "airPhase.H"
#include "sandShotCloud.H"
#include "OFstream.H"
#include "contactOverlap.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class sandShotReport Declaration
\*---------------------------------------------------------------------------*/

class sandShotReport
{
    // Private data

        const sandShotCloud& cloud_;

        const airPhase& air_;

        //- Vent group names (empty without ventInteraction)
        wordList groupNames_;

        //- Mesh patches of each vent group
        labelListList groupPatches_;

        autoPtr<OFstream> massFile_;
        autoPtr<OFstream> ventFlowFile_;
        autoPtr<OFstream> pressureFile_;
        autoPtr<OFstream> airBalanceFile_;
        autoPtr<OFstream> shotFile_;
        autoPtr<OFstream> overlapFile_;

        //- Ambient absolute pressure [Pa] (the shot column's, else 1 atm)
        scalar ambientPressure_;

        //- The run's largest chamber gauge/absolute pressure and vent
        //  Mach number, and whether each has been warned about
        scalar maxPressureRatio_;
        scalar maxVentMach_;
        bool pressureWarned_;
        bool machWarned_;


    // Private Member Functions

        //- Open one output file and write its header
        autoPtr<OFstream> openFile
        (
            const fileName& dir,
            const word& name,
            const string& header
        ) const;


public:

    // Constructors

        sandShotReport
        (
            const sandShotCloud& cloud,
            const airPhase& air
        );


    // Member Functions

        //- Write the progress line and one line of each time series
        void write();

        //- The incompressibility check's largest values, to the log
        void summary() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
