/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Application
    sandShotBalance

Group
    grpParallelUtilities

Description
    A decomposition that shares the sand between the ranks by its count,
    for redistributePar to move the decomposed mesh, fields and cloud to,
    so that a run can be re-balanced at a written time as the sand moves.

    Run on the decomposed case, in parallel, at the time to balance at:
    each cell weighs its particles (the cloud written at that time) plus
    -cellWeight (the air's cost of a cell, in particles; default 1: on
    the default chamber's shot 5.5 s of air over 1226 cells against 19.6 s
    of sand over about 4200 particles on average, 2026-12-22), and
    recursive coordinate bisection of the cell centres (the axis along
    which the weight spreads most, cut where the weight halves, and again
    in each half) gives each rank an equal weight in one compact piece.

    Writes processorN/constant/cellDecomposition (each rank's cells' new
    rank, the manual method's file) and system/decomposeParDict.balance
    (method manual), and prints the particles and cells a rank before and
    after. Then:

        mpirun -np N redistributePar -parallel -overwrite -latestTime \
            -decomposeParDict system/decomposeParDict.balance

    moves everything, the cloud's collision histories included, and the
    run goes on from that time (runParallelBalanced in
    etc/sandShotRunFunctions does the legs).

Usage
    mpirun -np N sandShotBalance -parallel [-latestTime | -time t]
        [-cloud sandCloud] [-cellWeight 1]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "passiveParticleCloud.H"
#include "timeSelector.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

// Cells [first, last) of order into nParts pieces of equal weight: the
// axis of the largest weighted spread, cut at the weight's share
void bisect
(
    const Foam::pointField& centres,
    const Foam::scalarField& weights,
    Foam::labelList& order,
    const Foam::label first,
    const Foam::label last,
    const Foam::label firstPart,
    const Foam::label nParts,
    Foam::labelList& part
)
{
    using namespace Foam;

    if (nParts == 1 || last - first < 2)
    {
        for (label i = first; i < last; ++i)
        {
            part[order[i]] = firstPart;
        }
        return;
    }

    // Weighted mean and spread of the centres along each axis
    scalar total = 0;
    vector mean(Zero);
    for (label i = first; i < last; ++i)
    {
        total += weights[order[i]];
        mean += weights[order[i]]*centres[order[i]];
    }
    mean /= max(total, VSMALL);
    vector spread(Zero);
    for (label i = first; i < last; ++i)
    {
        spread += weights[order[i]]*cmptSqr(centres[order[i]] - mean);
    }
    direction axis = 0;
    for (direction d = 1; d < vector::nComponents; ++d)
    {
        if (spread[d] > spread[axis])
        {
            axis = d;
        }
    }

    std::stable_sort
    (
        order.begin() + first,
        order.begin() + last,
        [&](const label a, const label b)
        {
            return centres[a][axis] < centres[b][axis];
        }
    );

    const label nA = nParts/2;
    const scalar target = total*nA/nParts;
    scalar sum = 0;
    label cut = first;
    while (cut < last - 1 && sum + 0.5*weights[order[cut]] < target)
    {
        sum += weights[order[cut]];
        ++cut;
    }
    cut = max(cut, first + 1);

    bisect(centres, weights, order, first, cut, firstPart, nA, part);
    bisect
    (
        centres, weights, order, cut, last, firstPart + nA, nParts - nA, part
    );
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "A decomposition that shares the sand between the ranks by count"
        " (processorN/constant/cellDecomposition, for redistributePar)"
    );
    timeSelector::addOptions(true, false);
    argList::addOption
    (
        "cloud", "name", "Cloud name (default: sandCloud)"
    );
    argList::addOption
    (
        "cellWeight", "w",
        "A cell's weight in particles: the air's cost of a cell (default 1)"
    );

    #include "setRootCase.H"
    #include "createTime.H"

    if (!Pstream::parRun())
    {
        FatalErrorInFunction
            << "sandShotBalance shares a decomposed case between its ranks:"
            << " run it with mpirun -np N ... -parallel" << exit(FatalError);
    }

    instantList times = timeSelector::selectIfPresent(runTime, args);
    if (times.empty())
    {
        FatalErrorInFunction
            << "No time selected in " << runTime.path() << exit(FatalError);
    }
    runTime.setTime(times.last(), 0);

    #include "createMesh.H"

    const word cloudName = args.opt<word>("cloud", "sandCloud");
    const scalar cellWeight = args.opt<scalar>("cellWeight", 1);
    if (cellWeight < 0)
    {
        FatalErrorInFunction
            << "-cellWeight " << cellWeight << " is negative"
            << exit(FatalError);
    }

    // The particles in each cell at this time (none written: none here)
    scalarField weights(mesh.nCells(), cellWeight);
    label nParticles = 0;
    {
        passiveParticleCloud cloud(mesh, cloudName, false);
        for (const passiveParticle& p : cloud)
        {
            weights[p.cell()] += 1;
            ++nParticles;
        }
    }
    const label nTotal = returnReduce(nParticles, sumOp<label>());
    Info<< "Time = " << runTime.timeName() << ": " << nTotal
        << " particles of cloud " << cloudName << ", a cell weighs "
        << cellWeight << " particles" << nl;

    // The master cuts all the cells (centres and weights gathered; the
    // cells are few next to the particles) and sends each rank its part
    List<pointField> allCentres(Pstream::nProcs());
    List<scalarField> allWeights(Pstream::nProcs());
    allCentres[Pstream::myProcNo()] = mesh.cellCentres();
    allWeights[Pstream::myProcNo()] = weights;
    Pstream::gatherList(allCentres);
    Pstream::gatherList(allWeights);

    List<labelList> allParts(Pstream::nProcs());
    if (Pstream::master())
    {
        const pointField centres(ListListOps::combine<pointField>
        (
            allCentres, accessOp<pointField>()
        ));
        const scalarField w(ListListOps::combine<scalarField>
        (
            allWeights, accessOp<scalarField>()
        ));
        labelList order(identity(centres.size()));
        labelList part(centres.size(), -1);
        bisect
        (
            centres, w, order, 0, centres.size(), 0, Pstream::nProcs(), part
        );

        scalarField partWeight(Pstream::nProcs(), 0);
        labelList partCells(Pstream::nProcs(), 0);
        forAll(part, celli)
        {
            partWeight[part[celli]] += w[celli];
            ++partCells[part[celli]];
        }

        label start = 0;
        forAll(allParts, proci)
        {
            const label n = allCentres[proci].size();
            allParts[proci] = SubList<label>(part, n, start);
            start += n;

            Info<< "    rank " << proci << ": " << n << " cells and "
                << label(sum(allWeights[proci]) - cellWeight*n + 0.5)
                << " particles now; " << partCells[proci] << " cells and "
                << label(partWeight[proci] - cellWeight*partCells[proci] + 0.5)
                << " particles after" << nl;
        }
    }
    // (scatterList would keep each rank's own entry: send them instead)
    labelList myParts;
    if (Pstream::master())
    {
        for (label proci = 1; proci < Pstream::nProcs(); ++proci)
        {
            OPstream toProc(Pstream::commsTypes::scheduled, proci);
            toProc << allParts[proci];
        }
        myParts.transfer(allParts[0]);
    }
    else
    {
        IPstream fromMaster
        (
            Pstream::commsTypes::scheduled, Pstream::masterNo()
        );
        fromMaster >> myParts;
    }

    labelIOList cellDecomposition
    (
        IOobject
        (
            "cellDecomposition",
            mesh.facesInstance(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        myParts
    );
    cellDecomposition.write();

    // The manual method reading each rank's file, for redistributePar,
    // in the case's own system/ (not a processor's)
    if (Pstream::master())
    {
        dictionary balanceDict;
        balanceDict.add("numberOfSubdomains", Pstream::nProcs());
        balanceDict.add("method", word("manual"));
        dictionary coeffs;
        coeffs.add("dataFile", fileName("cellDecomposition"));
        balanceDict.add("coeffs", coeffs);

        OFstream os
        (
            runTime.globalPath()/runTime.system()/"decomposeParDict.balance"
        );
        IOobject header
        (
            "decomposeParDict", runTime.system(), runTime,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        );
        header.writeHeader(os, "dictionary");
        os  << "// sandShotBalance at " << runTime.timeName() << ": "
            << "each rank's cells' new rank in "
            << "processorN/constant/cellDecomposition" << nl << nl;
        balanceDict.write(os, false);
        IOobject::writeEndDivider(os);
    }

    Info<< "Wrote processor*/constant/cellDecomposition and "
        << "system/decomposeParDict.balance" << nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
