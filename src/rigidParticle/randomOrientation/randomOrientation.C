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

#include "randomOrientation.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::quaternion Foam::uniformRandomOrientation(Random& rnd)
{
    using constant::mathematical::twoPi;

    const scalar u1 = rnd.sample01<scalar>();
    const scalar u2 = rnd.sample01<scalar>();
    const scalar u3 = rnd.sample01<scalar>();

    const scalar r1 = Foam::sqrt(1 - u1);
    const scalar r2 = Foam::sqrt(u1);

    return quaternion
    (
        r2*Foam::cos(twoPi*u3),
        vector
        (
            r1*Foam::sin(twoPi*u2),
            r1*Foam::cos(twoPi*u2),
            r2*Foam::sin(twoPi*u3)
        )
    );
}


Foam::quaternion Foam::uniformRandomOrientationMarsaglia(Random& rnd)
{
    return uniformRandomOrientationMarsagliaOf(rnd);
}


// ************************************************************************* //
