/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Description
    The discrepancy workflow's fit on a study: the parameters it fits (the
    present coefficients and the parameters of the effects switched on),
    scaled to [0, 1] over their ranges; the residuals of states, normalised
    by the measurements' uncertainties, from real runs (caseRunner); and the
    bounded Levenberg-Marquardt fit (discrepancyFit::levenbergMarquardt)
    with a finite-difference Jacobian and the parameters' uncertainties.

SourceFiles
    studyFit.C

\*---------------------------------------------------------------------------*/

#ifndef studyFit_H
#define studyFit_H

#include "discrepancyStudy.H"
#include "caseRunner.H"
#include "measurements.H"
#include "leastSquares.H"

#include <string>
#include <vector>

namespace Foam
{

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

//- The fitted parameters of a state: the study's coefficients, then the
//  parameters of each effect that is on (present effects are fixed)
std::vector<fitParameter> fitParameters
(
    const discrepancyStudy& study,
    const discrepancyStudy::state& m
);

//- A state's parameters scaled to [0, 1]
discrepancyFit::Vector scaledOf
(
    const std::vector<fitParameter>& p,
    const discrepancyStudy::state& m
);

//- The state with its parameters set from scaled x, each rounded to 6
//  significant digits (the run store's keys stay readable)
discrepancyStudy::state withScaled
(
    const std::vector<fitParameter>& p,
    discrepancyStudy::state m,
    const discrepancyFit::Vector& x
);

//- Degrees of freedom of a fit of m parameters to n observables (at
//  least 1)
int dofOf(const label n, const label m);

//- The parameters' standard uncertainties in their own units: (J^T J)^-1
//  of the normalised residuals r and their Jacobian J over the scaled
//  parameters, scaled by the reduced chi-square where it exceeds 1 (the
//  runs' own scatter is in the residuals, not in the uncertainties)
discrepancyFit::Vector sigmaOf
(
    const std::vector<fitParameter>& p,
    const discrepancyFit::Matrix& J,
    const discrepancyFit::Vector& r
);

// The workflow's evaluation: normalised residuals of states
class residuals
{
    const discrepancyStudy& study_;
    const measurements& meas_;
    caseRunner& runner_;

    //- Every state evaluated and all its observables (measured or not), in
    //  order: the runs the identifiability step estimates sensitivities on
    mutable std::vector<std::pair<discrepancyStudy::state,
        std::vector<scalar>>> history_;

public:

    residuals
    (
        const discrepancyStudy& s,
        const measurements& m,
        caseRunner& r
    )
    : study_(s), meas_(m), runner_(r) {}

    discrepancyFit::Vector simulated(const std::vector<scalar>& all) const
    {
        discrepancyFit::Vector y(meas_.observable.size());
        for (size_t i = 0; i < meas_.observable.size(); ++i)
        {
            y(i) = all[meas_.observable[i]];
        }
        return y;
    }

    std::vector<discrepancyFit::Vector> operator()
    (
        const std::vector<discrepancyStudy::state>& states,
        const std::string& why
    ) const
    {
        const auto all = runner_.evaluate(states, why);
        for (size_t s = 0; s < states.size(); ++s)
        {
            history_.emplace_back(states[s], all[s]);
        }
        std::vector<discrepancyFit::Vector> r;
        for (const auto& a : all)
        {
            r.push_back
            (
                (simulated(a) - meas_.value).cwiseQuotient(meas_.uncertainty)
            );
        }
        return r;
    }

    const std::vector<std::pair<discrepancyStudy::state,
        std::vector<scalar>>>& history() const
    {
        return history_;
    }
    discrepancyFit::Vector operator()
    (
        const discrepancyStudy::state& m,
        const std::string& why
    ) const
    {
        return (*this)(std::vector<discrepancyStudy::state>{m}, why)[0];
    }
};

struct fitResult
{
    discrepancyStudy::state model;
    std::vector<fitParameter> parameters;
    discrepancyFit::Vector x, r;
    discrepancyFit::Matrix J;
    discrepancyFit::Matrix J0;          // the finite-difference Jacobian at the start
    discrepancyFit::Vector sigma;       // physical units
    label iterations = 0;
    std::vector<std::string> log;
    double chi2() const { return r.squaredNorm(); }
};

//- Levenberg-Marquardt from start over all parameters of the state
//  (coefficients and effects on). r0, J0: its known residual and Jacobian
//  (J0 may have fewer columns: those missing are finite-differenced)
fitResult fit
(
    const discrepancyStudy& study,
    const residuals& res,
    const discrepancyStudy::state& start,
    const discrepancyFit::Vector& r0,
    const discrepancyFit::Matrix& J0,
    const std::string& why
);

} // End namespace Foam

#endif

// ************************************************************************* //
