/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::caseRunner

Description
    Runs the experiments of a discrepancy study for model states and reads
    their observables. Each run is a clone of the experiment's library case
    (its inputs, not its results) in the run store, edited with
    foamDictionary (an entry that is not in the case stops the run: a
    misspelt entry would otherwise be added and change nothing), and run
    with the experiment's command, `jobs` runs at a time.

    The store is keyed by the experiment and its edits: a run that exists
    is read, not rerun, so an interrupted workflow resumes where it stopped
    and studies that share a store (-cache) share their runs. A run being
    made by another process is waited for (its folder is created
    atomically).

    Deferred experiments (defer: those none of whose observables is
    measured) are not run by evaluate; their observables are NaN. The
    identifiability step runs them on their own (evaluate with `only`).

SourceFiles
    caseRunner.C

\*---------------------------------------------------------------------------*/

#ifndef caseRunner_H
#define caseRunner_H

#include "discrepancyStudy.H"

#include <set>

namespace Foam
{

class caseRunner
{
    const discrepancyStudy& study_;
    fileName store_;
    label jobs_;

    //- Experiments evaluate leaves out unless asked for (defer)
    std::set<word> deferred_;

    label nRun_ = 0;
    label nReused_ = 0;
    double runSeconds_ = 0;

    //- The runs whose observables this process has read from their files
    std::set<std::string> refreshed_;

    struct job
    {
        const discrepancyStudy::experiment* x;
        std::vector<discrepancyStudy::edit> edits;
        fileName dir;
        std::string key;
        std::string what;
    };

    std::string key
    (
        const discrepancyStudy::experiment& x,
        const std::vector<discrepancyStudy::edit>& edits
    ) const;

    //- The run folder of a key in the store
    fileName dirOf
    (
        const discrepancyStudy::experiment& x,
        const std::string& key
    ) const;

    //- Clone the case into dir and apply the edits
    void prepare(const job& j) const;

    //- The entries an edit names in its clone: its path, or every path
    //  its * components match there
    std::vector<std::string> matchingEntries
    (
        const job& j,
        const discrepancyStudy::edit& e
    ) const;

    //- Read the experiment's observables from a finished run
    void readObservables(const job& j) const;

    //- Wait for a run that another process is making
    bool waitForOther(const job& j) const;


public:

    caseRunner
    (
        const discrepancyStudy& study,
        const fileName& store,
        label jobs
    );

    //- Leave these experiments out of evaluate unless asked for
    void defer(const std::set<word>& experiments)
    { deferred_ = experiments; }

    const std::set<word>& deferred() const { return deferred_; }

    //- The study's observables (all, in its order) for each state; runs
    //  what the store does not have. 'why' names the batch in the log.
    //  The experiments run: those in `only`, or (null) all not deferred;
    //  the observables of the others are NaN.
    std::vector<std::vector<scalar>> evaluate
    (
        const std::vector<discrepancyStudy::state>& states,
        const std::string& why,
        const std::set<word>* only = nullptr
    );

    //- The run folder of an experiment for a state
    fileName runDir
    (
        const discrepancyStudy::state& m,
        const discrepancyStudy::experiment& x
    ) const;

    label nRun() const { return nRun_; }
    label nReused() const { return nReused_; }
    double runSeconds() const { return runSeconds_; }
};

} // End namespace Foam

#endif
