/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "measurements.H"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace df = discrepancyFit;

// * * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * //

Foam::measurements Foam::measurements::read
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
        if (f.size() != 4 && f.size() != 5)
        {
            FatalErrorInFunction
                << file.c_str() << " line " << lineNo << ": " << f.size()
                << " fields, expected 4 "
                << "(experiment,observable,value,uncertainty) or 5, a point "
                << "of a time series (experiment,observable,time,value,"
                << "uncertainty)" << exit(FatalError);
        }
        // a point of a series carries its time before the value
        const bool point = f.size() == 5;
        const std::string& vField = f[point ? 3 : 2];
        const std::string& uField = f[point ? 4 : 3];
        char* end = nullptr;
        const double value = std::strtod(vField.c_str(), &end);
        const bool isNumber = end && *end == '\0' && !vField.empty();
        if (!isNumber)
        {
            if (lineNo == 1 || m.observable.empty())
            {
                continue;   // the header
            }
            FatalErrorInFunction
                << file.c_str() << " line " << lineNo << ": value '"
                << vField.c_str() << "' is not a number" << exit(FatalError);
        }
        const double unc = std::strtod(uField.c_str(), &end);
        if (!(end && *end == '\0') || !(unc > 0) || !std::isfinite(value))
        {
            FatalErrorInFunction
                << file.c_str() << " line " << lineNo << ": uncertainty '"
                << uField.c_str() << "' of " << f[0].c_str() << '/'
                << f[1].c_str() << " must be a positive number"
                << exit(FatalError);
        }
        label k = -1;
        if (point)
        {
            const double t = std::strtod(f[2].c_str(), &end);
            if (!(end && *end == '\0') || f[2].empty() || !std::isfinite(t))
            {
                FatalErrorInFunction
                    << file.c_str() << " line " << lineNo << ": time '"
                    << f[2].c_str() << "' of " << f[0].c_str() << '/'
                    << f[1].c_str() << " is not a number" << exit(FatalError);
            }
            k = study.findSeriesPoint(f[0], f[1], t);
            if (k < 0)
            {
                FatalErrorInFunction
                    << file.c_str() << " line " << lineNo << ": the study "
                    << study.dictFile().c_str() << " has no time " << t
                    << " in a series " << f[1].c_str() << " of experiment "
                    << f[0].c_str() << " (its observables' `times`)"
                    << exit(FatalError);
            }
        }
        else
        {
            k = study.findObservable(f[0], f[1]);
        }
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


// ************************************************************************* //
