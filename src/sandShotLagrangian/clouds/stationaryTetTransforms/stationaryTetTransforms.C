/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "stationaryTetTransforms.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::stationaryTetTransforms::stationaryTetTransforms
(
    const polyMesh& mesh,
    const bool enabled
)
:
    mesh_(mesh),
    enabled_(enabled),
    slots_(nullptr, std::free),
    nSegments_(0),
    nWithinTet_(0)
{
    reset();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::stationaryTetTransforms::reset()
{
    if (!enabled_)
    {
        return;
    }

    // A face of n points has n - 2 triangles (tetIndices: tetPt 1 to
    // n - 2) on each side it has a cell
    const faceList& faces = mesh_.faces();
    ownerStart_.setSize(mesh_.nFaces());
    neighbourStart_.setSize(mesh_.nFaces(), -1);

    label n = 0;
    forAll(faces, facei)
    {
        const label nTris = max(faces[facei].size() - 2, 0);
        ownerStart_[facei] = n;
        n += nTris;
        if (facei < mesh_.nInternalFaces())
        {
            neighbourStart_[facei] = n;
            n += nTris;
        }
    }

    // Zeroed pages the system maps only as they are written
    slots_.reset
    (
        static_cast<scalar*>
        (
            std::calloc(size_t(max(n, 1))*slotSize, sizeof(scalar))
        )
    );
    if (!slots_)
    {
        FatalErrorInFunction
            << "Cannot allocate the reverse transforms of " << n
            << " tets" << exit(FatalError);
    }
}


// ************************************************************************* //
