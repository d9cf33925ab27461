/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "studyFit.H"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace df = discrepancyFit;

// * * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * //

std::vector<Foam::fitParameter> Foam::fitParameters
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

discrepancyFit::Vector Foam::scaledOf
(
    const std::vector<fitParameter>& p,
    const discrepancyStudy::state& m
)
{
    df::Vector x(p.size());
    for (size_t j = 0; j < p.size(); ++j) x(j) = p[j].scaled(p[j].get(m));
    return x;
}

Foam::discrepancyStudy::state Foam::withScaled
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


int Foam::dofOf(const label n, const label m)
{
    return std::max(int(n - m), 1);
}


Foam::fitResult Foam::fit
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
        // Downwards where the range allows: a resistance (rolling, friction)
        // above what the sand needs to rest changes little under the
        // rolling spring, so the sensitivity lives below the value
        const double step = f.x(j) - h >= 0 ? -h : h;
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

    f.sigma = sigmaOf(f.parameters, f.J, f.r);
    return f;
}


discrepancyFit::Vector Foam::sigmaOf
(
    const std::vector<fitParameter>& p,
    const discrepancyFit::Matrix& J,
    const discrepancyFit::Vector& r
)
{
    const label m = label(p.size());
    const df::Matrix C = df::covariance(J);
    const double birge =
        std::max(1.0, r.squaredNorm()/dofOf(label(r.size()), m));
    df::Vector sigma(m);
    for (label j = 0; j < m; ++j)
    {
        sigma(j) = std::sqrt(std::max(C(j, j), 0.0)*birge)
           *(p[j].upper - p[j].lower);
    }
    return sigma;
}


// ************************************************************************* //
