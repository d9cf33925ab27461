/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives

Description
    GreenSandFast: the Verlet neighbour list, built on a cell grid with a
    skin, the pairs' tangential histories carried over by origProc and
    origId, and each particle's candidate wall faces.
    Included by GreenSandFast.H (template definitions).
\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::GreenSandFast<CloudType>::resizeEntries(const label n)
{
    x_.resize(n); U_.resize(n); L_.resize(n); F_.resize(n); T_.resize(n);
    r_.resize(n); m_.resize(n); invI_.resize(n);
    realOf_.resize(n); shift_.resize(n); identity_.resize(n);
    origProc_.resize(n); origId_.resize(n);
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::buildNeighbours
(
    const historySource source
)
{
    double rMax = 0;
    for (label i = 0; i < nReal_; ++i)
    {
        rMax = std::max(rMax, r_[i]);
    }

    // The images of this build; the old list's entries are matched by
    // identity, as the images are numbered anew
    if (Pstream::parRun())
    {
        rMax = rankReductions::max(rMax);
    }
    const std::vector<int64_t> oldIdentity(identity_);

    buildGhosts(2*rMax + skin_);
    exchangeHalo(2*rMax + skin_);

    // Each entry's row in the last fluid step's list (by origProc and
    // origId: the real ones' rows not yet rebuilt), -1 if it had none
    std::vector<label> lastRowOf;
    if (source == historySource::lastStep)
    {
        const label nLast = label(nbrStart_.size()) - 1;
        identityTable lastRow(nLast);
        for (label i = 0; i < nLast; ++i)
        {
            lastRow.insert(identityKey(lastOrigProc_[i], lastOrigId_[i]), i);
        }
        lastRowOf.resize(x_.size());
        for (label a = 0; a < label(x_.size()); ++a)
        {
            lastRowOf[a] = lastRow.find(identityKey(origProc_[a], origId_[a]));
        }
    }
    crossedPairs crossed;
    if (source == historySource::lastStep && Pstream::parRun())
    {
        // This build's entries (particles and images) by identity
        identityTable entryOf(x_.size());
        for (label a = 0; a < label(x_.size()); ++a)
        {
            entryOf.insert(identityKey(origProc_[a], origId_[a]), a);
        }
        exchangeCrossedHistories(lastRowOf, entryOf, crossed);

        // Particles crossed processors, none moved half the skin: the
        // list kept, renumbered, where the arrivals' builds are known
        if (renumberRows(2*rMax + skin_, lastRowOf, entryOf, crossed))
        {
            return;
        }
    }

    particleGrid grid;
    binParticles(2*rMax + skin_, grid);

    std::vector<label> start(nReal_ + 1, 0);
    std::vector<label> nbr;
    std::vector<contactLaw::vec3> history, rollingHistory;
    const bool rolling = contactLaw::rollingSpring(pair_.parameters());
    takeSpareList
    (
        nbr_.size() + label(x_.size()) + 9*grid.rowMax,
        rolling,
        nbr,
        history,
        rollingHistory
    );
    label nPairs = 0;

    for (label i = 0; i < nReal_; ++i)
    {
        if (nPairs + 9*grid.rowMax > label(nbr.size()))
        {
            nbr.resize(2*nbr.size() + 9*grid.rowMax);
            history.resize(nbr.size());
            rollingHistory.resize(rolling ? nbr.size() : 0);
        }
        const label first = nPairs;
        listCandidates(i, grid, nbr, nPairs);
        start[i + 1] = nPairs;

        // The row's histories zeroed: a pair with none carried over starts
        // from zero
        std::fill
        (
            history.begin() + first, history.begin() + nPairs,
            contactLaw::vec3()
        );
        if (rolling)
        {
            std::fill
            (
                rollingHistory.begin() + first,
                rollingHistory.begin() + nPairs,
                contactLaw::vec3()
            );
        }

        crossedHistories_ += carryHistories
        (
            i, source, start, nbr, oldIdentity, lastRowOf, crossed,
            history, rollingHistory
        );
    }

    installList(nPairs, start, nbr, history, rollingHistory);
    updatePairConstants();

    xBuild_.assign(x_.begin(), x_.begin() + nReal_);
    listWallCandidates();

    mixedBuilds_ = false;
    ++rebuilds_;
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::binReals(particleGrid& grid) const
{
    double rMax = 0;
    for (label i = 0; i < nReal_; ++i)
    {
        rMax = std::max(rMax, r_[i]);
    }
    binParticles(2*rMax + skin_, grid);
}


template<class CloudType>
template<class Visit>
void Foam::GreenSandFast<CloudType>::visitNearby
(
    const label i,
    const particleGrid& grid,
    const Visit& visit
) const
{
    const label nx = grid.nx, ny = grid.ny, nz = grid.nz;
    const label c = grid.cellOf[i];
    const label ci = c % nx, cj = (c/nx) % ny, ck = c/(nx*ny);
    const label i0 = max(ci - 1, 0), i1 = min(ci + 1, nx - 1);
    for (label k = max(ck - 1, 0); k <= min(ck + 1, nz - 1); ++k)
    {
        for (label j = max(cj - 1, 0); j <= min(cj + 1, ny - 1); ++j)
        {
            const label row = nx*(j + ny*k);
            const label q1 = grid.cellStart[i1 + row + 1];
            for (label q = grid.cellStart[i0 + row]; q < q1; ++q)
            {
                visit(q);
            }
        }
    }
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::rebuildMoved()
{
    using contactLaw::vec3;

    const label n = nReal_;
    particleGrid grid;
    binReals(grid);

    std::vector<char> moved(n, 0);
    for (const label m : movers_)
    {
        moved[m] = 1;
    }

    // A mover's pairs with the resting particles numbered before it go to
    // those particles' rows (a half list keeps a pair in the row of its
    // lower number): found from the mover's side, sorted by row
    std::vector<label> addedRow, addedMover;
    for (const label m : movers_)
    {
        visitNearby(m, grid, [&](const label q)
        {
            const label other = grid.cellItems[q];
            if (other >= m || moved[other])
            {
                return;
            }
            const vec3 d = x_[m] - grid.cellX[q];
            const double reach = r_[m] + grid.cellR[q] + skin_;
            if (dot(d, d) < reach*reach)
            {
                addedRow.push_back(other);
                addedMover.push_back(m);
            }
        });
    }
    std::vector<label> addStart, place;
    sortByRow(addedRow, n, addStart, place);
    std::vector<label> addedTo(addedRow.size());
    for (size_t a = 0; a < addedRow.size(); ++a)
    {
        addedTo[place[a]] = addedMover[a];
    }

    // The new list: a resting particle's row keeps its resting partners
    // and their histories, and takes its movers; a mover's row is searched
    // again. A pair new to a row finds its history in the row's old
    // entries; the histories are zeroed once, beside the list (each slot
    // serves one pair)
    const bool rolling = contactLaw::rollingSpring(pair_.parameters());
    const bool rollingKept =
        rolling && rollingHistory_.size() == history_.size();
    std::vector<label> start(n + 1, 0);
    std::vector<label> nbr(nbr_.size() + addedRow.size() + 9*grid.rowMax);
    std::vector<vec3> history(nbr.size());
    std::vector<vec3> rollingHistory(rolling ? nbr.size() : 0);
    label nPairs = 0;
    auto carry = [&](const label i, const label k)
    {
        for (label q = nbrStart_[i]; q < nbrStart_[i + 1]; ++q)
        {
            if (nbr_[q] == nbr[k])
            {
                history[k] = history_[q];
                if (rollingKept)
                {
                    rollingHistory[k] = rollingHistory_[q];
                }
                return;
            }
        }
    };
    for (label i = 0; i < n; ++i)
    {
        const label oldRow = nbrStart_[i + 1] - nbrStart_[i];
        const label room =
            std::max(9*grid.rowMax, oldRow + addStart[i + 1] - addStart[i]);
        if (nPairs + room > label(nbr.size()))
        {
            nbr.resize(2*nbr.size() + room);
            history.resize(nbr.size());
            rollingHistory.resize(rolling ? nbr.size() : 0);
        }
        if (moved[i])
        {
            const label k0 = nPairs;
            listCandidates(i, grid, nbr, nPairs);
            for (label k = k0; k < nPairs; ++k)
            {
                carry(i, k);
            }
        }
        else
        {
            for (label q = nbrStart_[i]; q < nbrStart_[i + 1]; ++q)
            {
                if (!moved[nbr_[q]])
                {
                    nbr[nPairs] = nbr_[q];
                    history[nPairs] = history_[q];
                    if (rollingKept)
                    {
                        rollingHistory[nPairs] = rollingHistory_[q];
                    }
                    ++nPairs;
                }
            }
            for (label a = addStart[i]; a < addStart[i + 1]; ++a)
            {
                nbr[nPairs] = addedTo[a];
                carry(i, nPairs);
                ++nPairs;
            }
        }
        start[i + 1] = nPairs;
    }
    installList(nPairs, start, nbr, history, rollingHistory);

    // The movers' wall faces from their new bins, the others' from where
    // their rows were built: listed again only when a mover changed bin
    bool binChanged = false;
    for (const label m : movers_)
    {
        binChanged =
            binChanged
         || wallBin(toFoam(x_[m])) != wallBin(toFoam(xBuild_[m]));
        xBuild_[m] = x_[m];
    }
    if (binChanged)
    {
        listWallCandidates();
    }

    mixedBuilds_ = true;
    ++rebuilds_;
    ++partialRebuilds_;
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::checkList() const
{
    using contactLaw::vec3;

    const label n = nReal_;
    particleGrid grid;
    binReals(grid);

    std::vector<label> row(x_.size(), -1);
    for (label i = 0; i < n; ++i)
    {
        for (label k = nbrStart_[i]; k < nbrStart_[i + 1]; ++k)
        {
            // A pair once, in the row of the lower number (an image's
            // number is above every real particle's)
            if (nbr_[k] <= i || row[nbr_[k]] == i)
            {
                FatalErrorInFunction
                    << "Particle " << nbr_[k] << " is listed "
                    << (nbr_[k] <= i ? "in the higher row " : "twice in row ")
                    << i << " of the neighbour list of " << typeName
                    << " (" << rebuilds_ << " rebuilds, " << renumberings_
                    << " renumberings)" << nl << exit(FatalError);
            }
            row[nbr_[k]] = i;
        }
        visitNearby(i, grid, [&](const label q)
        {
            const label other = grid.cellItems[q];
            const vec3 d = x_[i] - grid.cellX[q];
            const double touch = r_[i] + grid.cellR[q];
            if (other > i && dot(d, d) < touch*touch && row[other] != i)
            {
                FatalErrorInFunction
                    << "Particles " << i << " and " << other
                    << " touch (distance " << std::sqrt(dot(d, d))
                    << " m, radii " << r_[i] << ", " << r_[other]
                    << " m) but are not in the neighbour list of "
                    << typeName << " (" << rebuilds_ << " rebuilds, "
                    << partialRebuilds_ << " of them partial)" << nl
                    << exit(FatalError);
            }
        });
    }
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::sortByRow
(
    const std::vector<label>& rowOfItem,
    const label nRows,
    std::vector<label>& start,
    std::vector<label>& place
)
{
    start.assign(nRows + 1, 0);
    for (const label row : rowOfItem)
    {
        ++start[row + 1];
    }
    for (label row = 0; row < nRows; ++row)
    {
        start[row + 1] += start[row];
    }
    std::vector<label> fill(start.begin(), start.end() - 1);
    place.resize(rowOfItem.size());
    for (size_t item = 0; item < rowOfItem.size(); ++item)
    {
        place[item] = fill[rowOfItem[item]]++;
    }
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::installList
(
    const label nPairs,
    std::vector<label>& start,
    std::vector<label>& nbr,
    std::vector<contactLaw::vec3>& history,
    std::vector<contactLaw::vec3>& rollingHistory
)
{
    nbr.resize(nPairs);
    history.resize(nPairs);
    rollingHistory.resize(rollingHistory.empty() ? 0 : nPairs);
    nbrStart_.swap(start);
    nbr_.swap(nbr);
    history_.swap(history);
    rollingHistory_.swap(rollingHistory);

    historyHeld_.resize(nPairs);
    const bool rolling = !rollingHistory_.empty();
    for (label k = 0; k < nPairs; ++k)
    {
        historyHeld_[k] =
            !contactLaw::isZero(history_[k])
         || (rolling && !contactLaw::isZero(rollingHistory_[k]));
    }

    // The list replaced, for the next rebuild to fill (takeSpareList)
    spareNbr_.swap(nbr);
    spareHistory_.swap(history);
    spareRollingHistory_.swap(rollingHistory);
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::takeSpareList
(
    const label size,
    const bool rolling,
    std::vector<label>& nbr,
    std::vector<contactLaw::vec3>& history,
    std::vector<contactLaw::vec3>& rollingHistory
)
{
    nbr.swap(spareNbr_);
    history.swap(spareHistory_);
    rollingHistory.swap(spareRollingHistory_);
    if (label(nbr.size()) < size)
    {
        nbr.resize(size);
    }
    history.resize(nbr.size());
    rollingHistory.resize(rolling ? nbr.size() : 0);
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::binParticles
(
    const double reach,
    particleGrid& grid
) const
{
    using contactLaw::vec3;

    const label n = label(x_.size());

    // Uniform grid of cells at least one cut-off wide over the particles
    vec3 lo = n ? x_[0] : vec3();
    vec3 hi = lo;
    for (label i = 0; i < n; ++i)
    {
        lo = vec3(std::min(lo.x, x_[i].x), std::min(lo.y, x_[i].y),
            std::min(lo.z, x_[i].z));
        hi = vec3(std::max(hi.x, x_[i].x), std::max(hi.y, x_[i].y),
            std::max(hi.z, x_[i].z));
    }
    double cell = reach;
    auto count = [&](double c, double extent)
    {
        return label(extent/c) + 1;
    };
    label nx = count(cell, hi.x - lo.x);
    label ny = count(cell, hi.y - lo.y);
    label nz = count(cell, hi.z - lo.z);
    while (double(nx)*ny*nz > 8.0*n + 64)
    {
        // A dilute cloud: fewer, larger cells
        cell *= 1.26;
        nx = count(cell, hi.x - lo.x);
        ny = count(cell, hi.y - lo.y);
        nz = count(cell, hi.z - lo.z);
    }
    grid.nx = nx;
    grid.ny = ny;
    grid.nz = nz;

    std::vector<label>& cellOf = grid.cellOf;
    std::vector<label>& cellStart = grid.cellStart;
    cellOf.assign(n, 0);
    cellStart.assign(nx*ny*nz + 1, 0);
    for (label i = 0; i < n; ++i)
    {
        const label ci = label((x_[i].x - lo.x)/cell);
        const label cj = label((x_[i].y - lo.y)/cell);
        const label ck = label((x_[i].z - lo.z)/cell);
        cellOf[i] = ci + nx*(cj + ny*ck);
        ++cellStart[cellOf[i] + 1];
    }
    for (label c = 0; c < nx*ny*nz; ++c)
    {
        cellStart[c + 1] += cellStart[c];
    }
    // The particles by cell, with a copy of their positions and radii in
    // that order: the search reads these in runs, not at random
    grid.cellItems.resize(n);
    grid.cellX.resize(n);
    grid.cellR.resize(n);
    {
        std::vector<label> fill(cellStart.begin(), cellStart.end() - 1);
        for (label i = 0; i < n; ++i)
        {
            const label q = fill[cellOf[i]]++;
            grid.cellItems[q] = i;
            grid.cellX[q] = x_[i];
            grid.cellR[q] = r_[i];
        }
    }

    // The most particles one row of three cells holds: a bound on the
    // candidates a particle adds to the list before they are tested
    grid.rowMax = 0;
    for (label c = 0; c < nx*ny*nz; ++c)
    {
        const label c0 = c - (c % nx > 0);
        const label c1 = c + (c % nx < nx - 1);
        grid.rowMax = std::max(grid.rowMax, cellStart[c1 + 1] - cellStart[c0]);
    }
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::listCandidates
(
    const label i,
    const particleGrid& grid,
    std::vector<label>& nbr,
    label& nPairs
) const
{
    using contactLaw::vec3;

    const label nx = grid.nx;
    const label ny = grid.ny;
    const label nz = grid.nz;
    const vec3 xi = x_[i];
    const double ri = r_[i];
    const label c = grid.cellOf[i];
    const label ci = c % nx;
    const label cj = (c/nx) % ny;
    const label ck = c/(nx*ny);
    const label i0 = std::max(ci - 1, label(0));
    const label i1 = std::min(ci + 1, nx - 1);

    for (label dk = -1; dk <= 1; ++dk)
    {
        const label k = ck + dk;
        if (k < 0 || k >= nz) continue;
        for (label dj = -1; dj <= 1; ++dj)
        {
            const label j = cj + dj;
            if (j < 0 || j >= ny) continue;

            // The row's three cells are one run of the cell list. Each
            // candidate is written, and kept (the count moves on) if it
            // is listed: no branch on the test, whose outcome a
            // processor cannot guess
            const label row = nx*(j + ny*k);
            const label q1 = grid.cellStart[i1 + row + 1];
            for (label q = grid.cellStart[i0 + row]; q < q1; ++q)
            {
                const label other = grid.cellItems[q];
                const vec3 d = xi - grid.cellX[q];
                const double reach = ri + grid.cellR[q] + skin_;
                nbr[nPairs] = other;
                nPairs += (other > i) & (dot(d, d) < reach*reach);
            }
        }
    }
}


template<class CloudType>
Foam::label Foam::GreenSandFast<CloudType>::carryHistories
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
) const
{
    using contactLaw::vec3;

    // The last lists' rolling torques exist when the spring is on now and
    // was on then (a restart from the constant torque starts them at zero)
    const bool rolling =
        !rollingHistory.empty() && rollingHistory_.size() == history_.size();
    label fromCrossed = 0;

    // The rows are short: the search is per rebuild, not per pair and
    // sub-step
    if (source == historySource::records)
    {
        const auto& records = parcels_[i]->collisionRecords().pairRecords();
        if (records.size())
        {
            for (label k = start[i]; k < start[i + 1]; ++k)
            {
                const label j = nbr[k];
                for (const auto& rec : records)
                {
                    if (rec.origIdOfOther() != origId_[j])
                    {
                        continue;
                    }
                    const label proc = rec.origProcOfOther();
                    if (proc == origProc_[j])
                    {
                        history[k] = toContact(rec.collisionData());
                    }
                    else if
                    (
                        !rollingHistory.empty()
                     && proc
                     == origProc_[j] + collisionHistories::rollingProcOffset
                    )
                    {
                        rollingHistory[k] = toContact(rec.collisionData());
                    }
                }
            }
        }
    }
    else if (source == historySource::subStep)
    {
        for (label k = start[i]; k < start[i + 1]; ++k)
        {
            for (label q = nbrStart_[i]; q < nbrStart_[i + 1]; ++q)
            {
                if (oldIdentity[nbr_[q]] == identity_[nbr[k]])
                {
                    history[k] = history_[q];
                    if (rolling)
                    {
                        rollingHistory[k] = rollingHistory_[q];
                    }
                    break;
                }
            }
        }
    }
    else
    {
        for (label k = start[i]; k < start[i + 1]; ++k)
        {
            vec3 h, hr;
            const label found =
                lastHistory(i, nbr[k], lastRowOf, crossed, h, hr);
            if (found)
            {
                history[k] = h;
                if (rolling) rollingHistory[k] = hr;
            }
            fromCrossed += (found == 2);
        }
    }
    return fromCrossed;
}


template<class CloudType>
Foam::label Foam::GreenSandFast<CloudType>::lastHistory
(
    const label i,
    const label j,
    const std::vector<label>& lastRowOf,
    const crossedPairs& crossed,
    contactLaw::vec3& h,
    contactLaw::vec3& hr
) const
{
    using contactLaw::vec3;

    const bool rolling =
        !rollingHistory_.empty() && rollingHistory_.size() == history_.size();

    // The pair was listed from either end (a particle that came in from
    // another processor is numbered after those already here; an image
    // goes by its particle's origProc and origId)
    auto inRow = [&](const label a, const label b, vec3& ha, vec3& hra)
    {
        const label row = lastRowOf[a];
        if (row < 0) return false;
        for (label q = nbrStart_[row]; q < nbrStart_[row + 1]; ++q)
        {
            const label other = nbr_[q];
            if
            (
                lastOrigId_[other] == origId_[b]
             && lastOrigProc_[other] == origProc_[b]
            )
            {
                ha = history_[q];
                hra = rolling ? rollingHistory_[q] : vec3();
                return true;
            }
        }
        return false;
    };
    if (inRow(i, j, h, hr))
    {
        return 1;
    }
    if (inRow(j, i, h, hr))
    {
        h = -h;
        hr = -hr;
        return 1;
    }
    if (!crossed.start.empty() && i < nReal_)
    {
        const uint64_t key = identityKey(origProc_[j], origId_[j]);
        for (label c = crossed.start[i]; c < crossed.start[i + 1]; ++c)
        {
            if (crossed.other[c] == key)
            {
                h = crossed.history[c];
                hr = crossed.rollingHistory[c];
                return 2;
            }
        }
    }
    return 0;
}


template<class CloudType>
bool Foam::GreenSandFast<CloudType>::renumberRows
(
    const double reach,
    const std::vector<label>& lastRowOf,
    const identityTable& entryOf,
    const crossedPairs& crossed
)
{
    using contactLaw::vec3;

    const label n = nReal_;
    const label nLast = label(nbrStart_.size()) - 1;

    // Where each row was built: a particle that stayed, here; one that
    // arrived, on the processor it left (its pairs with those that stayed
    // are in their rows, from when it was an image here; the half-skin
    // check from those positions keeps every pair listed, as before)
    std::vector<vec3> build(n);
    std::vector<char> arrived(n, 0);
    for (label i = 0; i < n; ++i)
    {
        if (lastRowOf[i] >= 0)
        {
            build[i] = xBuild_[lastRowOf[i]];
        }
        else
        {
            arrived[i] = 1;
        }
    }
    for (size_t c = 0; c < crossed.builtRow.size(); ++c)
    {
        const label a = crossed.builtRow[c];
        if (arrived[a] == 1)
        {
            build[a] = crossed.builtAt[c];
            arrived[a] = 2;
        }
    }
    for (label i = 0; i < n; ++i)
    {
        if (arrived[i] == 1)
        {
            return false;
        }
    }

    // The last list's entries by their number now (-1: gone from reach)
    std::vector<label> newOf(lastOrigProc_.size());
    for (label e = 0; e < label(newOf.size()); ++e)
    {
        newOf[e] =
            entryOf.find(identityKey(lastOrigProc_[e], lastOrigId_[e]));
    }

    // Each kept pair of a particle that stayed in the row of its real
    // particle (the lower number if both are), its histories from that
    // side; then the arrivals' rows searched for the pairs they have with
    // the images and with each other (a pair of an arrival with one that
    // left, say, was in the last list too: it is taken from the search)
    const bool rolling = contactLaw::rollingSpring(pair_.parameters());
    const bool rollingKept =
        rolling && rollingHistory_.size() == history_.size();
    std::vector<label>& rowOf = renumberedRow_;
    std::vector<label>& partner = renumberedPartner_;
    std::vector<vec3>& history = renumberedHistory_;
    std::vector<vec3>& rollingHistory = renumberedRollingHistory_;
    rowOf.clear();
    partner.clear();
    history.clear();
    rollingHistory.clear();
    rowOf.reserve(nbr_.size());
    partner.reserve(nbr_.size());
    history.reserve(nbr_.size());
    rollingHistory.reserve(rolling ? nbr_.size() : 0);
    for (label r = 0; r < nLast; ++r)
    {
        const label i = newOf[r];
        for (label q = nbrStart_[r]; q < nbrStart_[r + 1]; ++q)
        {
            const label j = newOf[nbr_[q]];
            const bool iStayed = i >= 0 && i < n && !arrived[i];
            const bool jStayed = j >= 0 && j < n && !arrived[j];
            if (i < 0 || j < 0 || !(iStayed || jStayed))
            {
                continue;
            }
            const bool fromI = i < n && (j >= n || i < j);
            const double sign = fromI ? 1 : -1;
            rowOf.push_back(fromI ? i : j);
            partner.push_back(fromI ? j : i);
            history.push_back(sign*history_[q]);
            if (rolling)
            {
                rollingHistory.push_back
                (
                    rollingKept ? sign*rollingHistory_[q] : vec3()
                );
            }
        }
    }

    // An arrival's row is searched now but its build position is the last
    // whole rebuild's, which it and its partners may be up to half the skin
    // from now, and again from there until the next rebuild: a skin either
    // way, so the search reaches two skins (the images lent cover that
    // while the skin is at most a diameter)
    particleGrid grid;
    binParticles(reach + skin_, grid);
    std::vector<label> candidates;
    label fromCrossed = 0;
    for (label i = 0; i < n; ++i)
    {
        if (!arrived[i])
        {
            continue;
        }
        candidates.clear();
        visitNearby(i, grid, [&](const label q)
        {
            const label other = grid.cellItems[q];
            const vec3 d = x_[i] - grid.cellX[q];
            const double within = r_[i] + grid.cellR[q] + 2*skin_;
            // With one that stayed: in the kept rows
            if
            (
                other > i && (other >= n || arrived[other])
             && dot(d, d) < within*within
            )
            {
                candidates.push_back(other);
            }
        });
        for (const label j : candidates)
        {
            vec3 h, hr;
            const label found = lastHistory(i, j, lastRowOf, crossed, h, hr);
            fromCrossed += (found == 2);
            rowOf.push_back(i);
            partner.push_back(j);
            history.push_back(h);
            if (rolling)
            {
                rollingHistory.push_back(rollingKept ? hr : vec3());
            }
        }
    }
    crossedHistories_ += fromCrossed;

    // By row, each row's pairs in the order found
    std::vector<label> start, place;
    sortByRow(rowOf, n, start, place);
    const label nPairs = start[n];
    std::vector<label> nbr;
    std::vector<vec3> sortedHistory, sortedRolling;
    takeSpareList(nPairs, rolling, nbr, sortedHistory, sortedRolling);
    for (size_t p = 0; p < rowOf.size(); ++p)
    {
        nbr[place[p]] = partner[p];
        sortedHistory[place[p]] = history[p];
        if (rolling)
        {
            sortedRolling[place[p]] = rollingHistory[p];
        }
    }
    installList(nPairs, start, nbr, sortedHistory, sortedRolling);
    updatePairConstants();

    xBuild_.swap(build);
    listWallCandidates();
    ++renumberings_;
    return true;
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::updatePairConstants()
{
    const label nAll = label(r_.size());
    uniformPairs_ = nAll > 0;
    for (label i = 1; i < nAll && uniformPairs_; ++i)
    {
        uniformPairs_ = r_[i] == r_[0] && m_[i] == m_[0];
    }
    if (uniformPairs_)
    {
        uniformPairConstants_ =
            contactLaw::pairConstantsOf(massBody(0), massBody(0));
    }
}


template<class CloudType>
void Foam::GreenSandFast<CloudType>::listWallCandidates()
{
    wallCandidateStart_.assign(nReal_ + 1, 0);
    wallCandidates_.clear();
    for (label i = 0; i < nReal_; ++i)
    {
        const label bin = wallBin(toFoam(xBuild_[i]));
        const label run = bin < 0 ? -1 : wallBinRun_.find(uint64_t(bin));
        if (run >= 0)
        {
            wallCandidates_.insert
            (
                wallCandidates_.end(),
                wallBinFaces_.begin() + wallBinStart_[run],
                wallBinFaces_.begin() + wallBinStart_[run + 1]
            );
        }
        wallCandidateStart_[i + 1] = label(wallCandidates_.size());
    }
}


// ************************************************************************* //
