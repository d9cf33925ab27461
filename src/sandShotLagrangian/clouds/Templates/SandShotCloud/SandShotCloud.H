/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
-------------------------------------------------------------------------------
Class
    Foam::SandShotCloud

Description
    The sand cloud of sandShotFoam: OpenFOAM's colliding cloud, whose motion
    is handed to the fast collision engine (greenSandFast) when that is the
    selected collision model. Any other collision model (pairCollision with
    greenSandPair and greenSandWall, none) runs as in CollidingCloud, so the
    cases do not depend on which engine is selected.

\*---------------------------------------------------------------------------*/

#ifndef SandShotCloud_H
#define SandShotCloud_H

#include "GreenSandFast.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class SandShotCloud
:
    public CloudType
{
public:

    typedef typename CloudType::parcelType parcelType;

    //- The cloud type the sub-models are selected for
    typedef CloudType collidingCloudType;


    // Constructors

        //- Construct given carrier fields
        SandShotCloud
        (
            const word& cloudName,
            const volScalarField& rho,
            const volVectorField& U,
            const volScalarField& mu,
            const dimensionedVector& g,
            bool readFields = true
        )
        :
            CloudType(cloudName, rho, U, mu, g, readFields)
        {}

        SandShotCloud(const SandShotCloud&) = delete;
        void operator=(const SandShotCloud&) = delete;


    // Member Functions

        //- Evolve the cloud, with this type as the tracking cloud so that
        //  its motion() is the one called
        void evolve()
        {
            if (this->solution().canEvolve())
            {
                typename parcelType::trackingData td(*this);
                this->solve(*this, td);
            }
        }

        //- Particle motion: the fast engine when selected, else as
        //  CollidingCloud
        template<class TrackCloudType>
        void motion
        (
            TrackCloudType& cloud,
            typename parcelType::trackingData& td
        )
        {
            GreenSandFast<CloudType>* engine =
                dynamic_cast<GreenSandFast<CloudType>*>(&this->collision());

            if (engine)
            {
                engine->advance(cloud, td);
            }
            else
            {
                CloudType::motion(cloud, td);
            }
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
