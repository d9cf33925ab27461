/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Description
    The pieces of the discrepancy report: numbers to a few significant
    digits, the markdown table of the residuals of several models, and a
    PNG of them (gnuplot).

SourceFiles
    residualReport.C

\*---------------------------------------------------------------------------*/

#ifndef residualReport_H
#define residualReport_H

#include "discrepancyStudy.H"
#include "measurements.H"

#include <ostream>
#include <string>
#include <vector>

namespace Foam
{

//- v to p significant digits
std::string num(const double v, const int p = 4);

//- The markdown table of the residuals r of the models named
void residualTable
(
    std::ostream& md,
    const discrepancyStudy& study,
    const measurements& meas,
    const std::vector<std::string>& names,
    const std::vector<discrepancyFit::Vector>& r
);

//- One PNG of the normalised residuals of several models (gnuplot; the
//  data and the script beside it)
void residualPlot
(
    const fileName& png,
    const discrepancyStudy& study,
    const measurements& meas,
    const std::vector<std::string>& names,
    const std::vector<discrepancyFit::Vector>& r,
    const std::string& title
);

//- For each measured time series (observables of value series), a PNG of
//  the measured points (with their uncertainty) against the simulated
//  series of the models named, in folder; returns the PNGs' names
std::vector<std::string> seriesPlots
(
    const fileName& folder,
    const discrepancyStudy& study,
    const measurements& meas,
    const std::vector<std::string>& names,
    const std::vector<discrepancyFit::Vector>& r
);

} // End namespace Foam

#endif

// ************************************************************************* //
