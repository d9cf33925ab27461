/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "residualReport.H"

#include <algorithm>
#include <map>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace
{

// Write a gnuplot script and run it; a failure only warns (the report's
// tables do not need the picture)
void gnuplot(const Foam::fileName& script, const std::string& text)
{
    std::ofstream(script) << text;
    if (std::system(("gnuplot '" + script + "' 2> /dev/null").c_str()) != 0)
    {
        WarningInFunction << "gnuplot failed on " << script << Foam::endl;
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * //

std::string Foam::num(const double v, const int p)
{
    std::ostringstream os;
    os.precision(p);
    os << v;
    return os.str();
}

void Foam::residualTable
(
    std::ostream& md,
    const discrepancyStudy& study,
    const measurements& meas,
    const std::vector<std::string>& names,
    const std::vector<discrepancyFit::Vector>& r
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

void Foam::residualPlot
(
    const fileName& png,
    const discrepancyStudy& study,
    const measurements& meas,
    const std::vector<std::string>& names,
    const std::vector<discrepancyFit::Vector>& r,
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
    gnuplot(png.lessExt() + ".gp", gp.str());
}


std::vector<std::string> Foam::seriesPlots
(
    const fileName& folder,
    const discrepancyStudy& study,
    const measurements& meas,
    const std::vector<std::string>& names,
    const std::vector<discrepancyFit::Vector>& r
)
{
    // The measured points of each series, in the order of their times
    std::map<std::string, std::vector<size_t>> groups;
    for (size_t i = 0; i < meas.observable.size(); ++i)
    {
        const auto& o = study.observables()[meas.observable[i]];
        if (!o.series.empty())
        {
            groups[o.experiment + '-' + o.series].push_back(i);
        }
    }
    std::vector<std::string> pngs;
    for (auto& g : groups)
    {
        std::sort
        (
            g.second.begin(), g.second.end(),
            [&](size_t a, size_t b)
            {
                return study.observables()[meas.observable[a]].time
                     < study.observables()[meas.observable[b]].time;
            }
        );
        const std::string base = "series-" + g.first;
        const fileName dat = folder/(base + ".dat");
        {
            std::ofstream os(dat);
            os.precision(8);
            os << "# t measured uncertainty";
            for (const auto& n : names) os << " \"" << n << '"';
            os << '\n';
            for (const size_t i : g.second)
            {
                os << study.observables()[meas.observable[i]].time << ' '
                   << meas.value(i) << ' ' << meas.uncertainty(i);
                for (const auto& v : r)
                {
                    os << ' ' << meas.value(i) + v(i)*meas.uncertainty(i);
                }
                os << '\n';
            }
        }
        const auto& o = study.observables()[meas.observable[g.second[0]]];
        std::ostringstream gp;
        gp << "set terminal pngcairo noenhanced size 640,420\n"
           << "set output '" << folder/(base + ".png") << "'\n"
           << "set title '" << o.experiment << ": " << o.series
           << ", measured and simulated'\n"
           << "set xlabel 't [s]'\nset ylabel '" << o.series
           << " (SI units)'\nset grid\nset key outside top center "
           << "horizontal\nplot '" << dat << "' using 1:2:3 with "
           << "yerrorbars pt 7 title 'measured'";
        for (size_t k = 0; k < names.size(); ++k)
        {
            gp << ", '' using 1:" << k + 4 << " with linespoints title '"
               << names[k] << "'";
        }
        gp << '\n';
        gnuplot(folder/(base + ".gp"), gp.str());
        pngs.push_back(base + ".png");
    }
    return pngs;
}


// ************************************************************************* //
