/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::stationaryTetTransforms

Description
    The reverse transform of each tet of a static mesh (OpenFOAM's particle::
    stationaryTetReverseTransform: the determinant and the barycentric
    tensor), kept once worked out, for the fast engine's one tracking a
    fluid step (sandShotCloudTracking.H).

    OpenFOAM's trackToFace works the transform out again from the mesh at
    every call, with the parcel's position, which it does not use: most of
    the 14 % of the flowing column's samples that trackToFace took (perf,
    2026-12-23; the whole tracking 5.4 % with the transforms kept,
    2026-12-24). Most parcels end a
    fluid step in the tet they began it in; for them the kept transform
    gives the same coordinates to the bit.

    A tet is a (cell, face of the cell, triangle of the face): its slot is
    the first of the face's triangles on that side of it, plus the
    triangle's index. The slots are zero until a parcel's tet is met, in
    memory the system maps only when touched (calloc), so a mesh the sand
    has not reached costs its two face-wise offsets (2 labels a face)
    only; a worked-out slot holds 13 scalars (104 bytes).

    A moving mesh has no fixed transform: the tracking then is OpenFOAM's,
    as it is when the transforms are not kept (keepTetTransforms false in
    greenSandFastCoeffs: the check that both give the same bits).

SourceFiles
    stationaryTetTransforms.C

\*---------------------------------------------------------------------------*/

#ifndef stationaryTetTransforms_H
#define stationaryTetTransforms_H

#include "polyMesh.H"
#include "barycentricTensor.H"

#include <cstdint>
#include <cstdlib>
#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class stationaryTetTransforms
{
public:

    //- Scalars a slot: the determinant, then the tensor's 12 components
    static constexpr label slotSize = 1 + barycentricTensor::nComponents;

    //- The tensor's components
    static constexpr direction nTensorComponents =
        barycentricTensor::nComponents;


private:

    // Private Data

        const polyMesh& mesh_;

        //- Whether the transforms are kept
        const bool enabled_;

        //- The first slot of each face's triangles in its owner cell, and
        //  in its neighbour cell (internal faces)
        labelList ownerStart_, neighbourStart_;

        //- The slots: zero until worked out
        std::unique_ptr<scalar[], void(*)(void*)> slots_;

        //- Segments tracked, and of them within their tet from the kept
        //  transform (the log's count at write times)
        uint64_t nSegments_, nWithinTet_;


public:

    // Constructors

        //- The slots of the mesh's tets, none worked out; none at all
        //  unless enabled
        stationaryTetTransforms(const polyMesh& mesh, const bool enabled);

        //- No copy
        stationaryTetTransforms(const stationaryTetTransforms&) = delete;
        void operator=(const stationaryTetTransforms&) = delete;


    // Member Functions

        //- Whether the transforms are kept and hold: the mesh does not
        //  move
        bool valid() const
        {
            return enabled_ && !mesh_.moving();
        }

        //- The slot of a parcel's tet
        scalar* slot
        (
            const label celli,
            const label tetFacei,
            const label tetPti
        ) const
        {
            const label start =
                mesh_.faceOwner()[tetFacei] == celli
              ? ownerStart_[tetFacei]
              : neighbourStart_[tetFacei];

            // In size_t: 13 scalars a tet pass a label's range at 165
            // million tets
            return slots_.get() + size_t(slotSize)*size_t(start + tetPti - 1);
        }

        //- Keep a transform in its slot; a determinant that is not
        //  positive and normal is kept as -1 (no fast track in that tet)
        static void store(scalar* s, const scalar detA, const barycentricTensor& T)
        {
            s[0] = std::isnormal(detA) && detA > 0 ? detA : -1;
            for (direction k = 0; k < nTensorComponents; ++k)
            {
                s[1 + k] = T[k];
            }
        }

        //- The kept tensor of a slot
        static barycentricTensor tensor(const scalar* s)
        {
            barycentricTensor T;
            for (direction k = 0; k < nTensorComponents; ++k)
            {
                T[k] = s[1 + k];
            }
            return T;
        }

        //- Count a segment tracked, and whether within its tet
        void count(const bool withinTet)
        {
            ++nSegments_;
            nWithinTet_ += withinTet;
        }

        uint64_t nSegments() const
        {
            return nSegments_;
        }

        uint64_t nWithinTet() const
        {
            return nWithinTet_;
        }

        //- Forget the transforms and number the tets again (after a
        //  change of the mesh's topology)
        void reset();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
