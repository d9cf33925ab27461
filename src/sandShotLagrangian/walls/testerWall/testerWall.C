/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "testerWall.H"
#include "TableBase.H"

// * * * * * * * * * * * * * * * * Local Functions  * * * * * * * * * * * * * //

namespace
{

Foam::vector unitVector
(
    const Foam::dictionary& dict,
    const Foam::word& key
)
{
    const Foam::vector v(dict.get<Foam::vector>(key));
    if (Foam::mag(v) < Foam::SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Entry " << key << " in " << dict.name()
            << " must be a non-zero vector" << Foam::nl
            << Foam::exit(Foam::FatalIOError);
    }
    return v/Foam::mag(v);
}


Foam::scalar positive
(
    const Foam::dictionary& dict,
    const Foam::word& key
)
{
    const Foam::scalar x(dict.get<Foam::scalar>(key));
    if (x <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry " << key << " = " << x << " in " << dict.name()
            << " must be positive" << Foam::nl
            << Foam::exit(Foam::FatalIOError);
    }
    return x;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::testerWall::testerWall(const word& name, const dictionary& dict)
:
    name_(name),
    shape_(shapeType::plane),
    origin_(dict.get<point>("origin")),
    direction_(Zero),
    radius_(0),
    sandInside_(true),
    length_(0),
    roughDiameter_(0),
    roughSpacing_(0),
    latticeE1_(Zero),
    latticeE2_(Zero),
    velocity_(Zero),
    translationStart_(0),
    translationEnd_(VGREAT),
    rotates_(false),
    rotationOrigin_(Zero),
    rotationAxis_(Zero),
    omega_(),
    rotationStart_(0),
    rotation_{-VGREAT, 0, 1, 0},
    shiftTime_(-VGREAT),
    shift_(Zero),
    servoLoad_(),
    servoMaxSpeed_(0),
    servoApproachSpeed_(0),
    servoStart_(0),
    servoGain_(-1),
    servoIntegralTime_(0.02),
    servoIntegral_(0),
    servoSeated_(false),
    servoDisplacement_(0),
    servoSpeed_(0),
    servoTime_(0),
    particleWall_(dict.subOrEmptyDict("particleWall")),
    parametersSet_(false),
    parameters_(),
    force_(Zero),
    torque_(Zero),
    load_(0),
    contacts_(0)
{
    const word shape(dict.get<word>("shape"));
    if (shape == "plane")
    {
        shape_ = shapeType::plane;
        direction_ = unitVector(dict, "normal");
    }
    else if (shape == "cylinder")
    {
        shape_ = shapeType::cylinder;
        direction_ = unitVector(dict, "axis");
        radius_ = positive(dict, "radius");
        length_ = positive(dict, "length");
        const word sand(dict.get<word>("sand"));
        if (sand != "inside" && sand != "outside")
        {
            FatalIOErrorInFunction(dict)
                << "Entry sand " << sand << " in " << dict.name()
                << " must be inside or outside" << nl << exit(FatalIOError);
        }
        sandInside_ = (sand == "inside");
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "Unknown shape " << shape << " for wall " << name << " in "
            << dict.name() << "; valid shapes: plane cylinder" << nl
            << exit(FatalIOError);
    }

    if (dict.found("roughness"))
    {
        const dictionary& d = dict.subDict("roughness");
        if (shape_ != shapeType::plane)
        {
            FatalIOErrorInFunction(d)
                << "Roughness (" << d.name() << ") is for a plane; wall "
                << name << " is a cylinder" << nl << exit(FatalIOError);
        }
        roughDiameter_ = positive(d, "diameter");
        roughSpacing_ = positive(d, "spacing");
        // Two directions in the plane for the lattice
        latticeE1_ = direction_ ^ vector(1, 0, 0);
        if (mag(latticeE1_) < 0.5) latticeE1_ = direction_ ^ vector(0, 0, 1);
        latticeE1_ /= mag(latticeE1_);
        latticeE2_ = direction_ ^ latticeE1_;
    }

    if (dict.found("translation"))
    {
        const dictionary& d = dict.subDict("translation");
        velocity_ = d.get<vector>("velocity");
        translationStart_ = d.getOrDefault<scalar>("start", 0);
        translationEnd_ = d.getOrDefault<scalar>("end", VGREAT);
        if (translationEnd_ <= translationStart_)
        {
            FatalIOErrorInFunction(d)
                << "Entry end = " << translationEnd_ << " in " << d.name()
                << " must be after start = " << translationStart_ << nl
                << exit(FatalIOError);
        }
    }

    if (dict.found("rotation"))
    {
        const dictionary& d = dict.subDict("rotation");
        rotates_ = true;
        rotationOrigin_ = d.get<point>("origin");
        rotationAxis_ = unitVector(d, "axis");
        omega_ = Function1<scalar>::New("omega", d);
        rotationStart_ = d.getOrDefault<scalar>("start", 0);

        // Turning must leave the surface in place: about the plane's
        // normal, or about the cylinder's own axis
        const vector offset(rotationOrigin_ - origin_);
        const bool aligned = mag(rotationAxis_ ^ direction_) < 1e-6;
        const bool onAxis =
            shape_ == shapeType::plane
         || mag(offset - (offset & direction_)*direction_) < 1e-9;
        if (!aligned || !onAxis)
        {
            FatalIOErrorInFunction(d)
                << "The rotation of wall " << name << " in " << d.name()
                << " must be about "
                << (shape_ == shapeType::plane
                    ? "the plane's normal" : "the cylinder's axis")
                << " (entries axis and origin), so that the surface stays"
                << " in place" << nl << exit(FatalIOError);
        }
    }

    if (dict.found("servo"))
    {
        const dictionary& d = dict.subDict("servo");
        if (shape_ != shapeType::plane)
        {
            FatalIOErrorInFunction(d)
                << "A servo (" << d.name() << ") moves a plane along its "
                << "normal; wall " << name << " is a cylinder" << nl
                << exit(FatalIOError);
        }
        if (dict.found("translation"))
        {
            FatalIOErrorInFunction(d)
                << "Wall " << name << " has both a servo and a translation"
                << " in " << dict.name() << "; give one" << nl
                << exit(FatalIOError);
        }
        servoLoad_ = Function1<scalar>::New("load", d);
        servoMaxSpeed_ = positive(d, "maxSpeed");
        servoApproachSpeed_ = servoMaxSpeed_;
        servoStart_ = d.getOrDefault<scalar>("start", 0);
        if (d.found("approachSpeed"))
        {
            servoApproachSpeed_ = positive(d, "approachSpeed");
        }
        if (d.found("gain"))
        {
            servoGain_ = positive(d, "gain");
        }
        if (d.found("integralTime"))
        {
            servoIntegralTime_ = positive(d, "integralTime");
        }
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::testerWall::translation(const scalar t) const
{
    const scalar moving =
        max(min(t, translationEnd_) - translationStart_, scalar(0));
    return moving*velocity_;
}


Foam::scalar Foam::testerWall::servoDisplacement(const scalar t) const
{
    if (!hasServo())
    {
        return 0;
    }
    return servoDisplacement_ + servoSpeed_*(t - servoTime_);
}


Foam::vector Foam::testerWall::velocityAt
(
    const point& x,
    const scalar t
) const
{
    vector u(Zero);
    if (t > translationStart_ && t <= translationEnd_)
    {
        u += velocity_;
    }
    if (hasServo())
    {
        u += servoSpeed_*direction_;
    }
    if (rotates_)
    {
        u += rotationAt(t).omega*(rotationAxis_ ^ (x - rotationOrigin_));
    }
    return u;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::testerWall::sites
(
    const point& x,
    const scalar r,
    const scalar t,
    FixedList<point, maxSites>& points,
    FixedList<vector, maxSites>& velocities
) const
{
    label n = 0;
    const vector& shift = shiftAt(t);

    if (shape_ == shapeType::plane)
    {
        // Distance on the sand's side. A centre behind the plane cannot be
        // told from one in front by the wall kernel (it takes the normal
        // from the site to the centre), so it is not touched: the servo's
        // speed limit keeps the plane from overrunning a particle
        const scalar distance = (x - origin_ - shift) & direction_;
        const scalar reach = r + 0.5*roughDiameter_;
        if (distance <= 0 || distance >= reach)
        {
            return 0;
        }
        if (distance < r)
        {
            points[n++] = x - distance*direction_;
        }

        if (roughDiameter_ > 0)
        {
            // The lattice turns with the plane: find the particle in the
            // plane's own frame, where the spheres stand still
            const rotationState& turn = rotationAt(t);
            const scalar c = turn.cosAngle, s = turn.sinAngle;
            const point xb =
                rotationOrigin_ + rotate(x - shift - rotationOrigin_, c, -s);
            const vector dx(xb - origin_);
            const scalar u = (dx & latticeE1_)/roughSpacing_;
            const scalar v = (dx & latticeE2_)/roughSpacing_;
            const label i0 = label(std::round(u)), j0 = label(std::round(v));
            const scalar Rs = 0.5*roughDiameter_;
            for (label i = i0 - 1; i <= i0 + 1; ++i)
            {
                for (label j = j0 - 1; j <= j0 + 1; ++j)
                {
                    const point centre =
                        origin_
                      + roughSpacing_*(i*latticeE1_ + j*latticeE2_);
                    const vector toParticle(xb - centre);
                    const scalar gap = mag(toParticle);
                    if (gap < r + Rs && gap > SMALL && n < maxSites)
                    {
                        const point siteb = centre + Rs/gap*toParticle;
                        points[n++] =
                            rotationOrigin_
                          + rotate(siteb - rotationOrigin_, c, s) + shift;
                    }
                }
            }
        }
    }
    else
    {
        const vector dx(x - origin_ - shift);
        const scalar along = dx & direction_;
        if (along < 0 || along > length_)
        {
            return 0;
        }
        const vector radial(dx - along*direction_);
        const scalar rho = mag(radial);
        const scalar gap = sandInside_ ? radius_ - rho : rho - radius_;
        if (gap >= r || rho < SMALL)
        {
            return 0;
        }
        points[n++] = origin_ + shift + along*direction_ + radius_/rho*radial;
    }

    for (label i = 0; i < n; ++i)
    {
        velocities[i] = velocityAt(points[i], t);
    }
    return n;
}


Foam::scalar Foam::testerWall::clearance
(
    const point& x,
    const scalar r,
    const scalar t
) const
{
    const vector dx(x - origin_ - shiftAt(t));
    if (shape_ == shapeType::plane)
    {
        // sites() returns nothing beyond the reach of the plane and its
        // roughness spheres
        return (dx & direction_) - (r + 0.5*roughDiameter_);
    }
    // Within r of the surface, whatever the position along the axis
    const vector radial(dx - (dx & direction_)*direction_);
    const scalar rho = mag(radial);
    return (sandInside_ ? radius_ - rho : rho - radius_) - r;
}


Foam::scalar Foam::testerWall::integrateOmega
(
    const scalar t0,
    const scalar t1
) const
{
    const auto* table =
        dynamic_cast<const Function1Types::TableBase<scalar>*>(&omega_());
    if (!table)
    {
        return omega_->integrate(t0, t1);
    }
    // Beyond its points a table holds its end values (its default
    // outOfBounds clamp), where v1912 cannot integrate it
    const scalarField xs(table->x());
    const scalar a = xs.first(), b = xs.last();
    scalar sum = 0;
    if (t0 < a)
    {
        sum += omega_->value(a)*(min(t1, a) - t0);
    }
    const scalar lo = max(t0, a), hi = min(t1, b);
    if (hi > lo)
    {
        sum += omega_->integrate(lo, hi);
    }
    if (t1 > b)
    {
        sum += omega_->value(b)*(t1 - max(t0, b));
    }
    return sum;
}


const Foam::testerWall::rotationState& Foam::testerWall::rotationAt
(
    const scalar t
) const
{
    if (t != rotation_.time)
    {
        scalar omega = 0, angle = 0;
        if (rotates_ && t > rotationStart_)
        {
            omega = omega_->value(t);
            angle = integrateOmega(rotationStart_, t);
        }
        rotation_ = {t, omega, cos(angle), sin(angle)};
    }
    return rotation_;
}


const Foam::vector& Foam::testerWall::shiftAt(const scalar t) const
{
    if (t != shiftTime_)
    {
        shift_ = translation(t) + servoDisplacement(t)*direction_;
        shiftTime_ = t;
    }
    return shift_;
}


Foam::vector Foam::testerWall::rotate
(
    const vector& v,
    const scalar c,
    const scalar s
) const
{
    if (!rotates_)
    {
        return v;
    }
    // Rodrigues' formula about the unit rotation axis
    const vector& k = rotationAxis_;
    return c*v + s*(k ^ v) + (1 - c)*(k & v)*k;
}


Foam::point Foam::testerWall::torqueOrigin() const
{
    return rotates_ ? rotationOrigin_ : origin_;
}


Foam::vector Foam::testerWall::torqueAxis() const
{
    return rotates_ ? rotationAxis_ : direction_;
}


void Foam::testerWall::addContact
(
    const point& particleCentre,
    const vector& forceOnParticle,
    const vector& torqueOnParticle
)
{
    // Newton's third law: the wall gets minus the particle's momentum and
    // angular momentum (about the torque origin) from this contact
    force_ -= forceOnParticle;
    torque_ -=
        ((particleCentre - torqueOrigin()) ^ forceOnParticle)
      + torqueOnParticle;
    // The normal load: the sand pushing the wall back along -normal
    // (for a cylinder: outward for sand inside)
    if (shape_ == shapeType::plane)
    {
        load_ += forceOnParticle & direction_;
    }
    else
    {
        load_ += mag(forceOnParticle - (forceOnParticle & direction_)*direction_);
    }
    ++contacts_;
}


void Foam::testerWall::resetLoads()
{
    force_ = Zero;
    torque_ = Zero;
    load_ = 0;
    contacts_ = 0;
}


Foam::scalar Foam::testerWall::targetLoad(const scalar t) const
{
    return hasServo() ? servoLoad_->value(t) : 0;
}


void Foam::testerWall::advanceServo(const scalar t, const scalar meanLoad)
{
    if (!hasServo())
    {
        return;
    }
    const scalar dt = t - servoTime_;
    servoDisplacement_ = servoDisplacement(t);
    servoTime_ = t;
    shiftTime_ = -VGREAT;

    const scalar target = targetLoad(t);
    const scalar gain =
        servoGain_ > 0 ? servoGain_ : servoMaxSpeed_/max(target, SMALL);
    const scalar error = target - meanLoad;

    if (t < servoStart_)
    {
        servoSpeed_ = 0;
        return;
    }

    // Come down onto the sand until it carries half the target
    if (!servoSeated_ && meanLoad < 0.5*target)
    {
        servoSpeed_ = servoApproachSpeed_;
        return;
    }
    servoSeated_ = true;

    // Integrate only while the proportional part leaves room: no wind-up
    // while the plane comes down onto the sand at full speed
    if (mag(gain*error) < servoMaxSpeed_)
    {
        servoIntegral_ += error*dt;
    }
    const scalar limit = servoMaxSpeed_*servoIntegralTime_/gain;
    servoIntegral_ = max(min(servoIntegral_, limit), -limit);

    servoSpeed_ = gain*(error + servoIntegral_/servoIntegralTime_);
    servoSpeed_ = max(min(servoSpeed_, servoMaxSpeed_), -servoMaxSpeed_);
}


void Foam::testerWall::setServoState
(
    const scalar s,
    const scalar v,
    const scalar integral,
    const bool seated,
    const scalar t
)
{
    servoDisplacement_ = s;
    servoSpeed_ = v;
    servoIntegral_ = integral;
    servoSeated_ = seated;
    servoTime_ = t;
    shiftTime_ = -VGREAT;
}


Foam::scalar Foam::testerWall::displacement(const scalar t) const
{
    return (translation(t) & direction_) + servoDisplacement(t);
}


// ************************************************************************* //
