/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
    GoogleTest unit tests of the discrepancy workflow's numerics
    (src/discrepancyFit/leastSquares): chi-square statistics against tables,
    the bounded Levenberg-Marquardt fit with Broyden updates against an
    analytic model, the explanation of a residual by candidate signatures
    and the covariance of a straight-line fit against its closed form; the
    correlations, the local sensitivities and the variance with one more
    measurement against closed forms.
\*---------------------------------------------------------------------------*/

#include "leastSquares.H"

#include <gtest/gtest.h>
#include <cmath>
#include <functional>

namespace df = discrepancyFit;

// Chi-square quantiles: Abramowitz & Stegun, table 26.8 (6 digits)
TEST(chiSquare, quantilesAgainstTables)
{
    EXPECT_NEAR(df::chiSquareQuantile(0.05, 1), 3.84146, 1e-4);
    EXPECT_NEAR(df::chiSquareQuantile(0.01, 1), 6.63490, 1e-4);
    EXPECT_NEAR(df::chiSquareQuantile(0.01, 3), 11.3449, 1e-3);
    EXPECT_NEAR(df::chiSquareQuantile(0.05, 10), 18.3070, 1e-3);
    EXPECT_NEAR(df::chiSquareQuantile(0.01, 30), 50.8922, 1e-3);
}

// Two degrees of freedom: Q = exp(-chi2/2) exactly
TEST(chiSquare, survivalOfTwoDegreesIsExponential)
{
    for (double x : {0.1, 1.0, 4.0, 12.0, 40.0})
    {
        EXPECT_NEAR(df::chiSquareSurvival(x, 2), std::exp(-x/2),
            1e-12*std::max(1.0, std::exp(-x/2)));
    }
    // one degree: Q(1/2, x/2) = erfc(sqrt(x/2))
    for (double x : {0.5, 2.0, 9.0})
    {
        EXPECT_NEAR(df::chiSquareSurvival(x, 1), std::erfc(std::sqrt(x/2)),
            1e-12);
    }
}

// A nonlinear model y = a exp(-b t) + c with bounds, parameters scaled to
// [0, 1]; finite-difference Jacobian once, Broyden updates after
TEST(levenbergMarquardt, recoversAnalyticModelWithBroyden)
{
    const double lo[3] = {0.5, 0.1, -1}, hi[3] = {5, 3, 1};
    const double truth[3] = {2.5, 1.2, 0.3};
    const int n = 12;
    auto model = [&](const df::Vector& x) -> df::Vector
    {
        const double a = lo[0] + x(0)*(hi[0] - lo[0]);
        const double b = lo[1] + x(1)*(hi[1] - lo[1]);
        const double c = lo[2] + x(2)*(hi[2] - lo[2]);
        df::Vector y(n);
        for (int i = 0; i < n; ++i) y(i) = a*std::exp(-b*0.25*i) + c;
        return y;
    };
    df::Vector xTrue(3);
    for (int j = 0; j < 3; ++j) xTrue(j) = (truth[j] - lo[j])/(hi[j] - lo[j]);
    const df::Vector data = model(xTrue);
    const double u = 0.01;
    auto residual = [&](const df::Vector& x) -> df::Vector
    {
        return (model(x) - data)/u;
    };

    df::Vector x = df::Vector::Constant(3, 0.5);
    df::Vector r = residual(x);
    df::Matrix J(n, 3);
    for (int j = 0; j < 3; ++j)
    {
        df::Vector xj = x; xj(j) += 0.05;
        J.col(j) = (residual(xj) - r)/0.05;
    }
    // The fit sandDiscrepancy runs, to convergence: no trust region, the
    // damping free to fall, stopped only by a vanishing step
    df::FitSettings settings;
    settings.maxIterations = 60;
    settings.minStep = 1e-12;
    settings.minFall = 0;
    settings.minLambda = 1e-6;
    const df::FitEnd end = df::levenbergMarquardt
    (
        x, r, J, settings,
        [&](const df::Vector& xt, int) { return residual(xt); },
        [&](const df::FitIteration& it)
        {
            for (int j = 0; j < 3; ++j)
            {
                EXPECT_GE(it.x(j), -1e-15);
                EXPECT_LE(it.x(j), 1 + 1e-15);
            }
        }
    );
    x = end.x;
    const int reruns = end.iterations;
    for (int j = 0; j < 3; ++j)
    {
        EXPECT_NEAR(lo[j] + x(j)*(hi[j] - lo[j]), truth[j], 1e-4*truth[j] + 1e-5)
            << "parameter " << j << " after " << reruns << " reruns";
    }
}

