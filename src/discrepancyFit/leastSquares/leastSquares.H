/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Namespace
    discrepancyFit

Description
    The numerics of the discrepancy workflow (sandDiscrepancy), pure and
    header-only (Eigen, nothing of OpenFOAM) so that the unit tests check
    them apart from the cases:

    - chi-square statistics: the survival function Q(dof/2, chi2/2) and its
      quantile, for "do the data agree with the model within uncertainty";
    - one bounded Levenberg-Marquardt step on normalised residuals
      r = (simulated - measured)/uncertainty in parameters scaled to [0, 1];
    - Broyden's rank-one update of the Jacobian after a step, so that each
      iteration costs one rerun instead of one per parameter;
    - the fit itself (levenbergMarquardt): those steps, each accepted only
      when its rerun lowers chi-square, with the damping and the stopping
      rules; the residual is the caller's (a set of case runs in
      sandDiscrepancy, a formula in the unit test);
    - how much of a residual a candidate effect's signature explains: the
      linearised joint least-squares fit of the present parameters (within
      their ranges) and the effect's amplitude t >= 0 (an effect switched
      on is not switched "negative");
    - the covariance of fitted parameters, (J^T J)^-1, their correlations,
      and what one more measurement would do to a parameter's variance
      (identifiability: which pairs the data cannot separate, which
      observable to measure next), from sensitivities estimated on the
      runs already made (a local linear model).

    The residuals of a DEM model are noisy (each run is another realisation
    of the packing), so the finite-difference steps are large (a fifth of a
    range by default) and every step is accepted only on a rerun.

\*---------------------------------------------------------------------------*/

