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

Application
    dustyCentralFoam

Group
    grpCompressibleSolvers

Description
    rhoCentralFoam (Kurganov & Tadmor's central-upwind fluxes, J. Comput.
    Phys. 160 (2000) 241, eqs. 4.1-4.4 and 4.13; Greenshields et al., Int.
    J. Numer. Meth. Fluids 63 (2010) 1, eqs. 7-12; psiThermo, laminar or
    turbulent) with a multi-stage explicit update in each time step, or an
    implicit LU-SGS step (lusgsUpdate.H), for steady states by local time
    stepping.

    Stock rhoCentralFoam advances each iteration by one forward-Euler step.
    Where the limiters are inactive (smooth, well resolved flow: ratio of
    successive gradients r near 1, psi(r) near 1) its face values are
    central and the semi-discrete operator has eigenvalues z = dt lambda
    near the imaginary axis, z = i y, where forward Euler amplifies,
    |1 + i y|^2 = 1 + y^2 (Hirsch, Numerical Computation of Internal and
    External Flows, vol. 1, 2nd ed., sec. 8.3). Such a mode grows until the
    limiter clips it, and the iteration ends in a limit cycle; on the
    cylinder's medium mesh it sits at the sonic line of the boundary layer.

    Here each time step is m stages of the low-storage scheme for steady
    flows (Jameson, Schmidt & Turkel, AIAA 81-1259, 1981),

    \f[
        q^{(0)} = q^n, \quad
        q^{(k)} = q^n - \alpha_k \Delta t\, R(q^{(k-1)}), \quad
        q^{n+1} = q^{(m)}, \quad \alpha_m = 1,
    \f]

    whose amplification factor for the linear problem is the polynomial
    g(z) = 1 + z + alpha_{m-1} z^2 + alpha_{m-1} alpha_{m-2} z^3 + ... With
    alpha = (1/3, 1/2, 1) it is the third-order Runge-Kutta polynomial
    1 + z + z^2/2 + z^3/6, stable on the imaginary axis for |y| <= sqrt(3)
    and on the negative real axis to z = -2.51. (Coefficients tuned for
    upwind schemes, e.g. van Leer, Tai & Powell's (0.1481, 0.4, 1), have
    alpha_{m-1} < 1/2 and amplify on the imaginary axis, as forward Euler
    does.) R is rhoCentralFoam's residual: the Kurganov-Tadmor convective
    fluxes of the stage's state (centralFluxes.H), the explicit viscous
    terms, and the viscous and heat-conduction corrections, implicit as in
    rhoCentralFoam and scaled by alpha_k (stageUpdate.H). The time step
    (global or local) is set once per step, from the first stage. With
    coeffs (1) the solver is stock rhoCentralFoam (the same fields to the
    last bit). The steady state does not depend on the coefficients or on
    the time step.

    createFields.H, createFieldRefs.H, readFluxScheme.H, centralCourantNo.H,
    setRDeltaT.H, directionInterpolate.H and the boundary conditions'
    library are rhoCentralFoam's, included from
    $FOAM_SOLVERS/compressible/rhoCentralFoam.

Usage
    system/fvSolution:
    \verbatim
    multiStage
    {
        coeffs      (0.333333 0.5 1);   // third-order Runge-Kutta polynomial
    }
    \endverbatim

    \table
        Property | Description                                  | Default
        coeffs   | alpha_k in (0, 1], increasing, the last = 1  | (1)
    \endtable

    The implicit step instead (lusgsUpdate.H; multiStage absent or (1)):
    \verbatim
    LUSGS
    {
        omega       1;      // factor on the spectral radius, [1, 10]
        nSweeps     2;      // pairs of Gauss-Seidel sweeps, [1, 100]
    }
    \endverbatim
    with a local Courant number (maxCo) far above 1, e.g. 100.

    Everything else (fields, thermophysicalProperties, fvSchemes with
    fluxScheme and localEuler, controlDict's maxCo, maxDeltaT and
    rDeltaTSmoothingCoeff) is as for rhoCentralFoam; maxCo sets the step
    dt of the whole update (stage k advances by alpha_k dt).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "checkedRead.H"
#include "psiThermo.H"
#include "turbulentFluidThermoModel.H"
#include "directionInterpolate.H"
#include "localEulerDdtScheme.H"
#include "fvcSmooth.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Density-based compressible flow solver based on central-upwind"
        " schemes of Kurganov and Tadmor, with a multi-stage explicit update"
        " or an implicit LU-SGS step for steady states."
    );

    #define NO_CONTROL
    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createFields.H"
    #include "createFieldRefs.H"
    #include "createTimeControls.H"

    turbulence->validate();

    #include "readFluxScheme.H"
    #include "readMultiStage.H"

    const dimensionedScalar v_zero(dimVolume/dimTime, Zero);

    // Courant numbers used to adjust the time-step
    scalar CoNum = 0.0;
    scalar meanCoNum = 0.0;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        forAll(stageCoeffs, stagei)
        {
            #include "centralFluxes.H"

            if (stagei == 0)
            {
                #include "centralCourantNo.H"
                #include "readTimeControls.H"

                if (LTS)
                {
                    #include "setRDeltaT.H"
                }
                else
                {
                    #include "setDeltaT.H"
                }

                ++runTime;

                Info<< "Time = " << runTime.timeName() << nl << endl;
            }

            if (lusgs)
            {
                #include "lusgsUpdate.H"
            }
            else
            {
                #include "stageUpdate.H"
            }
        }

        turbulence->correct();

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
