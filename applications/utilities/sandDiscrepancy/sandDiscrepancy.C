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
    5. report.md (tables, PNG plots), result (a dictionary: named effects,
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
#include "OSspecific.H"
#include "OFstream.H"
#include "discrepancyStudy.H"
#include "caseRunner.H"
#include "leastSquares.H"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>

using namespace Foam;
namespace df = discrepancyFit;

// * * * * * * * * * * * * * * * * Measurements  * * * * * * * * * * * * * * //

struct measurements
{
    std::vector<label> observable;   // index into the study's observables
    df::Vector value, uncertainty;
    fileName file;
};

static measurements readMeasurements
(
    const fileName& file,
    const discrepancyStudy& study
)
{
    std::ifstream is(file);
    if (!is.good())
    {
        FatalErrorInFunction
            << "cannot open the measurement file " << file
            << exit(FatalError);
    }
    measurements m;
    m.file = file;
    std::vector<double> v, u;
    std::string line;
    label lineNo = 0;
    while (std::getline(is, line))
    {
        ++lineNo;
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        if (line[line.find_first_not_of(" \t")] == '#') continue;
        std::vector<std::string> f;
        std::stringstream ss(line);
        std::string field;
        while (std::getline(ss, field, ','))
        {
            const auto a = field.find_first_not_of(" \t\r");
            const auto b = field.find_last_not_of(" \t\r");
            f.push_back(a == std::string::npos ? "" : field.substr(a, b-a+1));
        }
        if (f.size() != 4)
        {
            FatalErrorInFunction
                << file.c_str() << " line " << lineNo << ": " << f.size()
                << " fields, expected 4 "
                << "(experiment,observable,value,uncertainty)"
                << exit(FatalError);
        }
        char* end = nullptr;
        const double value = std::strtod(f[2].c_str(), &end);
        const bool isNumber = end && *end == '\0' && !f[2].empty();
        if (!isNumber)
        {
            if (lineNo == 1 || m.observable.empty())
            {
                continue;   // the header
            }
            FatalErrorInFunction
                << file.c_str() << " line " << lineNo << ": value '" << f[2].c_str()
                << "' is not a number" << exit(FatalError);
        }
        const double unc = std::strtod(f[3].c_str(), &end);
        if (!(end && *end == '\0') || !(unc > 0) || !std::isfinite(value))
        {
            FatalErrorInFunction
                << file.c_str() << " line " << lineNo << ": uncertainty '" << f[3].c_str()
                << "' of " << f[0].c_str() << '/' << f[1].c_str()
                << " must be a positive number" << exit(FatalError);
        }
        const label k = study.findObservable(f[0], f[1]);
        if (k < 0)
        {
            FatalErrorInFunction
                << file.c_str() << " line " << lineNo << ": the study "
                << study.dictFile().c_str() << " has no observable " << f[1].c_str()
                << " of experiment " << f[0].c_str() << exit(FatalError);
        }
        if (std::find(m.observable.begin(), m.observable.end(), k)
         != m.observable.end())
        {
            FatalErrorInFunction
                << file.c_str() << " line " << lineNo << ": " << f[0].c_str() << '/' << f[1].c_str()
                << " is measured twice" << exit(FatalError);
        }
        m.observable.push_back(k);
        v.push_back(value);
        u.push_back(unc);
    }
    if (m.observable.empty())
    {
        FatalErrorInFunction
            << file.c_str() << ": no measurements" << exit(FatalError);
    }
    m.value = Eigen::Map<df::Vector>(v.data(), v.size());
    m.uncertainty = Eigen::Map<df::Vector>(u.data(), u.size());
    return m;
}


// * * * * * * * * * * * * * * * * The model * * * * * * * * * * * * * * * * //

// A fitted parameter: a present coefficient or the k-th parameter of an
// effect that is on; scaled to [0, 1] over its range for the fit
struct fitParameter
{
    word label_;            // e.g. muSpp or rollingParticleParticle/muRpp
    label coefficient = -1; // index into study.coefficients(), or
    word effect;            // the effect and
    label k = -1;           // its parameter index
    scalar lower, upper;

    scalar get(const discrepancyStudy::state& m) const
    {
        return coefficient >= 0
            ? m.coefficients[coefficient] : m.effectsOn.at(effect)[k];
    }
    void set(discrepancyStudy::state& m, const scalar v) const
    {
        if (coefficient >= 0) m.coefficients[coefficient] = v;
        else m.effectsOn.at(effect)[k] = v;
    }
    scalar scaled(const scalar v) const { return (v - lower)/(upper - lower); }
    scalar unscaled(const scalar z) const { return lower + z*(upper - lower); }
};

static std::vector<fitParameter> fitParameters
(
    const discrepancyStudy& study,
    const discrepancyStudy::state& m
)
{
    std::vector<fitParameter> p;
    for (size_t i = 0; i < study.coefficients().size(); ++i)
    {
        const auto& c = study.coefficients()[i];
        fitParameter f;
        f.label_ = c.name; f.coefficient = label(i);
        f.lower = c.lower; f.upper = c.upper;
        p.push_back(f);
    }
    for (const auto& on : m.effectsOn)
    {
        if (study.isPresentEffect(on.first)) continue;  // fixed, not fitted
        const auto& e = study.findEffect(on.first);
        for (size_t k = 0; k < e.parameters.size(); ++k)
        {
            fitParameter f;
            f.label_ = e.name + '/' + e.parameters[k].name;
            f.effect = e.name; f.k = label(k);
            f.lower = e.parameters[k].lower; f.upper = e.parameters[k].upper;
            p.push_back(f);
        }
    }
    return p;
}

static df::Vector scaledOf
(
    const std::vector<fitParameter>& p,
    const discrepancyStudy::state& m
)
{
    df::Vector x(p.size());
    for (size_t j = 0; j < p.size(); ++j) x(j) = p[j].scaled(p[j].get(m));
    return x;
}

static discrepancyStudy::state withScaled
(
    const std::vector<fitParameter>& p,
    discrepancyStudy::state m,
    const df::Vector& x
)
{
    for (size_t j = 0; j < p.size(); ++j)
    {
        // round to 6 significant digits: the run store's keys stay readable
        const double v = p[j].unscaled(x(j));
        std::ostringstream os; os.precision(6); os << v;
        p[j].set(m, std::stod(os.str()));
    }
    return m;
}


// The workflow's evaluation: normalised residuals of states
class residuals
{
    const discrepancyStudy& study_;
    const measurements& meas_;
    caseRunner& runner_;

public:

    residuals
    (
        const discrepancyStudy& s,
        const measurements& m,
        caseRunner& r
    )
    : study_(s), meas_(m), runner_(r) {}

    df::Vector simulated(const std::vector<scalar>& all) const
    {
        df::Vector y(meas_.observable.size());
        for (size_t i = 0; i < meas_.observable.size(); ++i)
        {
            y(i) = all[meas_.observable[i]];
        }
        return y;
    }

    std::vector<df::Vector> operator()
    (
        const std::vector<discrepancyStudy::state>& states,
        const std::string& why
    ) const
    {
        const auto all = runner_.evaluate(states, why);
        std::vector<df::Vector> r;
        for (const auto& a : all)
        {
            r.push_back
            (
                (simulated(a) - meas_.value).cwiseQuotient(meas_.uncertainty)
            );
        }
        return r;
    }

    df::Vector operator()
    (
        const discrepancyStudy::state& m,
        const std::string& why
    ) const
    {
        return (*this)(std::vector<discrepancyStudy::state>{m}, why)[0];
    }
};


// * * * * * * * * * * * * * * * * * The fit * * * * * * * * * * * * * * * * //

// Degrees of freedom of a fit of m parameters to n observables (at least 1)
static int dofOf(const label n, const label m)
{
    return std::max(int(n - m), 1);
}

struct fitResult
{
    discrepancyStudy::state model;
    std::vector<fitParameter> parameters;
    df::Vector x, r;
    df::Matrix J;
    df::Matrix J0;          // the finite-difference Jacobian at the start
    df::Vector sigma;       // physical units
    label iterations = 0;
    std::vector<std::string> log;
    double chi2() const { return r.squaredNorm(); }
};

// Levenberg-Marquardt from 'start' over all parameters of the state
// (coefficients and effects on). r0/J0: known residual and Jacobian
// (J0 may have fewer columns: those missing are finite-differenced).
static fitResult fit
(
    const discrepancyStudy& study,
    const residuals& res,
    const discrepancyStudy::state& start,
    const df::Vector& r0,
    const df::Matrix& J0,
    const std::string& why
)
{
    fitResult f;
    f.model = start;
    f.parameters = fitParameters(study, start);
    f.x = scaledOf(f.parameters, start);
    f.r = r0;
    const label m = label(f.parameters.size());
    f.J = df::Matrix::Zero(r0.size(), m);
    if (m == 0) { f.sigma = df::Vector(); return f; }

    // Finite differences for the columns not known
    const double h = study.finiteDifferenceStep();
    std::vector<discrepancyStudy::state> probes;
    std::vector<label> cols;
    std::vector<double> steps;
    for (label j = 0; j < m; ++j)
    {
        if (j < J0.cols()) { f.J.col(j) = J0.col(j); continue; }
        df::Vector xj = f.x;
        const double step = f.x(j) + h <= 1 ? h : -h;
        xj(j) += step;
        probes.push_back(withScaled(f.parameters, start, xj));
        cols.push_back(j);
        steps.push_back(step);
    }
    if (probes.size())
    {
        const auto rj = res(probes, why + ": sensitivities");
        for (size_t i = 0; i < cols.size(); ++i)
        {
            f.J.col(cols[i]) = (rj[i] - f.r)/steps[i];
        }
    }
    f.J0 = f.J;

    // The runs are noisy: the linearisation is believed within one
    // finite-difference step (the trust region)
    df::FitSettings settings;
    settings.maxIterations = study.maxIterations();
    settings.trust = h;
    discrepancyStudy::state trial;
    const df::FitEnd end = df::levenbergMarquardt
    (
        f.x, f.r, f.J, settings,
        [&](const df::Vector& xt, const int n)
        {
            trial = withScaled(f.parameters, f.model, xt);
            std::ostringstream name;
            name << why << ": iteration " << n;
            return res(trial, name.str());
        },
        [&](const df::FitIteration& it)
        {
            std::ostringstream os;
            os << "iteration " << it.number << ": " << study.describe(trial)
               << ", chi2 " << it.chi2 << " (predicted " << it.predicted
               << ", was " << it.before << ")"
               << (it.accepted ? ": accepted" : ": rejected (damping up)");
            f.log.push_back(os.str());
            std::cout << "  " << os.str() << std::endl;
        },
        [&](const df::Vector&)
        {
            f.model = trial;
            return scaledOf(f.parameters, trial);
        }
    );
    f.x = end.x;
    f.r = end.r;
    f.J = end.J;
    f.iterations = end.iterations;
    if (end.stop == df::FitStop::smallStep)
    {
        f.log.push_back("step below 0.001 of the ranges: converged");
    }
    else if (end.stop == df::FitStop::smallFall)
    {
        f.log.push_back("chi2 fell by less than 2 %: converged");
    }

    // (J^T J)^-1, scaled by the reduced chi-square where it exceeds 1 (the
    // runs' own scatter is in the residuals, not in the uncertainties)
    const df::Matrix C = df::covariance(f.J);
    const double birge =
        std::max(1.0, f.chi2()/dofOf(label(f.r.size()), m));
    f.sigma.resize(m);
    for (label j = 0; j < m; ++j)
    {
        f.sigma(j) = std::sqrt(std::max(C(j, j), 0.0)*birge)
           *(f.parameters[j].upper - f.parameters[j].lower);
    }
    return f;
}


// * * * * * * * * * * * * * * * * Reporting * * * * * * * * * * * * * * * * //

static std::string num(const double v, const int p = 4)
{
    std::ostringstream os;
    os.precision(p);
    os << v;
    return os.str();
}

// The residual table of several models
static void residualTable
(
    std::ostream& md,
    const discrepancyStudy& study,
    const measurements& meas,
    const std::vector<std::string>& names,
    const std::vector<df::Vector>& r
)
{
    md << "| observable | measured | uncertainty |";
    for (const auto& n : names) md << ' ' << n << " simulated | residual |";
    md << "\n|---|---|---|";
    for (size_t k = 0; k < names.size(); ++k) md << "---|---|";
    md << '\n';
    for (size_t i = 0; i < meas.observable.size(); ++i)
    {
        const auto& o = study.observables()[meas.observable[i]];
        md << "| " << o.experiment << '/' << o.name << " | "
           << num(meas.value(i)) << " | " << num(meas.uncertainty(i)) << " |";
        for (size_t k = 0; k < names.size(); ++k)
        {
            const double y = meas.value(i) + r[k](i)*meas.uncertainty(i);
            md << ' ' << num(y) << " | " << num(r[k](i), 3)
               << (std::abs(r[k](i)) > 2 ? " **beyond**" : "") << " |";
        }
        md << '\n';
    }
    md << "| chi-square | | |";
    for (size_t k = 0; k < names.size(); ++k)
    {
        md << " | " << num(r[k].squaredNorm()) << " |";
    }
    md << "\n\n(residual = (simulated - measured)/uncertainty; **beyond**: "
       << "more than 2 uncertainties off)\n\n";
}

// One PNG of the normalised residuals of several models (gnuplot)
static void residualPlot
(
    const fileName& png,
    const discrepancyStudy& study,
    const measurements& meas,
    const std::vector<std::string>& names,
    const std::vector<df::Vector>& r,
    const std::string& title
)
{
    const fileName dat = png.lessExt() + ".dat";
    {
        std::ofstream os(dat);
        os << "# observable";
        for (const auto& n : names) os << " \"" << n << '"';
        os << '\n';
        for (size_t i = 0; i < meas.observable.size(); ++i)
        {
            const auto& o = study.observables()[meas.observable[i]];
            os << '"' << o.experiment << '/' << o.name << '"';
            for (const auto& v : r) os << ' ' << v(i);
            os << '\n';
        }
    }
    std::ostringstream gp;
    gp << "set terminal pngcairo noenhanced size "
       << 300 + 70*meas.observable.size() << ",420\n"
       << "set output '" << png << "'\n"
       << "set title '" << title << "'\n"
       << "set style data histogram\nset style histogram clustered gap 1\n"
       << "set style fill solid 0.8 border -1\nset boxwidth 0.9\n"
       << "set xtics rotate by -30\nset grid ytics\n"
       << "set ylabel '(simulated - measured)/uncertainty'\n"
       << "set arrow from graph 0, first 2 to graph 1, first 2 nohead dt 2\n"
       << "set arrow from graph 0, first -2 to graph 1, first -2 nohead dt 2\n"
       << "set key outside top center horizontal\n"
       << "plot ";
    for (size_t k = 0; k < names.size(); ++k)
    {
        gp << (k ? ", " : "") << "'" << dat << "' using " << k + 2
           << (k == 0 ? ":xtic(1)" : "") << " title '" << names[k] << "'";
    }
    gp << '\n';
    const fileName script = png.lessExt() + ".gp";
    std::ofstream(script) << gp.str();
    if (std::system(("gnuplot '" + script + "' 2> /dev/null").c_str()) != 0)
    {
        WarningInFunction << "gnuplot failed on " << script << endl;
    }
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
        "CSV: experiment,observable,value,uncertainty (SI units)"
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

    argList args(argc, argv, false, false, false);

    if (!args.found("study"))
    {
        FatalErrorInFunction << "give -study DIR" << exit(FatalError);
    }
    fileName studyDir = args.get<fileName>("study").expand();
    if (!studyDir.isAbsolute()) studyDir = cwd()/studyDir;
    const discrepancyStudy study(studyDir);
    const label jobs = args.getOrDefault<label>("jobs", study.jobs());

    // Synthetic measurements: the study's own cases, noise added
    if (args.found("synthesise"))
    {
        fileName out = args.get<fileName>("synthesise").expand();
        if (!out.isAbsolute()) out = cwd()/out;
        discrepancyStudy::state m = study.presentModel();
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
        const auto y = runner.evaluate({m}, "synthesise")[0];
        std::mt19937 rng(args.getOrDefault<label>("seed", 1));
        std::normal_distribution<double> normal(0, 1);
        std::ofstream os(out);
        os.precision(8);
        os << "# synthesised by sandDiscrepancy from " << study.dictFile()
           << "\n# model: " << study.describe(m) << "; noise seed "
           << args.getOrDefault<label>("seed", 1) << '\n'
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
            os << o.experiment << ',' << o.name << ','
               << y[i] + o.syntheticUncertainty*normal(rng) << ','
               << o.syntheticUncertainty << '\n';
        }
        Info<< "sandDiscrepancy: wrote " << out << " (" << study.describe(m)
            << ")" << endl;
        return 0;
    }

    if (!args.found("measurements"))
    {
        FatalErrorInFunction
            << "give -measurements FILE (or -synthesise FILE)"
            << exit(FatalError);
    }
    const measurements measured =
        readMeasurements(args.get<fileName>("measurements").expand(), study);
    auto absolute = [](fileName f)
    {
        f.expand();
        return f.isAbsolute() ? f : fileName(cwd()/f);
    };
    const fileName outDir =
        absolute(args.getOrDefault<fileName>("output", studyDir/"result"));
    mkDir(outDir);
    const fileName store =
        absolute(args.getOrDefault<fileName>("cache", outDir/"runs"));
    const label maxEffects =
        args.getOrDefault<label>("maxEffects", study.maxEffects());
    const label N = label(measured.observable.size());
    const double alpha = study.significance();

    caseRunner runner(study, store, jobs);
    std::ostringstream md;
    md << "# Discrepancy study: " << studyDir.name() << "\n\n"
       << "Study `" << study.dictFile() << "`, measurements `"
       << measured.file << "` (" << N << " observables). Significance "
       << alpha << ", an effect is named when it explains at least "
       << 100*study.minExplained() << " % of the discrepancy.\n\n";
    auto writeReport = [&]()
    {
        std::ofstream(outDir/"report.md") << md.str();
    };

    // 0. The runs' own scatter: realisations of the present model, their
    // spread added to each measurement's uncertainty (a model that is
    // right still misses a measurement by its own scatter)
    measurements meas = measured;
    if (study.scatter().runs > 0)
    {
        Info<< "sandDiscrepancy: 0. the runs' own scatter" << endl;
        std::vector<discrepancyStudy::state> real;
        for (label k = 0; k <= study.scatter().runs; ++k)
        {
            real.push_back(study.presentModel());
            real.back().realisation = k;
        }
        const auto all = runner.evaluate(real, "0. the runs' own scatter");
        df::Matrix Y(N, all.size());
        for (size_t k = 0; k < all.size(); ++k)
        {
            for (label i = 0; i < N; ++i)
            {
                Y(i, k) = all[k][measured.observable[i]];
            }
        }
        const df::Vector mean = Y.rowwise().mean();
        const df::Vector sd =
            ((Y.colwise() - mean).array().square().rowwise().sum()
           /double(all.size() - 1)).sqrt();
        meas.uncertainty =
            (measured.uncertainty.array().square() + sd.array().square())
           .sqrt();
        md << "## 0. The runs' own scatter\n\n"
           << all.size() << " realisations of the present model ("
           << study.scatter().where.entry << " nudged by "
           << study.scatter().relativeChange << " relative, "
           << "too little to matter physically; the granular flow is "
           << "chaotic). Their standard deviation is added to each "
           << "measurement's uncertainty in quadrature, and the residuals "
           << "below are normalised by the sum.\n\n"
           << "| observable | measurement uncertainty | runs' scatter | "
           << "uncertainty used |\n|---|---|---|---|\n";
        for (label i = 0; i < N; ++i)
        {
            const auto& o = study.observables()[meas.observable[i]];
            md << "| " << o.experiment << '/' << o.name << " | "
               << num(measured.uncertainty(i), 3) << " | " << num(sd(i), 3)
               << " | " << num(meas.uncertainty(i), 3) << " |\n";
        }
        md << "\n";
        writeReport();
    }
    const residuals res(study, meas, runner);

    // 1. The present model
    Info<< "sandDiscrepancy: 1. the present model" << endl;
    const discrepancyStudy::state present = study.presentModel();
    const df::Vector r0 = res(present, "1. present model");
    const double chi2Present = r0.squaredNorm();
    {
        md << "## 1. The present model\n\n" << study.describe(present)
           << "\n\n";
        residualTable(md, study, meas, {"present"}, {r0});
        label beyond = 0;
        for (label i = 0; i < N; ++i) beyond += std::abs(r0(i)) > 2;
        md << beyond << " of " << N << " observables beyond 2 uncertainties; "
           << "chi-square " << num(chi2Present) << " for " << N
           << " observables (p = "
           << num(df::chiSquareSurvival(chi2Present, N), 3) << ").\n\n"
           << "![residuals](residuals-present.png)\n\n";
        residualPlot
        (
            outDir/"residuals-present.png", study, meas, {"present"}, {r0},
            "present model"
        );
        writeReport();
    }

    // 2. Re-calibration of the present coefficients
    Info<< "sandDiscrepancy: 2. re-calibration" << endl;
    fitResult current =
        fit(study, res, present, r0, df::Matrix(), "2. re-calibration");
    const double chi2Recalibrated = current.chi2();
    const df::Vector rRecalibrated = current.r;
    {
        md << "## 2. Re-calibration of the present coefficients\n\n";
        if (current.parameters.empty())
        {
            md << "The model has no present coefficients to re-calibrate.\n\n";
        }
        else
        {
            md << "| coefficient | range | present | re-calibrated | "
               << "uncertainty |\n|---|---|---|---|---|\n";
            for (size_t j = 0; j < current.parameters.size(); ++j)
            {
                const auto& p = current.parameters[j];
                md << "| " << p.label_ << " | " << p.lower << " - "
                   << p.upper << " | " << p.get(present) << " | "
                   << num(p.get(current.model)) << " | "
                   << num(current.sigma(j), 2) << " |\n";
            }
            md << "\n";
            for (const auto& l : current.log) md << "- " << l << '\n';
            md << "\n";
        }
        const int dof = dofOf(N, label(current.parameters.size()));
        md << "chi-square " << num(chi2Present) << " -> "
           << num(chi2Recalibrated) << " (" << dof << " degrees of freedom,"
           << " p = " << num(df::chiSquareSurvival(chi2Recalibrated, dof), 3)
           << ").\n\n";
        writeReport();
    }

    // 3.-4. Candidate effects, one at a time
    std::vector<word> named;
    struct addedEffect { word name; double chi2Before, chi2After, explained; };
    std::vector<addedEffect> added;
    std::vector<std::pair<std::string, df::Vector>> stages
    {
        {"present", r0}, {"re-calibrated", rRecalibrated}
    };
    std::string conclusion;
    label round = 0;
    for (;; ++round)
    {
        const int dof = dofOf(N, label(current.parameters.size()));
        const double chi2 = current.chi2();
        const double p = df::chiSquareSurvival(chi2, dof);
        md << "## " << 3 + 2*round << ". Candidate effects"
           << (round ? " (again, with " + named.back() + ")" : "") << "\n\n";
        if (p >= alpha)
        {
            std::ostringstream os;
            os << "the data agree with the model within their uncertainty "
               << "(chi-square " << num(chi2) << ", " << dof
               << " degrees of freedom, p = " << num(p, 3) << " >= " << alpha
               << ")" << (round ? "" : ": no effect is missing");
            conclusion = os.str();
            md << "No discrepancy is left: " << conclusion << ".\n\n";
            break;
        }
        if (round >= maxEffects)
        {
            std::ostringstream os;
            os << "a discrepancy is left (chi-square " << num(chi2)
               << ", p = " << num(p, 3) << "), but maxEffects = "
               << maxEffects << " effects were added";
            conclusion = os.str();
            md << conclusion << ".\n\n";
            break;
        }
        md << "Model-form discrepancy: chi-square " << num(chi2) << " with "
           << dof << " degrees of freedom (p = " << num(p, 3) << " < "
           << alpha << ").\n\n";

        // Probe runs, at each linearisation point: the model as it is now
        // and, in the first round, the present model too (where the
        // re-calibration ran a coefficient to its bound to imitate a
        // missing effect, the present model is the better place to see the
        // effect's own signature)
        Info<< "sandDiscrepancy: " << 3 + 2*round << ". candidate effects"
            << endl;
        struct point
        {
            std::string name;
            discrepancyStudy::state model;
            df::Vector x, r;
            df::Matrix J;
        };
        std::vector<point> points
        {
            {"the model now", current.model, current.x, current.r, current.J}
        };
        if (round == 0 && current.parameters.size() && current.iterations)
        {
            points.push_back
            (
                {"the present model", present, scaledOf(current.parameters,
                 present), r0, current.J0}
            );
        }
        struct candidate
        {
            const discrepancyStudy::effect* e;
            std::string status;
            df::Explanation x;
            label at = 0;           // the linearisation point of x
            df::Vector s;           // its signature there
            double tMax = 1;
            bool probed = false;
            bool significant = false;
        };
        std::vector<candidate> cands;
        std::vector<discrepancyStudy::state> probes;
        for (const auto& e : study.effects())
        {
            candidate c;
            c.e = &e;
            bool seen = false;
            for (const auto& o : meas.observable)
            {
                seen = seen || study.acts
                (
                    e, study.findExperiment(study.observables()[o].experiment)
                );
            }
            const bool inModel =
                current.model.effectsOn.count(e.name) > 0
             || study.isCoefficient(e);
            wordList missing;
            for (const word& r : e.requiredEffects)
            {
                if (!current.model.effectsOn.count(r)) missing.append(r);
            }
            if (inModel) c.status = "in the model already";
            else if (!seen) c.status = "not seen by these experiments";
            else if (missing.size())
            {
                c.status = "acts only with " + missing[0] + " on";
            }
            else
            {
                c.probed = true;
                std::vector<scalar> v;
                c.tMax = e.parameters.empty() ? 1 : GREAT;
                for (const auto& pe : e.parameters)
                {
                    v.push_back(pe.probe);
                    // how far its range lets the amplitude go
                    const double end = pe.probe > pe.off ? pe.upper : pe.lower;
                    c.tMax = std::min(c.tMax, (end - pe.off)/(pe.probe - pe.off));
                }
                for (const auto& pt : points)
                {
                    probes.push_back(pt.model);
                    probes.back().effectsOn[e.name] = v;
                }
            }
            cands.push_back(c);
        }
        const auto rp = probes.size()
          ? res(probes, "candidate effects: probe runs")
          : std::vector<df::Vector>();
        size_t ip = 0;
        const double trust = study.finiteDifferenceStep();
        for (auto& c : cands)
        {
            if (!c.probed) continue;
            for (size_t k = 0; k < points.size(); ++k)
            {
                const point& pt = points[k];
                const df::Vector s = rp[ip++] - pt.r;
                df::Explanation x;
                if (c.e->parameters.empty())
                {
                    // a switch is on or off: the coefficients' best fit to
                    // the residual with it on (t = 1)
                    x = df::explainResidual
                    (
                        pt.r + s, pt.J, pt.x, 0*s, 0, trust
                    );
                    x.chi2After = x.chi2Before;
                    x.amplitude = 1;
                }
                else
                {
                    x = df::explainResidual
                    (
                        pt.r, pt.J, pt.x, s, c.tMax, trust
                    );
                }
                // against the same reference: the model now, as rerun
                x.chi2Before = chi2;
                x.explained = std::max(0.0, (chi2 - x.chi2After)/chi2);
                if (k == 0 || x.chi2After < c.x.chi2After)
                {
                    c.x = x; c.at = label(k); c.s = s;
                }
            }
            const double drop = c.x.chi2Before - c.x.chi2After;
            const int np = std::max(int(c.e->parameters.size()), 1);
            c.significant =
                drop > df::chiSquareQuantile(alpha, np)
             && c.x.explained >= study.minExplained();
            c.status =
                c.significant ? "explains it" : "does not explain it";
        }
        std::stable_sort
        (
            cands.begin(), cands.end(),
            [](const candidate& a, const candidate& b)
            {
                return (a.probed ? a.x.explained : -2)
                     > (b.probed ? b.x.explained : -2);
            }
        );
        label best = -1;
        for (size_t i = 0; i < cands.size(); ++i)
        {
            if (cands[i].significant) { best = label(i); break; }
        }
        md << "| effect | what it is | explains | chi-square with it "
           << "(linearised) | its parameter (linear estimate) | from | |\n"
           << "|---|---|---|---|---|---|---|\n";
        std::vector<std::string> sigNames{"-residual"};
        std::vector<df::Vector> sigs{-current.r};
        for (size_t i = 0; i < cands.size(); ++i)
        {
            const candidate& c = cands[i];
            md << "| " << c.e->name << " | " << c.e->description << " | ";
            if (c.probed)
            {
                md << num(100*c.x.explained, 3) << " % | "
                   << num(c.x.chi2Before) << " -> " << num(c.x.chi2After)
                   << " | ";
                for (size_t k = 0; k < c.e->parameters.size(); ++k)
                {
                    const auto& pe = c.e->parameters[k];
                    md << pe.name << ' '
                       << num(pe.off + c.x.amplitude*(pe.probe - pe.off), 3)
                       << ' ';
                }
                if (c.e->parameters.empty()) md << "(a switch)";
                md << " | " << points[c.at].name;
                if (c.at == 0)
                {
                    sigNames.push_back(c.e->name);
                    sigs.push_back(c.x.amplitude*c.s);
                }
            }
            else
            {
                md << " | | | ";
            }
            md << " | " << (label(i) == best ? "**named**" : c.status)
               << " |\n";
        }
        md << "\n(explains: the part of the chi-square " << num(chi2)
           << " of the model now that the effect removes in the linearised "
           << "fit with the present coefficients, within their ranges; from: "
           << "the model its probe run and the linearisation start from)\n\n";
        {
            const std::string png =
                "signatures-" + std::to_string(round + 1) + ".png";
            residualPlot
            (
                outDir/png, study, meas, sigNames, sigs,
                "what is left (-residual) and what each effect gives "
                "(signature x fitted amplitude)"
            );
            md << "![signatures](" << png << ")\n\n";
        }

        if (best < 0)
        {
            std::ostringstream os;
            os << "no candidate effect explains the discrepancy that the "
               << "present coefficients leave (chi-square " << num(chi2)
               << ", p = " << num(p, 3) << "): a model-form discrepancy "
               << "outside the library";
            conclusion = os.str();
            md << "**" << conclusion << "**.\n\n";
            break;
        }

        // 4. Add it, fit it with the coefficients, from its linear estimate
        const candidate& c = cands[best];
        const point& pt = points[c.at];
        const word name = c.e->name;
        md << "**Named: " << name << "** (" << c.e->description << "): it "
           << "explains " << num(100*c.x.explained, 3)
           << " % of the discrepancy.\n\n";
        Info<< "sandDiscrepancy: named " << name << "; " << 4 + 2*round
            << ". fitting it" << endl;
        const df::Vector rBefore = current.r;
        const double chi2Before = current.chi2();
        const auto oldParams = current.parameters;
        df::Vector xs = pt.x;
        if (c.x.dx.size()) xs += c.x.dx;
        xs = xs.cwiseMax(0).cwiseMin(1);
        discrepancyStudy::state start = withScaled(oldParams, pt.model, xs);
        std::vector<scalar> v;
        df::Matrix J0 = pt.J;
        J0.conservativeResize(N, pt.J.cols() + c.e->parameters.size());
        for (size_t k = 0; k < c.e->parameters.size(); ++k)
        {
            const auto& pe = c.e->parameters[k];
            const double zOff = (pe.off - pe.lower)/(pe.upper - pe.lower);
            const double zProbe = (pe.probe - pe.lower)/(pe.upper - pe.lower);
            const double z = std::min(std::max
            (
                zOff + c.x.amplitude*(zProbe - zOff), 0.0
            ), 1.0);
            v.push_back(pe.lower + z*(pe.upper - pe.lower));
            J0.col(pt.J.cols() + k) = c.s/(zProbe - zOff);
        }
        start.effectsOn[name] = v;
        const auto params = fitParameters(study, start);
        // rounding as in the fit, so that the start is a stored run
        start = withScaled(params, start, scaledOf(params, start));
        const df::Vector rStart = res(start, "named effect: linear estimate");
        fitResult next = fit
        (
            study, res, start, rStart, J0, "fitting " + name
        );
        if (rStart.squaredNorm() < next.chi2())
        {
            next.model = start; next.r = rStart;
        }
        const double chi2After = next.chi2();
        md << "## " << 4 + 2*round << ". " << name << " added and fitted\n\n"
           << "| parameter | range | before | fitted | uncertainty |\n"
           << "|---|---|---|---|---|\n";
        for (size_t j = 0; j < next.parameters.size(); ++j)
        {
            const auto& pp = next.parameters[j];
            const bool isNew = pp.effect == name;
            md << "| " << pp.label_ << " | " << pp.lower << " - " << pp.upper
               << " | " << (isNew ? std::string("(off)")
                  : num(pp.get(current.model))) << " | "
               << num(pp.get(next.model)) << " | " << num(next.sigma(j), 2)
               << " |\n";
        }
        md << "\nstart (linear estimate): " << study.describe(start)
           << ", chi-square " << num(rStart.squaredNorm()) << "\n\n";
        for (const auto& l : next.log) md << "- " << l << '\n';
        md << "\nGap: chi-square " << num(chi2Before) << " -> "
           << num(chi2After) << " (" << num(100*(1 - chi2After/chi2Before), 3)
           << " % smaller)\n\n";
        residualTable
        (
            md, study, meas, {"before", "with " + name}, {rBefore, next.r}
        );
        if (chi2Before - chi2After <= df::chiSquareQuantile
            (alpha, std::max(int(c.e->parameters.size()), 1)))
        {
            std::ostringstream os;
            os << name << " was named by its signature, but the reruns did "
               << "not confirm it (chi-square " << num(chi2Before) << " -> "
               << num(chi2After) << "); it is not added";
            conclusion = os.str();
            md << "**" << conclusion << "**.\n\n";
            break;
        }
        named.push_back(name);
        added.push_back({name, chi2Before, chi2After, c.x.explained});
        current = next;
        stages.push_back({"with " + name, current.r});
        writeReport();
    }

    // 5. Summary, plot, result, case dictionaries
    const double chi2Final = current.chi2();
    std::vector<std::string> names;
    std::vector<df::Vector> rs;
    for (const auto& s : stages) { names.push_back(s.first); rs.push_back(s.second); }
    residualPlot
    (
        outDir/"residuals.png", study, meas, names, rs,
        "normalised residuals at each step"
    );
    std::string namedText = named.empty() ? "No effect named" : "Named:";
    for (const auto& n : named) namedText += " " + n;
    md << "## Summary\n\n"
 << namedText << "; " << conclusion << ".\n\n"
       << "chi-square: present model " << num(chi2Present)
       << ", re-calibrated " << num(chi2Recalibrated) << ", final "
       << num(chi2Final) << " (" << num(100*(1 - chi2Final/chi2Present), 3)
       << " % smaller than the present model's).\n\n"
       << "Final model: " << study.describe(current.model) << ".\n\n"
       << "![residuals](residuals.png)\n\n";
    residualTable(md, study, meas, names, rs);
    md << "Runs: " << runner.nRun() << " made (" << num(runner.runSeconds(), 3)
       << " s of run time), " << runner.nReused() << " read from the store `"
       << store << "`.\n\nThe final model's case dictionaries: `cases/`.\n";
    writeReport();

    // The machine-readable result
    {
        OFstream os(outDir/"result");
        os << "// sandDiscrepancy result: " << study.dictFile() << ", "
           << meas.file << nl << nl;
        os.writeEntry("conclusion", string(conclusion));
        os.writeEntry("namedEffects", wordList(named.begin(), named.end()));
        os.beginBlock("chiSquare");
        os.writeEntry("observables", N);
        os.writeEntry("present", chi2Present);
        os.writeEntry("recalibrated", chi2Recalibrated);
        os.writeEntry("final", chi2Final);
        os.writeEntry("reduction", 1 - chi2Final/chi2Present);
        os.endBlock();
        os.beginBlock("effects");
        for (const auto& a : added)
        {
            os.beginBlock(a.name);
            os.writeEntry("explained", a.explained);
            os.writeEntry("chiSquareBefore", a.chi2Before);
            os.writeEntry("chiSquareAfter", a.chi2After);
            os.endBlock();
        }
        os.endBlock();
        os.beginBlock("parameters");
        for (size_t j = 0; j < current.parameters.size(); ++j)
        {
            const auto& pp = current.parameters[j];
            std::string key(pp.label_);
            std::replace(key.begin(), key.end(), '/', '_');
            os.beginBlock(word(key));
            os.writeEntry("value", pp.get(current.model));
            os.writeEntry("uncertainty", current.sigma(j));
            os.writeEntry("lower", pp.lower);
            os.writeEntry("upper", pp.upper);
            os.endBlock();
        }
        os.endBlock();
        os.beginBlock("residuals");
        for (label i = 0; i < N; ++i)
        {
            const auto& o = study.observables()[meas.observable[i]];
            os.beginBlock(word(o.experiment + '_' + o.name));
            os.writeEntry("measured", meas.value(i));
            os.writeEntry("uncertainty", meas.uncertainty(i));
            os.writeEntry("present", r0(i));
            os.writeEntry("final", current.r(i));
            os.endBlock();
        }
        os.endBlock();
        os.writeEntry("runsMade", runner.nRun());
        os.writeEntry("runSeconds", runner.runSeconds());
    }

    // The final model's edited dictionaries, per experiment
    for (const auto& x : study.experiments())
    {
        const fileName dir = runner.runDir(current.model, x);
        for (const auto& e : study.edits(current.model, x))
        {
            const fileName dst = outDir/"cases"/x.name/e.file;
            mkDir(dst.path());
            cp(dir/e.file, dst);
        }
    }

    Info<< nl << "sandDiscrepancy: " << (named.empty() ? "no effect named"
        : "named " + named[0] + (named.size() > 1 ? " and more" : ""))
        << "; chi-square " << chi2Present << " -> " << chi2Final
        << "; report " << outDir/"report.md" << nl << "End" << nl << endl;
    return 0;
}


// ************************************************************************* //
