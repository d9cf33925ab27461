/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::SandShotCloud

Description
    The sand cloud of sandShotFoam: OpenFOAM's colliding cloud, whose motion
    is handed to the fast collision engine (greenSandFast) when that is the
    selected collision model. Any other collision model (pairCollision with
    greenSandPair and greenSandWall, none) runs as in CollidingCloud, so the
    cases do not depend on which engine is selected. Its log lines (info)
    come from one walk of the parcels, which also keeps their mass for the
    solver's report.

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
    // Private data

        //- The mass summed by info() and the time step and parcel count
        //  it was summed at
        scalar infoMass_;
        label infoTimeIndex_;
        label infoParcels_;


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
            CloudType(cloudName, rho, U, mu, g, readFields),
            infoMass_(0),
            infoTimeIndex_(-1),
            infoParcels_(-1)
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
                if (isA<GreenSandFast<CloudType>>(this->collision()))
                {
                    // The engine advances every parcel over the whole step,
                    // the new ones included. InjectionModel::inject would
                    // first track each new parcel from its injection time
                    // to the step's end (OpenFOAM's Euler step, without its
                    // contacts, and stopped at a processor face, so that a
                    // parallel run started another state than the serial
                    // one): as the leapfrog's half kick its move is none,
                    // a new parcel's force being zero
                    td.part() = parcelType::trackingData::tpVelocityHalfStep;
                }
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

        //- The cloud's lines of the log, as KinematicCloud::info and
        //  CollidingCloud::info print them every step, from one walk of
        //  the parcels instead of five (momentum, kinetic energy, particles
        //  per parcel, mass, rotational energy: each a walk of the linked
        //  list; KinematicCloud::info took 4.1 % of a 2 mm chamber shot's
        //  samples, this 1.3 %). The same sums in the same order, so the
        //  same digits
        void info()
        {
            vector linearMomentum(Zero);
            scalar linearKineticEnergy = 0;
            scalar particles = 0;
            scalar mass = 0;
            scalar rotationalKineticEnergy = 0;
            for (const parcelType& p : *this)
            {
                linearMomentum += p.nParticle()*p.mass()*p.U();
                linearKineticEnergy +=
                    p.nParticle()*0.5*p.mass()*(p.U() & p.U());
                particles += p.nParticle();
                mass += p.nParticle()*p.mass();
                rotationalKineticEnergy +=
                    p.nParticle()*0.5*p.momentOfInertia()
                   *(p.omega() & p.omega());
            }
            infoMass_ = mass;
            infoTimeIndex_ = this->db().time().timeIndex();
            infoParcels_ = this->size();

            // In pairs: a vector2D's sum is one of MPI's allreduces, a
            // vector's or a label's a gather and a scatter
            label nTotParcel = this->size();
            if (Pstream::parRun())
            {
                vector2D sums[4] =
                {
                    {linearMomentum.x(), linearMomentum.y()},
                    {linearMomentum.z(), scalar(nTotParcel)},
                    {linearKineticEnergy, particles},
                    {mass, rotationalKineticEnergy}
                };
                for (vector2D& pair : sums)
                {
                    reduce(pair, sumOp<vector2D>());
                }
                linearMomentum =
                    vector(sums[0].x(), sums[0].y(), sums[1].x());
                nTotParcel = label(sums[1].y());
                linearKineticEnergy = sums[2].x();
                particles = sums[2].y();
                mass = sums[3].x();
                rotationalKineticEnergy = sums[3].y();
            }

            Info<< "Cloud: " << this->name() << nl
                << "    Current number of parcels       = " << nTotParcel << nl
                << "    Current mass in system          = " << mass << nl
                << "    Linear momentum                 = " << linearMomentum
                << nl
                << "   |Linear momentum|                = "
                << mag(linearMomentum) << nl
                << "    Linear kinetic energy           = "
                << linearKineticEnergy << nl
                << "    Average particle per parcel     = "
                << (nTotParcel ? particles/nTotParcel : 0) << nl;

            this->injectors().info(Info);
            this->surfaceFilm().info(Info);
            this->patchInteraction().info(Info);

            Info<< "    Rotational kinetic energy       = "
                << rotationalKineticEnergy << nl;
        }

        //- This processor's sand mass, as KinematicCloud::massInSystem:
        //  the sum info() took this step while the parcels are as many
        //  (the solver's report asks after evolve, a walk saved), else a
        //  walk of its own
        scalar massInSystem() const
        {
            if
            (
                infoTimeIndex_ == this->db().time().timeIndex()
             && infoParcels_ == this->size()
            )
            {
                return infoMass_;
            }
            return CloudType::massInSystem();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
