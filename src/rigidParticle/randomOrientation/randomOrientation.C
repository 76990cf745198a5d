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
    scalar x1, y1, s1;
    do
    {
        x1 = 2*rnd.sample01<scalar>() - 1;
        y1 = 2*rnd.sample01<scalar>() - 1;
        s1 = x1*x1 + y1*y1;
    } while (s1 >= 1);

    scalar x2, y2, s2;
    do
    {
        x2 = 2*rnd.sample01<scalar>() - 1;
        y2 = 2*rnd.sample01<scalar>() - 1;
        s2 = x2*x2 + y2*y2;
    } while (s2 >= 1 || s2 <= 0);

    const scalar f = Foam::sqrt((1 - s1)/s2);
    return quaternion(x1, vector(y1, f*x2, f*y2));
}


// ************************************************************************* //
