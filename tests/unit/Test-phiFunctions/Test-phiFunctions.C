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
    Test-phiFunctions

Description
    Writes the exponential integrator's factors phi1(x), phi2(x) and
    phi12(x) (Foam::exponentialFactors) for the x given as arguments, one
    line "x phi1 phi2 phi12_1 phi12_2" each with 17 significant digits, for
    the comparison with values computed to 50 digits
    (tests/test_phi_functions.py).

Usage
    Test-phiFunctions x1 x2 ...

\*---------------------------------------------------------------------------*/

#include "exponentialFactors.H"

#include <cstdio>
#include <cstdlib>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    for (int i = 1; i < argc; ++i)
    {
        const double x = std::strtod(argv[i], nullptr);
        double p1 = 0, p2 = 0;
        exponentialFactors::phi12(x, p1, p2);
        std::printf
        (
            "%.17g %.17g %.17g %.17g %.17g\n",
            x, exponentialFactors::phi1(x), exponentialFactors::phi2(x),
            p1, p2
        );
    }
    return 0;
}


// ************************************************************************* //
