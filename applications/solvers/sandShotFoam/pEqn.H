// The air's pressure corrector (as DPMFoam's pEqn.H), with the vents'
// Robin condition on the flux and the sand's displacement in the
// continuity (d(alpha_c)/dt)
{
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA) + alphacf*rAUf*fvc::ddtCorr(U, phi)
    );

    if (p.needReference())
    {
        adjustPhi(phiHbyA, U, p);
    }

    phiHbyA += phiForces;

    // Flux-consistent walls and the vents' Robin condition
    constrainPressure(p, U, phiHbyA, rAUf);
    ventPressureFvPatchScalarField::constrainVents
    (
        p, U, phiHbyA, rAUf, alphacf
    );

    // Non-orthogonal pressure corrector loop
    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(alphacf*rAUf, p)
         ==
            fvc::ddt(alphac) + fvc::div(alphacf*phiHbyA)
        );

        pEqn.setReference(air.pRefCell(), air.pRefValue());

        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - pEqn.flux()/alphacf;

            p.relax();

            U = HbyA
              + rAU*air.reconstruct
                (
                    (phiForces - pEqn.flux()/alphacf)/rAUf
                );
            U.correctBoundaryConditions();
        }
    }
}
