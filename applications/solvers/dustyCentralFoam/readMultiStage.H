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
    The pseudo-time update of dustyCentralFoam. Explicit (default): the
    stage coefficients alpha_k, fvSolution's multiStage/coeffs, default (1)
    (forward Euler, stock rhoCentralFoam); each must lie in (0, 1], they
    must increase, and the last must be 1 (consistency), otherwise a
    FatalIOError names the entry. Implicit: fvSolution's sub-dictionary
    LUSGS (lusgsUpdate.H) with its spectral-radius factor omega in [1, 10]
    (default 1) and nSweeps in [1, 100] (default 1: LU-SGS; more: symmetric
    Gauss-Seidel pairs); it excludes a multi-stage update (coeffs other
    than (1) are refused).

\*---------------------------------------------------------------------------*/

scalarList stageCoeffs(1, scalar(1));
{
    const dictionary& solution = mesh.solutionDict();
    if (solution.found("multiStage"))
    {
        const dictionary& dict = solution.subDict("multiStage");
        stageCoeffs = dict.get<scalarList>("coeffs");

        bool ok = !stageCoeffs.empty() && mag(stageCoeffs.last() - 1) < SMALL;
        forAll(stageCoeffs, k)
        {
            ok =
                ok && stageCoeffs[k] > 0 && stageCoeffs[k] <= 1
             && (k == 0 || stageCoeffs[k] > stageCoeffs[k-1]);
        }
        if (!ok)
        {
            FatalIOErrorInFunction(dict)
                << "entry 'coeffs' " << stageCoeffs << " in " << dict.name()
                << ": stage coefficients must lie in (0, 1], increase, and"
                << " end with 1" << nl << exit(FatalIOError);
        }
    }
    Info<< "multiStage: " << stageCoeffs.size() << " stage(s), coeffs "
        << stageCoeffs << nl << endl;
}

bool lusgs = false;
scalar lusgsOmega = 1;
label lusgsSweeps = 1;
{
    const dictionary& solution = mesh.solutionDict();
    if (solution.found("LUSGS"))
    {
        const dictionary& dict = solution.subDict("LUSGS");
        lusgs = true;
        // the spectral-radius factor
        lusgsOmega =
            readCheckedOrDefault(dict, "omega", 1, allowedScalars::closed(1, 10));
        if (stageCoeffs.size() != 1)
        {
            FatalIOErrorInFunction(dict)
                << "LUSGS in " << solution.name() << " with multiStage/coeffs "
                << stageCoeffs << ": the implicit step has one stage;"
                << " give coeffs (1) or remove LUSGS" << nl
                << exit(FatalIOError);
        }
        // the pairs of sweeps per step
        lusgsSweeps =
            readCheckedOrDefault
            (
                dict, "nSweeps", 1, allowedLabels::closed(1, 100)
            );
        Info<< "LUSGS: implicit pseudo-time step, omega " << lusgsOmega
            << ", " << lusgsSweeps << " pair(s) of sweeps" << nl << endl;
    }
}

// ************************************************************************* //
