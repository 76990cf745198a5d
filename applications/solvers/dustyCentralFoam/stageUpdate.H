/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dustyFoam: dusty-gas flow over bodies
   \\    /   O peration     | on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of dustyFoam, distributed under the GNU General Public
    License v3 or later, like the OpenFOAM it builds on.

Description
    One stage of dustyCentralFoam: q = q^n - alpha dt R(q_previous stage)
    for rho, rhoU and rhoE, with the viscous and heat-conduction
    corrections implicit and scaled by alpha. The ddt terms measure from the
    old-time level q^n (the time index changes once per step, so oldTime()
    is q^n in every stage); the fluxes are those of centralFluxes.H, the
    viscous work that of viscousWork.H.

\*---------------------------------------------------------------------------*/

{
    const dimensionedScalar alpha("alpha", dimless, stageCoeffs[stagei]);

    const volScalarField muEff("muEff", turbulence->muEff());
    const volTensorField tauMC("tauMC", muEff*dev2(Foam::T(fvc::grad(U))));

    // Density
    solve(fvm::ddt(rho) + alpha*fvc::div(phi));

    // Momentum: convection, then the implicit viscous correction
    solve(fvm::ddt(rhoU) + alpha*fvc::div(phiUp));

    U.ref() = rhoU()/rho();
    U.correctBoundaryConditions();
    rhoU.boundaryFieldRef() == rho.boundaryField()*U.boundaryField();

    if (!inviscid)
    {
        solve
        (
            fvm::ddt(rho, U) - fvc::ddt(rho, U)
          - alpha*fvm::laplacian(muEff, U)
          - alpha*fvc::div(tauMC)
        );
        rhoU = rho*U;
    }

    // Energy: convection and viscous work, then implicit conduction
    #include "viscousWork.H"

    solve
    (
        fvm::ddt(rhoE)
      + alpha*fvc::div(phiEp)
      - alpha*fvc::div(sigmaDotU)
    );

    e = rhoE/rho - 0.5*magSqr(U);
    e.correctBoundaryConditions();
    thermo.correct();
    rhoE.boundaryFieldRef() ==
        rho.boundaryField()*(e.boundaryField() + 0.5*magSqr(U.boundaryField()));

    if (!inviscid)
    {
        solve
        (
            fvm::ddt(rho, e) - fvc::ddt(rho, e)
          - alpha*fvm::laplacian(turbulence->alphaEff(), e)
        );
        thermo.correct();
        rhoE = rho*(e + 0.5*magSqr(U));
    }

    p.ref() = rho()/psi();
    p.correctBoundaryConditions();
    rho.boundaryFieldRef() == psi.boundaryField()*p.boundaryField();
}

// ************************************************************************* //