// A step that would leave the box stops at its face
TEST(levenbergMarquardt, stepStaysInTheBox)
{
    df::Matrix J = df::Matrix::Identity(2, 2);
    df::Vector r(2); r << -5, 0.2;    // wants x0 += 5, x1 -= 0.2
    df::Vector x(2); x << 0.8, 0.1;
    const df::Vector dx = df::levenbergMarquardtStep(x, r, J, 0);
    EXPECT_NEAR(x(0) + dx(0), 1.0, 1e-12);
    EXPECT_NEAR(x(1) + dx(1), 0.0, 1e-12);
}

// The residual is 0.7 of effect B's signature plus what a present
// parameter can remove: B explains it all, with amplitude 0.7; A (another
// direction) little; C, whose signature points the wrong way, nothing
// (its amplitude is held at 0)
TEST(explainResidual, namesTheSignatureInTheResidual)
{
    const int n = 6;
    df::Matrix J(n, 1);
    J << 1, 1, 1, 1, 1, 1;                      // an offset
    df::Vector sA(n), sB(n);
    sA << 1, -1, 1, -1, 1, -1;
    sB << 0, 1, 2, 3, 4, 5;
    const df::Vector x = df::Vector::Constant(1, 0.5);
    df::Vector r = -(0.7*sB + 0.3*J.col(0));    // r + J dx + s t = 0
    const auto a = df::explainResidual(r, J, x, sA);
    const auto b = df::explainResidual(r, J, x, sB);
    const auto c = df::explainResidual(r, J, x, -sB);
    EXPECT_NEAR(b.explained, 1.0, 1e-10);
    EXPECT_NEAR(b.amplitude, 0.7, 1e-10);
    EXPECT_NEAR(b.dx(0), 0.3, 1e-10);
    EXPECT_LT(a.explained, 0.1);
    EXPECT_EQ(c.amplitude, 0.0);
    EXPECT_NEAR(c.explained, 0.0, 1e-12);
    // what the present parameter alone leaves: the offset it would take,
    // mean(-r) = 2.05, is beyond its range, so it stops at dx = 0.5
    EXPECT_NEAR(b.chi2Before, (r + 0.5*J.col(0)).squaredNorm(), 1e-10);
}

// The present parameter at x = 0.9 can only move by 0.1 (its range ends at
// 1): the offset it cannot take is left, and B's amplitude is capped by
// tMax. Against the closed forms of the held fits.
TEST(explainResidual, keepsParametersInTheirRanges)
{
    const int n = 6;
    df::Matrix J(n, 1);
    J << 1, 1, 1, 1, 1, 1;
    df::Vector sB(n);
    sB << 0, 1, 2, 3, 4, 5;
    const df::Vector x = df::Vector::Constant(1, 0.9);
    const df::Vector r = -(0.7*sB + 0.3*J.col(0));
    const auto b = df::explainResidual(r, J, x, sB);
    EXPECT_NEAR(b.dx(0), 0.1, 1e-12);
    // with dx held at 0.1: t = -(r + 0.1 J).sB/|sB|^2
    const df::Vector rh = r + 0.1*J.col(0);
    const double t = -rh.dot(sB)/sB.squaredNorm();
    EXPECT_NEAR(b.amplitude, t, 1e-10);
    EXPECT_NEAR(b.chi2After, (rh + t*sB).squaredNorm(), 1e-10);
    const auto capped = df::explainResidual(r, J, x, sB, 0.5);
    EXPECT_NEAR(capped.amplitude, 0.5, 1e-12);
}

