/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "contactOverlap.H"
#include "Time.H"
#include "dictionary.H"
#include "rankReductions.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(contactOverlap, 0);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactOverlap::contactOverlap(const objectRegistry& cloud)
:
    regIOobject
    (
        IOobject
        (
            typeName,
            cloud.time().constant(),
            cloud,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        )
    ),
    max_(0),
    sum_(0),
    count_(0),
    warningRatio_(0.05),
    warningSource_("the default"),
    runMax_(0),
    warned_(false)
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::contactOverlap& Foam::contactOverlap::New(const objectRegistry& cloud)
{
    contactOverlap* found = cloud.getObjectPtr<contactOverlap>(typeName);
    if (!found)
    {
        found = new contactOverlap(cloud);
        regIOobject::store(found);
    }
    return *found;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::contactOverlap::readWarningRatio(const dictionary& dict)
{
    warningRatio_ = dict.getOrDefault<scalar>("overlapWarning", 0.05);
    warningSource_ = "overlapWarning in " + dict.name();
    if (warningRatio_ <= 0 || warningRatio_ >= 1)
    {
        FatalIOErrorInFunction(dict)
            << "overlapWarning = " << warningRatio_ << " in dictionary "
            << dict.name() << " must be in (0, 1): the largest overlap"
            << " over radius warned about" << nl << exit(FatalIOError);
    }
}


Foam::contactOverlap::sample Foam::contactOverlap::take()
{
    sample s{max_, sum_, count_};
    if (Pstream::parRun())
    {
        s.max = rankReductions::max(s.max);
        vector2D sumAndCount(sum_, count_);
        reduce(sumAndCount, sumOp<vector2D>());
        sum_ = sumAndCount.x();
        s.contacts = label(sumAndCount.y());
    }
    s.mean = s.contacts > 0 ? sum_/s.contacts : 0;

    max_ = 0;
    sum_ = 0;
    count_ = 0;

    runMax_ = max(runMax_, s.max);
    if (s.max > warningRatio_ && !warned_)
    {
        warned_ = true;
        WarningInFunction
            << "t = " << time().timeName() << " s: a contact overlaps "
            << s.max*100 << " % of its radius, beyond "
            << warningRatio_*100 << " % (" << warningSource_ << "): "
            << "Hertz's law is a small-strain result; a stiffer sand "
            << "(youngsModulus) or a study showing the result insensitive "
            << "to it is needed" << endl;
    }
    return s;
}


// ************************************************************************* //
