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

Function
    Foam::uniformRandomOrientation

Description
    A rotation drawn uniformly on SO(3) (Haar measure) as a unit quaternion,
    by Shoemake's method ("Uniform random rotations", Graphics Gems III,
    1992): three uniform numbers u1, u2, u3 give
        q = (sqrt(1-u1) sin(2 pi u2), sqrt(1-u1) cos(2 pi u2),
             sqrt(u1) sin(2 pi u3),   sqrt(u1) cos(2 pi u3)).
    Used for the random, equiprobable orientation of every trial (paper
    section 3) and for non-spherical parcels at injection.  The quaternion
    maps body to world coordinates (quaternion::R(), quaternion::transform).

SourceFiles
    randomOrientation.C

\*---------------------------------------------------------------------------*/

#ifndef randomOrientation_H
#define randomOrientation_H

#include "quaternion.H"
#include "Random.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- A unit quaternion uniformly distributed on SO(3); three draws of rnd
quaternion uniformRandomOrientation(Random& rnd);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
