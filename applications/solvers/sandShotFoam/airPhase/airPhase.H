/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::airPhase

Description
    The air of the sand shot: incompressible, with the continuous-phase
    volume fraction alpha_c = max(1 - theta, alphacMin) of the sand cloud,
    coupled both ways to the cloud through OpenFOAM's cloud momentum source
    (the cloud's SU, semi-implicit when the cloud's sourceTerms say so). It
    holds the air's fields; the solver solves them with PIMPLE as OpenFOAM's
    DPMFoam does (UEqn.H, pEqn.H).

    theta, the particle volume fraction of each cell, is smoothed by
    implicit diffusion over a length l (solve theta_s - l^2 lap(theta_s) =
    theta with zero-flux walls; it conserves the sand volume and spreads a
    particle over ~l; Sun & Xiao, Int. J. Multiphase Flow 72 (2015) 233)
    so that cells near the particle size still give a usable field.

    Sand that enters the chamber displaces its volume of air: the old-time
    alpha_c is the last step's, so d(alpha_c)/dt in the continuity pushes
    that air out through the vents. The shot's injection hands over the
    part of its next layer that has already crossed the slot plane
    (ShotSlotInjection::addPendingVolume), so that theta grows as the sand
    flows in instead of by a whole layer at once (which would send a
    pressure spike through the chamber at each layer). The sand present
    at alpha_c's first correction in the time loop (a bed injected in
    place, a restart's particles) is its initial state and displaces
    nothing.

    system/controlDict's sandStepsPerAirStep N (default 1) solves the air
    at every N-th time step only, over N deltaT: the cloud's momentum
    sources of the N steps are summed (keepSandSources) and alpha_c is
    corrected at the air's steps, so that the air gets all the sand's
    momentum and displacement; in between, the drag reads the last
    solve's air. The chamber's pressure answers to the air's step (the
    spikes above), so its cases keep 1 (run/disamatic/README.md).

    A coupled run stops with an error naming system/controlDict's
    maxCourant (default 5; the chamber runs below 0.5) when the air's
    Courant number exceeds it: the air is then diverging, and the written
    times are kept.

    With the cloud's "coupled false" the air is not solved: it stays as
    read (at rest for the DEM-only sand shot) and the particles feel it
    one way; the fields p, phi and the turbulence model are then not read.

    constant/transportProperties:
    \verbatim
    transportModel       Newtonian;
    rhoInf               1.2;      // kg/m^3
    nu                   1.5e-05;  // m^2/s
    alphacMin            0.36;     // floor on alpha_c (coupled runs)
    thetaSmoothingLength 0.004;    // m, 0 = cell values (coupled runs)
    \endverbatim

SourceFiles
    airPhase.C

\*---------------------------------------------------------------------------*/

#ifndef airPhase_H
#define airPhase_H

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "pimpleControl.H"
#include "basicKinematicCollidingCloud.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class airPhase Declaration
\*---------------------------------------------------------------------------*/

class airPhase
{
public:

    typedef PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>
        turbulenceModelType;


private:

    // Private data

        fvMesh& mesh_;

        //- constant/transportProperties (read, not registered: the
        //  transport model registers its own copy)
        IOdictionary properties_;

        dimensionedScalar rhoInf_;

        dimensionedScalar nu_;

        //- Air velocity (interstitial)
        volVectorField U_;

        //- Air density and dynamic viscosity, the fields the cloud reads
        volScalarField rho_;
        volScalarField mu_;

        //- Continuous-phase volume fraction; 0/alphac is optional: its
        //  boundary conditions say what is outside an inlet (fixedValue 1
        //  at a distributor fed from an air plenum), zeroGradient otherwise
        autoPtr<volScalarField> alphac_;

        scalar alphacMin_;

        scalar thetaSmoothingLength_;

        //- The air's Courant number above which the run stops as diverging
        //  (system/controlDict maxCourant, default 5)
        scalar maxCourant_;

        //- The sand's steps (system/controlDict deltaT) to one step of the
        //  air (system/controlDict sandStepsPerAirStep, default 1): the air
        //  at its own Courant number where the sand's injection needs
        //  shorter steps
        label sandStepsPerAirStep_;

        bool coupled_;

        //- alpha_c has been corrected in the time loop: the sand of its
        //  first correction there is the run's initial state
        bool alphacStarted_;

        //- The sand's momentum sources (the cloud's UTrans, UCoeff) of the
        //  steps since the air was last solved
        vectorField UTransKept_;
        scalarField UCoeffKept_;

