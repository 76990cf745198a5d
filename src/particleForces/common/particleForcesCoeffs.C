/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | dustyFoam: supersonic dusty-gas flow
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2026 dustyFoam authors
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

\*---------------------------------------------------------------------------*/

#include "particleForcesCoeffs.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::scalar Foam::particleForces::readCoeff
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar minVal,
    const bool strictMin,
    const scalar maxVal,
    const bool strictMax
)
{
    const scalar value = dict.getOrDefault<scalar>(key, deflt);

    const bool lowOk = strictMin ? (value > minVal) : (value >= minVal);
    const bool highOk = strictMax ? (value < maxVal) : (value <= maxVal);

    if (!lowOk || !highOk)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' = " << value << " is out of range: "
            << "need " << key << (strictMin ? " > " : " >= ") << minVal;

        if (maxVal < VGREAT)
        {
            FatalIOError
                << " and " << key << (strictMax ? " < " : " <= ") << maxVal;
        }

        FatalIOError
            << " in dictionary " << dict.name() << nl
            << exit(FatalIOError);
    }

    return value;
}


// ************************************************************************* //
