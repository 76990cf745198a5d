/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dustyFoam: dusty-gas flow on OpenFOAM v1912
   \\    /   O peration     |
    \\  /    A nd           | Copyright (C) 2026 dustyFoam authors
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of dustyFoam, built on OpenFOAM.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    OpenFOAM is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with OpenFOAM.  If not, see <http://www.gnu.org/licenses/>.

Application
    rhoCentralRKFoam

Group
    grpCompressibleSolvers

Description
    rhoCentralFoam (Kurganov-Tadmor central-upwind fluxes, laminar or
    turbulent, psiThermo) with a multi-stage explicit update in each time
    step, for steady states by local time stepping.

    Stock rhoCentralFoam advances each iteration by one forward-Euler step.
    Forward Euler with a second-order (limited-linear) reconstruction is
    linearly unstable for the long, smooth waves wherever the limiters are
    inactive: the amplification factor of a mode of phase angle theta is
    about 1 + (nu theta)^2/2 while the reconstruction's dissipation removes
    only O(theta^4). In the subsonic region between a bow shock and a body
    such modes are trapped and grow until the limiters clip them, and the
    iteration ends in a limit cycle instead of a steady state.

    Here each time step is m stages of the low-storage scheme used for
    steady flows (Jameson, Schmidt & Turkel 1981; van Leer, Tai & Powell
    1989),

    \f[
        q^{(0)} = q^n, \quad
        q^{(k)} = q^n - \alpha_k \Delta t R(q^{(k-1)}), \quad
        q^{n+1} = q^{(m)}, \quad \alpha_m = 1,
    \f]

    whose stability region contains a stretch of the imaginary axis, so the
    smooth modes are damped. R is rhoCentralFoam's residual: the KT
    convective fluxes (centralFluxes.H) and the viscous and heat-conduction
    terms, which stay implicit in their own correction steps, scaled by
    alpha_k. The time step (global or local) is set once per step, from the
    first stage. With coeffs (1) the solver is stock rhoCentralFoam.

    Steady state does not depend on the coefficients or the time step.

Usage
    system/fvSolution:
    \verbatim
    multiStage
    {
        coeffs      (0.1481 0.4 1);  // van Leer's 3 stages for upwind schemes
    }
    \endverbatim

    \table
        Property | Description                               | Default
        coeffs   | alpha_k in (0, 1], increasing, last = 1   | (1)
    \endtable

    Everything else (fields, thermophysicalProperties, fvSchemes with
    fluxScheme, controlDict's maxCo and rDeltaTSmoothingCoeff with
    localEuler) is as for rhoCentralFoam. maxCo limits each stage.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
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
        " for steady states."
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

            #include "stageUpdate.H"
        }

        turbulence->correct();

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
