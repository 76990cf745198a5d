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
    One implicit pseudo-time step of dustyCentralFoam: matrix-free LU-SGS
    (lower-upper symmetric Gauss-Seidel; Jameson & Yoon, AIAA J. 25 (1987)
    929; in the matrix-free form for unstructured meshes of Luo, Baum &
    Loehner, J. Comput. Phys. 146 (1998) 664, and Sharov &
    Nakahashi, AIAA J. 36 (1998) 484) on the residual of rhoCentralFoam.

    The residual R(q) of cell i (integrated over its volume V_i) is the
    steady part of rhoCentralFoam's equations: the Kurganov-Tadmor
    convective fluxes of centralFluxes.H, the viscous stress and its work
    (viscousWork.H) and the heat conduction, all explicit,

    \f[
        R_\rho = \sum_f \phi_f, \quad
        R_{\rho U} = \sum_f \phi_{U,f} + p_f S_f
            - \nabla\cdot(\mu\nabla U) - \nabla\cdot\tau_{MC}, \quad
        R_{\rho E} = \sum_f \phi_{E,f} - \sum_f \sigma_f\cdot U_f
            - \nabla\cdot(\alpha_{eff}\nabla e),
    \f]

    so the steady state is that of the explicit update to round-off. The
    implicit operator is the first-order Rusanov linearisation of the
    fluxes, the increment of the flux through face f of cell i

    \f[
        \delta F_f = \tfrac12 [A_i \delta q_i + A_j \delta q_j] \cdot S_f
            - \tfrac12 \psi_f (\delta q_j - \delta q_i),
        \quad
        \psi_f = \omega (|U_f\cdot S_f| + c_f |S_f|)
            + 2 \frac{\max(4\mu/3, \alpha_{eff})}{\rho_f}
              \frac{|S_f|}{|d_f|},
    \f]

    (omega >= 1 the spectral-radius factor, d_f the distance of the cell
    centres; A_i dq_i summed over the closed cell's faces vanishes), which
    gives the scalar diagonal D_i = V_i/dt_i + 1/2 sum_f psi_f and the
    off-diagonal products 1/2 [F(q_j + dq_j) - F(q_j)].S_f - 1/2 psi_f
    dq_j, F the Euler flux: no Jacobian is stored. With the cells in
    OpenFOAM's order (owner < neighbour on every internal face) the lower
    part is the owner side of a cell's faces; one forward and one backward
    sweep solve (D + L) D^-1 (D + U) dq = -R:

    \f[
        \delta q^*_i = D_i^{-1}\Big[-R_i - \sum_{j<i} L_{ij}\delta q^*_j\Big],
        \quad
        \delta q_i = \delta q^*_i - D_i^{-1}\sum_{j>i} U_{ij}\delta q_j .
    \f]

    Further pairs of sweeps (nSweeps > 1) are symmetric Gauss-Seidel
    iterations on (D + L + U) dq = -R, each cell from its neighbours'
    latest increments. Boundary and processor faces enter the diagonal
    only (the neighbour's increment is taken as zero: on several ranks the
    sweeps are block-Jacobi). dt_i is the local time step of rhoCentralFoam's
    setRDeltaT.H at controlDict's maxCo, which for LU-SGS may be far above
    1 (the operator is diagonally dominant for any dt). An increment that
    would lower rho or T by more than half in a cell is scaled down there
    (it is not at convergence, so the steady state is unchanged).

\*---------------------------------------------------------------------------*/

{
    // Old-time levels: the change monitors compare with the step's start
    rho.oldTime();
    rhoU.oldTime();
    rhoE.oldTime();

    const volScalarField muEff("muEff", turbulence->muEff());
    const volScalarField alphaEff("alphaEff", turbulence->alphaEff());
    const volTensorField tauMC("tauMC", muEff*dev2(Foam::T(fvc::grad(U))));

    // Residual R, integrated over each cell; rhs = -R
    const scalarField& V = mesh.V().field();
    scalarField rhsRho(-V*fvc::div(phi)().primitiveField());
    vectorField rhsRhoU(-V*fvc::div(phiUp)().primitiveField());
    scalarField rhsRhoE(-V*fvc::div(phiEp)().primitiveField());
    if (!inviscid)
    {
        #include "viscousWork.H"

        rhsRhoU +=
            V
           *(
                fvc::laplacian(muEff, U)
              + fvc::div(tauMC)
            )().primitiveField();
        rhsRhoE +=
            V
           *(
                fvc::div(sigmaDotU)
              + fvc::laplacian(alphaEff, e)
            )().primitiveField();
    }

    // Cell states and the pressure of a conservative state,
    // p = (gamma - 1) (rhoE - |rhoU|^2/(2 rho) - rho e0), e0 = e - Cv T
    const scalarField& rhoI = rho.primitiveField();
    const vectorField& rhoUI = rhoU.primitiveField();
    const scalarField& rhoEI = rhoE.primitiveField();
    const vectorField& UI = U.primitiveField();
    const scalarField& cI = c.primitiveField();
    const scalarField gm1(thermo.gamma()().primitiveField() - 1);
    const scalarField Cv(thermo.Cv()().primitiveField());
    const scalarField e0(e.primitiveField() - Cv*T.primitiveField());
    scalarField nu(mesh.nCells(), Zero);
    if (!inviscid)
    {
        nu = max(4.0/3.0*muEff.primitiveField(), alphaEff.primitiveField())
            /rhoI;
    }

    // Euler flux through S of the state (r, m, E) of cell k
    auto eulerFlux = [&]
    (
        const label k,
        const scalar r,
        const vector& m,
        const scalar E,
        const vector& S,
        scalar& fr,
        vector& fm,
        scalar& fE
    )
    {
        const scalar un = (m & S)/r;
        const scalar pk = gm1[k]*(E - 0.5*magSqr(m)/r - r*e0[k]);
        fr = r*un;
        fm = un*m + pk*S;
        fE = un*(E + pk);
    };

    // Off-diagonal product of face f (normal S out of the cell being
    // solved) with the increment of its neighbour j: subtracted from sums
    auto offDiagonal = [&]
    (
        const label j,
        const vector& S,
        const scalar psiF,
        const scalar dr,
        const vector& dm,
        const scalar dE,
        scalar& sr,
        vector& sm,
        scalar& sE
    )
    {
        scalar fr0, fE0, fr1, fE1;
        vector fm0, fm1;
        eulerFlux(j, rhoI[j], rhoUI[j], rhoEI[j], S, fr0, fm0, fE0);
        eulerFlux
        (
            j, rhoI[j] + dr, rhoUI[j] + dm, rhoEI[j] + dE, S, fr1, fm1, fE1
        );
        sr -= 0.5*(fr1 - fr0 - psiF*dr);
        sm -= 0.5*(fm1 - fm0 - psiF*dm);
        sE -= 0.5*(fE1 - fE0 - psiF*dE);
    };

    // Spectral radii of the faces and the diagonal
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const vectorField& Sf = mesh.Sf().primitiveField();
    const scalarField& magSf = mesh.magSf().primitiveField();
    const vectorField& Cc = mesh.C().primitiveField();

    scalarField psiF(mesh.nInternalFaces());
    scalarField D(V*(LTS ? trDeltaT().primitiveField() : scalarField
    (
        mesh.nCells(), 1/runTime.deltaTValue()
    )));
    forAll(psiF, facei)
    {
        const label i = own[facei];
        const label j = nei[facei];
        psiF[facei] =
            lusgsOmega
           *(
                mag(0.5*(UI[i] + UI[j]) & Sf[facei])
              + 0.5*(cI[i] + cI[j])*magSf[facei]
            )
          + (nu[i] + nu[j])*magSf[facei]/mag(Cc[j] - Cc[i]);
        D[i] += 0.5*psiF[facei];
        D[j] += 0.5*psiF[facei];
    }
    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& patch = mesh.boundary()[patchi];
        const labelUList& faceCells = patch.faceCells();
        const vectorField& pSf = patch.Sf();
        const vectorField pd(patch.delta());
        forAll(faceCells, k)
        {
            const label i = faceCells[k];
            D[i] +=
                0.5*lusgsOmega*(mag(UI[i] & pSf[k]) + cI[i]*mag(pSf[k]))
              + nu[i]*mag(pSf[k])/mag(pd[k]);
        }
    }

    // Symmetric Gauss-Seidel sweeps on (D + L + U) dq = -R: forward, then
    // backward, each cell from its neighbours' latest increments. The first
    // pair is LU-SGS, (D + L) D^-1 (D + U) dq = -R (the forward sweep sees
    // zero increments above, the backward one the forward's below).
    const cellList& cellFaces = mesh.cells();
    const label nInternal = mesh.nInternalFaces();
    scalarField dRho(mesh.nCells(), Zero);
    vectorField dRhoU(mesh.nCells(), Zero);
    scalarField dRhoE(mesh.nCells(), Zero);

    auto relaxCell = [&](const label i)
    {
        scalar sr = rhsRho[i];
        vector sm = rhsRhoU[i];
        scalar sE = rhsRhoE[i];
        for (const label facei : cellFaces[i])
        {
            if (facei < nInternal)
            {
                const bool owner = (own[facei] == i);
                const label j = owner ? nei[facei] : own[facei];
                offDiagonal
                (
                    j, owner ? Sf[facei] : -Sf[facei], psiF[facei],
                    dRho[j], dRhoU[j], dRhoE[j], sr, sm, sE
                );
            }
        }
        dRho[i] = sr/D[i];
        dRhoU[i] = sm/D[i];
        dRhoE[i] = sE/D[i];
    };

    for (label sweep = 0; sweep < lusgsSweeps; ++sweep)
    {
        for (label i = 0; i < mesh.nCells(); ++i)
        {
            relaxCell(i);
        }
        for (label i = mesh.nCells() - 1; i >= 0; --i)
        {
            relaxCell(i);
        }
    }

    // Positivity: at most half of rho and of T removed in one step
    label nLimited = 0;
    forAll(dRho, i)
    {
        scalar f = 1;
        for (label k = 0; k < 10; ++k)
        {
            const scalar r = rhoI[i] + f*dRho[i];
            const scalar rE =
                rhoEI[i] + f*dRhoE[i]
              - 0.5*magSqr(rhoUI[i] + f*dRhoU[i])/max(r, SMALL);
            const scalar Tnew = (rE/max(r, SMALL) - e0[i])/Cv[i];
            if (r >= 0.5*rhoI[i] && Tnew >= 0.5*T[i])
            {
                break;
            }
            f *= 0.5;
        }
        if (f < 1)
        {
            ++nLimited;
            dRho[i] *= f;
            dRhoU[i] *= f;
            dRhoE[i] *= f;
        }
    }
    if (returnReduce(nLimited, sumOp<label>()))
    {
        Info<< "LUSGS: increment limited in "
            << returnReduce(nLimited, sumOp<label>()) << " cells" << endl;
    }

    rho.primitiveFieldRef() += dRho;
    rhoU.primitiveFieldRef() += dRhoU;
    rhoE.primitiveFieldRef() += dRhoE;

    // The primitive variables and the boundary values, as in stageUpdate.H
    U.ref() = rhoU()/rho();
    U.correctBoundaryConditions();
    rhoU.boundaryFieldRef() == rho.boundaryField()*U.boundaryField();

    e = rhoE/rho - 0.5*magSqr(U);
    e.correctBoundaryConditions();
    thermo.correct();
    rhoE.boundaryFieldRef() ==
        rho.boundaryField()*(e.boundaryField() + 0.5*magSqr(U.boundaryField()));

    p.ref() = rho()/psi();
    p.correctBoundaryConditions();
    rho.boundaryFieldRef() == psi.boundaryField()*p.boundaryField();
}

// ************************************************************************* //
