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
Application
    Test-blockRandom

Description
    Unit test of Foam::blockRandom, the rebound sampler's inline copy of
    Foam::Random: for each seed given, the same sequence of draws from both
    (uniform and Gaussian mixed in a fixed irregular pattern, so that the
    Gaussian's cached second value and the uniform draws interleave as in
    the sampler) must be equal to the bit. Writes one line per seed,
    "seed draws mismatches first", and exits with 1 on any mismatch.

Usage
    Test-blockRandom -draws N seed1 seed2 ...

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Random.H"
#include "blockRandom.H"

#include <cstdio>
#include <cstring>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption("draws", "N", "Draws per seed (default 1000000)");
    argList::addArgument("seed");
    argList::noMandatoryArgs();

    argList args(argc, argv, false, true);
    const label nDraws = args.getOrDefault<label>("draws", 1000000);

    bool ok = args.size() > 1;
    for (label argi = 1; argi < args.size(); ++argi)
    {
        const label seed = args.get<label>(argi);
        Random a(seed);
        blockRandom b(seed);
        label mismatches = 0, first = -1;
        for (label i = 0; i < nDraws; ++i)
        {
            // Gaussian where (i mod 7)^2 mod 7 < 3 (i mod 7 in {0, 1, 3, 4,
            // 6}): runs of both kinds, odd and even numbers of Gaussians
            const label m = i % 7;
            const bool gauss = (m*m) % 7 < 3;
            const scalar x =
                gauss ? a.GaussNormal<scalar>() : a.sample01<scalar>();
            const scalar y =
                gauss ? b.GaussNormal<scalar>() : b.sample01<scalar>();
            if (std::memcmp(&x, &y, sizeof(x)) != 0)
            {
                if (first < 0)
                {
                    first = i;
                }
                ++mismatches;
            }
        }
        std::printf
        (
            "%d %d %d %d\n", int(seed), int(nDraws), int(mismatches),
            int(first)
        );
        ok = ok && mismatches == 0;
    }
    return ok ? 0 : 1;
}


// ************************************************************************* //
