// Carrier phase (air) fields the cloud needs: density, velocity, viscosity.
// The air is at rest in this DEM-only solver; U's boundary conditions give
// the wall velocities that the particle-wall contacts see.

#include "readGravitationalAcceleration.H"

Info<< "Reading transportProperties\n" << endl;

IOdictionary transportProperties
(
    IOobject
    (
        "transportProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ_IF_MODIFIED,
        IOobject::NO_WRITE
    )
);

const dimensionedScalar rhoAir("rhoInf", dimDensity, transportProperties);
const dimensionedScalar nuAir("nu", dimViscosity, transportProperties);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

volScalarField rho
(
    IOobject("rho", runTime.timeName(), mesh),
    mesh,
    rhoAir
);

volScalarField mu
(
    IOobject("mu", runTime.timeName(), mesh),
    mesh,
    rhoAir*nuAir
);

const word cloudName(args.getOrDefault<word>("cloud", "sandCloud"));

Info<< "Constructing cloud " << cloudName << endl;
basicKinematicCollidingCloud sandCloud(cloudName, rho, U, mu, g);
