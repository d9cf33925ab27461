/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::testerWall

Description
    A wall of the calibration testers that is not a mesh patch, because it
    moves: the ring shear tester's turning ring and its load-controlled lid,
    the slump test's lifted mould. A plane or a cylinder, given by formula,
    that greenSandWall touches with the particle-wall law like a mesh wall
    (same kernel, same tangential records), with its own optional
    coefficient overrides (particleWall: e.g. a rough floor that stands in
    for the tester's bars).

    Shapes
    - plane:    origin, normal (unit, pointing into the sand); infinite.
    - cylinder: origin (on the axis), axis (unit), radius, sand inside or
                outside, and the extent along the axis from the origin,
                length (the mould's height); a particle beyond its ends
                does not touch it (the rim is not modelled).

    Roughness (plane)  roughness { diameter 0.004; spacing 0.004; }
      spheres of that diameter, their centres on the plane on a square
      lattice of that spacing, that move with the plane: a rough plate,
      like a layer of glued grains, so that the sand shears within itself
      and not along a flat wall it can roll on (the ring shear tester's
      bars do this). A contact with a roughness sphere uses the wall law
      at the contact point (as a flat wall there; Hertz's effective radius
      is the particle's).

    Motions (any combination, each from its start time)
    - translation { velocity (vx vy vz); start 0.5; end 1; }
    - rotation    { origin (x y z); axis (0 0 1); omega 2; start 0; }
      about an axis along the plane's normal or the cylinder's axis, so the
      surface stays in place and only its velocity changes; omega [rad/s]
      is a Function1 of time (a constant, or e.g. a table that stops the
      ring between the ring shear test's pre-shear and its shear to
      failure; beyond its points a table holds its end values), the angle
      its integral from start;
    - servo (plane)  { load table (...); maxSpeed 0.01; approachSpeed 0.1;
                         start 0.1; gain 0.008; integralTime 0.02; }
      moves the plane along its normal so that the normal load of the sand
      on it follows the load table [N]: from start (default 0; a fill that
      is still settling would fall away from it), at approachSpeed until
      the load first reaches half its target (default maxSpeed; one
      protruding grain does not stop it), then a PI controller, speed =
      gain*(e + (integral of e)/integralTime), e = target - load, limited
      to maxSpeed, set once a fluid step from the mean load of the step's
      collision sub-steps. Default gain maxSpeed/target, default
      integralTime 0.02 s; the integral, which removes the lag behind a
      sand that compacts as it shears, grows only while the proportional
      part is below maxSpeed. Kinematic: the plane has no mass. Stable
      while gain*(stiffness of the sand under it)*deltaT < 1: a plane that
      chatters (its speed flipping sign each step) carries a mean load off
      its target; the file of analyticWalls shows the load against it.

    The loads (force and torque of the sand on the wall, summed over the
    sub-steps of a step and over processors) are collected here; the
    analyticWalls cloud function object that owns the walls averages,
    moves, writes and restarts them.

SourceFiles
    testerWall.C

\*---------------------------------------------------------------------------*/

#ifndef testerWall_H
#define testerWall_H

#include "dictionary.H"
#include "Function1.H"
#include "point.H"
#include "FixedList.H"
#include "autoPtr.H"
#include "contactCoefficients.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class testerWall
{
public:

    enum class shapeType { plane, cylinder };

private:

    // Private data

        word name_;

        shapeType shape_;

        //- Plane: a point on it; cylinder: a point on the axis [m]
        point origin_;

        //- Plane: unit normal into the sand; cylinder: unit axis
        vector direction_;

        //- Cylinder radius [m]
        scalar radius_;

        //- Cylinder: the sand is inside
        bool sandInside_;

        //- Cylinder: extent along the axis from the origin [m]
        scalar length_;

        //- Plane: roughness spheres (diameter 0: none) and their lattice
        scalar roughDiameter_;
        scalar roughSpacing_;
        vector latticeE1_;
        vector latticeE2_;

        // Translation
        vector velocity_;
        scalar translationStart_;
        scalar translationEnd_;

        // Rotation
        bool rotates_;
        point rotationOrigin_;
        vector rotationAxis_;
        autoPtr<Function1<scalar>> omega_;
        scalar rotationStart_;

        //- The rotation at the time last asked for: sites() is called for
        //  every particle at one time, and a table's integral is a search
        struct rotationState
        {
            scalar time;
            scalar omega;
            scalar cosAngle;
            scalar sinAngle;
        };
        mutable rotationState rotation_;

        //- The translation and servo shift at the time last asked for, as
        //  the rotation: the same for every particle of a sub-step
        mutable scalar shiftTime_;
        mutable vector shift_;

        // Servo
        autoPtr<Function1<scalar>> servoLoad_;
        scalar servoMaxSpeed_;
        scalar servoApproachSpeed_;
        scalar servoStart_;
        scalar servoGain_;
        scalar servoIntegralTime_;

        //- Integral of the load error [N s]
        scalar servoIntegral_;

        //- The plane has come down onto the sand (half the target load)
        bool servoSeated_;

        //- Servo displacement along the normal at servoTime_ [m]
        scalar servoDisplacement_;

        //- Servo speed along the normal, held over the step [m/s]
        scalar servoSpeed_;

        //- Time of servoDisplacement_ [s]
        scalar servoTime_;

        //- The particle-wall coefficient overrides of this wall
        dictionary particleWall_;

        //- The contact parameters, set by greenSandWall on first use
        bool parametersSet_;
        contactLaw::contactParameters parameters_;

        // Loads of the sand on the wall, summed since the last reset
        vector force_;
        vector torque_;
        scalar load_;
        label contacts_;


    // Private Member Functions

        //- Translation since the start [m] at time t
        vector translation(const scalar t) const;

        //- Servo displacement along the normal at time t [m]
        scalar servoDisplacement(const scalar t) const;

        //- The wall's surface velocity at x, time t
        vector velocityAt(const point& x, const scalar t) const;

        //- The integral of omega from t0 to t1 [rad]
        scalar integrateOmega(const scalar t0, const scalar t1) const;

        //- The angular speed and the angle turned by time t (cached)
        const rotationState& rotationAt(const scalar t) const;


        //- Rotate v about the rotation axis by the angle of cosine c and
        //  sine s
        vector rotate(const vector& v, const scalar c, const scalar s) const;


public:

    // Constructors

        //- Construct from its dictionary; FatalIOError naming the keyword
        //  for a bad entry
        testerWall(const word& name, const dictionary& dict);


    // Member Functions

        const word& name() const { return name_; }

        shapeType shape() const { return shape_; }

        bool hasServo() const { return servoLoad_.valid(); }

        //- The most contact sites a particle can have with one wall
        static const label maxSites = 10;

        //- The points of the wall within r of a sphere at x at time t (the
        //  nearest point of the plane or cylinder, and of each roughness
        //  sphere), with the wall's velocity there; returns how many. A
        //  cylinder beyond its ends is not touched (no rim).
        label sites
        (
            const point& x,
            const scalar r,
            const scalar t,
            FixedList<point, maxSites>& points,
            FixedList<vector, maxSites>& velocities
        ) const;

        //- translation(t) + servoDisplacement(t)*direction_ (cached; the
        //  servo's changes clear it). sites() places the plane and the
        //  cylinder by this shift alone: the rotation turns only the
        //  roughness lattice, inside the plane's reach, and the surface
        //  velocity
        const vector& shiftAt(const scalar t) const;

        //- A lower bound of the gap between a sphere at x of radius r and
        //  every site sites() could return at time t (> 0: none). It
        //  follows the shift: it moves by at most the shift's change
        scalar clearance(const point& x, const scalar r, const scalar t)
            const;

        //- Axis that torques are taken about: the rotation's, or the
        //  wall's own (plane: through the origin along the normal)
        point torqueOrigin() const;
        vector torqueAxis() const;

        //- The wall's own coefficient overrides (may be empty)
        const dictionary& particleWall() const { return particleWall_; }

        bool parametersSet() const { return parametersSet_; }

        const contactLaw::contactParameters& parameters() const
        {
            return parameters_;
        }

        void setParameters(const contactLaw::contactParameters& p)
        {
            parameters_ = p;
            parametersSet_ = true;
        }

        //- Add the reaction of one contact: the force and the torque
        //  (about the particle centre) that the wall gave the particle
        void addContact
        (
            const point& particleCentre,
            const vector& forceOnParticle,
            const vector& torqueOnParticle
        );

        //- Sums since the last reset (this processor)
        const vector& force() const { return force_; }
        const vector& torque() const { return torque_; }
        scalar load() const { return load_; }
        label contacts() const { return contacts_; }

        void resetLoads();

        //- Servo: the target load at time t [N]
        scalar targetLoad(const scalar t) const;

        //- Servo: advance the displacement to time t and set the speed for
        //  the next step from the mean normal load of the step just done
        void advanceServo(const scalar t, const scalar meanLoad);

        //- Servo state, for restarts
        scalar servoDisplacementNow() const { return servoDisplacement_; }
        scalar servoSpeed() const { return servoSpeed_; }
        scalar servoIntegral() const { return servoIntegral_; }
        bool servoSeated() const { return servoSeated_; }
        void setServoState
        (
            const scalar s,
            const scalar v,
            const scalar integral,
            const bool seated,
            const scalar t
        );

        //- The wall's position along its normal/axis since time 0 [m]
        scalar displacement(const scalar t) const;

        //- The wall's normal (plane) or axis (cylinder)
        const vector& direction() const { return direction_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
