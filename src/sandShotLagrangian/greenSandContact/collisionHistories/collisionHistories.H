/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Namespace
    Foam::collisionHistories

Description
    Where a contact's two histories live in a parcel's collision records
    (OpenFOAM's CollisionRecordList, one vector a record): the tangential
    stretch in the record OpenFOAM's own models use, and the rolling
    spring's torque (rollingModel elasticPlastic) in a second record, so
    that both travel with the parcel between processors and are written
    and read with it (restart from any written time), on both engines.

    - A pair: the rolling record is the pair record keyed by the other
      parcel's origProc + rollingProcOffset (no run has 2^24 processors)
      and its origId.
    - A wall site: the rolling record is the first wall record after the
      tangential one with exactly its relative position (the two are
      written together at every touch; two distinct sites never share a
      position to the last bit). OpenFOAM's matchWallRecord returns the
      first match, the tangential record, and CollisionRecordList::update
      keeps the records' order, so the twin is never taken for a site of
      its own.

\*---------------------------------------------------------------------------*/

#ifndef collisionHistories_H
#define collisionHistories_H

#include "DynamicList.H"
#include "label.H"
#include "vector.H"

#include <type_traits>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace collisionHistories
{

//- The origProc key offset of a pair's rolling record
constexpr label rollingProcOffset = label(1) << 24;


//- Whether a pair record holds a rolling history
inline bool isRollingKey(const label origProcKey)
{
    return origProcKey >= rollingProcOffset;
}


//- The rolling history of the pair with the parcel (origProc, origId),
//  created (zero) if the contact has none
template<class RecordList>
inline vector& pairRolling
(
    RecordList& records,
    const label origProc,
    const label origId
)
{
    return
        records.matchPairRecord
        (
            origProc + rollingProcOffset,
            origId
        ).collisionData();
}


//- The tangential history of the wall site at pRel from the parcel's
//  centre and, with rolling, its rolling history (else nullptr), created
//  (zero) if new; both records are marked accessed and take pRel. The
//  site is found as OpenFOAM's WallCollisionRecord::match finds it: the
//  first record within the cone of half-angle acos(|pRel|/radius)
template<class RecordList>
inline vector& wallHistories
(
    RecordList& records,
    const vector& pRel,
    const scalar radius,
    const bool rolling,
    vector*& rollingHistory
)
{
    rollingHistory = nullptr;
    if (!rolling)
    {
        return records.matchWallRecord(pRel, radius).collisionData();
    }

    // CollisionRecordList gives only a const view of the parcel's own list
    typedef typename std::remove_const
    <
        typename std::remove_reference
        <
            decltype(records.wallRecords())
        >::type
    >::type listType;
    typedef typename listType::value_type recordType;
    listType& list = const_cast<listType&>(records.wallRecords());

    const scalar magPRel = mag(pRel);
    const scalar cosAcceptance = magPRel/radius;
    label t = -1;
    for (label k = 0; k < list.size() && t < 0; ++k)
    {
        const vector& q = list[k].pRel();
        if ((pRel & q)/(mag(q)*magPRel) > cosAcceptance)
        {
            t = k;
        }
    }
    label twin = -1;
    for (label k = t + 1; t >= 0 && k < list.size() && twin < 0; ++k)
    {
        if (list[k].pRel() == list[t].pRel())
        {
            twin = k;
        }
    }

    if (t < 0)
    {
        t = list.size();
        list.append(recordType(true, pRel));
    }
    else
    {
        list[t] = recordType(true, pRel, list[t].collisionData());
    }
    if (twin < 0)
    {
        twin = list.size();
        list.append(recordType(true, pRel));
    }
    else
    {
        list[twin] = recordType(true, pRel, list[twin].collisionData());
    }

    rollingHistory = &list[twin].collisionData();
    return list[t].collisionData();
}

} // End namespace collisionHistories
} // End namespace Foam

#endif
