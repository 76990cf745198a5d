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
