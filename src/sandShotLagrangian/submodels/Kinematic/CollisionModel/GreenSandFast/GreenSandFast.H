/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::GreenSandFast

Group
    grpLagrangianIntermediateCollisionSubModels

Description
    The fast collision engine: the same green-sand contact law
    (contactLaw::greenSandContact, with the coefficients of greenSandPair and
    greenSandWall) advanced on contiguous per-particle arrays.

    pairCollision tracks every parcel through the mesh at every collision
    sub-step, evaluates each position from barycentric coordinates for every
    pair and searches the parcels' collision records for every pair. Here,
    once per fluid step:
      - the parcels are gathered into arrays (position, velocity, angular
        momentum, force, torque) and the air's force on each is evaluated
        once, frozen over the fluid step (the coupling interval of CFD-DEM
        codes): explicit part and implicit drag coefficient, integrated per
        sub-step by the cloud's own velocity integration scheme;
      - the sub-steps run on the arrays (velocity Verlet as OpenFOAM's
        CollidingCloud: half kick, drift, contact forces, half kick), with a
        Verlet neighbour list on a uniform grid (rebuilt when a particle has
        moved half the skin) that keeps each pair's histories (tangential
        and, with rollingModel elasticPlastic, rolling) in the list itself,
        so no record is searched per pair; the wall faces are binned once
        and each particle keeps its candidate faces from the last rebuild;
        flat and sharp wall sites are classified as OpenFOAM's
        PairCollision does (a face wholly behind a flat site's plane is
        not worked out: its site would be that one's duplicate) and
        evaluated by greenSandWall, which also touches the walls given
        by formula (analyticWalls);
      - the parcels are tracked once through the mesh to their new
        positions (patch interactions, vents and processor transfers as
        before), without the force update KinematicParcel::move makes at
        each face (PositionTrackingCloud).
    On request (partialRebuild true; serial runs without cyclic patches)
    only the moved particles' rows are rebuilt: when a particle has moved
    half the skin (0.4 once some rows were kept), those that have moved a
    fifth of it since their rows were built have their pairs searched
    again, the others keep theirs with their histories; more than a
    quarter of the particles moved rebuilds the whole list. The filling
    shot's jet then costs its own rows, not the packed bed's.
    The neighbour list, its pair histories and constants outlive the fluid
    step while the same particles come back in the same order and none has
    moved half the skin (a rebuild after an injection or an escape takes
    the histories from the old list by origProc and origId). The histories
    go to the parcels' collision records at each write time, so results
    restart from any written time and the two engines share files.
    The momentum given to the air is summed over the sub-steps into the
    parcel's cell at the start of the fluid step.

    Translational cyclic patches are periodic images of the particles near
    them (ghosts that lend their state to contacts). In a parallel run
    (decomposePar, mpirun) the particles within reach of another
    processor's mesh are lent to it as images through Pstream at each
    rebuild and their state at each sub-step, and the wall faces within
    reach are copied once; each processor evaluates the pairs of its own
    particles. A particle that changes processor takes its pairs'
    histories with it, and the list is kept through such crossings: the
    pairs of the particles that stayed are renumbered, the arrivals' rows
    searched (renumberRows; an injection still rebuilds the whole list).
    Cyclic patches in a parallel run are not supported (a clear error).

    The walls given by formula (analyticWalls: a tester's planes and
    cylinders) are evaluated for the particles that may reach one before
    the list is next rebuilt; the others skip them (the same bits).

Usage
    In the cloud's subModels, the same coefficients as pairCollision:
    \verbatim
    collisionModel greenSandFast;

    greenSandFastCoeffs
    {
        maxInteractionDistance  4e-3;   // largest particle diameter [m]
        skin                    0.25;   // of maxInteractionDistance
        partialRebuild          false;  // true: the moved particles' rows
        checkNeighbourList      false;  // check the list each sub-step
        keepTetTransforms       true;   // false: OpenFOAM's tracking alone
        skipFacesBehindFlatSites true;  // false: every wall face in reach
                                        // worked out (PairCollision's way)
        skipWallsOutOfReach     true;   // false: every particle against
                                        // each wall given by formula
        greenSandPairCoeffs { ... }     // as for pairCollision
        greenSandWallCoeffs { ... }
    }
    \endverbatim

SourceFiles
    GreenSandFast.C             constructors, the fluid step (advance)
    GreenSandFastWalls.C        wall faces: bins, velocities
    GreenSandFastHalo.C         images lent to other processors, the
                                histories of particles that change
                                processor, cyclic ghosts
    GreenSandFastNeighbours.C   the Verlet list and its pair histories
    GreenSandFastContacts.C     contact forces of a sub-step, collision records

\*---------------------------------------------------------------------------*/

#ifndef GreenSandFast_H
#define GreenSandFast_H

#include "CollisionModel.H"
#include "GreenSandPair.H"
#include "GreenSandWall.H"
#include "contactGeometry.H"
#include "greenSandContactBatch.H"
#include "collisionHistories.H"
#include "PositionTrackingCloud.H"
#include "rankReductions.H"

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class GreenSandFast
:
    public CollisionModel<CloudType>
{
public:

    typedef typename CloudType::parcelType parcelType;

    //- Where a rebuilt neighbour list takes its pairs' histories from
    enum class historySource
    {
        records,    // the parcels' collision records (first step, restart)
        subStep,    // the list of this fluid step (entries by identity)
        lastStep    // the list of the last fluid step (by origProc, origId)
    };


private:

    //- Touching pairs given to the law at once (greenSandContactBatch):
    //  a few vector widths, the block well inside the first-level cache
    static constexpr int contactBatchSize = 32;


    //- Where a particle stands to a wall face: beyond its reach; over
    //  it (the projection inside its edges, the nearest point); by its
    //  boundary; or clear of the boundary (a planar convex face whose
    //  projection lies outside an edge by more than 1e-4 radii: its
    //  nearest point, if in reach, cannot be a flat site); then taken as
    //  a flat site
    enum class faceSide : unsigned char
    {
        beyondReach, over, byBoundary, clearOfBoundary, flat
    };

    //- A particle's contact sites on the mesh walls in a sub-step, as
    //  OpenFOAM's PairCollision classifies them: flat (a face's interior),
    //  other (edges and corners, before the duplicates go) and sharp (the
    //  edges and corners kept); each with the wall's velocity, the patch
    //  whose coefficients apply and the exclusion radius (squared) or
    //  distance that sorts out the duplicates
    struct wallSites
    {
        DynamicList<point> flatPoints, otherPoints, sharpPoints;
        DynamicList<vector> flatU, otherU, sharpU;
        DynamicList<label> flatPatch, otherPatch, sharpPatch;
        DynamicList<scalar> flatExclusion, otherDistances, sharpExclusion;

        //- Each flat site's face when it is the projection onto that
        //  face (else -1), and the particle's height over its plane
        DynamicList<label> flatFace;
        DynamicList<scalar> flatHeight;

        //- Each candidate face's side and nearest point, as the first
        //  pass found them
        DynamicList<faceSide> side;
        DynamicList<point> nearPoint;
        DynamicList<scalar> nearDistance;
    };


    //- The particles and their images binned on a uniform grid for the
    //  neighbour search: each one's cell, the cells' runs of the list
    //  (cellStart) with positions and radii copied in that order, and the
    //  most particles a row of three cells holds
    struct particleGrid
    {
        label nx, ny, nz;
        std::vector<label> cellOf, cellStart, cellItems;
        std::vector<contactLaw::vec3> cellX;
        std::vector<double> cellR;
        label rowMax;
    };

    //- Rows by particle identity, open-addressed: a rebuild after
    //  particles crossed processors (or were injected) finds each entry's
    //  last row once; std::unordered_map's node a particle took 5 % of a
    //  2-rank flowing column's samples in malloc and free. Also the wall
    //  bins' runs by bin number
    class identityTable
    {
        std::vector<uint64_t> keys_;
        std::vector<label> rows_;
        int shift_;

        label slot(const uint64_t key) const
        {
            // Fibonacci hashing: the keys' consecutive ids spread over
            // the high bits
            return label((key*0x9E3779B97F4A7C15ull) >> shift_);
        }

    public:

        explicit identityTable(const label n)
        {
            int bits = 4;
            while ((label(1) << bits) < 2*n) ++bits;
            keys_.assign(size_t(1) << bits, 0);
            rows_.assign(size_t(1) << bits, -1);
            shift_ = 64 - bits;
        }

        void insert(const uint64_t key, const label row)
        {
            const label mask = label(rows_.size()) - 1;
            label s = slot(key);
            while (rows_[s] >= 0 && keys_[s] != key) s = (s + 1) & mask;
            keys_[s] = key;
            rows_[s] = row;
        }

        //- The row of key, -1 if none
        label find(const uint64_t key) const
        {
            const label mask = label(rows_.size()) - 1;
            for (label s = slot(key); rows_[s] >= 0; s = (s + 1) & mask)
            {
                if (keys_[s] == key) return rows_[s];
            }
            return -1;
        }
    };

    //- The pair histories of particles that came in from another
    //  processor, sent by the one whose last list held them: by the
    //  particle's new row (start, a run for each real particle), the other
    //  particle's identity and the pair's two histories from this side
    struct crossedPairs
    {
        std::vector<label> start;
        std::vector<uint64_t> other;
        std::vector<contactLaw::vec3> history, rollingHistory;

        //- The arrivals (rows here) and where their rows were last built
        std::vector<label> builtRow;
        std::vector<contactLaw::vec3> builtAt;
    };


    // Private data

        //- Particle-particle law and the sub-step count
        GreenSandPair<CloudType> pair_;

        //- Particle-wall law (mesh sites and analytic walls)
        GreenSandWall<CloudType> wall_;

        //- Largest particle diameter [m]
        scalar maxInteractionDistance_;

        //- Neighbour-list skin [m]
        scalar skin_;

        //- Whether only the rows of the particles that have moved are
        //  rebuilt (partialRebuild, default off; serial runs without
        //  cyclic patches, else the whole list), and whether every
        //  touching pair is checked to be listed at each sub-step
        //  (checkNeighbourList, default off: a test's check)
        bool partialRebuild_;
        bool checkNeighbourList_;

        //- Whether a wall face clear of its boundary and wholly behind a
        //  flat site's plane is passed over (behindFlatSite), and how
        //  many such faces were, of those clear of their boundary in
        //  reach of the plane (skipFacesBehindFlatSites, default true;
        //  false works every one out, as PairCollision does)
        bool skipFacesBehindFlatSites_;
        mutable scalar facesBehindFlatSites_, facesClearOfBoundary_;

        //- Whether a particle out of reach of every wall given by formula
        //  skips them (analyticInReach_; skipWallsOutOfReach, default
        //  true; false evaluates every particle against each), and the
        //  particle-sub-steps that met them, of all
        bool skipWallsOutOfReach_;
        scalar analyticEvaluated_, analyticAll_;


        // Wall faces, binned once

            scalar wallBinSize_;
            point wallBinOrigin_;
            label wallBinsX_, wallBinsY_, wallBinsZ_;

            //- The faces in reach of each bin that has any, end to end
            //  (wallBinStart_: a bin's run), the bin's run found by its
            //  number (open-addressed: std::unordered_map's modulo was
            //  1.5 % of a flowing column's samples)
            identityTable wallBinRun_;
            std::vector<label> wallBinStart_;
            std::vector<label> wallBinFaces_;

            //- Per binned face (the bins hold indices into these): its
            //  points (and the face over them), unit normal, centre, the
            //  largest distance of a point from the centre and from the
            //  plane, whether it is planar (then a projection inside its
            //  edges is its nearest point) and convex (then a point
            //  outside an edge is that far from the face at least) and
            //  its velocity this fluid
            //  step. The
            //  processor's own faces come first, with their mesh face and
            //  patch; then the copies of other processors' faces in reach
            std::vector<pointField> wallPoints_;
            std::vector<face> wallLocalFace_;
            std::vector<vector> wallNormal_, wallCentre_, wallU_;
            std::vector<scalar> wallRadius_, wallOffPlane_;
            std::vector<bool> wallPlanar_, wallConvex_;
            std::vector<label> wallFace_, wallPatch_;

            //- The patch whose wall coefficients each binned face takes
            //  (its own for copies too: a vent group's own)
            std::vector<label> wallCoefficientPatch_;


        // Parallel runs: each processor's mesh box, the own wall faces
        // another processor holds copies of (and where the copies of its
        // faces are here), and the particles lent to each processor as
        // images (and where its images sit here)

            List<boundBox> procBoxes_;
            std::vector<std::vector<label>> wallSent_, wallReceived_;
            std::vector<std::vector<label>> haloSent_;
            std::vector<label> haloStart_, haloSize_;

            //- The images' state as it crosses at each sub-step (kept, so
            //  that a sub-step allocates nothing)
            std::vector<std::vector<contactLaw::vec3>>
                haloSendBuffer_, haloReceiveBuffer_;
            bool wallBinsBuilt_;


        // Periodic images: for each translational cyclic patch its plane
        // (a point, the outward unit normal) and the shift that takes a
        // particle near it to its image beyond the neighbour patch

            std::vector<vector> cyclicPoint_, cyclicNormal_, cyclicShift_;


        // The particles of the fluid step: the real ones first, then the
        // images (ghosts), which only lend their state to contacts

            std::vector<parcelType*> parcels_;
            label nReal_;
            std::vector<label> realOf_;
            std::vector<contactLaw::vec3> shift_;
            std::vector<int64_t> identity_;
            std::vector<label> origProc_, origId_;
            std::vector<contactLaw::vec3> x_, x0_, U_, L_, W_, F_, T_, xBuild_;
            std::vector<double> r_, m_, invI_;

            // Parcels held at a vent (inactive): they stay where they are
            // over the sub-steps, as the tracking leaves them, and other
            // particles touch them as they would a wall
            std::vector<char> held_;

            // Air's force, frozen over the fluid step: the explicit part
            // of the acceleration (coupled and not) summed once a fluid
            // step, its implicit coefficient, and the air's momentum, which
            // is summed only when the air is coupled (as OpenFOAM's
            // KinematicParcel::calc does)
            std::vector<vector> aAir_, aNonCoupled_, dUTrans_;
            std::vector<double> bCoupled_, massEff_;
            bool coupled_;

            // Verlet half list (j > i) with each pair's tangential history
            // and its rolling spring's torque (empty without the spring)
            std::vector<label> nbrStart_, nbr_;
            std::vector<contactLaw::vec3> history_, rollingHistory_;

            // A byte a listed pair: zero when both its histories are known
            // to be zero, so that a pair apart is passed without reading
            // them (most listed pairs of a flowing bed are apart: their 48
            // bytes a sub-step were the column's largest stream of memory).
            // Set for every non-zero history when a list is installed and
            // for every touching pair, cleared when a pair apart is cleared
            std::vector<unsigned char> historyHeld_;

            // The list before it, whose buffers the next rebuild fills: a
            // rebuild that allocated and zeroed its own (1.5 lists' room)
            // spent a third of its time there, in the page faults of
            // memory given back after each (the chamber's 2555 rebuilds a
            // shot; perf, 2026-12-23). A rebuild held both lists before
            // too; kept, they add their unused room (the 1e5 column's
            // private peak 134 -> 140 MB)
            std::vector<label> spareNbr_;
            std::vector<contactLaw::vec3> spareHistory_, spareRollingHistory_;

            // renumberRows' pairs before they are sorted into rows, kept
            // for the same reason
            std::vector<label> renumberedRow_, renumberedPartner_;
            std::vector<contactLaw::vec3>
                renumberedHistory_, renumberedRollingHistory_;

            // A pair's constants (effective radius, mass, inertia): one set
            // for all while every particle has the same size and mass (the
            // cases' clusters), else worked out for each touching pair. A
            // set kept for every listed pair cost 32 bytes a pair
            bool uniformPairs_;
            contactLaw::pairConstants uniformPairConstants_;

            // Candidate wall faces of each particle at the last rebuild,
            // copied out of the bins into one array (the bins' lists sit
            // in the hash map's nodes, a cache miss per particle and
            // sub-step)
            std::vector<label> wallCandidateStart_, wallCandidates_;

            // Last sub-step each particle's wall records were touched
            std::vector<label> wallTouched_;

            // Whether a particle may reach a wall given by formula
            // (analyticWalls: a tester's planes and cylinders): one that
            // cannot skips them (every particle against each of the ring
            // shear's four walls at every sub-step was half its run).
            // Worked out where the particles and the walls stand, within
            // twice the skin; again at each list rebuild or renumbering
            // (between two a particle moves at most the skin: it stays
            // within half of it of where the list was built) and once a
            // wall has shifted by the skin
            std::vector<char> analyticInReach_;
            label analyticInReachCount_;
            std::vector<vector> analyticReachShift_;
            label analyticReachRebuilds_;
            label analyticReachRenumberings_;


        // The list of the last fluid step: it is kept while the same
        // particles come back in the same order (no injection, no escape,
        // no processor change) and none has moved half the skin since it
        // was built; the pair histories then stay in it, and go to the
        // parcels' collision records only at a write time (restart)

            bool listBuilt_;
            std::vector<label> lastOrigProc_, lastOrigId_;

            // Whether the parcels' records hold pair entries (those read at
            // the start, or written at the last write time): the list has
            // them once it is built, and they are dropped then
            bool pairRecordsHeld_;


        // The particles whose rows a partial rebuild renews (those moved
        // a fifth of the skin since their own rows were built), and
        // whether the rows are of more than one build (some kept at a
        // partial rebuild): the list is then rebuilt at 0.4 of the skin,
        // not half

            std::vector<label> movers_;
            bool mixedBuilds_;


        // Statistics

            label rebuilds_;
            label partialRebuilds_;

            //- Pair histories taken from another processor's last list
            label crossedHistories_;

            //- Lists kept through a renumbering (renumberRows)
            label renumberings_;
            label steps_;


        //- The mesh's tet transforms, worked out once for the tracking
        //  (stationaryTetTransforms)

            stationaryTetTransforms tetTransforms_;


    // Private Member Functions

        //- One number for a particle's (origProc, origId): the key by
        //  which histories and velocities find their particle again
        static uint64_t identityKey(const label proc, const label id)
        {
            return (uint64_t(uint32_t(proc)) << 32) | uint32_t(id);
        }

        //- Bin the wall faces (once)
        void buildWallBins();

        //- Add one wall face to the binned list
        void addWallFace
        (
            const pointField& points,
            const label facei,
            const label patchi
        );

        //- The wall faces' velocities this fluid step (the carrier U on
        //  the patch; copies from their processors)
        void refreshWallVelocities();

        //- The translational cyclic patches (once); FatalError for others
        void findCyclics();

        //- Parallel: lend the particles within reach of each processor's
        //  box to it, and take its lent ones as images
        void exchangeHalo(const double reach);

        //- Parallel: the lent particles' state after a sub-step's drift
        void updateHalo();

        //- Parallel, after particles crossed processors: the last list's
        //  histories of the pairs of those that left (lastRowOf: the new
        //  entries' last rows) to the other processors, and the ones sent
        //  here filed under their particles' new rows (entryOf: this
        //  build's entries by identity)
        void exchangeCrossedHistories
        (
            const std::vector<label>& lastRowOf,
            const identityTable& entryOf,
            crossedPairs& crossed
        ) const;

        //- The per-entry arrays (particles and their images) sized n
        void resizeEntries(const label n);

        //- Images of the particles within reach of a cyclic patch, and of
        //  those images near another (corners)
        void buildGhosts(const double reach);

        //- Images follow their particles
        void moveGhosts();

        //- Linear index of the wall bin of a point (-1 outside)
        label wallBin(const point& x) const;

        //- Rebuild the neighbour list, carrying the histories over
        void buildNeighbours(const historySource source);

        //- A built list (its first nPairs entries) takes the old one's
        //  place, which becomes the spare list; the rolling histories only
        //  when given
        void installList
        (
            const label nPairs,
            std::vector<label>& start,
            std::vector<label>& nbr,
            std::vector<contactLaw::vec3>& history,
            std::vector<contactLaw::vec3>& rollingHistory
        );

        //- The spare list's buffers for a rebuild, at least size entries
        //  (their contents stale: each row's histories are zeroed as it is
        //  listed); the rolling histories only when rolling
        void takeSpareList
        (
            const label size,
            const bool rolling,
            std::vector<label>& nbr,
            std::vector<contactLaw::vec3>& history,
            std::vector<contactLaw::vec3>& rollingHistory
        );

        //- Renew the rows of the movers only (serial, no images): a
        //  mover's pairs are searched again, the other pairs kept with
        //  their histories (the bound that keeps it valid: subStep)
        void rebuildMoved();

        //- Whether every touching pair of a real particle (a search of
        //  all pairs on the grid, images included) is in the list, once;
        //  FatalError naming the pair if one is not (checkNeighbourList)
        void checkList() const;

        //- The particles and images on a grid of cells at least reach wide
        void binParticles(const double reach, particleGrid& grid) const;

        //- The particles on the grid of the list's reach (serial, no
        //  images: rebuildMoved, checkList)
        void binReals(particleGrid& grid) const;

        //- visit(q) for each grid entry q of the cells round particle i's
        //  (rebuildMoved, checkList; listCandidates keeps its own
        //  branch-free walk, the hot one)
        template<class Visit>
        void visitNearby
        (
            const label i,
            const particleGrid& grid,
            const Visit& visit
        ) const;

        //- Append particle i's candidates within its reach plus the skin
        //  (j > i) to nbr from nPairs on; nbr has room for 9 rows
        void listCandidates
        (
            const label i,
            const particleGrid& grid,
            std::vector<label>& nbr,
            label& nPairs
        ) const;

        //- The histories of particle i's new row from source: its records,
        //  this fluid step's list (by identity) or the last step's (by
        //  origProc and origId, lastRowOf: each entry's row in it, -1 if
        //  none; the pair listed from either end, or sent with a particle
        //  that crossed from another processor: how many came so is
        //  returned); the rolling ones too when rollingHistory is not empty
        label carryHistories
        (
            const label i,
            const historySource source,
            const std::vector<label>& start,
            const std::vector<label>& nbr,
            const std::vector<int64_t>& oldIdentity,
            const std::vector<label>& lastRowOf,
            const crossedPairs& crossed,
            std::vector<contactLaw::vec3>& history,
            std::vector<contactLaw::vec3>& rollingHistory
        ) const;

        //- The last fluid step's history of the pair (i, j) from i's
        //  side: from the row of either in the last list (lastRowOf), else
        //  sent with a particle that crossed; 0 if none, 1 if from here,
        //  2 if from another processor
        label lastHistory
        (
            const label i,
            const label j,
            const std::vector<label>& lastRowOf,
            const crossedPairs& crossed,
            contactLaw::vec3& h,
            contactLaw::vec3& hr
        ) const;

        //- Parallel, after particles crossed processors with none moved
        //  half the skin: the last list kept, its pairs renumbered (each in
        //  the row of its real particle, the lower if both are), and only
        //  the arrivals' rows searched (reach: the list's, two skins
        //  searched). Its rows keep their builds' positions: an arrival's
        //  sent by the processor it left; false (nothing changed) if one
        //  was not
        bool renumberRows
        (
            const double reach,
            const std::vector<label>& lastRowOf,
            const identityTable& entryOf,
            const crossedPairs& crossed
        );

        //- Items by row, a stable counting sort: each row's run of the
        //  sorted order (start, nRows + 1 entries) and each item's place
        //  in it
        static void sortByRow
        (
            const std::vector<label>& rowOfItem,
            const label nRows,
            std::vector<label>& start,
            std::vector<label>& place
        );

        //- A particle's radius and mass, for its pairs' constants
        contactLaw::body massBody(const label i) const
        {
            contactLaw::body b;
            b.radius = r_[i];
            b.mass = m_[i];
            return b;
        }

        //- Whether all particles (images too) have one size and mass, and
        //  then their pairs' constants
        void updatePairConstants();

        //- Each particle's candidate wall faces, out of the bin of where
        //  its row was built (xBuild)
        void listWallCandidates();

        //- Contact forces of one sub-step at time t, sub-step h
        //  (sub-steps counted from 1; the last leaves the records to
        //  writeRecords): the spins, then pairs and walls
        void contactForces
        (
            const scalar t,
            const scalar h,
            const label s,
            const bool last
        );

        //- Particle-particle forces of the list's touching pairs
        void pairForces(const scalar h);

        //- Which particles may reach an analytic wall, worked out again
        //  when out of date
        void updateAnalyticReach(const scalar t);

        //- Particle-wall forces: mesh sites and the walls by formula
        void wallForces
        (
            const scalar t,
            const scalar h,
            const label s,
            const bool last
        );

        //- Where a particle at pos of radius r stands to binned wall
        //  face w, and its height over the face's plane
        faceSide sideOfFace
        (
            const label w,
            const point& pos,
            const scalar r,
            scalar& height
        ) const;

        //- Whether all of face w lies on or beyond the plane of a flat
        //  site's face, away from the particle: then its nearest point,
        //  in reach, is a duplicate of that site (the distance of a point
        //  p of that plane or beyond from the site f obeys |f - p|^2 <=
        //  |pos - p|^2 - height^2 < r^2 - height^2, the exclusion)
        bool behindFlatSite(const label w, const wallSites& sites) const;

        //- Particle i's wall contact sites on the mesh faces
        void classifyWallSites(const label i, wallSites& sites) const;

        //- Gather the parcels into the arrays, with the air's force on
        //  each held over the fluid step and the smallest Rayleigh time;
        //  true when they are the last step's particles in its order (the
        //  neighbour list holds)
        template<class TrackCloudType>
        bool gather
        (
            TrackCloudType& cloud,
            typename parcelType::trackingData& td,
            const scalar deltaT,
            scalar& minRayleighTime
        );

        //- Sub-step s of nSub, of length h, at time t, on the arrays:
        //  half kick, drift (the list rebuilt when a particle has moved
        //  half the skin), contact forces, half kick
        void subStep
        (
            const integrationScheme& integrator,
            const scalar t,
            const scalar h,
            const label s,
            const label nSub
        );


        //- Particle i's velocity change from the air and gravity over a
        //  sub-step h (integrationScheme::delta). Without an implicit part
        //  (no drag: a DEM-only run) every scheme's effective step is h
        //  itself, so its virtual call is skipped, to the same bits
        inline vector velocityDelta
        (
            const integrationScheme& integrator,
            const vector& U,
            const scalar h,
            const label i
        ) const
        {
            return
                bCoupled_[i] == 0
              ? aAir_[i]*h
              : integrator.delta(U, h, aAir_[i], bCoupled_[i]);
        }
        //- The arrays back to the parcels, the air's momentum source into
        //  the cells of the start of the step, and each parcel the
        //  velocity that lands it where the arrays have it
        template<class TrackCloudType>
        void scatter(TrackCloudType& cloud, const scalar deltaT);

        //- Track the parcels once through the mesh (patch interactions,
        //  vents, processor transfers), the air's forces off
        template<class TrackCloudType>
        void track
        (
            TrackCloudType& cloud,
            typename parcelType::trackingData& td,
            const scalar deltaT
        );

        //- Each parcel's own velocity back after the tracking, also to
        //  those that changed processor
        template<class TrackCloudType>
        void restoreVelocities(TrackCloudType& cloud);

        //- Whether a wall touched particle i at sub-step s or later: then
        //  its records may hold wall entries the next update drops
        bool wallTouchedSince(const label i, const label s) const
        {
            return wallTouched_[i] >= s;
        }

        //- Write the pair histories (and rolling ones) to the parcels'
        //  records (write times only), and refresh the records as a
        //  pairCollision step does (all at a write time, else those a wall
        //  touched in the last two of the nSub sub-steps)
        void writeRecords(const bool pairHistories, const label nSub);

        //- A parcel's records at their own size: a DynamicList's first
        //  entry reserves 16 (896 bytes for a wall's, 512 for a pair's),
        //  and an update keeps the capacity; a copy holds only its size
        static void compactRecords(collisionRecordList& records);

        //- The pair entries out of the parcels' records once the list
        //  holds their histories (the wall entries stay, which the wall
        //  model reads at every sub-step)
        void dropPairRecords();


public:

    //- Runtime type information
    TypeName("greenSandFast");


    // Constructors

        //- Construct from dictionary
        GreenSandFast(const dictionary& dict, CloudType& owner);

        //- Construct copy (not implemented, as PairCollision)
        GreenSandFast(const GreenSandFast<CloudType>& cm);

        //- Construct and return a clone
        virtual autoPtr<CollisionModel<CloudType>> clone() const
        {
            return autoPtr<CollisionModel<CloudType>>
            (
                new GreenSandFast<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~GreenSandFast() = default;


    // Member Functions

        //- Number of collision sub-steps in this fluid step
        virtual label nSubCycles() const;

        //- Not used: the engine moves the particles itself (advance)
        virtual void collide();

        //- Advance the cloud one fluid step: sub-steps on the arrays, one
        //  tracking through the mesh
        template<class TrackCloudType>
        void advance
        (
            TrackCloudType& cloud,
            typename parcelType::trackingData& td
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "GreenSandFast.C"
    #include "GreenSandFastWalls.C"
    #include "GreenSandFastHalo.C"
    #include "GreenSandFastNeighbours.C"
    #include "GreenSandFastContacts.C"
#endif

#endif

// ************************************************************************* //
