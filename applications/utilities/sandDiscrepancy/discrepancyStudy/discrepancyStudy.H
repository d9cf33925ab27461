/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::discrepancyStudy

Description
    A discrepancy study as sandDiscrepancy reads it from the study folder's
    dictionary (studyDict): the experiments (cases of the library and how
    each is run), the observables (where each number is read), the model's
    present coefficients (entry, value, allowed range), the candidate
    effects (the model terms it may lack: the entries that switch each on,
    its parameters, their probe values and ranges, a one-line description)
    and the workflow's settings.

    A model state is the present coefficients' values and the effects
    switched on with their parameters; edits() turns it into the dictionary
    entries of one experiment's clone. Every effect that is off is set to
    its `off` values, so the study, not the case, defines the starting
    model.

SourceFiles
    discrepancyStudy.C

\*---------------------------------------------------------------------------*/

#ifndef discrepancyStudy_H
#define discrepancyStudy_H

#include "dictionary.H"
#include "fileName.H"
#include "scalarList.H"
#include "wordList.H"
#include <map>
#include <string>
#include <vector>

namespace Foam
{

class discrepancyStudy
{
public:

    //- One dictionary entry of a case: file (relative to the case), entry
    //  (foamDictionary's slash-separated path)
    struct caseEntry
    {
        fileName file;
        string entry;
    };

    struct experiment
    {
        word name;
        fileName caseDir;       // the library case it clones
        string command;         // run in the clone, e.g. "./Allrun"
        string prepare;         // run in the clone before it is edited
                                // (e.g. to generate an included file)
    };

    struct observable
    {
        word name;
        word experiment;
        fileName file;          // relative to the clone
        label column;           // 0-based, whitespace-separated
        word reduction;         // final | mean | max | at
        scalar from, to;        // time window of mean/max (column 0)
        scalar syntheticUncertainty;    // -synthesise only; <= 0: none

        //- A point of a time series (value series): the series' name and
        //  the time the point is read at (reduction at: interpolated
        //  linearly in column 0; mean over from-to with the series'
        //  window); name is then series@time
        word series;
        scalar time = 0;
    };

    //- A fitted parameter: a present coefficient or an effect's parameter
    struct parameter
    {
        word name;
        caseEntry where;
        scalar value;           // the present value (coefficients)
        scalar off;             // the value that switches it off (effects)
        scalar probe;           // the value its signature is probed at
        scalar lower, upper;    // allowed range
    };

    //- An entry an effect sets when on (and off), parameter-less
    struct switchEntry
    {
        caseEntry where;
        string on, off;
    };

    struct effect
    {
        word name;
        string description;
        std::vector<parameter> parameters;
        std::vector<switchEntry> switches;
        wordList requiredEffects;     // effects that must be on for it to act
        wordList experiments;   // where it acts (empty: see actsWhere)
        fileName actsWhere;     // a file the case must have for it to act
                                // (empty: one of the effect's files)
    };

    //- Present coefficients' values and the effects on (with parameters)
    struct state
    {
        std::vector<scalar> coefficients;
        std::map<word, std::vector<scalar>> effectsOn;
        label realisation = 0;  // > 0: another realisation (scatter)
    };

    //- How the runs' own scatter is found, one of:
    //  - fillSeed: each experiment's entry of its fill's (or pour's) seed;
    //    realisation k fills the case with seed k, another packing of the
    //    same sand, as a laboratory's repeated test is;
    //  - an entry nudged by a change too small to matter physically
    //    (relativeChange): another realisation of the chaotic granular
    //    flow from the same fill, which scatters less than another fill
    struct scatterSpec
    {
        std::map<word, caseEntry> fillSeed;     // by experiment
        caseEntry where;
        scalar value = 0;
        scalar relativeChange = 0;
        label runs = 0;         // 0: no scatter runs
        bool atFinalModel = true;   // the realisations again at the end

        bool byFill() const { return !fillSeed.empty(); }
    };

    //- One edit of a clone: file, entry, value as text
    struct edit
    {
        fileName file;
        string entry;
        string value;
    };


private:

    fileName dir_;
    fileName dictFile_;
    std::vector<experiment> experiments_;
    std::vector<observable> observables_;
    std::vector<parameter> coefficients_;
    std::vector<effect> effects_;

    scatterSpec scatter_;

    //- Effects the starting model has, at fixed values (not fitted)
    std::map<word, std::vector<scalar>> presentEffects_;

    // Workflow settings
    scalar finiteDifferenceStep_;
    label maxIterations_;
    scalar significance_;
    scalar minExplained_;
    label maxEffects_;
    label jobs_;

    static parameter readParameter
    (
        const dictionary& dict,
        const word& name,
        bool isEffect
    );


public:

    //- Read the study from dir/studyDict
    explicit discrepancyStudy(const fileName& dir);

    const fileName& dir() const { return dir_; }
    const fileName& dictFile() const { return dictFile_; }
    const std::vector<experiment>& experiments() const
    { return experiments_; }
    const std::vector<observable>& observables() const
    { return observables_; }
    const std::vector<parameter>& coefficients() const
    { return coefficients_; }
    const std::vector<effect>& effects() const { return effects_; }

    //- Whether the effect is in the starting model at fixed values
    bool isPresentEffect(const word& name) const
    { return presentEffects_.count(name) > 0; }

    const scatterSpec& scatter() const { return scatter_; }

    scalar finiteDifferenceStep() const { return finiteDifferenceStep_; }
    label maxIterations() const { return maxIterations_; }
    scalar significance() const { return significance_; }
    scalar minExplained() const { return minExplained_; }
    label maxEffects() const { return maxEffects_; }
    label jobs() const { return jobs_; }

    const experiment& findExperiment(const word& name) const;
    const effect& findEffect(const word& name) const;
    label findObservable(const word& experiment, const word& name) const;

    //- The point of series `series` of `experiment` at time t (a relative
    //  1e-6 apart at most), or -1
    label findSeriesPoint
    (
        const word& experiment,
        const word& series,
        const scalar t
    ) const;

    //- Whether the effect acts on the experiment (listed there, or one of
    //  its files exists in the experiment's case)
    bool acts(const effect& e, const experiment& x) const;

    //- Whether one of the effect's parameters is a present coefficient
    bool isCoefficient(const effect& e) const;

    //- The starting model: the coefficients' present values, no effect on
    state presentModel() const;

    //- The edits that make an experiment's clone the model 'm'
    std::vector<edit> edits(const state& m, const experiment& x) const;

    //- Text of a state, e.g. "muSpp 0.6, rollingParticleParticle(muRpp 0.3)"
    std::string describe(const state& m) const;
};

} // End namespace Foam

#endif