        // Coupled air flow (created by couple())

            autoPtr<pimpleControl> pimple_;
            autoPtr<volScalarField> p_;
            autoPtr<surfaceScalarField> phi_;
            autoPtr<surfaceScalarField> alphacf_;
            autoPtr<surfaceScalarField> alphaPhi_;
            autoPtr<singlePhaseTransportModel> transport_;
            autoPtr<turbulenceModelType> turbulence_;
            label pRefCell_;
            scalar pRefValue_;

            //- fvc::reconstruct's face-normal weights and the inverse of
            //  their cell sums: the mesh does not move, so they are built
            //  once instead of at every call (four calls a time step)
            autoPtr<surfaceVectorField> SfHat_;
            autoPtr<volTensorField> reconstructInverse_;


    // Private Member Functions

        //- Non-negative entry of transportProperties, FatalIOError otherwise
        scalar readNonNegative(const word& key, const scalar deflt) const;

        //- Particle volume fraction of the cloud and (entering) of the
        //  sand entering through the slot, smoothed
        tmp<volScalarField> theta
        (
            const basicKinematicCollidingCloud& cloud,
            const bool entering = true
        ) const;



public:

    // Constructors

        //- Read transportProperties and U; create rho, mu and alphac
        explicit airPhase(fvMesh& mesh);


    // Member Functions

        //- Create (coupled) or skip (uncoupled) the air-flow fields
        void couple(const bool coupled);

        bool coupled() const
        {
            return coupled_;
        }

        volVectorField& U()
        {
            return U_;
        }

        const volScalarField& rho() const
        {
            return rho_;
        }

        const volScalarField& mu() const
        {
            return mu_;
        }

        const volScalarField& alphac() const
        {
            return alphac_();
        }

        scalar rhoInf() const
        {
            return rhoInf_.value();
        }

        //- alpha_c from the cloud's particle volume fraction
        void correctAlphac(const basicKinematicCollidingCloud& cloud);

        label sandStepsPerAirStep() const
        {
            return sandStepsPerAirStep_;
        }

        //- Whether the air is solved at this time step: at every
        //  sandStepsPerAirStep-th step from the run's start (always when
        //  not coupled: alpha_c is then corrected at every step)
        bool solvesThisStep() const;

        //- After the cloud's step: keep its momentum sources on a step the
        //  air is not solved at, or add those kept to the cloud's on a step
        //  it is, so that the air's step gets the momentum of all the
        //  sand's steps it spans (its sources divided by the air's step)
        void keepSandSources(basicKinematicCollidingCloud& cloud);

        //- The viscosity the cloud's drag reads, from the transport model
        void correctViscosity();

        //- fvc::reconstruct(ssf) with the cached mesh weights: the same
        //  arithmetic, so the same digits
        tmp<volVectorField> reconstruct
        (
            const tmp<surfaceScalarField>& tssf
        ) const;


        // The coupled air flow (coupled runs only), solved by the
        // solver's UEqn.H and pEqn.H

            pimpleControl& pimple()
            {
                return pimple_();
            }

            volScalarField& p()
            {
                return p_();
            }

            surfaceScalarField& phi()
            {
                return phi_();
            }

            const surfaceScalarField& alphacf() const
            {
                return alphacf_();
            }

            surfaceScalarField& alphaPhi()
            {
                return alphaPhi_();
            }

            turbulenceModelType& turbulence()
            {
                return turbulence_();
            }

            label pRefCell() const
            {
                return pRefCell_;
            }

            scalar pRefValue() const
            {
                return pRefValue_;
            }

        //- Air mass flow [kg/s] out of each patch (coupled runs)
        scalarField patchMassFlow() const;

        //- Volume-averaged gauge pressure [Pa] (coupled runs)
        scalar meanPressure() const;

        //- Largest gauge pressure [Pa] in the chamber (coupled runs)
        scalar maxGaugePressure() const;

        //- The air's volume flux alpha_c phi [m^3/s] (coupled runs)
        const surfaceScalarField& alphaPhi() const
        {
            return alphaPhi_();
        }

        //- Largest Courant number of the air over its own step
        //  (sandStepsPerAirStep times deltaT; coupled runs)
        scalar CourantNumber() const;

        //- Stop the run, naming system/controlDict's maxCourant, when the
        //  air's Courant number exceeds it: the air is diverging (a run
        //  that blew up would otherwise end in a floating-point exception)
        void checkCourant() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
