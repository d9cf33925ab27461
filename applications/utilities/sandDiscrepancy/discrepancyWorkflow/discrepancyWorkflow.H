/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::discrepancyWorkflow

Description
    The discrepancy workflow of sandDiscrepancy on one study and one set of
    measurements, step by step, each step adding its section to report.md:

    0. scatter: realisations of the present model, their spread added to
       each measurement's uncertainty in quadrature (when the study asks);
    1. presentModel: its normalised residuals and chi-square;
    2. recalibrate: the present coefficients fitted within their ranges;
    3. candidateRound: if chi-square is still improbable, each candidate
       effect probed (linearisationPoints, probeCandidates), ranked
       (candidateTable) and the best named when it explains enough of it;
    4. addEffect: the named effect added and fitted with the coefficients,
       the gap before and after; then 3. again, up to maxEffects;
    5. summary; identifiability: the fitted parameters' correlations, the
       pairs the data cannot separate, the parameters they hardly see, the
       unmeasured observable (and the experiment) that would shrink the
       worst-determined parameter's uncertainty most, the experiments with
       nothing measured (deferred by the constructor, not run by the fit)
       run here near the final model for their sensitivities; the result
       dictionary (writeResult) and the final model's case dictionaries
       (writeCases).
    then finalScatter (scatter atFinalModel, default): the realisations run
       again at the final model, whose flow (with cohesion or rolling
       resistance) may scatter more than the present model's; the final
       chi-square and the fitted parameters' uncertainties with that
       scatter in place of the present model's (from the final fit's
       Jacobian, the rows rescaled, and from a fresh finite-difference
       Jacobian at the final model), beside those the fit used.

SourceFiles
    discrepancyWorkflow.C

\*---------------------------------------------------------------------------*/

#ifndef discrepancyWorkflow_H
#define discrepancyWorkflow_H

#include "discrepancyStudy.H"
#include "caseRunner.H"
#include "measurements.H"
#include "studyFit.H"

#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace Foam
{

class discrepancyWorkflow
{
    // The study and the data

        const discrepancyStudy& study_;
        const fileName studyDir_;

        //- As read, and with the runs' own scatter added (step 0)
        const measurements measured_;
        measurements meas_;

        //- The runs' own scatter at the present model (step 0) and at the
        //  final one (step 6; empty when not run), and with the latter:
        //  the final chi-square and the parameters' uncertainties
        discrepancyFit::Vector presentScatter_, finalScatter_;
        double chi2FinalScatter_ = 0;
        discrepancyFit::Vector sigmaFinalScatter_;
        discrepancyFit::Vector sigmaFreshJacobian_;

        const fileName outDir_;
        const fileName store_;
        const label maxEffects_;
        const label N_;
        const double alpha_;

        caseRunner runner_;

        //- The residuals of states, against meas_ (after step 0)
        std::unique_ptr<residuals> res_;


    // What the steps found

        std::ostringstream md_;
        discrepancyStudy::state present_;
        discrepancyFit::Vector r0_;
        double chi2Present_;
        double chi2Recalibrated_;
        fitResult current_;
        std::vector<word> named_;

        struct addedEffect
        {
            word name;
            double chi2Before, chi2After, explained;
        };
        std::vector<addedEffect> added_;

        //- The residuals after each step, for the plots and the summary
        std::vector<std::pair<std::string, discrepancyFit::Vector>> stages_;

        std::string conclusion_;

        //- A discrepancy outside the library, and the observables it
        //  sits in (more than 2 uncertainties off)
        bool outsideLibrary_ = false;
        std::vector<std::string> unexplained_;

        //- What the data can tell apart (identifiability)
        struct nextMeasurement
        {
            word experiment, observable;
            scalar uncertainty = 0;     // assumed: the study's syntheticUncertainty
            scalar shrink = 0;          // of the worst parameter's uncertainty
            label count = 1;            // observables measured together
        };
        discrepancyFit::Matrix correlations_;
        std::vector<std::pair<label, label>> inseparable_;
        label worst_ = -1;
        std::vector<nextMeasurement> next_;
        std::vector<nextMeasurement> nextExperiments_;  // all its observables
        std::vector<label> undetermined_;   // uncertainty > half the range


    // A round of candidate effects

        //- Where an effect's signature is taken and its fit linearised
        struct linearisation
        {
            std::string name;
            discrepancyStudy::state model;
            discrepancyFit::Vector x, r;
            discrepancyFit::Matrix J;
        };

        struct candidate
        {
            const discrepancyStudy::effect* e;
            std::string status;
            discrepancyFit::Explanation x;
            label at = 0;                   // the linearisation point of x
            discrepancyFit::Vector s;       // its signature there
            double tMax = 1;
            bool probed = false;
            bool significant = false;
        };


    // Private Member Functions

        void writeReport() const;

        //- 0. The runs' own scatter: a model that is right still misses a
        //  measurement by its own scatter
        void scatter();

        //- 1. The present model
        void presentModel();

        //- The runs' own scatter again, at the final model
        void finalScatter();

        //- The standard deviation of each measured observable over
        //  realisations 0..runs of a state (the scatter runs)
        discrepancyFit::Vector realisationScatter
        (
            const discrepancyStudy::state& m,
            const std::string& why
        );

        //- 2. Re-calibration of the present coefficients
        void recalibrate();

        //- 3. One round of candidate effects (and 4. when one is named);
        //  false when the workflow stops
        bool candidateRound(const label round);

        //- What a discrepancy outside the library means, said plainly
        void outsideLibrary(const std::vector<candidate>& cands);

        //- The probe runs' linearisation points: the model as it is now
        //  and, in the first round, the present model too
        std::vector<linearisation> linearisationPoints(const label round);

        //- Each effect's status; the probed ones' signatures and what they
        //  explain of chi2, ranked
        std::vector<candidate> probeCandidates
        (
            const std::vector<linearisation>& points,
            const double chi2
        );

        //- The round's table and signature plot
        void candidateTable
        (
            const std::vector<candidate>& cands,
            const std::vector<linearisation>& points,
            const label best,
            const double chi2,
            const label round
        );

        //- 4. The named effect added and fitted from its linear estimate;
        //  false when the reruns do not confirm it
        bool addEffect
        (
            const candidate& c,
            const linearisation& pt,
            const label round
        );

        //- 5. The summary section and plot
        void summary();

        //- The fitted parameters' correlations, the pairs the data
        //  cannot separate, and which unmeasured observable of the study
        //  would shrink the worst-determined parameter's uncertainty most
        //  (sensitivities from the runs already made)
        void identifiability();

        //- The machine-readable result dictionary
        void writeResult() const;

        //- The final model's edited dictionaries, per experiment
        void writeCases() const;


public:

    // Constructors

        discrepancyWorkflow
        (
            const discrepancyStudy& study,
            const fileName& studyDir,
            const fileName& measurementsFile,
            const fileName& outDir,
            const fileName& store,
            const label jobs,
            const label maxEffects
        );


    // Member Functions

        //- Run the steps and write the report, the result and the cases
        void run();
};

} // End namespace Foam

#endif

// ************************************************************************* //
