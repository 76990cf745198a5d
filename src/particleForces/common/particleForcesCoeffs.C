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
