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
    clears the histories of the others, as greenSandContact does.

\*---------------------------------------------------------------------------*/

#ifndef contactLaw_greenSandContactBatch_H
#define contactLaw_greenSandContactBatch_H

#include "greenSandContact.H"

namespace contactLaw
{

//- The radius and pair constants shared by every contact of a block of
//  particles of one size and mass (the cases' clusters): given once rather
//  than copied into each contact's slot and read back
struct uniformPair
{
    double radius;
    pairConstants k;
};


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

    // In and out: the tangential history and the rolling spring's torque
    // (rollingModel elasticPlastic; unread otherwise)
    double hx[Size], hy[Size], hz[Size];
    double mx[Size], my[Size], mz[Size];

    // Out: force on i, torques on i and j, overlap over the smaller radius
    double fx[Size], fy[Size], fz[Size];
    double tix[Size], tiy[Size], tiz[Size];
    double tjx[Size], tjy[Size], tjz[Size];
    double overlapRatio[Size];

    //- Contact c: r_i - r_j, v_i - v_j, the spins, the radii, the pair's
    //  constants and its histories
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
        const vec3& history,
        const vec3& rollingHistory
    )
    {
        setState(c, r, v, wi, wj, history, rollingHistory);
        radiusI[c] = Ri;
        radiusJ[c] = Rj;
        effectiveRadius[c] = k.effectiveRadius;
        effectiveMass[c] = k.effectiveMass;
        minRadius[c] = k.minRadius;
        inverseInertiaSum[c] = k.inverseInertiaSum;
    }

    //- Contact c without its radii and constants: those of a uniformPair
    void setState
    (
        const int c,
        const vec3& r,
        const vec3& v,
        const vec3& wi,
        const vec3& wj,
        const vec3& history,
        const vec3& rollingHistory
    )
    {
        rx[c] = r.x; ry[c] = r.y; rz[c] = r.z;
        vx[c] = v.x; vy[c] = v.y; vz[c] = v.z;
        wix[c] = wi.x; wiy[c] = wi.y; wiz[c] = wi.z;
        wjx[c] = wj.x; wjy[c] = wj.y; wjz[c] = wj.z;
        hx[c] = history.x; hy[c] = history.y; hz[c] = history.z;
        mx[c] = rollingHistory.x;
        my[c] = rollingHistory.y;
        mz[c] = rollingHistory.z;
    }

    // Contact c's results
    vec3 history(const int c) const { return vec3(hx[c], hy[c], hz[c]); }
    vec3 rollingHistory(const int c) const
    {
        return vec3(mx[c], my[c], mz[c]);
    }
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


//- The law for the first m contacts of the block, the rolling model and
//  whether the pairs share one uniformPair (u) template arguments, so that
//  the loop holds no test
template<bool RollingSpring, bool Uniform, int Size>
inline void greenSandContactBatchLoop
(
    contactBatch<Size>& b,
    const contactParameters& p,
    const double dt,
    const int m,
    const uniformPair& u
)
{
    #pragma GCC ivdep
    for (int c = 0; c < m; ++c)
    {
        const vec3 rij(b.rx[c], b.ry[c], b.rz[c]);
        pairConstants k;
        if (Uniform)
        {
            k = u.k;
        }
        else
        {
            k.effectiveRadius = b.effectiveRadius[c];
            k.effectiveMass = b.effectiveMass[c];
            k.minRadius = b.minRadius[c];
            k.inverseInertiaSum = b.inverseInertiaSum[c];
        }
        const contactGeometry g = touchingPairGeometry
        (
            rij, std::sqrt(dot(rij, rij)), vec3(b.vx[c], b.vy[c], b.vz[c]),
            vec3(b.wix[c], b.wiy[c], b.wiz[c]),
            vec3(b.wjx[c], b.wjy[c], b.wjz[c]),
            Uniform ? u.radius : b.radiusI[c],
            Uniform ? u.radius : b.radiusJ[c],
            k
        );

        vec3 xi(b.hx[c], b.hy[c], b.hz[c]);
        vec3 M(b.mx[c], b.my[c], b.mz[c]);
        const contactForces f =
            greenSandContactTouching<RollingSpring>(g, p, xi, M, dt);

        b.hx[c] = xi.x; b.hy[c] = xi.y; b.hz[c] = xi.z;
        b.mx[c] = M.x; b.my[c] = M.y; b.mz[c] = M.z;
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
    const uniformPair none{};
    if (rollingSpring(p))
    {
        greenSandContactBatchLoop<true, false>(b, p, dt, m, none);
    }
    else
    {
        greenSandContactBatchLoop<false, false>(b, p, dt, m, none);
    }
}


//- The law for the first m contacts of a block set by setState, every pair
//  of radius u.radius and constants u.k
template<int Size>
inline void greenSandContactBatch
(
    contactBatch<Size>& b,
    const contactParameters& p,
    const double dt,
    const int m,
    const uniformPair& u
)
{
    if (rollingSpring(p))
    {
        greenSandContactBatchLoop<true, true>(b, p, dt, m, u);
    }
    else
    {
        greenSandContactBatchLoop<false, true>(b, p, dt, m, u);
    }
}


} // End namespace contactLaw

#endif
