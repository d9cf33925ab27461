/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "ventSettings.H"
#include "calculatedFvPatchFields.H"
#include "surfaceFields.H"
#include "HashSet.H"
#include "wallPolyPatch.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(ventSettings, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::ventSettings::readNonNegative
(
    const dictionary& dict,
    const word& key
)
{
    const scalar value = dict.get<scalar>(key);
    if (value < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Vent entry " << key << " = " << value << " must not be "
            << "negative in " << dict.name() << nl << exit(FatalIOError);
    }
    return value;
}


void Foam::ventSettings::readResistance
(
    const dictionary& groupDict,
    ventGroup& group
)
{
    const dictionary& rDict = groupDict.subDict("resistance");
    const word type(rDict.get<word>("type"));

    if (type == "coefficients")
    {
        group.linear = readNonNegative(rDict, "linear");
        group.quadratic = readNonNegative(rDict, "quadratic");
        group.openAreaFraction =
            rDict.getOrDefault<scalar>("openAreaFraction", 1);
    }
    else if (type == "slots")
    {
        const scalar phi = rDict.get<scalar>("openAreaFraction");
        if (phi <= 0 || phi > 1)
        {
            FatalIOErrorInFunction(rDict)
                << "openAreaFraction = " << phi << " must be in (0, 1] in "
                << rDict.name() << nl << exit(FatalIOError);
        }
        const scalar w = readNonNegative(rDict, "slotWidth");
        const scalar L = readNonNegative(rDict, "slotDepth");
        if (w <= 0)
        {
            FatalIOErrorInFunction(rDict)
                << "slotWidth must be positive in " << rDict.name() << nl
                << exit(FatalIOError);
        }
        const scalar K =
            rDict.found("lossCoefficient")
          ? readNonNegative(rDict, "lossCoefficient")
          : 1.5;

        group.openAreaFraction = phi;
        group.linear = 12*muAir_*L/(sqr(w)*phi);
        group.quadratic = 0.5*K*rhoAir_/sqr(phi);
    }
    else
    {
        FatalIOErrorInFunction(rDict)
            << "Unknown vent resistance type " << type << " in "
            << rDict.name() << "; valid types: (coefficients slots)" << nl
            << exit(FatalIOError);
    }
}


