/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    measurements

Description
    The measurements a discrepancy study is run against: a CSV file of
    experiment,observable,value,uncertainty (SI units; lines starting with
    # and a header line are skipped). Each row must name an observable of
    the study, once, with a positive uncertainty; anything else stops with
    an error naming the file and the line. A point of a time series (an
    observable of the study with value series) is a row of five fields,
    experiment,observable,time,value,uncertainty, one row a time; the
    time must be one of the series' times.

SourceFiles
    measurements.C

\*---------------------------------------------------------------------------*/

#ifndef measurements_H
#define measurements_H

#include "discrepancyStudy.H"
#include "leastSquares.H"

#include <vector>

namespace Foam
{

//- The measured values, in the study's observable order of the file
struct measurements
{
    //- Read and check the file against the study's observables
    static measurements read
    (
        const fileName& file,
        const discrepancyStudy& study
    );

    std::vector<label> observable;   // index into the study's observables
    discrepancyFit::Vector value, uncertainty;
    fileName file;
};

} // End namespace Foam

#endif

// ************************************************************************* //
