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


// ************************************************************************* //
