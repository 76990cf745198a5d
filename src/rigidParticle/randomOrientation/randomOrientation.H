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
    Foam::uniformRandomOrientationMarsaglia

Description
    A rotation drawn uniformly on SO(3) (Haar measure) as a unit quaternion,
    by Shoemake's method ("Uniform random rotations", Graphics Gems III,
    1992): three uniform numbers u1, u2, u3 give
        q = (sqrt(1-u1) sin(2 pi u2), sqrt(1-u1) cos(2 pi u2),
             sqrt(u1) sin(2 pi u3),   sqrt(u1) cos(2 pi u3)).
    Used for the random, equiprobable orientation of every trial (paper
    section 3) and for non-spherical parcels at injection.  The quaternion
    maps body to world coordinates (quaternion::R(), quaternion::transform).

    uniformRandomOrientationMarsaglia draws the same distribution (uniform
    on the unit 3-sphere of quaternions) by Marsaglia's method ("Choosing a
    point from the surface of a sphere", Ann. Math. Stat. 43, 1972): two
    points (x1, y1), (x2, y2) uniform in the unit disc by rejection
    (4/pi x 4 = 5.1 draws on average), s_i = x_i^2 + y_i^2,
        q = (x1, y1, x2 f, y2 f),  f = sqrt((1 - s1)/s2),
    without trigonometric functions (the Monte Carlo of reboundSampler).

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

//- The same distribution by Marsaglia's method; about 5.1 draws of rnd
quaternion uniformRandomOrientationMarsaglia(Random& rnd);

//- uniformRandomOrientationMarsaglia for any generator with Random's
//  sample01<scalar>() (the same draws, the same quaternion: the sampler's
//  inline copy of Random calls it without the library calls per draw)
template<class Rng>
inline quaternion uniformRandomOrientationMarsagliaOf(Rng& rnd)
{
    scalar x1, y1, s1;
    do
    {
        x1 = 2*rnd.template sample01<scalar>() - 1;
        y1 = 2*rnd.template sample01<scalar>() - 1;
        s1 = x1*x1 + y1*y1;
    } while (s1 >= 1);

    scalar x2, y2, s2;
    do
    {
        x2 = 2*rnd.template sample01<scalar>() - 1;
        y2 = 2*rnd.template sample01<scalar>() - 1;
        s2 = x2*x2 + y2*y2;
    } while (s2 >= 1 || s2 <= 0);

    const scalar f = Foam::sqrt((1 - s1)/s2);
    return quaternion(x1, vector(y1, f*x2, f*y2));
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
