/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::GreenSandPair

Group
    grpLagrangianIntermediateCollisionPairSubModels

Description
    Particle-particle contacts of the green-sand contact law (Hertz-Mindlin
    with non-linear damping, Coulomb cap, constant JKR cohesion,
    constant-torque rolling resistance), evaluated by the pure kernel
    contactLaw::greenSandContact. The tangential overlap is kept in the
    parcels' pair collision records (both parcels, opposite signs, so that
    the history survives processor boundaries as for the stock models).

    frictionLoad is the load of the Coulomb cap and of the rolling torque:
    adhesive (the default), F_Hertz + F_c = |F_n + 2 F_c|, the cohesion
    adding to the strength of the contact as in adhesive contact mechanics
    (Thornton 1991, Marshall 2009; contactLaw/frictionLoad), or net, |F_n|,
    the literal reading of the study's law.

    The particle material (youngsModulus, poissonsRatio) is read from the
    cloud's constantProperties, next to rho0.

    Collision sub-steps: the Rayleigh time t_R of the smallest particle
    (contactLaw::rayleighTime) bounds the sub-step deltaT/nSubCycles. With
    nSubCycles given, a sub-step above rayleighTimeFraction*t_R stops the
    run naming both numbers; without it, nSubCycles is chosen so that the
    sub-step is at most rayleighTimeFraction*t_R.

    Checked: rho0 in constantProperties must be positive (when read);
    under pairCollision no particle may be wider than the collision
    model's maxInteractionDistance (each fluid step; greenSandFast checks
    it in its own walk of the parcels).

Usage
    \verbatim
    pairModel greenSandPair;

    greenSandPairCoeffs
    {
        restitution          0.3;     // e, (0, 1]
        staticFriction       0.6;     // mu_s,p-p
        rollingResistance    0.1;     // mu_r,p-p
        cohesionEnergy       0.05;    // W [J/m^2]
        rollingSpin          relative; // optional: relative | tangential
        frictionLoad         adhesive; // optional: adhesive | net
        rayleighTimeFraction 0.2;     // optional, default 0.2
        overlapWarning       0.05;    // optional: largest delta/R warned
        nSubCycles           20;      // optional, default: from t_R
    }
    \endverbatim

SourceFiles
    GreenSandPair.C

\*---------------------------------------------------------------------------*/

#ifndef GreenSandPair_H
#define GreenSandPair_H

#include "PairModel.H"
#include "contactOverlap.H"
#include "contactCoefficients.H"
#include "rayleighTime.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class GreenSandPair
:
    public PairModel<CloudType>
{
    // Private data

        //- Particle material, from constantProperties
        contactLaw::materialCoefficients particle_;

        //- Effective particle-particle parameters for the kernel
        contactLaw::contactParameters params_;

        //- Largest admissible sub-step as a fraction of the Rayleigh time
        scalar rayleighTimeFraction_;

        //- User-set number of sub-steps (0: chosen from the Rayleigh time)
        label nSubCycles_;

        //- Last reported number of sub-steps
        mutable label reportedSubCycles_;

        //- The cloud's overlap monitor (contactOverlap), each contact added
        contactOverlap& overlap_;


    // Private Member Functions

        //- Stop when a particle is wider than maxInteractionDistance
        void checkInteractionDistance() const;


public:

    //- Runtime type information
    TypeName("greenSandPair");


    // Constructors

        //- Construct from dictionary
        GreenSandPair(const dictionary& dict, CloudType& cloud);


    //- Destructor
    virtual ~GreenSandPair() = default;


    // Member Functions

        //- The effective particle-particle parameters of the kernel
        const contactLaw::contactParameters& parameters() const
        {
            return params_;
        }

        //- The cloud's overlap monitor
        contactOverlap& overlap() const
        {
            return overlap_;
        }

        //- Rayleigh time of one particle
        scalar rayleighTime(const typename CloudType::parcelType& p) const
        {
            return contactLaw::rayleighTime
            (
                0.5*p.d(),
                p.rho(),
                particle_.youngsModulus,
                particle_.poissonsRatio
            );
        }

        //- Smallest Rayleigh time of the particles on all processors
        //  (VGREAT when there are none)
        scalar minRayleighTime() const;

        //- Number of collision sub-steps in this fluid step, given the
        //  smallest Rayleigh time on all processors (the fast engine takes
        //  it in its own walk of the parcels)
        label nSubCycles(const scalar minRayleighTime) const;

        //- Whether the model controls the collision sub-step
        virtual bool controlsTimestep() const;

        //- Number of collision sub-steps in this fluid step
        virtual label nSubCycles() const;

        //- Calculate the pair interaction between parcels
        virtual void evaluatePair
        (
            typename CloudType::parcelType& pA,
            typename CloudType::parcelType& pB
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "GreenSandPair.C"
#endif

#endif

// ************************************************************************* //
