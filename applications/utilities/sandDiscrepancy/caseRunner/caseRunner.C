/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
    Cloning, editing and running the experiments of a discrepancy study, a
    few at a time, with a run store keyed by the edits.
\*---------------------------------------------------------------------------*/

#include "caseRunner.H"
#include "OSspecific.H"
#include "IFstream.H"
#include "OFstream.H"
#include "clock.H"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

// * * * * * * * * * * * * * * * Local functions * * * * * * * * * * * * * * //

namespace
{

// A case's results and logs, which a clone does not take
bool isOutput(const std::string& name)
{
    if (name.compare(0, 4, "log.") == 0 || name.compare(0, 9, "processor") == 0
     || name == "postProcessing" || name == "runs" || name == "report"
     || name == "sweeps" || name == "dynamicCode")
    {
        return true;
    }
    if (name.size() > 5 && name.compare(name.size() - 5, 5, ".foam") == 0)
    {
        return true;
    }
    char* end = nullptr;
    const double t = std::strtod(name.c_str(), &end);
    return end && *end == '\0' && end != name.c_str() && t != 0;
}

std::string quoted(const std::string& s)
{
    std::string q = "'";
    for (char c : s)
    {
        if (c == '\'') q += "'\\''"; else q += c;
    }
    return q + "'";
}

int shell(const std::string& command)
{
    const int rc = std::system(command.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 1;
}

std::string readText(const Foam::fileName& f)
{
    std::ifstream is(f);
    std::stringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::caseRunner::caseRunner
(
    const discrepancyStudy& study,
    const fileName& store,
    const label jobs
)
:
    study_(study),
    store_(store),
    jobs_(jobs)
{
    mkDir(store_);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

std::string Foam::caseRunner::key
(
    const discrepancyStudy::experiment& x,
    const std::vector<discrepancyStudy::edit>& edits
) const
{
    std::ostringstream os;
    os << "experiment " << x.name << '\n'
       << "case " << x.caseDir << '\n';
    if (!x.prepare.empty()) os << "prepare " << x.prepare << '\n';
    os << "command " << x.command << '\n';
    for (const auto& e : edits)
    {
        os << "edit " << e.file << ' ' << e.entry << ' ' << e.value << '\n';
    }
    return os.str();
}


Foam::fileName Foam::caseRunner::dirOf
(
    const discrepancyStudy::experiment& x,
    const std::string& key
) const
{
    std::ostringstream os;
    os << x.name << '-' << std::hex << std::setw(16) << std::setfill('0')
       << std::hash<std::string>()(key);
    return store_/os.str();
}


Foam::fileName Foam::caseRunner::runDir
(
    const discrepancyStudy::state& m,
    const discrepancyStudy::experiment& x
) const
{
    return dirOf(x, key(x, study_.edits(m, x)));
}


std::vector<std::string> Foam::caseRunner::matchingEntries
(
    const job& j,
    const discrepancyStudy::edit& e
) const
{
    // The entry's path, with a component * standing for every sub-
    // dictionary there (e.g. groups/*/resistance/openAreaFraction: each vent
    // group's insert, however the case wrote them); the paths that exist
    const std::string inClone = "cd " + quoted(j.dir) + " && ";
    std::vector<std::string> paths{""};
    std::istringstream is(e.entry);
    std::string part;
    while (std::getline(is, part, '/'))
    {
        std::vector<std::string> next;
        for (const std::string& p : paths)
        {
            if (part != "*")
            {
                next.push_back(p.empty() ? part : p + '/' + part);
                continue;
            }
            const fileName keys = j.dir/"keywords.tmp";
            if
            (
                shell
                (
                    inClone + "foamDictionary -keywords "
                  + (p.empty() ? std::string() : "-entry " + quoted(p) + ' ')
                  + quoted(e.file) + " > " + quoted(keys) + " 2> /dev/null"
                )
            )
            {
                continue;
            }
            std::istringstream ks(readText(keys));
            std::string k;
            while (ks >> k) next.push_back(p.empty() ? k : p + '/' + k);
            rm(keys);
        }
        paths = next;
    }
    std::vector<std::string> found;
    for (const std::string& p : paths)
    {
        if
        (
            !shell
            (
                inClone + "foamDictionary -entry " + quoted(p) + ' '
              + quoted(e.file) + " > /dev/null 2>&1"
            )
        )
        {
            found.push_back(p);
        }
    }
    return found;
}


void Foam::caseRunner::prepare(const job& j) const
{
    const fileName& src = j.x->caseDir;
    for (const fileName::Type t : {fileName::DIRECTORY, fileName::FILE})
    {
        for (const fileName& f : readDir(src, t, false, false))
        {
            // cp -a: scripts stay executable
            if
            (
                !isOutput(f)
             && shell("cp -a " + quoted(src/f) + ' ' + quoted(j.dir))
            )
            {
                FatalErrorInFunction
                    << "cannot copy " << src/f << " to " << j.dir
                    << exit(FatalError);
            }
        }
    }
    if
    (
        !j.x->prepare.empty()
     && shell
        (
            "cd " + quoted(j.dir) + " && " + j.x->prepare
          + " > log.prepare 2>&1"
        )
    )
    {
        FatalErrorInFunction
            << "experiment " << j.x->name << ": its prepare command ("
            << j.x->prepare << ") failed in " << j.dir << " (see its "
            << "log.prepare)" << exit(FatalError);
    }
    for (const auto& e : j.edits)
    {
        // From the clone: $FOAM_CASE in its #include lines is the clone
        const std::string inClone = "cd " + quoted(j.dir) + " && ";
        const fileName file = j.dir/e.file;
        const std::vector<std::string> entries = matchingEntries(j, e);
        // The entry must be there: -set would add a misspelt one silently
        if (entries.empty())
        {
            FatalErrorInFunction
                << "experiment " << j.x->name << ": there is no entry "
                << e.entry << " in " << e.file << " of case " << src
                << " (named in " << study_.dictFile() << ')'
                << exit(FatalError);
        }
        for (const std::string& entry : entries)
        {
            if
            (
                shell
                (
                    inClone + "foamDictionary -entry " + quoted(entry)
                  + " -set " + quoted(e.value) + ' ' + quoted(e.file)
                  + " > /dev/null"
                )
            )
            {
                FatalErrorInFunction
                    << "experiment " << j.x->name << ": foamDictionary "
                    << "could not set " << entry << " to " << e.value
                    << " in " << file << exit(FatalError);
            }
        }
    }
    std::ofstream(j.dir/"key") << j.key;
    std::ofstream(j.dir/(j.x->name + ".foam"));
}


void Foam::caseRunner::readObservables(const job& j) const
{
    std::ofstream out(j.dir/"observables.tmp");
    out.precision(12);
    for (const auto& o : study_.observables())
    {
        if (o.experiment != j.x->name) continue;
        const fileName f = j.dir/o.file;
        std::ifstream is(f);
        if (!is.good())
        {
            FatalErrorInFunction
                << "observable " << o.name << " of experiment "
                << o.experiment << ": the run did not write " << o.file
                << " (run " << j.dir << ", see its log.sandDiscrepancy)"
                << exit(FatalError);
        }
        std::string line;
        double value = 0, maxValue = -GREAT;
        label n = 0;
        bool sawRow = false;
        double tLast = -GREAT, vLast = 0;     // the row before, for `at`
        while (std::getline(is, line))
        {
            std::istringstream ls(line);
            std::vector<std::string> cols;
            std::string c;
            while (ls >> c) cols.push_back(c);
            if (cols.empty() || cols[0][0] == '#') continue;
            if (label(cols.size()) <= o.column)
            {
                FatalErrorInFunction
                    << "observable " << o.name << ": " << f << " has "
                    << cols.size() << " columns, column " << o.column
                    << " asked (from 0)" << exit(FatalError);
            }
            const double t = std::strtod(cols[0].c_str(), nullptr);
            const double v = std::strtod(cols[o.column].c_str(), nullptr);
            sawRow = true;
            if (o.reduction == "final")
            {
                value = v; n = 1;
            }
            else if (o.reduction == "at")
            {
                // linear between the rows either side of the time; a row
                // within a relative 1e-6 of it is at it (a run's last
                // time step ends on its end time only to round-off)
                const double tol = 1e-6*std::max(std::abs(o.time), 1e-3);
                if (n == 0 && t >= o.time - tol)
                {
                    value =
                        tLast > -GREAT && t > o.time + tol
                      ? vLast + (v - vLast)*(o.time - tLast)/(t - tLast)
                      : v;
                    n = t <= o.time + tol || tLast > -GREAT;
                }
                tLast = t;
                vLast = v;
            }
            else if (t >= o.from && t <= o.to)
            {
                value += v; maxValue = std::max(maxValue, v); ++n;
            }
        }
        if (!sawRow || n == 0)
        {
            FatalErrorInFunction
                << "observable " << o.name << ": no data rows in " << f
                << (o.reduction == "final" ? "" : " in its time window")
                << (o.reduction == "at" ? " (the series' time is beyond "
                    "the run's rows or before its first)" : "")
                << exit(FatalError);
        }
        if (o.reduction == "mean") value /= n;
        if (o.reduction == "max") value = maxValue;
        if (!std::isfinite(value))
        {
            FatalErrorInFunction
                << "observable " << o.name << " of run " << j.dir << " is "
                << value << " (" << f << ", column " << o.column << ')'
                << exit(FatalError);
        }
        out << o.name << ' ' << value << '\n';
    }
    out.close();
    mv(j.dir/"observables.tmp", j.dir/"observables");
}


bool Foam::caseRunner::waitForOther(const job& j) const
{
    // Another process made the folder: wait while its process lives
    for (;;)
    {
        if (isFile(j.dir/"observables")) return true;
        if (isFile(j.dir/"failed"))
        {
            FatalErrorInFunction
                << "experiment " << j.x->name << " failed in " << j.dir
                << " (see its log.sandDiscrepancy; remove the folder to "
                << "retry)" << exit(FatalError);
        }
        const std::string pid = readText(j.dir/"pid");
        const long p = std::atol(pid.c_str());
        if (p > 0 && ::kill(p, 0) != 0 && errno == ESRCH)
        {
            return false;   // its maker died: make it here
        }
        std::this_thread::sleep_for(std::chrono::seconds(2));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::vector<std::vector<Foam::scalar>> Foam::caseRunner::evaluate
(
    const std::vector<discrepancyStudy::state>& states,
    const std::string& why,
    const std::set<word>* only
)
{
    const auto runs = [&](const word& name)
    {
        return only ? only->count(name) > 0 : !deferred_.count(name);
    };

    // The runs the states need, once each
    std::vector<job> jobs;
    std::set<std::string> seen;
    std::vector<std::map<word, fileName>> dirs(states.size());
    for (size_t s = 0; s < states.size(); ++s)
    {
        for (const auto& x : study_.experiments())
        {
            if (!runs(x.name)) continue;
            job j;
            j.x = &x;
            j.edits = study_.edits(states[s], x);
            j.key = key(x, j.edits);
            j.dir = dirOf(x, j.key);
            j.what = x.name + " (" + study_.describe(states[s]) + ")";
            dirs[s][x.name] = j.dir;
            if (seen.insert(j.dir).second) jobs.push_back(j);
        }
    }

    // Those the store does not have
    std::vector<job> todo;
    for (const job& j : jobs)
    {
        if (isFile(j.dir/"observables"))
        {
            if (readText(j.dir/"key") != j.key)
            {
                FatalErrorInFunction
                    << "run store " << j.dir << " holds another run (hash "
                    << "collision); remove it" << exit(FatalError);
            }
            ++nReused_;
            continue;
        }
        todo.push_back(j);
    }
    if (todo.size())
    {
        std::cout << why << ": " << todo.size() << " run(s), "
            << (jobs.size() - todo.size()) << " from the store" << std::endl;
    }

    // Run them, jobs_ at a time
    struct running { size_t index; std::chrono::steady_clock::time_point t0; };
    std::map<pid_t, running> active;
    size_t next = 0, done = 0;
    while (done < todo.size())
    {
        while (next < todo.size() && label(active.size()) < jobs_)
        {
            const job& j = todo[next];
            if (::mkdir(j.dir.c_str(), 0777) != 0)
            {
                if (waitForOther(j))
                {
                    ++next; ++done; ++nReused_;
                    continue;
                }
                rmDir(j.dir, true);
                ::mkdir(j.dir.c_str(), 0777);
            }
            std::ofstream(j.dir/"pid") << ::getpid();
            prepare(j);
            const std::string cmd =
                "cd " + quoted(j.dir) + " && " + j.x->command
              + " > log.sandDiscrepancy 2>&1";
            const pid_t pid = ::fork();
            if (pid == 0)
            {
                ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
                ::_exit(127);
            }
            active[pid] = running{next, std::chrono::steady_clock::now()};
            ++next;
        }
        if (active.empty()) continue;
        int status = 0;
        const pid_t pid = ::waitpid(-1, &status, 0);
        auto it = active.find(pid);
        if (it == active.end()) continue;
        const job& j = todo[it->second.index];
        const double seconds = std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - it->second.t0
        ).count();
        active.erase(it);
        ++done;
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        {
            std::ofstream(j.dir/"failed") << status;
            FatalErrorInFunction
                << "experiment " << j.x->name << " failed (" << j.x->command
                << ") in " << j.dir << ": see its log.sandDiscrepancy. "
                << "Finished runs stay in the store; rerun to resume."
                << exit(FatalError);
        }
        readObservables(j);
        refreshed_.insert(j.dir);
        ++nRun_;
        runSeconds_ += seconds;
        std::cout << "  run " << done << '/' << todo.size() << ": " << j.what
            << ", " << std::fixed << std::setprecision(0) << seconds
            << " s" << std::defaultfloat << std::setprecision(6)
            << std::endl;
    }

    // The observables, in the study's order. A stored run is read again
    // from its files once: the store's key is the run's edits, not how this
    // study reads its observables (a series' window, a column)
    for (const job& j : jobs)
    {
        if (refreshed_.insert(j.dir).second && !isFile(j.dir/"failed"))
        {
            readObservables(j);
        }
    }
    std::vector<std::vector<scalar>> result(states.size());
    for (size_t s = 0; s < states.size(); ++s)
    {
        std::map<word, std::map<word, double>> values;
        for (const auto& d : dirs[s])
        {
            std::ifstream is(d.second/"observables");
            std::string name;
            double v;
            while (is >> name >> v) values[d.first][name] = v;
        }
        for (const auto& o : study_.observables())
        {
            if (!runs(o.experiment))
            {
                result[s].push_back(std::nan(""));
                continue;
            }
            auto x = values[o.experiment].find(o.name);
            if (x == values[o.experiment].end())
            {
                FatalErrorInFunction
                    << "run " << dirs[s][o.experiment] << " has no "
                    << "observable " << o.name << " (a run store made by "
                    << "another study? remove it)" << exit(FatalError);
            }
            result[s].push_back(x->second);
        }
    }
    return result;
}


// ************************************************************************* //
