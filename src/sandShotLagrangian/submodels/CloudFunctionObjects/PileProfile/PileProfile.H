/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::PileProfile

Group
    grpLagrangianIntermediateFunctionObjects

Description
    The surface profile of a sand pile around a vertical axis and the angle
    of repose fitted to it: the calibration pile of run/calibration/sandPile.

    "Up" is against gravity; the plate is the plane through the axis point
    normal to it. Around the axis, rings of width binWidth out to radius
    are cut into nSectors sectors; the surface height of a ring-sector is
    the highest particle top (centre height + d/2) in it, and the profile
    h(r) of a ring the mean over its sectors (an empty sector counts 0), so
    that a lopsided pile is averaged, not enveloped. From the profile:
    - height: the largest h(r), at the apex ring (the first such ring; the
      innermost rings hold few particles, so a pile may dip at the axis);
    - base radius: where h(r) falls below baseHeight (default 1.5
      particle diameters: more than the one loose layer that rolls out
      ahead of the toe), outward from the apex, linear between the centres
      of the last ring above it and the next;
    - angle of repose: atan of minus the slope of the least-squares line
      through the rings between the apex and the base radius whose h lies
      between flank[0] and flank[1] times the height (default 0.2 and 0.8:
      the flank, without the rounded apex and the toe).
    With maxSpeed, only particles slower than it count: the falling stream
    of a pour is not the pile.
    With slumpFrom (the slump test, run/calibration/slump: the time the
    mould starts to lift), the height at that time is the initial height,
    and each line also gives the slump (initial height - height) and the
    spread diameter (2 base radius).
    With runOut f, each line also gives the run-out radius: the distance
    from the axis within which the fraction f of the sand's mass lies
    (from a histogram of binWidth/20 bins, linear within a bin; beyond
    radius: radius). The slump test's clusters that roll out of the
    slumped heap over the plate are stopped by their rolling resistance on
    it alone, so the 95 % run-out answers to mu_r,p-w and hardly to the
    sand's own coefficients (run/calibration/README.md), where the spread,
    the heap's edge, answers to all of them.
    With flankRadius r_f, each line also gives the flank height h(r_f),
    linear between the ring centres either side: the pile's shoulder,
    which cohesion holds up once the pour stops (the calibration pile's
    cohesion observable, run/calibration/README.md).
    With upperSlope (r_1 r_2), each line also gives the upper slope, the
    angle [deg] of the chord of the profile from r_1 to r_2 (each height
    linear between the ring centres either side): the upper cone, which
    the flowing layer leaves at the angle rolling resistance holds while
    the apex and the shoulder rise with cohesion alike (the calibration
    pile's mu_r,p-p observable, run/calibration/README.md).

    Every interval steps it writes one line to

        postProcessing/lagrangian/<cloud>/<name>/<startTime>/pileProfile.dat

    (time, particles within radius, height, base radius [m], angle [deg],
    then slump and spread [m] with slumpFrom, then the run-out [m] with
    runOut, then the flank height [m] with flankRadius, then the upper
    slope [deg] with upperSlope)
    and prints it as a line starting with `pileProfile:`; the last such line
    of a run is its summary. At write times it writes the profile,
    <name>/<time>/profile.dat (r of the ring centre, h [m]).

Usage
    \verbatim
    cloudFunctions
    {
        pile
        {
            type        pileProfile;
            axis        (0.07 0 0.07);  // on the plate, under the funnel [m]
            radius      0.07;           // profile out to [m]
            binWidth    0.004;          // ring width [m]
            nSectors    8;              // optional, default 8
            flank       (0.2 0.8);      // optional, fraction of the height
            baseHeight  0.006;          // optional, default 1.5 d [m]
            maxSpeed    0.5;            // optional, default: all [m/s]
            interval    100;            // optional: steps between lines
            slumpFrom   0.3;            // optional: mould lifted at [s]
            runOut      0.95;           // optional: mass fraction within
            flankRadius 0.03;           // optional: flank height at [m]
            upperSlope  (0.006 0.022);  // optional: chord's radii [m]
        }
    }
    \endverbatim

SourceFiles
    PileProfile.C

\*---------------------------------------------------------------------------*/

#ifndef PileProfile_H
#define PileProfile_H

#include "CloudFunctionObject.H"
#include "OFstream.H"
#include "Vector2D.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class PileProfile
:
    public CloudFunctionObject<CloudType>
{
public:

    //- What the profile gives
    struct pileShape
    {
        label particles;
        scalar height;
        scalar baseRadius;
        scalar angle;       // [deg]; NaN when fewer than 2 flank rings
    };


private:

    // Private data

        //- A point on the axis, on the plate [m]
        point axis_;

        //- Profile out to this radius [m]
        scalar radius_;

        //- Ring width [m]
        scalar binWidth_;

        //- Sectors a ring is cut into
        label nSectors_;

        //- Flank: fit between these fractions of the height
        Vector2D<scalar> flank_;

        //- Height above which a ring belongs to the pile [m]; <0: 1.5 d
        scalar baseHeight_;

        //- Only particles slower than this make the surface [m/s]; <0: all
        scalar maxSpeed_;

        //- Steps between lines
        label interval_;

        //- Steps since the last line
        label stepsSinceLine_;

        //- Slump test: the time the mould lifts [s] (<0: not a slump test),
        //  and the height then [m] (<0: not yet reached; kept for restarts)
        scalar slumpFrom_;
        scalar initialHeight_;

        //- Run-out: the mass fraction whose radius is written (<0: none)
        scalar runOut_;

        //- The radius whose profile height is written [m] (<0: none)
        scalar flankRadius_;

        //- The radii of the upper slope's chord [m] (x < 0: none)
        Vector2D<scalar> upperSlope_;

        //- Output file (master only)
        autoPtr<OFstream> filePtr_;


    // Private Member Functions

        //- Check the coefficients; FatalIOError naming file and keyword
        void checkCoeffs() const;

        //- Mean surface height of each ring [m], summed over processors;
        //  also the particle count and the largest diameter
        scalarList profile(label& nParticles, scalar& dMax) const;

        //- Height, base radius and angle from a profile
        pileShape shape
        (
            const scalarList& h,
            const label nParticles,
            const scalar dMax
        ) const;

        //- The radius within which the fraction runOut_ of the mass of
        //  the counted particles lies [m], over all processors
        scalar runOutRadius() const;

        //- The profile's height at radius r, linear between the ring
        //  centres either side [m]
        scalar heightAt(const scalarList& h, const scalar r) const;

        //- The angle of the profile's chord between upperSlope_'s radii
        //  [deg]
        scalar upperSlopeAngle(const scalarList& h) const;

        //- Open the file and write its header
        void openFile();


protected:

    //- Write the profile at write times
    virtual void write();


public:

    //- Runtime type information
    TypeName("pileProfile");


    // Constructors

        //- Construct from dictionary
        PileProfile
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy
        PileProfile(const PileProfile<CloudType>& pp);

        //- Construct and return a clone
        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new PileProfile<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~PileProfile() = default;


    // Member Functions

        //- Record the pile's shape after the cloud has evolved
        virtual void postEvolve();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "PileProfile.C"
#endif

#endif

// ************************************************************************* //
