/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    contactLaw::contactBatch, contactLaw::greenSandContactBatch

Description
    greenSandContact (the one statement of the law) for a block of touching
    particle pairs at once, laid out one array per component, so that the
    compiler evaluates four or eight contacts in one vector instruction. A
    contact's law is a chain of dependent square roots and divisions
    (distance, normal, sqrt(R* delta), sqrt(m* sqrt(R* delta)), the history's
    rescaling, the spin's magnitude): one at a time the core waits on each;
    side by side it does not.

    The law is not restated here: each contact's geometry is
    touchingPairGeometry (pairGeometry's) and its forces are
    greenSandContactTouching (greenSandContact's), whose parts
    (hertzNormal, constantCohesion, mindlinTangential, constantTorqueRolling)
    are written branch-free, with a safe operand for every division and
    root, as all lanes are evaluated (OpenFOAM traps floating-point
    exceptions). This file holds only the block's layout and the loop. The
    unit tests hold the two paths to the same results
    (validation/unit/contactBatchTest.C, GreenSandContactBatch.*).

    The caller gives only touching pairs (0 < |r_i - r_j| < R_i + R_j); it
    clears the history of the others, as greenSandContact does.

\*---------------------------------------------------------------------------*/

#ifndef contactLaw_greenSandContactBatch_H
#define contactLaw_greenSandContactBatch_H

#include "greenSandContact.H"

namespace contactLaw
{

//- A block of up to Size contacts: the pair's state in, the forces out
template<int Size>
struct contactBatch
{
    // In: r_i - r_j, v_i - v_j, the spins, the radii, the pair constants
    double rx[Size], ry[Size], rz[Size];
    double vx[Size], vy[Size], vz[Size];
    double wix[Size], wiy[Size], wiz[Size];
    double wjx[Size], wjy[Size], wjz[Size];
    double radiusI[Size], radiusJ[Size];
    double effectiveRadius[Size], effectiveMass[Size];
    double minRadius[Size], inverseInertiaSum[Size];

    // In and out: the tangential history
    double hx[Size], hy[Size], hz[Size];

    // Out: force on i, torques on i and j, overlap over the smaller radius
    double fx[Size], fy[Size], fz[Size];
    double tix[Size], tiy[Size], tiz[Size];
    double tjx[Size], tjy[Size], tjz[Size];
    double overlapRatio[Size];

    //- Contact c: r_i - r_j, v_i - v_j, the spins, the radii, the pair's
    //  constants and its tangential history
    void set
    (
        const int c,
        const vec3& r,
        const vec3& v,
        const vec3& wi,
        const vec3& wj,
        const double Ri,
        const double Rj,
        const pairConstants& k,
        const vec3& history
    )
    {
        rx[c] = r.x; ry[c] = r.y; rz[c] = r.z;
        vx[c] = v.x; vy[c] = v.y; vz[c] = v.z;
        wix[c] = wi.x; wiy[c] = wi.y; wiz[c] = wi.z;
        wjx[c] = wj.x; wjy[c] = wj.y; wjz[c] = wj.z;
        radiusI[c] = Ri;
        radiusJ[c] = Rj;
        effectiveRadius[c] = k.effectiveRadius;
        effectiveMass[c] = k.effectiveMass;
        minRadius[c] = k.minRadius;
        inverseInertiaSum[c] = k.inverseInertiaSum;
        hx[c] = history.x; hy[c] = history.y; hz[c] = history.z;
    }

    // Contact c's results
    vec3 history(const int c) const { return vec3(hx[c], hy[c], hz[c]); }
    vec3 forceOnI(const int c) const { return vec3(fx[c], fy[c], fz[c]); }
    vec3 torqueOnI(const int c) const
    {
        return vec3(tix[c], tiy[c], tiz[c]);
    }
    vec3 torqueOnJ(const int c) const
    {
        return vec3(tjx[c], tjy[c], tjz[c]);
    }
};


//- The law for the first m contacts of the block
template<int Size>
inline void greenSandContactBatch
(
    contactBatch<Size>& b,
    const contactParameters& p,
    const double dt,
    const int m
)
{
    #pragma GCC ivdep
    for (int c = 0; c < m; ++c)
    {
        const vec3 rij(b.rx[c], b.ry[c], b.rz[c]);
        pairConstants k;
        k.effectiveRadius = b.effectiveRadius[c];
        k.effectiveMass = b.effectiveMass[c];
        k.minRadius = b.minRadius[c];
        k.inverseInertiaSum = b.inverseInertiaSum[c];
        const contactGeometry g = touchingPairGeometry
        (
            rij, std::sqrt(dot(rij, rij)), vec3(b.vx[c], b.vy[c], b.vz[c]),
            vec3(b.wix[c], b.wiy[c], b.wiz[c]),
            vec3(b.wjx[c], b.wjy[c], b.wjz[c]),
            b.radiusI[c], b.radiusJ[c], k
        );

        vec3 xi(b.hx[c], b.hy[c], b.hz[c]);
        const contactForces f = greenSandContactTouching(g, p, xi, dt);

        b.hx[c] = xi.x; b.hy[c] = xi.y; b.hz[c] = xi.z;
        b.fx[c] = f.forceOnI.x; b.fy[c] = f.forceOnI.y; b.fz[c] = f.forceOnI.z;
        b.tix[c] = f.torqueOnI.x;
        b.tiy[c] = f.torqueOnI.y;
        b.tiz[c] = f.torqueOnI.z;
        b.tjx[c] = f.torqueOnJ.x;
        b.tjy[c] = f.torqueOnJ.y;
        b.tjz[c] = f.torqueOnJ.z;
        b.overlapRatio[c] = g.overlap/k.minRadius;
    }
}

} // End namespace contactLaw

#endif
