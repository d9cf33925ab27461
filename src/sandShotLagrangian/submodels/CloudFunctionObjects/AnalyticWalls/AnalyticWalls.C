/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "AnalyticWalls.H"
#include "Pstream.H"
#include "startTimeFile.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::AnalyticWalls<CloudType>::readWalls()
{
    const dictionary& wallsDict = this->coeffDict().subDict("walls");
    const wordList names(wallsDict.toc());
    if (names.empty())
    {
        FatalIOErrorInFunction(wallsDict)
            << "No walls in " << wallsDict.name() << nl << exit(FatalIOError);
    }

    walls_.setSize(names.size());
    forAll(names, i)
    {
        walls_.set(i, new testerWall(names[i], wallsDict.subDict(names[i])));

        // A restart continues the servo where it was written
        testerWall& w = walls_[i];
        if (w.hasServo())
        {
            const scalar t = this->owner().time().value();
            w.setServoState
            (
                this->template getModelProperty<scalar>
                (
                    names[i] + "ServoDisplacement"
                ),
                this->template getModelProperty<scalar>(names[i] + "ServoSpeed"),
                this->template getModelProperty<scalar>
                (
                    names[i] + "ServoIntegral"
                ),
                this->template getModelProperty<bool>
                (
                    names[i] + "ServoSeated",
                    false
                ),
                t
            );
        }
    }
    stepLoads_.setSize(walls_.size());
    lineSums_.setSize(walls_.size());
}


template<class CloudType>
void Foam::AnalyticWalls<CloudType>::openFiles()
{
    if (!Pstream::master() || files_.size())
    {
        return;
    }

    files_.setSize(walls_.size());
    forAll(walls_, i)
    {
        const testerWall& w = walls_[i];
        files_.set(i, startTimeFile(*this, w.name() + ".dat", 8).ptr());
        OFstream& os = files_[i];
        os  << "# testerWall " << w.name() << " of cloud "
            << this->owner().name() << ": "
            << (w.shape() == testerWall::shapeType::plane
                ? "plane, normal " : "cylinder, axis ")
            << w.direction() << "; loads of the sand on the wall, means "
            << "over " << interval_ << " steps; torque about the axis "
            << w.torqueAxis() << " through " << w.torqueOrigin() << nl
            << "# t displacement_m Fx_N Fy_N Fz_N load_N targetLoad_N "
            << "torque_Nm contacts" << nl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::AnalyticWalls<CloudType>::AnalyticWalls
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
    walls_(),
    interval_(this->coeffDict().template getOrDefault<label>("interval", 10)),
    stepsSinceLine_(0),
    subSteps_(0),
    lastSubStepTime_(-VGREAT),
    stepLoads_(),
    lineSums_(),
    files_()
{
    if (interval_ < 1)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "Entry interval = " << interval_ << " in "
            << this->coeffDict().name() << " must be at least 1" << nl
            << exit(FatalIOError);
    }
    readWalls();
}


template<class CloudType>
Foam::AnalyticWalls<CloudType>::AnalyticWalls
(
    const AnalyticWalls<CloudType>& aw
)
:
    CloudFunctionObject<CloudType>(aw),
    walls_(),
    interval_(aw.interval_),
    stepsSinceLine_(0),
    subSteps_(0),
    lastSubStepTime_(-VGREAT),
    stepLoads_(),
    lineSums_(),
    files_()
{
    readWalls();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::AnalyticWalls<CloudType>::wallIndex
(
    const word& name,
    const dictionary& asker
) const
{
    forAll(walls_, i)
    {
        if (walls_[i].name() == name)
        {
            return i;
        }
    }
    wordList names(walls_.size());
    forAll(walls_, i)
    {
        names[i] = walls_[i].name();
    }
    FatalIOErrorInFunction(asker)
        << "No wall " << name << " in analyticWalls " << this->modelName()
        << " (asked for in " << asker.name() << "); its walls: " << names
        << nl << exit(FatalIOError);
    return -1;
}


template<class CloudType>
void Foam::AnalyticWalls<CloudType>::postEvolve()
{
    const Time& time = this->owner().time();
    const scalar t = time.value();

    // The processors without particles saw no sub-step
    label nSub = subSteps_;
    reduce(nSub, maxOp<label>());
    nSub = max(nSub, 1);
    subSteps_ = 0;

    forAll(walls_, i)
    {
        testerWall& w = walls_[i];

        wallLoads l;
        l.force = w.force();
        l.load = w.load();
        l.torque = w.torque() & w.torqueAxis();
        l.contacts = w.contacts();
        reduce(l.force, sumOp<vector>());
        reduce(l.load, sumOp<scalar>());
        reduce(l.torque, sumOp<scalar>());
        reduce(l.contacts, sumOp<label>());
        l.force /= nSub;
        l.load /= nSub;
        l.torque /= nSub;
        l.contacts = label(scalar(l.contacts)/nSub + 0.5);
        w.resetLoads();

        stepLoads_[i] = l;
        lineSums_[i].force += l.force;
        lineSums_[i].load += l.load;
        lineSums_[i].torque += l.torque;
        lineSums_[i].contacts += l.contacts;

        w.advanceServo(t, l.load);
        if (w.hasServo())
        {
            this->setModelProperty
            (
                w.name() + "ServoDisplacement",
                w.servoDisplacementNow()
            );
            this->setModelProperty(w.name() + "ServoSpeed", w.servoSpeed());
            this->setModelProperty
            (
                w.name() + "ServoIntegral",
                w.servoIntegral()
            );
            this->setModelProperty
            (
                w.name() + "ServoSeated",
                w.servoSeated()
            );
        }
    }

    if (++stepsSinceLine_ >= interval_)
    {
        if (Pstream::master())
        {
            openFiles();
            forAll(walls_, i)
            {
                const testerWall& w = walls_[i];
                const wallLoads& s = lineSums_[i];
                const scalar n = stepsSinceLine_;
                OFstream& os = files_[i];
                os  << t << ' ' << w.displacement(t) << ' '
                    << s.force.x()/n << ' ' << s.force.y()/n << ' '
                    << s.force.z()/n << ' ' << s.load/n << ' '
                    << w.targetLoad(t) << ' ' << s.torque/n << ' '
                    << label(s.contacts/n + 0.5) << nl;
                os.flush();
            }
        }
        forAll(lineSums_, i)
        {
            lineSums_[i] = wallLoads();
        }
        stepsSinceLine_ = 0;
    }

    CloudFunctionObject<CloudType>::postEvolve();
}


// ************************************************************************* //
