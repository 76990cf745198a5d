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
    Independent random streams: splitmix64 (Steele, Lea & Flood 2014) of a
    seed and stream keys, so that the stream of a parcel (or cell, step...)
    depends only on its keys, not on the rank or on the order of work.

    streamSeed(seed, i) gives a seed for OpenFOAM's Random, whose
    generator (drand48) would give correlated first numbers for seeds that
    differ by a constant; the mixed seeds are uncorrelated.

\*---------------------------------------------------------------------------*/

#ifndef streamSeed_H
#define streamSeed_H

#include "label.H"
#include <cstdint>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The splitmix64 finaliser of z + golden ratio
inline uint64_t splitMix64(uint64_t z)
{
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30))*0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27))*0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

//- A seed (non-negative label) for stream (key1, key2) of a master seed
inline label streamSeed(const label seed, const label key1, const label key2 = 0)
{
    const uint64_t h =
        splitMix64
        (
            splitMix64(splitMix64(uint64_t(seed)) ^ uint64_t(key1))
          ^ uint64_t(key2)
        );
    return label(h >> 33);
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