#ifndef discrepancyFit_leastSquares_H
#define discrepancyFit_leastSquares_H

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace discrepancyFit
{

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;


// * * * * * * * * * * * * * *  Chi-square  * * * * * * * * * * * * * * * * //

//- Regularised upper incomplete gamma function Q(a, x) (series for x < a+1,
//  continued fraction otherwise; Numerical Recipes' split, 1e-14 relative)
inline double gammaQ(const double a, const double x)
{
    if (x <= 0) return 1;
    const double lnPre = -x + a*std::log(x) - std::lgamma(a);
    if (x < a + 1)
    {
        double term = 1/a, sum = term;
        for (int n = 1; n < 1000; ++n)
        {
            term *= x/(a + n);
            sum += term;
            if (std::abs(term) < 1e-15*std::abs(sum)) break;
        }
        return 1 - sum*std::exp(lnPre);
    }
    // Lentz's continued fraction
    const double tiny = 1e-300;
    double b = x + 1 - a, c = 1/tiny, d = 1/b, h = d;
    for (int i = 1; i < 1000; ++i)
    {
        const double an = -i*(i - a);
        b += 2;
        d = an*d + b; if (std::abs(d) < tiny) d = tiny;
        c = b + an/c; if (std::abs(c) < tiny) c = tiny;
        d = 1/d;
        const double del = d*c;
        h *= del;
        if (std::abs(del - 1) < 1e-15) break;
    }
    return std::exp(lnPre)*h;
}

//- Probability that chi-square with dof degrees of freedom exceeds chi2
inline double chiSquareSurvival(const double chi2, const int dof)
{
    return gammaQ(0.5*std::max(dof, 1), 0.5*std::max(chi2, 0.0));
}

//- The chi-square value exceeded with probability alpha (bisection)
inline double chiSquareQuantile(const double alpha, const int dof)
{
    double lo = 0, hi = std::max(10.0, 10.0*dof);
    while (chiSquareSurvival(hi, dof) > alpha) hi *= 2;
    for (int i = 0; i < 200; ++i)
    {
        const double mid = 0.5*(lo + hi);
        (chiSquareSurvival(mid, dof) > alpha ? lo : hi) = mid;
    }
    return 0.5*(lo + hi);
}


// * * * * * * * * * * * * * Least squares  * * * * * * * * * * * * * * * * //

//- Least squares min |r + A d| with each d_j in [lower_j, upper_j] (an
//  active set: a component that would leave its interval is held at the
//  bound it crossed and the others refitted; +-infinity: unbounded).
//  damping: Marquardt's lambda, added as lambda*diag(A^T A).
inline Vector boxedLinearFit
(
    const Vector& r,
    const Matrix& A,
    const Vector& lower,
    const Vector& upper,
    const double damping = 0
)
{
    const int m = int(A.cols());
    Eigen::VectorXi held = Eigen::VectorXi::Zero(m);
    Vector d = Vector::Zero(m);
    for (int pass = 0; pass <= m; ++pass)
    {
        // the held components' part of the residual
        Vector rh = r;
        for (int j = 0; j < m; ++j) if (held(j)) rh += A.col(j)*d(j);
        Matrix N = A.transpose()*A;
        Vector g = -A.transpose()*rh;
        for (int j = 0; j < m; ++j)
        {
            N(j, j) += damping*std::max(N(j, j), 1e-12) + 1e-12;
            if (held(j))
            {
                N.row(j).setZero(); N.col(j).setZero();
                N(j, j) = 1; g(j) = 0;
            }
        }
        const Vector free = N.completeOrthogonalDecomposition().solve(g);
        bool changed = false;
        for (int j = 0; j < m; ++j)
        {
            if (held(j)) continue;
            d(j) = free(j);
            if (d(j) < lower(j)) { d(j) = lower(j); held(j) = 1; changed = true; }
            else if (d(j) > upper(j)) { d(j) = upper(j); held(j) = 1; changed = true; }
        }
        if (!changed) break;
    }
    return d;
}

//- Unbounded least squares min |r + A d|
inline Vector linearFit(const Vector& r, const Matrix& A)
{
    const double inf = std::numeric_limits<double>::infinity();
    return boxedLinearFit
    (
        r, A, Vector::Constant(A.cols(), -inf), Vector::Constant(A.cols(), inf)
    );
}

//- The interval of a step dx from x that keeps x + dx in [0, 1] and each
//  |dx_j| <= trust (the trust region: where a linearisation from finite
//  differences of that size is believed)
inline void stepBounds
(
    const Vector& x,
    const double trust,
    Vector& lower,
    Vector& upper
)
{
    lower = (-x).cwiseMax(-trust);
    upper = (Vector::Ones(x.size()) - x).cwiseMin(trust);
}

//- One Levenberg-Marquardt step from x (each component in [0, 1]) for
//  residual r and Jacobian J (dr/dx), damping lambda (Marquardt's scaling by
//  diag(J^T J)); the step keeps x + dx in the box and in the trust region.
inline Vector levenbergMarquardtStep
(
    const Vector& x,
    const Vector& r,
    const Matrix& J,
    const double lambda,
    const double trust = std::numeric_limits<double>::infinity()
)
{
    Vector lower, upper;
    stepBounds(x, trust, lower, upper);
    return boxedLinearFit(r, J, lower, upper, lambda);
}

//- The chi-square that the linear model r + J dx predicts
inline double predictedChiSquare
(
    const Vector& r,
    const Matrix& J,
    const Vector& dx
)
{
    return (r + J*dx).squaredNorm();
}

//- Broyden's update of J after the step dx changed the residual by dr
inline void broydenUpdate(Matrix& J, const Vector& dx, const Vector& dr)
{
    const double dd = dx.squaredNorm();
    if (dd < 1e-300) return;
    J += (dr - J*dx)*dx.transpose()/dd;
}

//- The settings of a fit (levenbergMarquardt)
struct FitSettings
{
    int maxIterations = 3;      // reruns
    double trust = std::numeric_limits<double>::infinity();   // |dx_j| <=
    double minStep = 1e-3;      // a step below it (of the ranges): converged
    double minFall = 0.02;      // an accepted step that lowers chi-square
                                // by less (relative): converged
    double lambda = 1e-2;       // the first damping
    double minLambda = 1e-4;    // the damping's floor
};

//- One iteration of a fit: the trial point, chi-square there, what the
//  linear model predicted, chi-square before it, and whether it was taken
struct FitIteration
{
    int number = 0;             // from 1
    Vector x;
    double chi2 = 0, predicted = 0, before = 0;
    bool accepted = false;
};

//- Why a fit stopped
enum class FitStop
{
    iterations,     // maxIterations reruns made
    smallStep,      // the next step below minStep
    smallFall       // an accepted step lowered chi-square by under minFall
};

//- Where a fit ended: parameters, residual, the Jacobian (Broyden-updated),
//  the number of reruns and why it stopped
struct FitEnd
{
    Vector x, r;
    Matrix J;
    int iterations = 0;
    FitStop stop = FitStop::iterations;
};

//- Bounded Levenberg-Marquardt from x (scaled to [0, 1]) with residual r
//  and Jacobian J there. residual(x, n) evaluates trial n; observe(it) is
//  told each trial as it is judged; accepted(x) is told an accepted point
//  and returns the point to go on from (a caller whose parameters live in
//  another form gives back its own scaling of them). A step is accepted
//  only when its rerun lowers chi-square; a rejected one raises the
//  damping tenfold, an accepted one lowers it tenfold. Broyden updates J
//  after every trial, accepted or not: each iteration is one rerun.
inline FitEnd levenbergMarquardt
(
    const Vector& x,
    const Vector& r,
    const Matrix& J,
    const FitSettings& settings,
    const std::function<Vector(const Vector&, int)>& residual,
    const std::function<void(const FitIteration&)>& observe =
        [](const FitIteration&) {},
    const std::function<Vector(const Vector&)>& accepted =
        [](const Vector& xt) { return xt; }
)
{
    FitEnd f;
    f.x = x;
    f.r = r;
    f.J = J;
    double lambda = settings.lambda;
    for (int it = 0; it < settings.maxIterations; ++it)
    {
        const Vector dx =
            levenbergMarquardtStep(f.x, f.r, f.J, lambda, settings.trust);
        if (dx.lpNorm<Eigen::Infinity>() < settings.minStep)
        {
            f.stop = FitStop::smallStep;
            break;
        }
        FitIteration trial;
        trial.number = it + 1;
        trial.x = f.x + dx;
        trial.predicted = predictedChiSquare(f.r, f.J, dx);
        const Vector rt = residual(trial.x, trial.number);
        ++f.iterations;
        broydenUpdate(f.J, dx, rt - f.r);
        trial.chi2 = rt.squaredNorm();
        trial.before = f.r.squaredNorm();
        trial.accepted = trial.chi2 < trial.before;
        observe(trial);
        if (!trial.accepted)
        {
            lambda *= 10;
            continue;
        }
        f.x = accepted(trial.x);
        f.r = rt;
        lambda = std::max(lambda/10, settings.minLambda);
        if (trial.before - trial.chi2 < settings.minFall*trial.before)
        {
            f.stop = FitStop::smallFall;
            break;
        }
    }
    return f;
}

//- Covariance of the parameters of a least-squares fit with normalised
//  residuals, (J^T J)^-1 (pseudo-inverse where a direction is not seen)
inline Matrix covariance(const Matrix& J)
{
    const Matrix N = J.transpose()*J;
    return N.completeOrthogonalDecomposition().pseudoInverse();
}


//- Correlations of a covariance, C_ij/sqrt(C_ii C_jj) (0 where a
//  variance is 0)
inline Matrix correlation(const Matrix& C)
{
    Matrix R = Matrix::Zero(C.rows(), C.cols());
    for (int i = 0; i < C.rows(); ++i)
    {
        for (int j = 0; j < C.cols(); ++j)
        {
            const double d = std::sqrt(std::max(C(i, i)*C(j, j), 0.0));
            R(i, j) = d > 0 ? C(i, j)/d : (i == j ? 1 : 0);
        }
    }
    return R;
}


//- Sensitivities dy/dx of observables from samples of runs near a point: a
//  local linear model y = a + G x fitted by least squares to the samples'
//  parameters X (one row a run, scaled parameters) and observables Y (one
//  row a run). Returns G (one row an observable); it needs more samples
//  than parameters, spread in every direction (else the minimum-norm
//  solution, which is 0 along a direction the runs did not move)
inline Matrix localSensitivities(const Matrix& X, const Matrix& Y)
{
    Matrix A(X.rows(), X.cols() + 1);
    A.col(0).setOnes();
    A.rightCols(X.cols()) = X;
    const Matrix B = A.completeOrthogonalDecomposition().solve(Y);
    return B.bottomRows(X.cols()).transpose();
}


//- Variance of parameter j once one more observable is measured: with
//  normalised residual Jacobian J and that observable's normalised
//  sensitivities g (dy/dx over its uncertainty), ((J^T J + g g^T)^-1)_jj
inline double varianceWith(const Matrix& J, const Vector& g, const int j)
{
    const Matrix N = J.transpose()*J + g*g.transpose();
    return N.completeOrthogonalDecomposition().pseudoInverse()(j, j);
}


//- The same once several observables are measured together (an
//  experiment): G holds their normalised sensitivities as rows,
//  ((J^T J + G^T G)^-1)_jj
inline double varianceWithAll(const Matrix& J, const Matrix& G, const int j)
{
    const Matrix N = J.transpose()*J + G.transpose()*G;
    return N.completeOrthogonalDecomposition().pseudoInverse()(j, j);
}


// * * * * * * * * * * * * *  Candidate effects  * * * * * * * * * * * * * * //

//- What a candidate effect's signature s (the change of the normalised
//  residuals when it is switched on at its probe value) explains of the
//  residual r of a model whose present parameters x (scaled to [0, 1])
//  have the Jacobian J: the linearised joint fit of their change dx (x + dx
//  kept in [0, 1], |dx_j| <= trust) and the effect's amplitude t in
//  [0, tMax] (t = 1: the
//  probe value; an effect switched on is not switched "negative").
//  chi2Before is the present parameters' own linear optimum.
struct Explanation
{
    double chi2Before = 0;   // min |r + J dx|^2 without the effect
    double chi2After = 0;    // min |r + J dx + s t|^2
    double amplitude = 0;    // t
    double explained = 0;    // (chi2Before - chi2After)/chi2Before
    Vector dx;               // the present parameters' change
};

inline Explanation explainResidual
(
    const Vector& r,
    const Matrix& J,
    const Vector& x,
    const Vector& s,
    const double tMax = std::numeric_limits<double>::infinity(),
    const double trust = std::numeric_limits<double>::infinity()
)
{
    const int m = int(J.cols());
    Matrix A(r.size(), m + 1);
    if (m) A.leftCols(m) = J;
    A.col(m) = s;
    Vector lower(m + 1), upper(m + 1), lx, ux;
    stepBounds(x, trust, lx, ux);
    lower.head(m) = lx;
    upper.head(m) = ux;
    lower(m) = 0;
    upper(m) = tMax;
    const Vector d = boxedLinearFit(r, A, lower, upper);

    Explanation e;
    const Vector d0 = m
      ? boxedLinearFit(r, J, lower.head(m), upper.head(m)) : Vector();
    e.chi2Before = m ? (r + J*d0).squaredNorm() : r.squaredNorm();
    e.chi2After = (r + A*d).squaredNorm();
    e.amplitude = d(m);
    e.dx = d.head(m);
    e.explained =
        e.chi2Before > 0 ? (e.chi2Before - e.chi2After)/e.chi2Before : 0;
    return e;
}

} // End namespace discrepancyFit

#endif
