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
