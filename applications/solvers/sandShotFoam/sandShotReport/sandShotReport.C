/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "sandShotReport.H"
#include "VentInteraction.H"
#include "shotColumn.H"
#include "rankReductions.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Patch-interaction models are instantiated on the cloud's kinematic base
typedef Foam::VentInteraction
<
    Foam::basicKinematicCollidingCloud::kinematicCloudType
> ventInteractionType;

const ventInteractionType* ventInteraction
(
    const Foam::basicKinematicCollidingCloud& cloud
)
{
    return dynamic_cast<const ventInteractionType*>(&cloud.patchInteraction());
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::autoPtr<Foam::OFstream> Foam::sandShotReport::openFile
(
    const fileName& dir,
    const word& name,
    const string& header
) const
{
    autoPtr<OFstream> os(new OFstream(dir/name));
    os().precision(10);
    os() << header.c_str() << nl;
    return os;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sandShotReport::sandShotReport
(
    const sandShotCloud& cloud,
    const airPhase& air
)
:
    cloud_(cloud),
    air_(air),
    ambientPressure_(101325),
    maxPressureRatio_(0),
    maxVentMach_(0),
    pressureWarned_(false),
    machWarned_(false)
{
    // (every processor: reading the header is collective)
    const bool column = shotColumn::present(cloud.mesh());
    if (column)
    {
        ambientPressure_ =
            IOdictionary
            (
                IOobject
                (
                    "shotColumn",
                    cloud.mesh().time().constant(),
                    cloud.mesh(),
                    IOobject::MUST_READ,
                    IOobject::NO_WRITE,
                    false
                )
            ).get<scalar>("ambientPressure");
    }

    const ventInteractionType* vents = ventInteraction(cloud);
    if (vents)
    {
        const List<ventSettings::ventGroup>& groups = vents->vents().groups();
        groupNames_.setSize(groups.size());
        groupPatches_.setSize(groups.size());
        forAll(groups, i)
        {
            groupNames_[i] = groups[i].name;
            groupPatches_[i] = groups[i].patchIDs;
        }
    }

    if (Pstream::master())
    {
        const Time& runTime = cloud.mesh().time();
        const fileName dir
        (
            runTime.globalPath()/"postProcessing"/"sandShot"
           /runTime.timeName()
        );
        mkDir(dir);

        string groups;
        for (const word& name : groupNames_)
        {
            groups += " " + name;
        }

        massFile_ = openFile
        (
            dir, "sandMass.dat",
            "# Sand mass balance [kg] of cloud " + cloud.name() + "\n"
            "# imbalance = injected - inDomain - retained - escaped\n"
            "# retained per vent group follows\n"
            "# t injected inDomain retained escaped imbalance" + groups
        );

        overlapFile_ = openFile
        (
            dir, "overlap.dat",
            "# Contact overlap over the smaller radius (contactOverlap), the"
            " largest and the mean over\n# the step's contacts and collision"
            " sub-steps, and the contacts counted\n# t max mean contacts"
        );

        if (air.coupled())
        {
            ventFlowFile_ = openFile
            (
                dir, "ventAirMassFlow.dat",
                "# Air mass flow [kg/s] out of the chamber through each vent"
                " group (negative: in)\n# t" + groups
            );
            pressureFile_ = openFile
            (
                dir, "chamberPressure.dat",
                "# Volume-averaged gauge pressure of the air [Pa]\n# t p"
            );
            airBalanceFile_ = openFile
            (
                dir, "airBalance.dat",
                "# Air volume balance: flow in through open patches and out"
                " through vents [m^3/s],\n# air volume in the chamber"
                " (integral of alpha_c) and sand volume injected [m^3]\n"
                "# t airIn airOut airVolume sandVolumeInjected"
            );
        }
        if (column)
        {
            // Written while a model of the run uses the column
            shotFile_ = openFile
            (
                dir, "shot.dat",
                "# The shot column (constant/shotColumn): hopper and chamber"
                " (at the slot) gauge pressures [Pa],\n# air in [m^3/s],"
                " sand in [kg/s], sand speed in the slot [m/s]\n"
                "# t hopper chamber airIn sandIn sandSpeed"
            );
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sandShotReport::write()
{
    const Time& runTime = cloud_.mesh().time();

    scalar injected = 0;
    forAll(cloud_.injectors(), i)
    {
        injected += cloud_.injectors()[i].massInjected();
    }
    const scalar inCloud = returnReduce(cloud_.massInSystem(), sumOp<scalar>());

    const ventInteractionType* vents = ventInteraction(cloud_);
    const scalarList retainedByGroup
    (
        vents ? vents->massRetained() : scalarList()
    );
    const scalar retained = sum(retainedByGroup);
    const scalar escaped =
        vents ? vents->massEscaped() : injected - inCloud;
    const scalar inDomain = inCloud - retained;
    const scalar imbalance = injected - inDomain - retained - escaped;

    const scalar elapsed = runTime.elapsedClockTime();
    const scalar done =
        (runTime.value() - runTime.startTime().value())
       /max(runTime.endTime().value() - runTime.startTime().value(), VSMALL);

    // The contacts' overlap over radius this step (contactOverlap; its
    // warning before the progress line, not inside it)
    const contactOverlap::sample overlap = contactOverlap::New(cloud_).take();

    Info<< "progress: t = " << runTime.timeName()
        << " s, particles = " << rankReductions::sum(cloud_.size())
        << ", sand injected = " << injected
        << " kg, in domain = " << inDomain
        << " kg, retained = " << retained
        << " kg, escaped = " << escaped << " kg";
    if (air_.coupled())
    {
        Info<< ", Co = " << air_.CourantNumber()
            << ", p mean = " << air_.meanPressure() << " Pa";
    }
    Info<< ", overlap max " << std::round(1e4*overlap.max)/100 << " % mean "
        << std::round(1e4*overlap.mean)/100 << " %";
    Info<< ", wall time left ~ "
        << (done > 0 ? max(elapsed*(1 - done)/done, 0) : 0) << " s" << endl;

    // The column, when the injection or the slot's air uses it
    const bool column =
        cloud_.mesh().thisDb().foundObject<shotColumn>(shotColumn::typeName);
    shotColumn::flows shotFlows{0, 0, 0};
    scalar hopper = 0, chamber = 0;
    if (column)
    {
        const shotColumn& sc = shotColumn::New(cloud_.mesh());
        shotFlows = sc.current();
        hopper = sc.hopperGauge();
        chamber = sc.chamberGauge();
        Info<< "shot: hopper " << hopper/1e5 << " bar, chamber at slot "
            << chamber << " Pa, air in " << shotFlows.airVolumeFlow*1e3
            << " L/s, sand in " << shotFlows.sandMassFlow << " kg/s at "
            << shotFlows.sandSpeed << " m/s" << endl;
    }

    // Air mass flow [kg/s] out of each patch (all processors; zero
    // without the air)
    const scalarField patchFlow(air_.patchMassFlow());

    // The incompressible air's validity
    scalar airIn = 0, airOut = 0, airVolume = 0;
    if (air_.coupled())
    {
        const scalar pMax = air_.maxGaugePressure();
        const scalar ratio = pMax/(ambientPressure_ + max(pMax, 0));
        scalar mach = 0;
        const surfaceScalarField& alphaPhi = air_.alphaPhi();
        const fvMesh& mesh = cloud_.mesh();
        if (vents)
        {
            const ventSettings& vs = vents->vents();
            for (const ventSettings::ventGroup& group : vs.groups())
            {
                for (const label patchi : group.patchIDs)
                {
                    // In the insert's slots: the face's superficial speed
                    // over its open fraction (plug cover, clogging, slots),
                    // on the faces that pass air
                    const scalarField& flux = alphaPhi.boundaryField()[patchi];
                    const scalarField& area =
                        mesh.magSf().boundaryField()[patchi];
                    forAll(flux, facei)
                    {
                        const scalar f = vs.passFraction(patchi, facei);
                        if (f > 0)
                        {
                            mach = max
                            (
                                mach,
                                mag(flux[facei])
                               /(area[facei]*group.openAreaFraction*f*343.0)
                            );
                        }
                    }
                }
            }
            mach = rankReductions::max(mach);
        }
        maxPressureRatio_ = max(maxPressureRatio_, ratio);
        maxVentMach_ = max(maxVentMach_, mach);
        if (ratio > 0.05 && !pressureWarned_)
        {
            pressureWarned_ = true;
            WarningInFunction
                << "t = " << runTime.timeName() << " s: the chamber's "
                << "largest gauge pressure is " << ratio*100 << " % of the "
                << "absolute pressure: beyond the incompressible range "
                << "(5 %), the air's density would change by that much"
                << endl;
        }
        if (mach > 0.3 && !machWarned_)
        {
            machWarned_ = true;
            WarningInFunction
                << "t = " << runTime.timeName() << " s: Mach number "
                << mach << " in a vent insert: beyond the incompressible "
                << "range (0.3)" << endl;
        }
        Info<< "air: p max/p abs = " << ratio << ", vent Mach = " << mach
            << endl;

        forAll(patchFlow, patchi)
        {
            const scalar volumeFlow = patchFlow[patchi]/air_.rhoInf();
            const bool isVent = vents && vents->vents().groupOfPatch(patchi) >= 0;
            if (isVent)
            {
                airOut += volumeFlow;
            }
            else
            {
                airIn -= volumeFlow;
            }
        }
        airVolume = gSum(air_.alphac().primitiveField()*mesh.V());
    }
    const scalar sandVolume = injected/cloud_.constProps().rho0();

    if (runTime.writeTime() && groupNames_.size())
    {
        Info<< "sand retained at vents:";
        forAll(groupNames_, i)
        {
            Info<< ' ' << groupNames_[i] << " = " << retainedByGroup[i]
                << " kg";
        }
        Info<< endl;
    }

    // Air flow through each vent group (all processors)
    scalarList ventFlow(groupNames_.size(), Zero);
    if (air_.coupled())
    {
        forAll(groupPatches_, i)
        {
            for (const label patchi : groupPatches_[i])
            {
                ventFlow[i] += patchFlow[patchi];
            }
        }
    }
    const scalar pMean = air_.meanPressure();

    if (Pstream::master())
    {
        OFstream& mass = massFile_();
        mass<< runTime.value() << ' ' << injected << ' ' << inDomain << ' '
            << retained << ' ' << escaped << ' ' << imbalance;
        for (const scalar m : retainedByGroup)
        {
            mass<< ' ' << m;
        }
        mass<< endl;

        overlapFile_() << runTime.value() << ' ' << overlap.max << ' '
            << overlap.mean << ' ' << overlap.contacts << endl;

        if (air_.coupled())
        {
            OFstream& flow = ventFlowFile_();
            flow<< runTime.value();
            for (const scalar q : ventFlow)
            {
                flow<< ' ' << q;
            }
            flow<< endl;

            pressureFile_() << runTime.value() << ' ' << pMean << endl;

            airBalanceFile_() << runTime.value() << ' ' << airIn << ' '
                << airOut << ' ' << airVolume << ' ' << sandVolume << endl;
        }
        if (column && shotFile_.valid())
        {
            shotFile_() << runTime.value() << ' ' << hopper << ' ' << chamber
                << ' ' << shotFlows.airVolumeFlow << ' '
                << shotFlows.sandMassFlow << ' ' << shotFlows.sandSpeed
                << endl;
        }
    }

    if (runTime.writeTime())
    {
        summary();
    }
}


void Foam::sandShotReport::summary() const
{
    const contactOverlap& overlap = contactOverlap::New(cloud_);
    Info<< "overlap check: largest overlap/radius = " << overlap.runMax()
        << " (warning above " << overlap.warningRatio() << ")" << endl;
    if (air_.coupled())
    {
        Info<< "incompressible check: largest chamber gauge/absolute "
            << "pressure = " << maxPressureRatio_ << " (range 0.05), "
            << "largest vent Mach number = " << maxVentMach_
            << " (range 0.3)" << endl;
    }
}


// ************************************************************************* //
