/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "discrepancyWorkflow.H"
#include "residualReport.H"
#include "OSspecific.H"
#include "OFstream.H"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

namespace df = discrepancyFit;

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::discrepancyWorkflow::discrepancyWorkflow
(
    const discrepancyStudy& study,
    const fileName& studyDir,
    const fileName& measurementsFile,
    const fileName& outDir,
    const fileName& store,
    const label jobs,
    const label maxEffects
)
:
    study_(study),
    studyDir_(studyDir),
    measured_(measurements::read(measurementsFile, study)),
    meas_(measured_),
    outDir_(outDir),
    store_(store),
    maxEffects_(maxEffects),
    N_(label(measured_.observable.size())),
    alpha_(study.significance()),
    runner_(study, store, jobs),
    chi2Present_(0),
    chi2Recalibrated_(0)
{
    mkDir(outDir_);
    md_ << "# Discrepancy study: " << studyDir_.name() << "\n\n"
        << "Study `" << study_.dictFile() << "`, measurements `"
        << measured_.file << "` (" << N_ << " observables). Significance "
        << alpha_ << ", an effect is named when it explains at least "
        << 100*study_.minExplained() << " % of the discrepancy.\n\n";

    // An experiment with nothing measured adds nothing to chi-square: the
    // fit does not run it; it is a candidate next experiment (step 5)
    std::set<word> deferred;
    for (const auto& x : study_.experiments())
    {
        bool measured = false;
        for (const label k : measured_.observable)
        {
            if (study_.observables()[k].experiment == x.name) measured = true;
        }
        if (!measured) deferred.insert(x.name);
    }
    runner_.defer(deferred);
    if (deferred.size())
    {
        md_ << "Nothing is measured of";
        for (const auto& x : deferred) md_ << ' ' << x;
        md_ << ": the fit does not run " << (deferred.size() > 1 ? "them" :
            "it") << "; step 5 runs each near the final model to rank it "
            << "as a next measurement.\n\n";
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::discrepancyWorkflow::writeReport() const
{
    std::ofstream(outDir_/"report.md") << md_.str();
}


discrepancyFit::Vector Foam::discrepancyWorkflow::realisationScatter
(
    const discrepancyStudy::state& m,
    const std::string& why
)
{
    std::vector<discrepancyStudy::state> real;
    for (label k = 0; k <= study_.scatter().runs; ++k)
    {
        real.push_back(m);
        real.back().realisation = k;
    }
    const auto all = runner_.evaluate(real, why);
    df::Matrix Y(N_, all.size());
    for (size_t k = 0; k < all.size(); ++k)
    {
        for (label i = 0; i < N_; ++i)
        {
            Y(i, k) = all[k][measured_.observable[i]];
        }
    }
    const df::Vector mean = Y.rowwise().mean();
    return
        ((Y.colwise() - mean).array().square().rowwise().sum()
       /double(all.size() - 1)).sqrt();
}


void Foam::discrepancyWorkflow::scatter()
{
    if (study_.scatter().runs > 0)
    {
        Info<< "sandDiscrepancy: 0. the runs' own scatter" << endl;
        const df::Vector sd = realisationScatter
        (
            study_.presentModel(), "0. the runs' own scatter"
        );
        presentScatter_ = sd;
        const label nReal = study_.scatter().runs + 1;
        meas_.uncertainty =
            (measured_.uncertainty.array().square() + sd.array().square())
           .sqrt();
        md_ << "## 0. The runs' own scatter\n\n"
            << nReal << " realisations of the present model (";
        if (study_.scatter().byFill())
        {
            md_ << "fills 0 to " << nReal - 1 << ": each case filled with "
                << "another seed, another packing of the same sand";
        }
        else
        {
            md_ << study_.scatter().where.entry << " nudged by "
                << study_.scatter().relativeChange << " relative, "
                << "too little to matter physically; the granular flow is "
                << "chaotic";
        }
        md_ << "). Their standard deviation is added to each "
            << "measurement's uncertainty in quadrature, and the residuals "
            << "below are normalised by the sum.\n\n"
            << "| observable | measurement uncertainty | runs' scatter | "
            << "uncertainty used |\n|---|---|---|---|\n";
        for (label i = 0; i < N_; ++i)
        {
            const auto& o = study_.observables()[meas_.observable[i]];
            md_ << "| " << o.experiment << '/' << o.name << " | "
                << num(measured_.uncertainty(i), 3) << " | " << num(sd(i), 3)
                << " | " << num(meas_.uncertainty(i), 3) << " |\n";
        }
        md_ << "\n";
        writeReport();
    }
}


void Foam::discrepancyWorkflow::presentModel()
{
    Info<< "sandDiscrepancy: 1. the present model" << endl;
    present_ = study_.presentModel();
    r0_ = (*res_)(present_, "1. present model");
    chi2Present_ = r0_.squaredNorm();
    {
        md_ << "## 1. The present model\n\n" << study_.describe(present_)
            << "\n\n";
        residualTable(md_, study_, meas_, {"present"}, {r0_});
        label beyond = 0;
        for (label i = 0; i < N_; ++i) beyond += std::abs(r0_(i)) > 2;
        md_ << beyond << " of " << N_ << " observables beyond 2 uncertainties; "
            << "chi-square " << num(chi2Present_) << " for " << N_
            << " observables (p = "
            << num(df::chiSquareSurvival(chi2Present_, N_), 3) << ").\n\n"
            << "![residuals](residuals-present.png)\n\n";
        residualPlot
        (
            outDir_/"residuals-present.png", study_, meas_, {"present"}, {r0_},
            "present model"
        );
        writeReport();
    }
}


void Foam::discrepancyWorkflow::recalibrate()
{
    Info<< "sandDiscrepancy: 2. re-calibration" << endl;
    current_ =
        fit(study_, (*res_), present_, r0_, df::Matrix(), "2. re-calibration");
    chi2Recalibrated_ = current_.chi2();
    const df::Vector rRecalibrated = current_.r;
    {
        md_ << "## 2. Re-calibration of the present coefficients\n\n";
        if (current_.parameters.empty())
        {
            md_ << "The model has no present coefficients to re-calibrate.\n\n";
        }
        else
        {
            md_ << "| coefficient | range | present | re-calibrated | "
                << "uncertainty |\n|---|---|---|---|---|\n";
            for (size_t j = 0; j < current_.parameters.size(); ++j)
            {
                const auto& p = current_.parameters[j];
                md_ << "| " << p.label_ << " | " << p.lower << " - "
                    << p.upper << " | " << p.get(present_) << " | "
                    << num(p.get(current_.model)) << " | "
                    << num(current_.sigma(j), 2) << " |\n";
            }
            md_ << "\n";
            for (const auto& l : current_.log) md_ << "- " << l << '\n';
            md_ << "\n";
        }
        const int dof = dofOf(N_, label(current_.parameters.size()));
        md_ << "chi-square " << num(chi2Present_) << " -> "
            << num(chi2Recalibrated_) << " (" << dof << " degrees of freedom,"
            << " p = " << num(df::chiSquareSurvival(chi2Recalibrated_, dof), 3)
            << ").\n\n";
        writeReport();
    }
    stages_ = {{"present", r0_}, {"re-calibrated", rRecalibrated}};
}


bool Foam::discrepancyWorkflow::candidateRound(const label round)
{
    const int dof = dofOf(N_, label(current_.parameters.size()));
    const double chi2 = current_.chi2();
    const double p = df::chiSquareSurvival(chi2, dof);
    md_ << "## " << 3 + 2*round << ". Candidate effects"
        << (round ? " (again, with " + named_.back() + ")" : "") << "\n\n";
    if (p >= alpha_)
    {
        std::ostringstream os;
        os << "the data agree with the model within their uncertainty "
           << "(chi-square " << num(chi2) << ", " << dof
           << " degrees of freedom, p = " << num(p, 3) << " >= " << alpha_
           << ")" << (round ? "" : ": no effect is missing");
        conclusion_ = os.str();
        md_ << "No discrepancy is left: " << conclusion_ << ".\n\n";
        return false;
    }
    if (round >= maxEffects_)
    {
        std::ostringstream os;
        os << "a discrepancy is left (chi-square " << num(chi2)
           << ", p = " << num(p, 3) << "), but maxEffects = "
           << maxEffects_ << " effects were added";
        conclusion_ = os.str();
        md_ << conclusion_ << ".\n\n";
        return false;
    }
    md_ << "Model-form discrepancy: chi-square " << num(chi2) << " with "
        << dof << " degrees of freedom (p = " << num(p, 3) << " < "
        << alpha_ << ").\n\n";

    const std::vector<linearisation> points = linearisationPoints(round);
    const std::vector<candidate> cands = probeCandidates(points, chi2);
    label best = -1;
    for (size_t i = 0; i < cands.size(); ++i)
    {
        if (cands[i].significant) { best = label(i); break; }
    }
    candidateTable(cands, points, best, chi2, round);

    if (best < 0)
    {
        std::ostringstream os;
        os << "no candidate effect explains the discrepancy that the "
           << "present coefficients leave (chi-square " << num(chi2)
           << ", p = " << num(p, 3) << "): a model-form discrepancy "
           << "outside the library";
        conclusion_ = os.str();
        md_ << "**" << conclusion_ << "**.\n\n";
        outsideLibrary(cands);
        return false;
    }

    return addEffect(cands[best], points[cands[best].at], round);
}


void Foam::discrepancyWorkflow::outsideLibrary
(
    const std::vector<candidate>& cands
)
{
    // Said plainly for the engineer who reads the report: the nearest term
    // is not the cause, where the gap sits, and where to look instead
    outsideLibrary_ = true;
    const candidate* nearest = nullptr;
    for (const auto& c : cands)
    {
        if (c.probed && (!nearest || c.x.explained > nearest->x.explained))
        {
            nearest = &c;
        }
    }
    // the observables beyond 2 uncertainties, the worst first
    std::vector<std::pair<double, label>> gap;
    for (label i = 0; i < N_; ++i)
    {
        if (std::abs(current_.r(i)) > 2)
        {
            gap.push_back({-std::abs(current_.r(i)), i});
        }
    }
    std::sort(gap.begin(), gap.end());

    md_ << "**What this means.** The measurements disagree with the model "
        << "and no effect of the library can close the gap";
    if (nearest)
    {
        md_ << ": the nearest, " << nearest->e->name << ", would remove "
            << num(100*nearest->x.explained, 2) << " % of it, less than the "
            << num(100*study_.minExplained(), 2) << " % an effect must "
            << "explain, so it is not named as the cause";
    }
    md_ << ". The gap sits in";
    for (size_t k = 0; k < gap.size(); ++k)
    {
        const auto& o = study_.observables()[meas_.observable[gap[k].second]];
        unexplained_.push_back(o.experiment + '/' + o.name);
        md_ << (k ? (k + 1 == gap.size() ? " and " : ", ") : " ")
            << o.experiment << '/' << o.name << " ("
            << num(current_.r(gap[k].second), 2) << " uncertainties)";
    }
    if (gap.empty()) md_ << " no single observable: it is spread over all";
    md_ << ". Look for what neither the model nor its library holds: the "
        << "experiment as it was run against its case here (its geometry, "
        << "its procedure, its sand), or an effect to add to the library. "
        << "The re-calibrated coefficients were fitted to data that carry "
        << "this gap: use them with care.\n\n";
}


std::vector<Foam::discrepancyWorkflow::linearisation>
Foam::discrepancyWorkflow::linearisationPoints(const label round)
{
    // Probe runs, at each linearisation point: the model as it is now
    // and, in the first round, the present model too (where the
    // re-calibration ran a coefficient to its bound to imitate a
    // missing effect, the present model is the better place to see the
    // effect's own signature)
    Info<< "sandDiscrepancy: " << 3 + 2*round << ". candidate effects"
        << endl;
    std::vector<linearisation> points
    {
        {"the model now", current_.model, current_.x, current_.r, current_.J}
    };
    if (round == 0 && current_.parameters.size() && current_.iterations)
    {
        points.push_back
        (
            {"the present model", present_, scaledOf(current_.parameters,
             present_), r0_, current_.J0}
        );
    }
    return points;
}


std::vector<Foam::discrepancyWorkflow::candidate>
Foam::discrepancyWorkflow::probeCandidates
(
    const std::vector<linearisation>& points,
    const double chi2
)
{
    std::vector<candidate> cands;
    std::vector<discrepancyStudy::state> probes;
    for (const auto& e : study_.effects())
    {
        candidate c;
        c.e = &e;
        bool seen = false;
        for (const auto& o : meas_.observable)
        {
            seen = seen || study_.acts
            (
                e, study_.findExperiment(study_.observables()[o].experiment)
            );
        }
        const bool inModel =
            current_.model.effectsOn.count(e.name) > 0
         || study_.isCoefficient(e);
        wordList missing;
        for (const word& r : e.requiredEffects)
        {
            if (!current_.model.effectsOn.count(r)) missing.append(r);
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
      ? (*res_)(probes, "candidate effects: probe runs")
      : std::vector<df::Vector>();
    size_t ip = 0;
    const double trust = study_.finiteDifferenceStep();
    for (auto& c : cands)
    {
        if (!c.probed) continue;
        for (size_t k = 0; k < points.size(); ++k)
        {
            const linearisation& pt = points[k];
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
            drop > df::chiSquareQuantile(alpha_, np)
         && c.x.explained >= study_.minExplained();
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
    return cands;
}


void Foam::discrepancyWorkflow::candidateTable
(
    const std::vector<candidate>& cands,
    const std::vector<linearisation>& points,
    const label best,
    const double chi2,
    const label round
)
{
    md_ << "| effect | what it is | explains | chi-square with it "
        << "(linearised) | its parameter (linear estimate) | from | |\n"
        << "|---|---|---|---|---|---|---|\n";
    std::vector<std::string> sigNames{"-residual"};
    std::vector<df::Vector> sigs{-current_.r};
    for (size_t i = 0; i < cands.size(); ++i)
    {
        const candidate& c = cands[i];
        md_ << "| " << c.e->name << " | " << c.e->description << " | ";
        if (c.probed)
        {
            md_ << num(100*c.x.explained, 3) << " % | "
                << num(c.x.chi2Before) << " -> " << num(c.x.chi2After)
                << " | ";
            for (size_t k = 0; k < c.e->parameters.size(); ++k)
            {
                const auto& pe = c.e->parameters[k];
                md_ << pe.name << ' '
                    << num(pe.off + c.x.amplitude*(pe.probe - pe.off), 3)
                    << ' ';
            }
            if (c.e->parameters.empty()) md_ << "(a switch)";
            md_ << " | " << points[c.at].name;
            if (c.at == 0)
            {
                sigNames.push_back(c.e->name);
                sigs.push_back(c.x.amplitude*c.s);
            }
        }
        else
        {
            md_ << " | | | ";
        }
        md_ << " | " << (label(i) == best ? "**named**" : c.status)
            << " |\n";
    }
    md_ << "\n(explains: the part of the chi-square " << num(chi2)
        << " of the model now that the effect removes in the linearised "
        << "fit with the present coefficients, within their ranges; from: "
        << "the model its probe run and the linearisation start from)\n\n";
    {
        const std::string png =
            "signatures-" + std::to_string(round + 1) + ".png";
        residualPlot
        (
            outDir_/png, study_, meas_, sigNames, sigs,
            "what is left (-residual) and what each effect gives "
            "(signature x fitted amplitude)"
        );
        md_ << "![signatures](" << png << ")\n\n";
    }
}


bool Foam::discrepancyWorkflow::addEffect
(
    const candidate& c,
    const linearisation& pt,
    const label round
)
{
    // 4. Add it, fit it with the coefficients, from its linear estimate
        const word name = c.e->name;
    md_ << "**Named: " << name << "** (" << c.e->description << "): it "
        << "explains " << num(100*c.x.explained, 3)
        << " % of the discrepancy.\n\n";
    Info<< "sandDiscrepancy: named " << name << "; " << 4 + 2*round
        << ". fitting it" << endl;
    const df::Vector rBefore = current_.r;
    const double chi2Before = current_.chi2();
    const auto oldParams = current_.parameters;
    df::Vector xs = pt.x;
    if (c.x.dx.size()) xs += c.x.dx;
    xs = xs.cwiseMax(0).cwiseMin(1);
    discrepancyStudy::state start = withScaled(oldParams, pt.model, xs);
    std::vector<scalar> v;
    df::Matrix J0 = pt.J;
    J0.conservativeResize(N_, pt.J.cols() + c.e->parameters.size());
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
    const auto params = fitParameters(study_, start);
    // rounding as in the fit, so that the start is a stored run
    start = withScaled(params, start, scaledOf(params, start));
    const df::Vector rStart = (*res_)(start, "named effect: linear estimate");
    fitResult next = fit
    (
        study_, (*res_), start, rStart, J0, "fitting " + name
    );
    if (rStart.squaredNorm() < next.chi2())
    {
        next.model = start; next.r = rStart;
    }
    const double chi2After = next.chi2();
    md_ << "## " << 4 + 2*round << ". " << name << " added and fitted\n\n"
        << "| parameter | range | before | fitted | uncertainty |\n"
        << "|---|---|---|---|---|\n";
    for (size_t j = 0; j < next.parameters.size(); ++j)
    {
        const auto& pp = next.parameters[j];
        const bool isNew = pp.effect == name;
        md_ << "| " << pp.label_ << " | " << pp.lower << " - " << pp.upper
            << " | " << (isNew ? std::string("(off)")
              : num(pp.get(current_.model))) << " | "
           << num(pp.get(next.model)) << " | " << num(next.sigma(j), 2)
           << " |\n";
    }
    md_ << "\nstart (linear estimate): " << study_.describe(start)
        << ", chi-square " << num(rStart.squaredNorm()) << "\n\n";
    for (const auto& l : next.log) md_ << "- " << l << '\n';
    md_ << "\nGap: chi-square " << num(chi2Before) << " -> "
        << num(chi2After) << " (" << num(100*(1 - chi2After/chi2Before), 3)
        << " % smaller)\n\n";
    residualTable
    (
        md_, study_, meas_, {"before", "with " + name}, {rBefore, next.r}
    );
    if (chi2Before - chi2After <= df::chiSquareQuantile
        (alpha_, std::max(int(c.e->parameters.size()), 1)))
    {
        std::ostringstream os;
        os << name << " was named by its signature, but the reruns did "
           << "not confirm it (chi-square " << num(chi2Before) << " -> "
           << num(chi2After) << "); it is not added";
        conclusion_ = os.str();
        md_ << "**" << conclusion_ << "**.\n\n";
        return false;
    }
    named_.push_back(name);
    added_.push_back({name, chi2Before, chi2After, c.x.explained});
    current_ = next;
    stages_.push_back({"with " + name, current_.r});
    writeReport();
    return true;
}


void Foam::discrepancyWorkflow::summary()
{
    const double chi2Final = current_.chi2();
    std::vector<std::string> names;
    std::vector<df::Vector> rs;
    for (const auto& s : stages_) { names.push_back(s.first); rs.push_back(s.second); }
    residualPlot
    (
        outDir_/"residuals.png", study_, meas_, names, rs,
        "normalised residuals at each step"
    );
    std::string namedText = named_.empty() ? "No effect named" : "Named:";
    for (const auto& n : named_) namedText += " " + n;
    md_ << "## Summary\n\n"
 << namedText << "; " << conclusion_ << ".\n\n"
        << "chi-square: present model " << num(chi2Present_)
        << ", re-calibrated " << num(chi2Recalibrated_) << ", final "
        << num(chi2Final) << " (" << num(100*(1 - chi2Final/chi2Present_), 3)
        << " % smaller than the present model's).\n\n"
        << "Final model: " << study_.describe(current_.model) << ".\n\n"
        << "![residuals](residuals.png)\n\n";
    residualTable(md_, study_, meas_, names, rs);
    const auto series = seriesPlots(outDir_, study_, meas_, names, rs);
    if (series.size())
    {
        md_ << "\nThe measured time series against the simulated ones "
            << "(error bars: the measurement's uncertainty with the runs' "
            << "own scatter):\n\n";
        for (const auto& png : series)
        {
            md_ << "![" << png << "](" << png << ")\n";
        }
        md_ << '\n';
    }
    md_ << "Runs: " << runner_.nRun() << " made (" << num(runner_.runSeconds(), 3)
        << " s of run time), " << runner_.nReused() << " read from the store `"
        << store_ << "`.\n\nThe final model's case dictionaries: `cases/`.\n";
    writeReport();
}


void Foam::discrepancyWorkflow::identifiability()
{
    Info<< "sandDiscrepancy: 5. identifiability" << endl;
    const auto& pars = current_.parameters;
    const label m = label(pars.size());
    md_ << "## What the measurements can tell apart, and the next "
        << "measurement\n\n";
    if (m == 0)
    {
        md_ << "No fitted parameters.\n\n";
        writeReport();
        return;
    }

    // Correlations of the final fit's parameters, (J^T J)^-1
    const df::Matrix C = df::covariance(current_.J);
    correlations_ = df::correlation(C);
    md_ << "Correlations of the fitted parameters ((J^T J)^-1 of the final "
        << "fit):\n\n|  |";
    for (const auto& p : pars) md_ << ' ' << p.label_ << " |";
    md_ << "\n|---|";
    for (label j = 0; j < m; ++j) md_ << "---|";
    md_ << '\n';
    for (label i = 0; i < m; ++i)
    {
        md_ << "| " << pars[i].label_ << " |";
        for (label j = 0; j < m; ++j) md_ << ' ' << num(correlations_(i, j), 2) << " |";
        md_ << '\n';
    }
    md_ << '\n';
    inseparable_.clear();
    for (label i = 0; i < m; ++i)
    {
        for (label j = i + 1; j < m; ++j)
        {
            if (std::abs(correlations_(i, j)) >= 0.9)
            {
                inseparable_.emplace_back(i, j);
                md_ << "- **" << pars[i].label_ << " and " << pars[j].label_
                    << " cannot be told apart by these measurements** "
                    << "(correlation " << num(correlations_(i, j), 2)
                    << "): they move the measured observables alike, so the "
                    << "fit trades one for the other.\n";
            }
        }
    }
    if (inseparable_.empty())
    {
        md_ << "No pair correlates beyond 0.9: the measurements separate "
            << "the fitted parameters.\n";
    }

    // Parameters the measurements hardly see: uncertainty beyond half the
    // range (before the reduced chi-square), whatever the correlations
    undetermined_.clear();
    for (label j = 0; j < m; ++j)
    {
        if (std::sqrt(std::max(C(j, j), 0.0)) > 0.5)
        {
            undetermined_.push_back(j);
            md_ << "- **" << pars[j].label_ << " is hardly seen by these "
                << "measurements**: its uncertainty is "
                << num(100*std::sqrt(C(j, j)), 2) << " % of its range.\n";
        }
    }

    // The worst-determined parameter: the largest uncertainty over its range
    worst_ = 0;
    for (label j = 1; j < m; ++j)
    {
        if (C(j, j) > C(worst_, worst_)) worst_ = j;
    }
    md_ << "\nWorst determined: " << pars[worst_].label_ << " (uncertainty "
        << num(current_.sigma(worst_), 2) << ", "
        << num(100*std::sqrt(std::max(C(worst_, worst_), 0.0)), 2)
        << " % of its range before the reduced chi-square).\n\n";

    // The study's observables not measured, with an assumed uncertainty,
    // and their sensitivities dy/dx (scaled parameters): of the
    // experiments the fit ran, from its runs; of the experiments nothing
    // is measured of (deferred), from runs made here
    const auto& obs = study_.observables();
    const std::set<word>& deferred = runner_.deferred();
    std::vector<label> fromFit, fromHere;
    for (label k = 0; k < label(obs.size()); ++k)
    {
        const bool measured =
            std::find(meas_.observable.begin(), meas_.observable.end(), k)
         != meas_.observable.end();
        if (measured || !(obs[k].syntheticUncertainty > 0)) continue;
        (deferred.count(obs[k].experiment) ? fromHere : fromFit).push_back(k);
    }
    std::vector<std::pair<label, df::Vector>> sens;     // observable, dy/dx

    // From the fit: a local linear model over the runs made with the
    // final model's effects, within two finite-difference steps of it
    std::vector<df::Vector> xs;
    std::vector<std::vector<scalar>> ys;
    const df::Vector x0 = current_.x;
    const double h = study_.finiteDifferenceStep();
    const double reach = 2*h + 1e-9;
    for (const auto& hs : res_->history())
    {
        const auto& s = hs.first;
        if (s.realisation != 0 || s.effectsOn.size()
            != current_.model.effectsOn.size()) continue;
        bool same = true;
        for (const auto& e : current_.model.effectsOn)
        {
            if (!s.effectsOn.count(e.first)) same = false;
        }
        if (!same) continue;
        const df::Vector x = scaledOf(pars, s);
        if ((x - x0).cwiseAbs().maxCoeff() > reach) continue;
        bool seen = false;
        for (const auto& y : xs) if ((y - x).norm() < 1e-9) seen = true;
        if (seen) continue;
        xs.push_back(x);
        ys.push_back(hs.second);
    }
    if (fromFit.size() && label(xs.size()) <= m)
    {
        md_ << "Only " << xs.size() << " runs near the final model: too few "
            << "to estimate the sensitivities of the unmeasured observables "
            << "of the experiments fitted (" << m + 1 << " needed).\n\n";
    }
    else if (fromFit.size())
    {
        df::Matrix X(xs.size(), m), Y(xs.size(), fromFit.size());
        for (size_t i = 0; i < xs.size(); ++i)
        {
            X.row(i) = xs[i].transpose();
            for (size_t c = 0; c < fromFit.size(); ++c)
            {
                Y(i, c) = ys[i][fromFit[c]];
            }
        }
        const df::Matrix G = df::localSensitivities(X, Y);
        for (size_t c = 0; c < fromFit.size(); ++c)
        {
            sens.emplace_back(fromFit[c], G.row(c).transpose());
        }
    }

    // From runs made here: each experiment nothing is measured of, at the
    // final model and one finite-difference step along each parameter
    if (fromHere.size())
    {
        std::vector<discrepancyStudy::state> states{current_.model};
        std::vector<double> steps;
        for (label j = 0; j < m; ++j)
        {
            df::Vector xj = x0;
            steps.push_back(x0(j) + h <= 1 ? h : -h);
            xj(j) += steps.back();
            states.push_back(withScaled(pars, current_.model, xj));
        }
        const auto y = runner_.evaluate
        (
            states, "5. identifiability: the experiments not measured",
            &deferred
        );
        for (const label k : fromHere)
        {
            df::Vector g(m);
            for (label j = 0; j < m; ++j)
            {
                g(j) = (y[j + 1][k] - y[0][k])/steps[j];
            }
            sens.emplace_back(k, g);
        }
        md_ << "The experiments nothing is measured of (";
        for (auto it = deferred.begin(); it != deferred.end(); ++it)
        {
            md_ << (it == deferred.begin() ? "" : ", ") << *it;
        }
        md_ << ") were run at the final model and one step of " << h
            << " of each range along each parameter (" << states.size()
            << " runs each) for their sensitivities.\n\n";
    }

    // Each candidate measured to its assumed uncertainty: the worst
    // parameter's uncertainty then, alone and with the whole experiment
    next_.clear();
    nextExperiments_.clear();
    const double before = C(worst_, worst_);
    const auto shrinkOf = [&](const double after)
    {
        return before > 0 ? 1 - std::sqrt(std::max(after, 0.0)/before) : 0;
    };
    std::map<word, std::vector<df::Vector>> byExperiment;
    for (const auto& sg : sens)
    {
        const auto& o = obs[sg.first];
        const df::Vector g = sg.second/o.syntheticUncertainty;
        nextMeasurement n;
        n.experiment = o.experiment;
        n.observable = o.name;
        n.uncertainty = o.syntheticUncertainty;
        n.shrink = shrinkOf(df::varianceWith(current_.J, g, worst_));
        next_.push_back(n);
        byExperiment[o.experiment].push_back(g);
    }
    for (const auto& e : byExperiment)
    {
        df::Matrix G(e.second.size(), m);
        for (size_t i = 0; i < e.second.size(); ++i)
        {
            G.row(i) = e.second[i].transpose();
        }
        nextMeasurement n;
        n.experiment = e.first;
        n.count = label(e.second.size());
        n.shrink = shrinkOf(df::varianceWithAll(current_.J, G, worst_));
        nextExperiments_.push_back(n);
    }
    const auto larger = [](const nextMeasurement& a, const nextMeasurement& b)
    { return a.shrink > b.shrink; };
    std::stable_sort(next_.begin(), next_.end(), larger);
    std::stable_sort(nextExperiments_.begin(), nextExperiments_.end(), larger);

    if (next_.empty())
    {
        md_ << "No observable of the study is left unmeasured (with a "
            << "syntheticUncertainty): to rank another measurement, add "
            << "its experiment to the study's experiments; one with "
            << "nothing measured is run only here.\n\n";
    }
    else
    {
        md_ << "The study's unmeasured observables, each measured to its "
            << "assumed uncertainty (the study's syntheticUncertainty):\n\n"
            << "| experiment | observable | sensitivities from | assumed "
            << "uncertainty | shrinks " << pars[worst_].label_
            << "'s uncertainty by |\n|---|---|---|---|---|\n";
        for (const auto& n : next_)
        {
            md_ << "| " << n.experiment << " | " << n.observable << " | "
                << (deferred.count(n.experiment) ? "runs made here"
                    : "the fit's runs (" + std::to_string(xs.size()) + ")")
                << " | " << num(n.uncertainty, 2) << " | "
                << num(100*n.shrink, 2) << " % |\n";
        }
        md_ << "\nWhole experiments, all their unmeasured observables "
            << "measured:\n\n| experiment | observables | shrinks "
            << pars[worst_].label_ << "'s uncertainty by |\n|---|---|---|\n";
        for (const auto& n : nextExperiments_)
        {
            md_ << "| " << n.experiment << " | " << n.count << " | "
                << num(100*n.shrink, 2) << " % |\n";
        }
        md_ << "\n**Measure next: " << next_[0].experiment << ' '
            << next_[0].observable << "** (to " << num(next_[0].uncertainty, 2)
            << "): it would shrink the uncertainty of " << pars[worst_].label_
            << " by " << num(100*next_[0].shrink, 2) << " %";
        if (nextExperiments_[0].shrink > next_[0].shrink + 0.01)
        {
            md_ << "; the whole " << nextExperiments_[0].experiment
                << " experiment by " << num(100*nextExperiments_[0].shrink, 2)
                << " %";
        }
        md_ << ".\n\n";
        Info<< "  next measurement: " << next_[0].experiment << ' '
            << next_[0].observable << " (shrinks " << pars[worst_].label_
            << " by " << 100*next_[0].shrink << " %); best experiment "
            << nextExperiments_[0].experiment << " ("
            << 100*nextExperiments_[0].shrink << " %)" << endl;
        md_ << "The shrinkages are linear estimates from single runs of a "
            << "chaotic flow: their order is the guide, not their size.\n\n";
    }
    writeReport();
}


void Foam::discrepancyWorkflow::finalScatter()
{
    if (study_.scatter().runs < 1 || !study_.scatter().atFinalModel)
    {
        return;
    }
    Info<< "sandDiscrepancy: the runs' own scatter at the final model"
        << endl;
    finalScatter_ = realisationScatter
    (
        current_.model, "the runs' own scatter at the final model"
    );
    const df::Vector used = meas_.uncertainty;
    const df::Vector withFinal =
        (measured_.uncertainty.array().square()
       + finalScatter_.array().square()).sqrt();

    // The final fit's residuals and Jacobian are normalised by `used`:
    // each row rescaled to the final model's scatter
    const df::Vector scale = used.cwiseQuotient(withFinal);
    const df::Vector r = current_.r.cwiseProduct(scale);
    chi2FinalScatter_ = r.squaredNorm();
    const label m = label(current_.parameters.size());
    sigmaFinalScatter_ = m > 0
      ? sigmaOf(current_.parameters, scale.asDiagonal()*current_.J, r)
      : df::Vector();

    // A fresh finite-difference Jacobian at the final model, one run a
    // parameter, its steps as the fit's first: the fit's last is
    // Broyden-updated from a few noisy reruns and, along a direction the
    // data hardly see (cohesion traded against friction in the slump), can
    // be far steeper than the runs are, and its uncertainty too small
    if (m > 0)
    {
        const double h = study_.finiteDifferenceStep();
        const df::Vector x = scaledOf(current_.parameters, current_.model);
        std::vector<discrepancyStudy::state> probes;
        std::vector<double> steps;
        for (label j = 0; j < m; ++j)
        {
            df::Vector xj = x;
            const double step = x(j) - h >= 0 ? -h : h;
            xj(j) += step;
            probes.push_back
            (
                withScaled(current_.parameters, current_.model, xj)
            );
            steps.push_back(step);
        }
        const auto rj =
            (*res_)(probes, "the final model: a fresh Jacobian");
        df::Matrix J(N_, m);
        for (label j = 0; j < m; ++j)
        {
            J.col(j) = (rj[j] - current_.r)/steps[j];
        }
        sigmaFreshJacobian_ =
            sigmaOf(current_.parameters, scale.asDiagonal()*J, r);
    }

    const label nReal = study_.scatter().runs + 1;
    md_ << "## The runs' own scatter at the final model\n\n"
        << nReal << " realisations of the final model, as in step 0. Its "
        << "flow may scatter more or less from run to run than the present "
        << "model's, whose scatter the fit above used (three realisations "
        << "estimate a standard deviation only roughly).\n\n"
        << "| observable | measurement uncertainty | present model's scatter "
        << "| final model's scatter |\n|---|---|---|---|\n";
    for (label i = 0; i < N_; ++i)
    {
        const auto& o = study_.observables()[meas_.observable[i]];
        md_ << "| " << o.experiment << '/' << o.name << " | "
            << num(measured_.uncertainty(i), 3) << " | "
            << (presentScatter_.size() ? num(presentScatter_(i), 3) : "-")
            << " | " << num(finalScatter_(i), 3) << " |\n";
    }
    md_ << "\nWith the final model's scatter: chi-square "
        << num(current_.chi2()) << " -> " << num(chi2FinalScatter_) << "."
        << (m > 0 ? " The fitted parameters' uncertainties (the final "
            "fit's Jacobian, its rows rescaled; and a fresh "
            "finite-difference Jacobian at the final model, one run a "
            "parameter):\n\n"
            "| parameter | fitted | uncertainty (present model's scatter) | "
            "uncertainty (final model's scatter) | uncertainty (fresh "
            "Jacobian, final model's scatter) |\n|---|---|---|---|---|\n"
            : "\n");
    for (label j = 0; j < m; ++j)
    {
        const auto& pp = current_.parameters[j];
        md_ << "| " << pp.label_ << " | " << num(pp.get(current_.model))
            << " | " << num(current_.sigma(j), 2) << " | "
            << num(sigmaFinalScatter_(j), 2) << " | "
            << num(sigmaFreshJacobian_(j), 2) << " |\n";
    }
    md_ << "\n";
    writeReport();
}


void Foam::discrepancyWorkflow::writeResult() const
{
    {
        OFstream os(outDir_/"result");
        os << "// sandDiscrepancy result: " << study_.dictFile() << ", "
           << meas_.file << nl << nl;
        os.writeEntry("conclusion", string(conclusion_));
        os.writeEntry("namedEffects", wordList(named_.begin(), named_.end()));
        os.writeEntry
        (
            "outsideLibrary", word(outsideLibrary_ ? "true" : "false")
        );
        os.writeEntry
        (
            "unexplained",
            List<string>(unexplained_.begin(), unexplained_.end())
        );
        os.beginBlock("chiSquare");
        os.writeEntry("observables", N_);
        os.writeEntry("present", chi2Present_);
        os.writeEntry("recalibrated", chi2Recalibrated_);
        os.writeEntry("final", current_.chi2());
        if (finalScatter_.size())
        {
            os.writeEntry("finalWithFinalScatter", chi2FinalScatter_);
        }
        os.writeEntry("reduction", 1 - current_.chi2()/chi2Present_);
        os.endBlock();
        os.beginBlock("effects");
        for (const auto& a : added_)
        {
            os.beginBlock(a.name);
            os.writeEntry("explained", a.explained);
            os.writeEntry("chiSquareBefore", a.chi2Before);
            os.writeEntry("chiSquareAfter", a.chi2After);
            os.endBlock();
        }
        os.endBlock();
        os.beginBlock("parameters");
        for (size_t j = 0; j < current_.parameters.size(); ++j)
        {
            const auto& pp = current_.parameters[j];
            std::string key(pp.label_);
            std::replace(key.begin(), key.end(), '/', '_');
            os.beginBlock(word(key));
            os.writeEntry("value", pp.get(current_.model));
            os.writeEntry("uncertainty", current_.sigma(j));
            if (finalScatter_.size())
            {
                os.writeEntry
                (
                    "uncertaintyFinalScatter", sigmaFinalScatter_(j)
                );
                os.writeEntry
                (
                    "uncertaintyFreshJacobian", sigmaFreshJacobian_(j)
                );
            }
            os.writeEntry("lower", pp.lower);
            os.writeEntry("upper", pp.upper);
            os.endBlock();
        }
        os.endBlock();
        os.beginBlock("residuals");
        for (label i = 0; i < N_; ++i)
        {
            const auto& o = study_.observables()[meas_.observable[i]];
            os.beginBlock(word(o.experiment + '_' + o.name));
            os.writeEntry("measured", meas_.value(i));
            os.writeEntry("uncertainty", meas_.uncertainty(i));
            os.writeEntry("present", r0_(i));
            os.writeEntry("final", current_.r(i));
            os.endBlock();
        }
        os.endBlock();
        os.beginBlock("identifiability");
        {
            const auto& pars = current_.parameters;
            wordList names(pars.size());
            forAll(names, j)
            {
                std::string key(pars[j].label_);
                std::replace(key.begin(), key.end(), '/', '_');
                names[j] = key;
            }
            os.writeEntry("parameters", names);
            List<scalarList> corr(pars.size());
            forAll(corr, i)
            {
                corr[i].setSize(pars.size());
                forAll(corr[i], j) corr[i][j] = correlations_(i, j);
            }
            os.writeEntry("correlations", corr);
            os.beginBlock("pairCorrelations");
            forAll(names, i)
            {
                for (label j = i + 1; j < names.size(); ++j)
                {
                    os.writeEntry(word(names[i] + '_' + names[j]), corr[i][j]);
                }
            }
            os.endBlock();
            List<wordList> pairs(inseparable_.size());
            forAll(pairs, k)
            {
                pairs[k] = wordList
                ({
                    names[inseparable_[k].first],
                    names[inseparable_[k].second]
                });
            }
            os.writeEntry("inseparable", pairs);
            wordList hardlySeen(undetermined_.size());
            forAll(hardlySeen, k) hardlySeen[k] = names[undetermined_[k]];
            os.writeEntry("undetermined", hardlySeen);
            if (worst_ >= 0) os.writeEntry("worstDetermined", names[worst_]);
            if (next_.size())
            {
                os.beginBlock("nextMeasurement");
                os.writeEntry("experiment", next_[0].experiment);
                os.writeEntry("observable", next_[0].observable);
                os.writeEntry("uncertainty", next_[0].uncertainty);
                os.writeEntry("shrink", next_[0].shrink);
                os.endBlock();
                os.beginBlock("nextExperiment");
                os.writeEntry("experiment", nextExperiments_[0].experiment);
                os.writeEntry("shrink", nextExperiments_[0].shrink);
                os.endBlock();
                os.beginBlock("shrinks");
                for (const auto& n : next_)
                {
                    os.writeEntry(word(n.experiment + '_' + n.observable),
                                  n.shrink);
                }
                os.endBlock();
            }
        }
        os.endBlock();
        os.writeEntry("runsMade", runner_.nRun());
        os.writeEntry("runSeconds", runner_.runSeconds());
    }
}


void Foam::discrepancyWorkflow::writeCases() const
{
    for (const auto& x : study_.experiments())
    {
        const fileName dir = runner_.runDir(current_.model, x);
        if (!isDir(dir)) continue;      // an experiment not run
        for (const auto& e : study_.edits(current_.model, x))
        {
            const fileName dst = outDir_/"cases"/x.name/e.file;
            mkDir(dst.path());
            cp(dir/e.file, dst);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::discrepancyWorkflow::run()
{
    scatter();
    res_.reset(new residuals(study_, meas_, runner_));
    presentModel();
    recalibrate();
    for (label round = 0; candidateRound(round); ++round)
    {}
    summary();
    identifiability();
    finalScatter();
    writeResult();
    writeCases();

    Info<< nl << "sandDiscrepancy: " << (named_.empty() ? "no effect named"
        : "named " + named_[0] + (named_.size() > 1 ? " and more" : ""))
        << "; chi-square " << chi2Present_ << " -> " << current_.chi2()
        << "; report " << outDir_/"report.md" << nl << "End" << nl << endl;
}


// ************************************************************************* //
