/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Description
    Reductions over the ranks that take one MPI_Allreduce each.

    OpenFOAM v1912 sends only a scalar's sum and min, and a vector2D's sum,
    to MPI's allreduce (PstreamReduceOps.H); every other reduce (a max, a
    label's sum, a bool's and/or, a vector's sum) is a gather up a tree of
    the ranks and a scatter down it: twice the allreduce's log2(N) message
    hops, one after the other. The engine takes one at every sub-step and
    the shot's models some forty a step. These give the same values: a max
    is the min of the negatives, and counts below 2^53 are exact as
    scalars.

\*---------------------------------------------------------------------------*/

#ifndef rankReductions_H
#define rankReductions_H

#include "PstreamReduceOps.H"
#include "vector2D.H"

namespace Foam
{
namespace rankReductions
{

//- The largest over the ranks
inline scalar max(const scalar value)
{
    scalar leastNegative = -value;
    reduce(leastNegative, minOp<scalar>());
    return -leastNegative;
}

//- Whether any rank has it
inline bool any(const bool value)
{
    scalar none = value ? 0 : 1;
    reduce(none, minOp<scalar>());
    return none == 0;
}

//- Whether every rank has it
inline bool all(const bool value)
{
    scalar every = value ? 1 : 0;
    reduce(every, minOp<scalar>());
    return every > 0;
}

//- Two counts summed over the ranks in one reduction
inline void sum(label& a, label& b)
{
    vector2D both(a, b);
    reduce(both, sumOp<vector2D>());
    a = label(both.x());
    b = label(both.y());
}

//- A count summed over the ranks
inline label sum(const label value)
{
    scalar total = value;
    reduce(total, sumOp<scalar>());
    return label(total);
}

} // End namespace rankReductions
} // End namespace Foam

#endif

// ************************************************************************* //
