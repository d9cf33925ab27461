/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
    Reading a discrepancy study (studyDict) and turning model states into
    the edits of each experiment's clone.
\*---------------------------------------------------------------------------*/

#include "discrepancyStudy.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "OStringStream.H"
#include "FixedList.H"
#include <sstream>

// * * * * * * * * * * * * * * * Local functions * * * * * * * * * * * * * * //

namespace
{

// The tokens of an entry as text ("true", "0.3", "(0 0 1)")
Foam::string entryText(const Foam::dictionary& dict, const Foam::word& key)
{
    Foam::ITstream& is = dict.lookup(key);
    Foam::OStringStream os;
    forAll(is, i)
    {
        if (i) os << ' ';
        os << is[i];
    }
    return os.str();
}

Foam::fileName expanded(Foam::fileName f)
{
    f.expand();
    return f;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::discrepancyStudy::parameter Foam::discrepancyStudy::readParameter
(
    const dictionary& dict,
    const word& name,
    const bool isEffect
)
{
    parameter p;
    p.name = name;
    p.where.file = dict.get<fileName>("file");
    p.where.entry = dict.get<string>("entry");
    const FixedList<scalar, 2> range = dict.get<FixedList<scalar, 2>>("range");
    p.lower = range[0];
    p.upper = range[1];
    if (!(p.upper > p.lower))
    {
        FatalIOErrorInFunction(dict)
            << "range (" << p.lower << ' ' << p.upper << ") of " << name
            << " is empty: give (lower upper) with lower < upper"
            << exit(FatalIOError);
    }
    auto inRange = [&](const word& key, const scalar v)
    {
        if (v < p.lower || v > p.upper)
        {
            FatalIOErrorInFunction(dict)
                << key << ' ' << v << " of " << name << " is outside its "
                << "range (" << p.lower << ' ' << p.upper << ')'
                << exit(FatalIOError);
        }
    };
    if (isEffect)
    {
        p.off = dict.get<scalar>("off");
        p.probe = dict.get<scalar>("probe");
        p.value = p.off;
        inRange("off", p.off);
        inRange("probe", p.probe);
    }
    else
    {
        p.value = dict.get<scalar>("value");
        p.off = p.probe = p.value;
        inRange("value", p.value);
    }
    return p;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::discrepancyStudy::discrepancyStudy(const fileName& dir)
:
    dir_(dir),
    dictFile_(dir/"studyDict")
{
    IFstream is(dictFile_);
    if (!is.good())
    {
        FatalErrorInFunction
            << "cannot open the study dictionary " << dictFile_
            << exit(FatalError);
    }
    const dictionary dict(is);

    // Experiments
    const dictionary& xDict = dict.subDict("experiments");
    for (const word& name : xDict.toc())
    {
        const dictionary& d = xDict.subDict(name);
        experiment x;
        x.name = name;
        x.caseDir = expanded(d.get<fileName>("case"));
        if (!x.caseDir.isAbsolute())
        {
            x.caseDir = dir_/x.caseDir;
        }
        x.command = d.get<string>("command");
        x.prepare = d.lookupOrDefault<string>("prepare", "");
        if (!isDir(x.caseDir))
        {
            FatalIOErrorInFunction(d)
                << "case " << x.caseDir << " of experiment " << name
                << " is not a folder" << exit(FatalIOError);
        }
        experiments_.push_back(x);
    }
    if (experiments_.empty())
    {
        FatalIOErrorInFunction(xDict)
            << "no experiments" << exit(FatalIOError);
    }

    // Observables
    const dictionary& oDict = dict.subDict("observables");
    for (const word& name : oDict.toc())
    {
        const dictionary& d = oDict.subDict(name);
        observable o;
        // the CSV's name: the key, or `name` where experiments share one
        o.name = d.lookupOrDefault<word>("name", name);
        o.experiment = d.get<word>("experiment");
        o.file = d.get<fileName>("file");
        o.column = d.get<label>("column");
        o.reduction = d.lookupOrDefault<word>("value", "final");
        o.from = d.lookupOrDefault<scalar>("from", -GREAT);
        o.to = d.lookupOrDefault<scalar>("to", GREAT);
        o.syntheticUncertainty =
            d.lookupOrDefault<scalar>("syntheticUncertainty", -1);
        if (o.column < 0)
        {
            FatalIOErrorInFunction(d)
                << "column " << o.column << " of observable " << name
                << " is negative (columns count from 0)"
                << exit(FatalIOError);
        }
        if (o.reduction != "final" && o.reduction != "mean"
         && o.reduction != "max" && o.reduction != "series")
        {
            FatalIOErrorInFunction(d)
                << "value " << o.reduction << " of observable " << name
                << " is not one of final, mean, max, series"
                << exit(FatalIOError);
        }
        for (const observable& other : observables_)
        {
            if (other.experiment == o.experiment && other.name == o.name)
            {
                FatalIOErrorInFunction(d)
                    << "observable " << o.name << " of experiment "
                    << o.experiment << " is defined twice"
                    << exit(FatalIOError);
            }
        }
        bool known = false;
        for (const experiment& x : experiments_)
        {
            known = known || x.name == o.experiment;
        }
        if (!known)
        {
            FatalIOErrorInFunction(d)
                << "experiment " << o.experiment << " of observable " << name
                << " is not in experiments" << exit(FatalIOError);
        }
        if (o.reduction != "series")
        {
            observables_.push_back(o);
            continue;
        }

        // A time series: one observable a time of `times`, read at that
        // time (e.g. a pressure transducer's trace, a pocket's fill from
        // shot video)
        const scalarList times(d.get<scalarList>("times"));
        if (times.empty())
        {
            FatalIOErrorInFunction(d)
                << "times of the series " << name << " is empty"
                << exit(FatalIOError);
        }
        // window > 0: each point the mean over the window about its time
        // (a transducer's filtered signal; the chaos of the granular flow
        // makes the instantaneous value of one run a poor estimate)
        const scalar window = d.lookupOrDefault<scalar>("window", 0);
        if (window < 0)
        {
            FatalIOErrorInFunction(d)
                << "window " << window << " of the series " << name
                << " is negative" << exit(FatalIOError);
        }
        forAll(times, k)
        {
            if (k && !(times[k] > times[k - 1]))
            {
                FatalIOErrorInFunction(d)
                    << "times of the series " << name << " do not increase: "
                    << times[k] << " follows " << times[k - 1]
                    << exit(FatalIOError);
            }
            observable p(o);
            std::ostringstream os;
            os << o.name << '@' << times[k];
            p.name = os.str();
            p.series = o.name;
            p.time = times[k];
            p.reduction = window > 0 ? "mean" : "at";
            p.from = times[k] - 0.5*window;
            p.to = times[k] + 0.5*window;
            observables_.push_back(p);
        }
    }

    // Present coefficients (may be none)
    if (dict.found("coefficients"))
    {
        const dictionary& cDict = dict.subDict("coefficients");
        for (const word& name : cDict.toc())
        {
            coefficients_.push_back
            (
                readParameter(cDict.subDict(name), name, false)
            );
        }
    }

    // Candidate effects
    const dictionary& eDict = dict.subDict("effects");
    for (const word& name : eDict.toc())
    {
        const dictionary& d = eDict.subDict(name);
        effect e;
        e.name = name;
        e.description = d.get<string>("description");
        if (d.found("parameters"))
        {
            const dictionary& pDict = d.subDict("parameters");
            for (const word& p : pDict.toc())
            {
                e.parameters.push_back
                (
                    readParameter(pDict.subDict(p), p, true)
                );
            }
        }
        if (d.found("switches"))
        {
            const dictionary& sDict = d.subDict("switches");
            for (const word& s : sDict.toc())
            {
                const dictionary& sd = sDict.subDict(s);
                switchEntry w;
                w.where.file = sd.get<fileName>("file");
                w.where.entry = sd.get<string>("entry");
                w.on = entryText(sd, "on");
                w.off = entryText(sd, "off");
                e.switches.push_back(w);
            }
        }
        for (const parameter& p : e.parameters)
        {
            if (e.switches.empty() && p.probe == p.off)
            {
                FatalIOErrorInFunction(d)
                    << "probe of " << p.name << " equals its off value "
                    << p.off << ": the probe run would not switch effect "
                    << name << " on" << exit(FatalIOError);
            }
        }
        if (e.parameters.empty() && e.switches.empty())
        {
            FatalIOErrorInFunction(d)
                << "effect " << name << " has neither parameters nor "
                << "switches: nothing would switch it on"
                << exit(FatalIOError);
        }
        e.requiredEffects =
            d.lookupOrDefault<wordList>("requires", wordList());
        e.experiments = d.lookupOrDefault<wordList>("experiments", wordList());
        e.actsWhere = d.lookupOrDefault<fileName>("actsWhere", fileName());
        effects_.push_back(e);
    }

    // Effects in the starting model at fixed values, e.g.
    //     presentEffects { wallFriction { muSpw 0.5; } }
    if (dict.found("presentEffects"))
    {
        const dictionary& pDict = dict.subDict("presentEffects");
        for (const word& name : pDict.toc())
        {
            const effect& e = findEffect(name);
            const dictionary& d = pDict.subDict(name);
            std::vector<scalar> v;
            for (const parameter& p : e.parameters)
            {
                const scalar x = d.get<scalar>(p.name);
                if (x < p.lower || x > p.upper)
                {
                    FatalIOErrorInFunction(d)
                        << p.name << ' ' << x << " of present effect " << name
                        << " is outside its range (" << p.lower << ' '
                        << p.upper << ')' << exit(FatalIOError);
                }
                v.push_back(x);
            }
            presentEffects_[name] = v;
        }
    }
    for (const effect& e : effects_)
    {
        for (const word& r : e.requiredEffects) findEffect(r);
        for (const word& x : e.experiments) findExperiment(x);
    }

    // The runs' own scatter (optional)
    if (dict.found("scatter"))
    {
        const dictionary& d = dict.subDict("scatter");
        scatter_.runs = d.get<label>("runs");
        scatter_.atFinalModel = d.getOrDefault<bool>("atFinalModel", true);
        if (scatter_.runs < 1)
        {
            FatalIOErrorInFunction(d)
                << "runs must be >= 1" << exit(FatalIOError);
        }
        if (d.found("fillSeed"))
        {
            // Every experiment another fill: one that kept its single fill
            // would add no scatter of its own and look too certain. One
            // { file; entry; } for all, or one for each experiment
            const dictionary& seeds = d.subDict("fillSeed");
            const bool common = seeds.found("file");
            for (const experiment& x : experiments_)
            {
                if (!common && !seeds.found(x.name))
                {
                    FatalIOErrorInFunction(seeds)
                        << "no fill seed for experiment " << x.name
                        << " (give file and entry, for all experiments, or "
                        << x.name << " { file ...; entry ...; })"
                        << exit(FatalIOError);
                }
                const dictionary& e =
                    common ? seeds : seeds.subDict(x.name);
                caseEntry w;
                w.file = e.get<fileName>("file");
                w.entry = e.get<string>("entry");
                if (!isFile(x.caseDir/w.file))
                {
                    FatalIOErrorInFunction(e)
                        << "experiment " << x.name << " has no file "
                        << w.file << " (in " << x.caseDir << ')'
                        << exit(FatalIOError);
                }
                scatter_.fillSeed[x.name] = w;
            }
        }
        else
        {
            scatter_.where.file = d.get<fileName>("file");
            scatter_.where.entry = d.get<string>("entry");
            scatter_.value = d.get<scalar>("value");
            scatter_.relativeChange = d.get<scalar>("relativeChange");
            if (!(scatter_.relativeChange > 0))
            {
                FatalIOErrorInFunction(d)
                    << "relativeChange must be > 0 (or give fillSeed)"
                    << exit(FatalIOError);
            }
        }
    }

    // Settings
    const dictionary& w = dict.subDict("workflow");
    finiteDifferenceStep_ = w.get<scalar>("finiteDifferenceStep");
    maxIterations_ = w.get<label>("maxIterations");
    significance_ = w.get<scalar>("significance");
    minExplained_ = w.get<scalar>("minExplained");
    maxEffects_ = w.get<label>("maxEffects");
    jobs_ = w.lookupOrDefault<label>("jobs", 2);
    if (finiteDifferenceStep_ <= 0 || finiteDifferenceStep_ > 0.5)
    {
        FatalIOErrorInFunction(w)
            << "finiteDifferenceStep " << finiteDifferenceStep_
            << " is outside (0, 0.5] (a fraction of each range)"
            << exit(FatalIOError);
    }
    if (significance_ <= 0 || significance_ >= 1)
    {
        FatalIOErrorInFunction(w)
            << "significance " << significance_ << " is outside (0, 1)"
            << exit(FatalIOError);
    }
    if (minExplained_ < 0 || minExplained_ > 1)
    {
        FatalIOErrorInFunction(w)
            << "minExplained " << minExplained_ << " is outside [0, 1]"
            << exit(FatalIOError);
    }
    if (maxIterations_ < 0 || maxEffects_ < 0 || jobs_ < 1)
    {
        FatalIOErrorInFunction(w)
            << "maxIterations and maxEffects must be >= 0, jobs >= 1"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::discrepancyStudy::experiment&
Foam::discrepancyStudy::findExperiment(const word& name) const
{
    for (const experiment& x : experiments_)
    {
        if (x.name == name) return x;
    }
    FatalErrorInFunction
        << "no experiment " << name << " in " << dictFile_
        << exit(FatalError);
    return experiments_[0];
}


const Foam::discrepancyStudy::effect&
Foam::discrepancyStudy::findEffect(const word& name) const
{
    for (const effect& e : effects_)
    {
        if (e.name == name) return e;
    }
    FatalErrorInFunction
        << "no effect " << name << " in " << dictFile_ << exit(FatalError);
    return effects_[0];
}


Foam::label Foam::discrepancyStudy::findSeriesPoint
(
    const word& experiment,
    const word& series,
    const scalar t
) const
{
    for (size_t i = 0; i < observables_.size(); ++i)
    {
        const observable& o = observables_[i];
        if
        (
            o.experiment == experiment && o.series == series
         && std::abs(o.time - t) <= 1e-6*std::max(std::abs(t), scalar(1e-3))
        )
        {
            return label(i);
        }
    }
    return -1;
}


Foam::label Foam::discrepancyStudy::findObservable
(
    const word& experiment,
    const word& name
) const
{
    for (size_t i = 0; i < observables_.size(); ++i)
    {
        if (observables_[i].experiment == experiment
         && observables_[i].name == name)
        {
            return label(i);
        }
    }
    return -1;
}


bool Foam::discrepancyStudy::isCoefficient(const effect& e) const
{
    for (const parameter& p : e.parameters)
    {
        for (const parameter& c : coefficients_)
        {
            if (c.where.file == p.where.file && c.where.entry == p.where.entry)
            {
                return true;
            }
        }
    }
    return false;
}


bool Foam::discrepancyStudy::acts(const effect& e, const experiment& x) const
{
    if (e.experiments.size())
    {
        return e.experiments.found(x.name);
    }
    if (!e.actsWhere.empty())
    {
        return isFile(x.caseDir/e.actsWhere);
    }
    for (const parameter& p : e.parameters)
    {
        if (isFile(x.caseDir/p.where.file)) return true;
    }
    for (const switchEntry& s : e.switches)
    {
        if (isFile(x.caseDir/s.where.file)) return true;
    }
    return false;
}


Foam::discrepancyStudy::state Foam::discrepancyStudy::presentModel() const
{
    state m;
    for (const parameter& p : coefficients_)
    {
        m.coefficients.push_back(p.value);
    }
    m.effectsOn = presentEffects_;
    return m;
}


std::vector<Foam::discrepancyStudy::edit> Foam::discrepancyStudy::edits
(
    const state& m,
    const experiment& x
) const
{
    std::vector<edit> result;
    auto number = [](const scalar v)
    {
        std::ostringstream os;
        os.precision(10);
        os << v;
        return os.str();
    };
    auto add = [&](const caseEntry& w, const std::string& value)
    {
        if (isFile(x.caseDir/w.file))
        {
            result.push_back(edit{w.file, w.entry, value});
        }
    };
    for (size_t i = 0; i < coefficients_.size(); ++i)
    {
        add(coefficients_[i].where, number(m.coefficients[i]));
    }
    if (m.realisation > 0 && scatter_.byFill())
    {
        add(scatter_.fillSeed.at(x.name), std::to_string(m.realisation));
    }
    else if (m.realisation > 0)
    {
        add
        (
            scatter_.where,
            number
            (
                scatter_.value*(1 + m.realisation*scatter_.relativeChange)
            )
        );
    }
    for (const effect& e : effects_)
    {
        if (!acts(e, x)) continue;      // its entries may not be there
        if (isCoefficient(e)) continue; // a present coefficient sets it
        auto on = m.effectsOn.find(e.name);
        const bool isOn = on != m.effectsOn.end();
        for (size_t k = 0; k < e.parameters.size(); ++k)
        {
            add
            (
                e.parameters[k].where,
                number(isOn ? on->second[k] : e.parameters[k].off)
            );
        }
        for (const switchEntry& s : e.switches)
        {
            add(s.where, isOn ? s.on : s.off);
        }
    }
    return result;
}


std::string Foam::discrepancyStudy::describe(const state& m) const
{
    std::ostringstream os;
    for (size_t i = 0; i < coefficients_.size(); ++i)
    {
        os << (i ? ", " : "") << coefficients_[i].name << ' '
           << m.coefficients[i];
    }
    for (const auto& on : m.effectsOn)
    {
        const effect& e = findEffect(on.first);
        os << (os.tellp() > 0 ? ", " : "")
           << (isPresentEffect(e.name) ? "" : "+") << e.name;
        if (e.parameters.size())
        {
            os << '(';
            for (size_t k = 0; k < e.parameters.size(); ++k)
            {
                os << (k ? ", " : "") << e.parameters[k].name << ' '
                   << on.second[k];
            }
            os << ')';
        }
    }
    if (m.realisation > 0)
    {
        os << (os.tellp() > 0 ? ", " : "")
           << (scatter_.byFill() ? "fill " : "realisation ")
           << m.realisation;
    }
    return os.str().empty() ? std::string("(no coefficients)") : os.str();
}


// ************************************************************************* //