void Foam::ventSettings::mapPlugs
(
    const dictionary& groupDict,
    ventGroup& group
)
{
    const dictionary* plugsDict = groupDict.findDict("plugs");
    if (!plugsDict)
    {
        return;
    }

    group.plugs.setSize(plugsDict->size());
    label plugi = 0;
    for (const entry& e : *plugsDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(*plugsDict)
                << "Vent plug " << e.keyword() << " of vent group "
                << group.name << " must be a dictionary (centre, diameter) "
                << "in " << plugsDict->name() << nl << exit(FatalIOError);
        }
        group.plugs[plugi++] = ventPlug(e.keyword(), e.dict());
    }

    // Each face of the group's patches: the share its plugs cover
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    const pointField& points = mesh_.points();
    scalarField plugArea(group.plugs.size(), Zero);
    for (const label patchi : group.patchIDs)
    {
        const polyPatch& pp = patches[patchi];
        const scalarField& magSf = mesh_.magSf().boundaryField()[patchi];
        scalarField& c = coverage_.boundaryFieldRef()[patchi];
        forAll(pp, facei)
        {
            scalar covered = 0;
            forAll(group.plugs, k)
            {
                const scalar a = group.plugs[k].coveredArea(pp[facei], points);
                plugArea[k] += a;
                covered += a;
            }
            c[facei] = min(covered/magSf[facei], 1);
        }
    }
    Pstream::listCombineGather(plugArea, plusEqOp<scalar>());
    Pstream::listCombineScatter(plugArea);

    forAll(group.plugs, k)
    {
        const ventPlug& plug = group.plugs[k];
        const dictionary& plugDict = plugsDict->subDict(plug.name());
        if (plugArea[k] <= 0)
        {
            wordList names(group.patchIDs.size());
            forAll(names, i)
            {
                names[i] = patches[group.patchIDs[i]].name();
            }
            FatalIOErrorInFunction(plugDict)
                << "Vent plug " << plug.name() << " of vent group "
                << group.name << " (centre " << plug.centre() << ", diameter "
                << plug.diameter() << ") lies off every face of the group's "
                << "patches " << names << ": its centre must be on one of "
                << "them, in " << plugDict.name() << nl << exit(FatalIOError);
        }
        if (plugArea[k] < 0.99*plug.area())
        {
            IOWarningInFunction(plugDict)
                << "Vent plug " << plug.name() << " of vent group "
                << group.name << ": only " << 100*plugArea[k]/plug.area()
                << " % of its area lies on the group's faces (it overhangs "
                << "their edge), in " << plugDict.name() << endl;
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ventSettings::ventSettings(const fvMesh& mesh)
:
    MeshObject<fvMesh, Foam::TopologicalMeshObject, ventSettings>(mesh),
    dict_
    (
        IOobject
        (
            "ventSettings",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    ),
    rhoAir_(0),
    muAir_(0),
    ambientPressure_(dict_.getOrDefault<scalar>("ambientPressure", 0)),
    clogging_(dict_.getOrDefault<bool>("clogging", false)),
    coverageFactor_(1),
    minOpenFraction_(0.05),
    groups_(),
    patchGroup_(mesh.boundaryMesh().size(), -1),
    openFraction_
    (
        IOobject
        (
            "ventOpenFraction",
            mesh.time().timeName(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("one", dimless, 1.0),
        calculatedFvPatchScalarField::typeName
    ),
    coverage_
    (
        IOobject
        (
            "ventCoverage",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("one", dimless, 1.0),
        calculatedFvPatchScalarField::typeName
    )
{
    const IOdictionary transport
    (
        IOobject
        (
            "transportProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    rhoAir_ = transport.get<dimensionedScalar>("rhoInf").value();
    muAir_ = rhoAir_*transport.get<dimensionedScalar>("nu").value();

    // Vents are walls to the sand (VentInteraction): the old keywords
    // that made them sinks are not read any more
    for (const word key : {"retention", "reboundCoeffs"})
    {
        if (dict_.found(key))
        {
            IOWarningInFunction(dict_)
                << key << " in " << dict_.name() << " is not used: vents are"
                << " walls to the sand, which rests against them with the"
                << " particle-wall law" << endl;
        }
    }

    if (clogging_)
    {
        const dictionary& cDict = dict_.subDict("cloggingCoeffs");
        coverageFactor_ = readNonNegative(cDict, "coverageFactor");
        minOpenFraction_ = readNonNegative(cDict, "minOpenFraction");
        if (minOpenFraction_ <= 0 || minOpenFraction_ > 1)
        {
            FatalIOErrorInFunction(cDict)
                << "minOpenFraction must be in (0, 1] in " << cDict.name()
                << nl << exit(FatalIOError);
        }
    }

    // Groups and their patches
    const dictionary& groupsDict = dict_.subDict("groups");
    const polyBoundaryMesh& patches = mesh.boundaryMesh();

    groups_.setSize(groupsDict.size());
    label groupi = 0;
    for (const entry& e : groupsDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(groupsDict)
                << "Vent group " << e.keyword() << " must be a dictionary in "
                << groupsDict.name() << nl << exit(FatalIOError);
        }
        const dictionary& gDict = e.dict();
        ventGroup& group = groups_[groupi];
        group.name = e.keyword();
        group.open = false;

        const wordRes patchNames(gDict.get<wordRes>("patches"));
        DynamicList<label> ids;
        for (const wordRe& name : patchNames)
        {
            const keyType key
            (
                name,
                name.isPattern() ? keyType::REGEX : keyType::LITERAL
            );
            ids.append(patches.indices(key));
        }
        group.patchIDs = labelHashSet(ids).sortedToc();
        if (group.patchIDs.empty())
        {
            FatalIOErrorInFunction(gDict)
                << "Vent group " << group.name << ": no patch of the mesh "
                << "matches patches " << patchNames << " in " << gDict.name()
                << nl << "Patches: " << patches.names() << nl
                << exit(FatalIOError);
        }
        for (const label patchi : group.patchIDs)
        {
            if (!isA<wallPolyPatch>(patches[patchi]))
            {
                FatalIOErrorInFunction(gDict)
                    << "Vent group " << group.name << ": patch "
                    << patches[patchi].name() << " is of type "
                    << patches[patchi].type() << "; a vent insert is steel"
                    << " the sand rests against, so its patch must be of "
                    << "type wall (constant/polyMesh/boundary, or patchInfo"
                    << " in snappyHexMeshDict), in " << gDict.name() << nl
                    << exit(FatalIOError);
            }
            if (patchGroup_[patchi] >= 0)
            {
                FatalIOErrorInFunction(gDict)
                    << "Patch " << patches[patchi].name() << " is in vent "
                    << "groups " << groups_[patchGroup_[patchi]].name
                    << " and " << group.name << " in " << dict_.name() << nl
                    << exit(FatalIOError);
            }
            patchGroup_[patchi] = groupi;
        }

        readResistance(gDict, group);
        mapPlugs(gDict, group);
        ++groupi;
    }

    // The vent setting: which groups are open
    const wordList openGroups(dict_.get<wordList>("openGroups"));
    for (const word& name : openGroups)
    {
        bool found = false;
        for (ventGroup& group : groups_)
        {
            if (group.name == name)
            {
                group.open = true;
                found = true;
            }
        }
        if (!found)
        {
            wordList names(groups_.size());
            forAll(groups_, i)
            {
                names[i] = groups_[i].name;
            }
            FatalIOErrorInFunction(dict_)
                << "openGroups names vent group " << name << ", which is "
                << "not defined in groups of " << dict_.name() << nl
                << "Defined groups: " << names << nl << exit(FatalIOError);
        }
    }

    Info<< "Vent settings (" << dict_.name() << "):" << nl;
    forAll(groups_, i)
    {
        const ventGroup& group = groups_[i];
        const scalar area = openArea(i);
        Info<< "    " << group.name << ": " << (group.open ? "open" : "closed")
            << ", patches";
        for (const label patchi : group.patchIDs)
        {
            Info<< ' ' << patches[patchi].name();
        }
        Info<< ", dp = " << group.linear << " u + " << group.quadratic
            << " |u| u Pa, open face area " << 1e6*area << " mm^2";
        if (group.plugs.size())
        {
            scalar plugsArea = 0;
            for (const ventPlug& plug : group.plugs)
            {
                plugsArea += plug.area();
            }
            Info<< " (" << group.plugs.size() << " plugs of " << 1e6*plugsArea
                << " mm^2)";
        }
        Info<< nl;
    }
    Info<< "    sand at vents: walls (resting sand counts as retained),"
        << " clogging " << (clogging_ ? "on" : "off") << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::ventSettings::openArea(const label groupi) const
{
    scalar area = 0;
    for (const label patchi : groups_[groupi].patchIDs)
    {
        area += sum(coverage(patchi)*mesh_.magSf().boundaryField()[patchi]);
    }
    return returnReduce(area, sumOp<scalar>());
}


void Foam::ventSettings::requireVent
(
    const label patchi,
    const word& fieldName,
    const word& conditionType
) const
{
    if (patchGroup_[patchi] < 0)
    {
        FatalErrorInFunction
            << "Patch " << mesh_.boundaryMesh()[patchi].name()
            << " of field " << fieldName << " is of type " << conditionType
            << " but belongs to no vent group in " << dict_.name()
            << exit(FatalError);
    }
}


Foam::scalar Foam::ventSettings::resistance
(
    const label patchi,
    const label facei,
    const scalar magU
) const
{
    const ventGroup& group = groups_[patchGroup_[patchi]];
    const scalar f = passFraction(patchi, facei);
    return group.linear/f + group.quadratic*magU/sqr(f);
}


void Foam::ventSettings::setCoveredArea
(
    const label patchi,
    const scalarField& area
) const
{
    if (!clogging_ || patchGroup_[patchi] < 0)
    {
        return;
    }

    scalarField& f = openFraction_.boundaryFieldRef()[patchi];
    const scalarField& faceArea = mesh_.magSf().boundaryField()[patchi];
    forAll(f, facei)
    {
        f[facei] =
            max(1 - coverageFactor_*area[facei]/faceArea[facei], minOpenFraction_);
    }
}


// ************************************************************************* //
