/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Application
    sandDiscrepancy

Description
    Finds where the model and the measurements disagree, whether the
    present coefficients can close the gap or an effect is missing from the
    model, which effect it is; adds it, fits it and shows the gap before
    and after. Real reruns of the project's cases throughout.

    0. The runs' own scatter (when the study asks for it): realisations
       of the present model, their spread added to each measurement's
       uncertainty in quadrature.
    1. The present model: normalised residuals (simulated - measured)/
       uncertainty, chi-square, the observables beyond their uncertainty.
    2. Re-calibration of the present coefficients within their ranges
       (Levenberg-Marquardt, finite-difference Jacobian, Broyden updates,
       each step accepted on a rerun). What is left is the model-form
       discrepancy if chi-square is still improbable (chi-square test at
       the study's significance).
    3. Each candidate effect: a probe run with it switched on gives its
       signature; the linearised joint fit with the present coefficients
       gives the part of the discrepancy it explains. Ranked; the best is
       named when it explains at least minExplained of it and its chi-square
       drop is significant.
    4. The named effect is added and fitted with the coefficients, rerun,
       gap before and after. Repeated up to maxEffects.
    5. What the measurements can tell apart: the fitted parameters'
       correlations, the pairs they cannot separate, the parameters they
       hardly see, and the unmeasured observable or experiment that would
       shrink the worst-determined parameter's uncertainty most. An
       experiment of the study with nothing measured is not run by the
       fit: it is run here, at the final model and one step along each
       parameter, to be ranked (e.g. the ring shear beside a pile and a
       slump).
       report.md (tables, PNG plots), result (a dictionary: named effects,
       fitted values with uncertainties, chi-square before and after) and
       the final model's case dictionaries (cases/<experiment>/...).

    With -synthesise it writes instead a measurement file from the study's
    own cases with the coefficients and effects given (-set, -switchOn) and
    Gaussian noise of each observable's syntheticUncertainty: the data with
    a hidden effect that the tests run the workflow on.

Usage
    sandDiscrepancy -study DIR -measurements FILE [-output DIR] [-cache DIR]
        [-jobs N] [-maxEffects N]
    sandDiscrepancy -study DIR -synthesise FILE [-set 'name=value ...']
        [-switchOn 'effect ...'] [-seed N] [-cache DIR]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "discrepancyStudy.H"
#include "caseRunner.H"
#include "discrepancyWorkflow.H"

#include <fstream>
#include <random>
#include <sstream>

using namespace Foam;

// * * * * * * * * * * * * * * * * Synthesise  * * * * * * * * * * * * * * * //

// -synthesise: measurements from the study's own cases with the given
// coefficients and effects, Gaussian noise of each observable's
// syntheticUncertainty added
static void synthesise
(
    const discrepancyStudy& study,
    const argList& args,
    const label jobs
)
{
    fileName out = args.get<fileName>("synthesise").expand();
    if (!out.isAbsolute()) out = cwd()/out;
    discrepancyStudy::state m = study.presentModel();
    // The data's own realisations. With fill seeds: as many fills as the
    // workflow's scatter runs (a laboratory repeats its test on fresh
    // sand), by default from the first fill that no run of the workflow
    // uses (its model 0, its scatter 1 to runs); the data their mean, the
    // uncertainty the noise and the mean's own scatter. Else the model's
    // own realisation (0)
    const bool byFill = study.scatter().byFill();
    const label nFills = byFill ? study.scatter().runs + 1 : 1;
    const label firstFill = args.getOrDefault<label>
    (
        "realisation", byFill ? study.scatter().runs + 1 : 0
    );
    if (firstFill < 0)
    {
        FatalErrorInFunction
            << "-realisation " << firstFill << " is negative"
            << exit(FatalError);
    }
    std::istringstream on(args.getOrDefault<string>("switchOn", ""));
    for (std::string e; on >> e;)
    {
        const auto& eff = study.findEffect(e);
        std::vector<scalar> v;
        for (const auto& p : eff.parameters) v.push_back(p.probe);
        m.effectsOn[e] = v;
    }
    std::istringstream sets(args.getOrDefault<string>("set", ""));
    for (std::string kv; sets >> kv;)
    {
        const auto eq = kv.find('=');
        if (eq == std::string::npos)
        {
            FatalErrorInFunction
                << "-set: '" << kv << "' is not name=value"
                << exit(FatalError);
        }
        const word name = kv.substr(0, eq);
        const scalar value = std::stod(kv.substr(eq + 1));
        bool found = false;
        for (size_t i = 0; i < study.coefficients().size(); ++i)
        {
            if (study.coefficients()[i].name == name)
            {
                m.coefficients[i] = value; found = true;
            }
        }
        for (const auto& e : study.effects())
        {
            for (size_t k = 0; k < e.parameters.size(); ++k)
            {
                if (e.parameters[k].name != name) continue;
                if (!m.effectsOn.count(e.name))
                {
                    std::vector<scalar> v;
                    for (const auto& p : e.parameters) v.push_back(p.probe);
                    m.effectsOn[e.name] = v;
                }
                m.effectsOn[e.name][k] = value;
                found = true;
            }
        }
        if (!found)
        {
            FatalErrorInFunction
                << "-set: " << name << " is neither a coefficient nor "
                << "an effect parameter of " << study.dictFile()
                << exit(FatalError);
        }
    }
    const fileName store = args.getOrDefault<fileName>
    (
        "cache", out.path()/"runs"
    );
    caseRunner runner(study, store, jobs);
    std::vector<discrepancyStudy::state> fills(nFills, m);
    for (label k = 0; k < nFills; ++k)
    {
        fills[k].realisation = firstFill + k;
    }
    const auto ys = runner.evaluate(fills, "synthesise");
    const size_t nObs = study.observables().size();
    std::vector<scalar> y(nObs, 0), sd(nObs, 0);
    for (size_t i = 0; i < nObs; ++i)
    {
        for (const auto& yk : ys) y[i] += yk[i]/nFills;
        if (nFills > 1)
        {
            for (const auto& yk : ys) sd[i] += sqr(yk[i] - y[i]);
            sd[i] = std::sqrt(sd[i]/(nFills - 1));
        }
    }
    std::mt19937 rng(args.getOrDefault<label>("seed", 1));
    std::normal_distribution<double> normal(0, 1);
    std::ofstream os(out);
    os.precision(8);
    os << "# synthesised by sandDiscrepancy from " << study.dictFile()
       << "\n# model: " << study.describe(m);
    if (byFill)
    {
        os << ", fills " << firstFill << " to " << firstFill + nFills - 1
           << " (their mean; the uncertainty the noise and the mean's "
           << "scatter, sd/sqrt(" << nFills << "))";
    }
    os << "; noise seed " << args.getOrDefault<label>("seed", 1) << '\n'
       << "experiment,observable,value,uncertainty\n";
    for (size_t i = 0; i < study.observables().size(); ++i)
    {
        const auto& o = study.observables()[i];
        if (!(o.syntheticUncertainty > 0))
        {
            FatalErrorInFunction
                << "observable " << o.name << " of " << study.dictFile()
                << " has no syntheticUncertainty (> 0) to synthesise "
                << "with" << exit(FatalError);
        }
        // a point of a series: its time in a column of its own
        os << o.experiment << ','
           << (o.series.empty() ? o.name : o.series) << ',';
        if (!o.series.empty()) os << o.time << ',';
        os << y[i] + o.syntheticUncertainty*normal(rng) << ','
           << std::sqrt(sqr(o.syntheticUncertainty) + sqr(sd[i])/nFills)
           << '\n';
    }
    Info<< "sandDiscrepancy: wrote " << out << " (" << study.describe(m)
        << (byFill ? ", " + std::to_string(nFills) + " fills" : "")
        << ")" << endl;
}


// * * * * * * * * * * * * * * * * * * Main  * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Finds where a model and measurements disagree, names the effect "
        "missing from the model, adds it, fits it and reports the gap "
        "before and after (or, with -synthesise, writes measurements from "
        "the study's own cases)."
    );
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption("study", "dir", "the study folder (its studyDict)");
    argList::addOption
    (
        "measurements", "file",
        "CSV: experiment,observable,value,uncertainty (SI units); a point "
        "of a time series: experiment,observable,time,value,uncertainty"
    );
    argList::addOption("output", "dir", "report folder (default <study>/result)");
    argList::addOption("cache", "dir", "run store (default <output>/runs)");
    argList::addOption("jobs", "N", "runs at a time (default: the study's)");
    argList::addOption("maxEffects", "N", "effects to add at most");
    argList::addOption
    (
        "synthesise", "file",
        "write measurements from the study's cases instead"
    );
    argList::addOption
    (
        "set", "'name=value ...'",
        "-synthesise: coefficients and effect parameters (an effect's "
        "parameter switches the effect on)"
    );
    argList::addOption
    (
        "switchOn", "'effect ...'",
        "-synthesise: effects on (parameters at their probe values)"
    );
    argList::addOption("seed", "N", "-synthesise: noise seed (default 1)");
    argList::addOption
    (
        "realisation", "K",
        "-synthesise: the data's first realisation (with scatter fillSeed: "
        "the data are the mean of fills K to K + runs; default K = runs + "
        "1, fills the workflow never runs; else 0, the model's own)"
    );

    argList args(argc, argv, false, false, false);

    if (!args.found("study"))
    {
        FatalErrorInFunction << "give -study DIR" << exit(FatalError);
    }
    fileName studyDir = args.get<fileName>("study").expand();
    if (!studyDir.isAbsolute()) studyDir = cwd()/studyDir;
    const discrepancyStudy study(studyDir);
    const label jobs = args.getOrDefault<label>("jobs", study.jobs());

    if (args.found("synthesise"))
    {
        synthesise(study, args, jobs);
        return 0;
    }

    if (!args.found("measurements"))
    {
        FatalErrorInFunction
            << "give -measurements FILE (or -synthesise FILE)"
            << exit(FatalError);
    }
    auto absolute = [](fileName f)
    {
        f.expand();
        return f.isAbsolute() ? f : fileName(cwd()/f);
    };
    const fileName outDir =
        absolute(args.getOrDefault<fileName>("output", studyDir/"result"));
    discrepancyWorkflow workflow
    (
        study,
        studyDir,
        args.get<fileName>("measurements").expand(),
        outDir,
        absolute(args.getOrDefault<fileName>("cache", outDir/"runs")),
        jobs,
        args.getOrDefault<label>("maxEffects", study.maxEffects())
    );
    workflow.run();
    return 0;
}


// ************************************************************************* //
