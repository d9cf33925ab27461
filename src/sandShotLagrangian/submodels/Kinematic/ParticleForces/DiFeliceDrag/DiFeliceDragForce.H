/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
-------------------------------------------------------------------------------
Class
    Foam::DiFeliceDragForce

Group
    grpLagrangianIntermediateForceSubModels

Description
    Di Felice drag for solid spheres in a suspension (dense drag with a
    voidage function whose exponent depends on the Reynolds number):

        F = 0.5 rho_c C_d (pi d^2/4) |u_r| u_r alpha_c^(2 - chi)

        C_d = (0.63 + 4.8/sqrt(Re_s))^2               (Dallavalle)

        chi = 3.7 - 0.65 exp(-(1.5 - log10(Re_s))^2/2)

        Re_s = alpha_c rho_c |u_r| d/mu_c

    with u_r = U_c - U the interstitial slip velocity, alpha_c the carrier
    volume fraction and Re_s the Reynolds number of the superficial slip
    alpha_c u_r. The force is the drag on the isolated sphere at the
    superficial slip, alpha_c^2 |u_r| u_r, times the voidage function
    alpha_c^(-chi). At alpha_c = 1 it is the single-sphere drag with the
    Dallavalle coefficient.

    Source: R. Di Felice, "The voidage function for fluid-particle
    interaction systems", Int. J. Multiphase Flow 20 (1994) 153-159
    (C_d after J.M. Dallavalle, Micromeritics, Pitman, 1948).

    Convention, compared with OpenFOAM's WenYuDrag: the same Reynolds
    number (Re_s = alpha_c Re, Re of the interstitial slip from the parcel),
    the same slip velocity and the same implicit form (Sp only, Su = 0).
    WenYuDrag is this expression with the fixed exponent chi = 4.65, the
    Richardson-Zaki n: it is the total interaction force with the
    suspension's buoyancy included. Di Felice's chi (3.7 at low and high
    Re) is n - 1: the drag alone, meant to be applied together with the
    pressure-gradient force on the particles. With only drag and gravity
    (gravity in OpenFOAM is buoyant in the fluid density, 1 - rho_c/rho_p),
    DiFeliceDrag therefore gives alpha_c times the force of the WenYu form
    at alpha_c < 1; both agree at alpha_c = 1.

Usage
    The carrier volume fraction field is looked up on the mesh by the name
    given as alphac; the solver must have registered it before the cloud
    (sandShotFoam's is "alphac", DPMFoam's "alpha.air").
    \verbatim
    particleForces
    {
        DiFeliceDrag
        {
            alphac      alphac;     // carrier volume fraction field
        }
        gravity;
    }
    \endverbatim

SourceFiles
    DiFeliceDragForce.C

\*---------------------------------------------------------------------------*/

#ifndef DiFeliceDragForce_H
#define DiFeliceDragForce_H

#include "ParticleForce.H"
#include "volFieldsFwd.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class DiFeliceDragForce Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class DiFeliceDragForce
:
    public ParticleForce<CloudType>
{
    // Private Data

        //- Reference to the carrier volume fraction field
        const volScalarField& alphac_;


    // Private Member Functions

        //- Dallavalle drag coefficient multiplied by Reynolds number,
        //  (0.63 sqrt(Re) + 4.8)^2: finite as Re -> 0
        static scalar CdRe(const scalar Re);

        //- Di Felice voidage exponent chi(Re)
        static scalar chi(const scalar Re);


public:

    //- Runtime type information
    TypeName("DiFeliceDrag");


    // Constructors

        //- Construct from mesh
        DiFeliceDragForce
        (
            CloudType& owner,
            const fvMesh& mesh,
            const dictionary& dict
        );

        //- Construct copy
        DiFeliceDragForce(const DiFeliceDragForce<CloudType>& df);

        //- Construct and return a clone
        virtual autoPtr<ParticleForce<CloudType>> clone() const
        {
            return autoPtr<ParticleForce<CloudType>>
            (
                new DiFeliceDragForce<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~DiFeliceDragForce() = default;


    // Member Functions

        // Evaluation

            //- Calculate the coupled force
            virtual forceSuSp calcCoupled
            (
                const typename CloudType::parcelType& p,
                const typename CloudType::parcelType::trackingData& td,
                const scalar dt,
                const scalar mass,
                const scalar Re,
                const scalar muc
            ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "DiFeliceDragForce.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
