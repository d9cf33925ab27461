/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::RingShear

Group
    grpLagrangianIntermediateFunctionObjects

Description
    The observables of a ring shear test (run/calibration/ringShear): an
    annular cell of sand between innerRadius and outerRadius under a lid
    that carries the normal load, the ring below turning. From the lid, a
    wall of an analyticWalls function object listed before this one:
    - normal stress  sigma = (normal load)/(pi (Ro^2 - Ri^2));
    - shear stress   tau = 3 |T|/(2 pi (Ro^3 - Ri^3)), T the torque of the
      sand on the lid about its axis (tau uniform over the annulus);
    - for each stage (a time window (start end) after the shear has become
      steady at one normal load) the means of sigma and tau, and how far
      the lid sank into the sample over it: a sample still compacting is
      not in steady flow (nor one still dilating), and with steadyLidTravel
      given a stage whose lid sank or rose further is warned of;
    - optionally, for each failure window (a shear to failure after a
      pre-shear, as a Schulze tester measures a yield locus: ASTM D6773),
      the peak of tau: the largest mean over consecutive blocks of
      failureBlock seconds, with the mean sigma of that block;
    - at the end of the run the yield locus tau = c + sigma tan(phi)
      fitted by least squares to the failure points (without failure
      windows: to the stages' steady means), the friction angle phi and
      the cohesion intercept c.
    Writes postProcessing/lagrangian/<cloud>/<name>/<startTime>/ringShear.dat
    (t, sigma, tau; every interval steps) and, at the end, yieldLocus.dat
    (a line a point of the locus, the fit in the header) and, with failure
    windows, preShear.dat (the stages' steady means: a Schulze test's
    pre-shear points, which should agree with each other); the stages'
    lid travel is the last column of preShear.dat, and of yieldLocus.dat
    without failure windows; the last
    `ringShear:` line of the log is the run's summary. A peak in a window's
    last block is flagged: the sand had not failed yet. The sums are kept
    for restarts.

Usage
    \verbatim
    cloudFunctions
    {
        tester { type analyticWalls; ... walls { lid { ... } ... } }
        shear
        {
            type        ringShear;
            walls       tester;         // the analyticWalls above
            lid         lid;            // its wall that carries the load
            innerRadius 0.02;           // [m]
            outerRadius 0.044;          // [m]
            stages      ((0.3 0.5) (0.7 0.9) (1.1 1.3));  // [s]
            failure     ((0.5 0.7) (0.9 1.1));  // optional [s]
            failureBlock 0.05;          // [s] with failure
            steadyLidTravel 0.5e-3;     // optional [m]: a stage whose
                                        // lid sinks or rises further is
                                        // not steady
            interval    10;             // optional: steps between lines
        }
    }
    \endverbatim

SourceFiles
    RingShear.C

\*---------------------------------------------------------------------------*/

#ifndef RingShear_H
#define RingShear_H

#include "CloudFunctionObject.H"
#include "AnalyticWalls.H"
#include "OFstream.H"
#include "Vector2D.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class RingShear
:
    public CloudFunctionObject<CloudType>
{
    // Private data

        //- Name of the analyticWalls function object, and of its lid wall
        word wallsName_;
        word lidName_;

        scalar innerRadius_;
        scalar outerRadius_;

        //- Averaging windows (start end) [s]
        List<Vector2D<scalar>> stages_;

        //- Shear-to-failure windows (start end) [s] and their block [s]
        List<Vector2D<scalar>> failure_;
        scalar failureBlock_;

        //- The lid's travel into the sample over a stage above which the
        //  stage is warned of as not steady (0: no check) [m]
        scalar steadyLidTravel_;

        label interval_;
        label stepsSinceLine_;

        //- Sums over each stage: sigma, tau and steps (kept for restarts)
        scalarList sigmaSum_;
        scalarList tauSum_;
        scalarList stageSteps_;

        //- The lid's displacement (into the sample) at each stage's first
        //  and last step [m]
        scalarList lidStart_;
        scalarList lidEnd_;

        //- Each failure window: the current block's sums and steps, its
        //  index, and the peak block's sigma and tau and end time
        scalarList blockSigmaSum_;
        scalarList blockTauSum_;
        scalarList blockSteps_;
        scalarList blockIndex_;
        scalarList peakSigma_;
        scalarList peakTau_;
        scalarList peakTime_;

        //- The lid, found on first use
        AnalyticWalls<CloudType>* walls_;
        label lid_;

        autoPtr<OFstream> filePtr_;


    // Private Member Functions

        void checkCoeffs() const;

        //- Find the analyticWalls function object and its lid
        void findLid();

        //- Add a step's sigma and tau to the failure windows' blocks
        void addToFailure(const scalar t, const scalar sigma, const scalar tau);

        //- The lid's travel into the sample over stage i [m]
        scalar lidTravel(const label i) const
        {
            return lidEnd_[i] - lidStart_[i];
        }

        //- Warn of the stages whose lid moved more than steadyLidTravel
        void checkSteady() const;

        //- Fit the yield locus, write and report it
        void writeYieldLocus() const;


protected:

    //- Nothing to write at write times: the stage sums are kept in the cloud's output properties
    virtual void write()
    {}


public:

    //- Runtime type information
    TypeName("ringShear");


    // Constructors

        RingShear
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        RingShear(const RingShear<CloudType>& rs);

        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new RingShear<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~RingShear() = default;


    // Member Functions

        //- Read the lid's loads after the step; the yield locus at the end
        virtual void postEvolve();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "RingShear.C"
#endif

#endif

// ************************************************************************* //
