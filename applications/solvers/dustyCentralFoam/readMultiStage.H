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
    The stage coefficients alpha_k of dustyCentralFoam: fvSolution's
    multiStage/coeffs, default (1) (forward Euler, stock rhoCentralFoam).
    Each must lie in (0, 1], they must increase, and the last must be 1
    (consistency), otherwise a FatalIOError names the entry.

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

// ************************************************************************* //