// Straight line y = p0 + p1 x with unit uncertainties: var(p1) = 1/Sxx,
// var(p0) = sum(x^2)/(n Sxx) (least squares, closed form)
TEST(covariance, straightLineFitClosedForm)
{
    const int n = 7;
    df::Matrix J(n, 2);
    double sx = 0, sxx = 0;
    for (int i = 0; i < n; ++i)
    {
        const double x = 0.5*i - 1;
        J(i, 0) = 1; J(i, 1) = x;
        sx += x; sxx += x*x;
    }
    const double Sxx = sxx - sx*sx/n;
    const df::Matrix C = df::covariance(J);
    EXPECT_NEAR(C(1, 1), 1/Sxx, 1e-12);
    EXPECT_NEAR(C(0, 0), sxx/(n*Sxx), 1e-12);
}


// Two parameters seen through their sum twice and, weakly, their
// difference: rows (1 1), (1 1), (e' -e') give J^T J = [[2+e, 2-e],
// [2-e, 2+e]] with e = e'^2, so their correlation is -(2-e)/(2+e), near
// -1 (a pair the data cannot separate), and var(x0) = (2+e)/(8e). One
// more measurement of the difference (g = (1 -1)) makes J^T J + g g^T =
// [[3+e, 1-e], [1-e, 3+e]]; one of the sum hardly helps
TEST(identifiability, correlationOfAnIllSeparatedPair)
{
    const double ep = 0.1, e = ep*ep;
    df::Matrix J(3, 2);
    J << 1, 1, 1, 1, ep, -ep;
    const df::Matrix R = df::correlation(df::covariance(J));
    EXPECT_NEAR(R(0, 1), -(2 - e)/(2 + e), 1e-12);
    EXPECT_NEAR(R(0, 0), 1, 1e-12);

    // with g = (1, -1): N = [[3+e, 1-e], [1-e, 3+e]], so
    // (N^-1)_00 = (3+e)/((3+e)^2 - (1-e)^2)
    df::Vector g(2);
    g << 1, -1;
    const double before = df::covariance(J)(0, 0);
    const double after = df::varianceWith(J, g, 0);
    EXPECT_NEAR(before, (2 + e)/((2 + e)*(2 + e) - (2 - e)*(2 - e)), 1e-10);
    EXPECT_NEAR(after, (3 + e)/((3 + e)*(3 + e) - (1 - e)*(1 - e)), 1e-12);
    // and a measurement of the sum alone hardly helps
    g << 1, 1;
    EXPECT_GT(df::varianceWith(J, g, 0), 0.95*before);

    // an experiment measuring both: rows (1 -1) and (1 1) add [[2, 0],
    // [0, 2]], so N = [[4+e, 2-e], [2-e, 4+e]]
    df::Matrix G(2, 2);
    G << 1, -1, 1, 1;
    EXPECT_NEAR
    (
        df::varianceWithAll(J, G, 0),
        (4 + e)/((4 + e)*(4 + e) - (2 - e)*(2 - e)), 1e-12
    );
}

// A linear model sampled at scattered points: the slopes come back exactly
TEST(identifiability, localSensitivitiesOfALinearModel)
{
    df::Matrix X(5, 2), Y(5, 2);
    const double x0[5] = {0.5, 0.75, 0.5, 0.6, 0.3};
    const double x1[5] = {0.4, 0.4, 0.65, 0.55, 0.2};
    for (int i = 0; i < 5; ++i)
    {
        X(i, 0) = x0[i]; X(i, 1) = x1[i];
        Y(i, 0) = 2.0 + 3.0*x0[i] - 1.5*x1[i];
        Y(i, 1) = -1.0 + 0.25*x1[i];
    }
    const df::Matrix G = df::localSensitivities(X, Y);
    EXPECT_NEAR(G(0, 0), 3.0, 1e-12);
    EXPECT_NEAR(G(0, 1), -1.5, 1e-12);
    EXPECT_NEAR(G(1, 0), 0.0, 1e-12);
    EXPECT_NEAR(G(1, 1), 0.25, 1e-12);
}
