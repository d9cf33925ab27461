// The air's momentum predictor (as DPMFoam's UcEqn.H): alpha_c-weighted,
// the cloud's implicit momentum source in the matrix, its explicit part and
// gravity as face forces in the flux
fvVectorMatrix UEqn
(
    fvm::ddt(alphac, U) + fvm::div(alphaPhi, U)
  - fvm::Sp(fvc::ddt(alphac) + fvc::div(alphaPhi), U)
  + air.turbulence().divDevRhoReff(U)
 ==
    (1.0/rho)*cloudSU
);

UEqn.relax();

volScalarField rAU(1.0/UEqn.A());
surfaceScalarField rAUf("Dp", fvc::interpolate(rAU));

const surfaceScalarField phiForces
(
    fvc::flux(rAU*cloudVolSUSu/rho) + rAUf*(g & mesh.Sf())
);

if (pimple.momentumPredictor())
{
    solve
    (
        UEqn
     ==
        air.reconstruct
        (
            phiForces/rAUf - fvc::snGrad(p)*mesh.magSf()
        )
    );
}
