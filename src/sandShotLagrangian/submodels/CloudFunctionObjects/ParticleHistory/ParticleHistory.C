/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "ParticleHistory.H"
#include "Pstream.H"
#include "startTimeFile.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::ParticleHistory<CloudType>::openFile()
{
    if (!Pstream::master() || filePtr_.valid())
    {
        return;
    }

    filePtr_ = startTimeFile(*this, "particleHistory.dat", 12);
    OFstream& os = filePtr_();
    os  << "# particleHistory of cloud " << this->owner().name() << nl
        << "# time origProc origId d x y z Ux Uy Uz omegax omegay omegaz"
        << nl;
}


template<class CloudType>
void Foam::ParticleHistory<CloudType>::write()
{}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::ParticleHistory<CloudType>::ParticleHistory
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
    maxParticles_
    (
        this->coeffDict().template getOrDefault<label>("maxParticles", 100)
    ),
    interval_
    (
        max(this->coeffDict().template getOrDefault<label>("interval", 1), 1)
    ),
    stepCount_(0),
    filePtr_()
{}


template<class CloudType>
Foam::ParticleHistory<CloudType>::ParticleHistory
(
    const ParticleHistory<CloudType>& ph
)
:
    CloudFunctionObject<CloudType>(ph),
    maxParticles_(ph.maxParticles_),
    interval_(ph.interval_),
    stepCount_(ph.stepCount_),
    filePtr_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::ParticleHistory<CloudType>::postEvolve()
{
    if (stepCount_++ % interval_ == 0)
    {
        // Rows of (origProc origId d x y z Ux Uy Uz wx wy wz)
        List<DynamicList<scalar>> rows(Pstream::nProcs());
        DynamicList<scalar>& local = rows[Pstream::myProcNo()];
        // At its size: grown by doubling, the rows of 1e5 particles took
        // 25 MB at the peak, not 9.6
        local.reserve(12*this->owner().size());

        for (const typename CloudType::parcelType& p : this->owner())
        {
            if (p.origId() < maxParticles_)
            {
                local.append(p.origProc());
                local.append(p.origId());
                local.append(p.d());
                const vector x(p.position());
                const vector w(p.omega());
                for (direction c = 0; c < 3; ++c) local.append(x[c]);
                for (direction c = 0; c < 3; ++c) local.append(p.U()[c]);
                for (direction c = 0; c < 3; ++c) local.append(w[c]);
            }
        }

        Pstream::gatherList(rows);

        if (Pstream::master())
        {
            openFile();
            OFstream& os = filePtr_();

            // Sorted by (origProc, origId) so that lines are comparable
            label nRows = 0;
            for (const DynamicList<scalar>& r : rows)
            {
                nRows += r.size()/12;
            }
            DynamicList<labelPair> keys(nRows);
            DynamicList<const scalar*> starts(nRows);
            for (const DynamicList<scalar>& r : rows)
            {
                for (label i = 0; i + 12 <= r.size(); i += 12)
                {
                    keys.append(labelPair(label(r[i]), label(r[i + 1])));
                    starts.append(&r[i]);
                }
            }
            labelList order(keys.size());
            forAll(order, i) order[i] = i;
            std::sort
            (
                order.begin(),
                order.end(),
                [&keys](label a, label b)
                {
                    return
                        keys[a].first() < keys[b].first()
                     || (
                            keys[a].first() == keys[b].first()
                         && keys[a].second() < keys[b].second()
                        );
                }
            );

            for (const label i : order)
            {
                const scalar* s = starts[i];
                os  << this->owner().time().value() << ' '
                    << label(s[0]) << ' ' << label(s[1]);
                for (label c = 2; c < 12; ++c)
                {
                    os  << ' ' << s[c];
                }
                os  << nl;
            }
            os.flush();
        }
    }

    CloudFunctionObject<CloudType>::postEvolve();
}


// ************************************************************************* //
