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

Class
    Foam::blockRandom

Description
    An inline copy of Foam::Random (OpenFOAM v1912) for the trials of a
    block: the same generator (Rand48 seeded by the seed), the same
    uniform01 and the same polar Box-Muller GaussNormal with its cached
    second value, so the same draws (to the bit in the baseline; in
    sampleBlock's x86-64-v3 clone the fused multiply-adds of v1^2 + v2^2
    and of Marsaglia's sums round once: round-off), without the library calls
    of Random per draw.  uniform01 is std::uniform_real_distribution's
    generate_canonical for Rand48 (range 2^31, so two draws u1, u2) without
    its long double: (u1 + 2^31 u2)/2^62, one rounding (the products by
    powers of two are exact), 1 mapped to the largest double below it.

    tests/test_rebound_statistics.py (Test-blockRandom) checks its draws
    against Foam::Random's, to the bit, for several seeds.

SourceFiles
    blockRandom.H

\*---------------------------------------------------------------------------*/

#ifndef blockRandom_H
#define blockRandom_H

#include "Rand48.H"
#include "scalar.H"
#include "label.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class blockRandom Declaration
\*---------------------------------------------------------------------------*/

class blockRandom
{
    Rand48 generator_;
    bool hasGaussSample_;
    scalar gaussSample_;

    static_assert
    (
        Rand48::min() == 0 && Rand48::max() == 0x7FFFFFFF,
        "blockRandom: the range of Rand48"
    );

    scalar uniform01()
    {
        const scalar u1 = generator_();
        const scalar u2 = generator_();
        const scalar r = (u1 + u2*2147483648.0)/4611686018427387904.0;
        return
            __builtin_expect(r >= 1, 0)
          ? std::nextafter(scalar(1), scalar(0))
          : r;
    }

public:

    explicit blockRandom(const label seed)
    :
        generator_(seed),
        hasGaussSample_(false),
        gaussSample_(0)
    {}

    template<class Type>
    Type sample01()
    {
        return uniform01();
    }

    template<class Type>
    Type GaussNormal()
    {
        if (hasGaussSample_)
        {
            hasGaussSample_ = false;
            return gaussSample_;
        }
        scalar rsq, v1, v2;
        do
        {
            v1 = 2*uniform01() - 1;
            v2 = 2*uniform01() - 1;
            rsq = sqr(v1) + sqr(v2);
        } while (rsq >= 1 || rsq == 0);

        const scalar fac = sqrt(-2*log(rsq)/rsq);

        gaussSample_ = v1*fac;
        hasGaussSample_ = true;

        return v2*fac;
    }
};

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
