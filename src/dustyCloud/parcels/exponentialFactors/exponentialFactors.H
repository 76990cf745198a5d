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

Namespace
    Foam::exponentialFactors

Description
    The factors of the exponential integrator of a parcel's translation and
    spin (DustyParcel::move, doc/derivations.md sect. 2):
        phi1(x) = (1 - exp(-x))/x,   phi2(x) = (x - 1 + exp(-x))/x^2,
    u(t) = u0 + (k (w - u0) + a) t phi1(k t) and the displacement
    u0 t + (k (w - u0) + a) t^2 phi2(k t) for the relaxation rate k.
    Below x = 0.2 their alternating Taylor series (to x^10, fewer terms
    for small x), above it the expm1 forms. tests/test_phi_functions.py
    checks them against values computed to 80 digits.

SourceFiles
    exponentialFactors.H

\*---------------------------------------------------------------------------*/

#ifndef exponentialFactors_H
#define exponentialFactors_H

#include "scalar.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace exponentialFactors
{

// Below this x, phi1 and phi2 are their Taylor series to x^10 (to fewer
// terms for small x: series): the truncation is below 5e-17 of the value
// (x^11/12! at x = 0.2) and the alternating series' round-off about an
// ulp, more accurate than the expm1 forms (the phi2 one loses about 2/x
// ulp to cancellation) and cheaper
constexpr scalar seriesBelow = 0.2;

// 1/(n + 1)! and 1/(n + 2)!, n = 0..10
constexpr scalar c1[11] =
    {
        1, 0.5, 0.16666666666666666,
        0.041666666666666664, 0.0083333333333333332, 0.0013888888888888889,
        0.00019841269841269841, 2.4801587301587302e-05, 2.7557319223985893e-06,
        2.7557319223985888e-07, 2.505210838544172e-08
    };
constexpr scalar c2[11] =
    {
        0.5, 0.16666666666666666, 0.041666666666666664,
        0.0083333333333333332, 0.0013888888888888889, 0.00019841269841269841,
        2.4801587301587302e-05, 2.7557319223985893e-06, 2.7557319223985888e-07,
        2.505210838544172e-08, 2.08767569878681e-09
    };

// sum_n c[n] (-x)^n by Estrin's scheme (a shorter dependency chain than
// Horner's), to x^4 for |x| < 0.002 and to x^6 for |x| < 0.02 (the first
// term left out, c[5] x^5 or c[7] x^7, below 5e-17 of the value there:
// the same accuracy as to x^10 below 0.2, in fewer operations for the
// small steps h k of most sub-steps)
inline scalar series(const scalar x, const scalar c[11])
{
    const scalar x2 = x*x;
    if (x2 < 4e-6)
    {
        return (c[0] - x*c[1]) + x2*((c[2] - x*c[3]) + x2*c[4]);
    }
    const scalar x4 = x2*x2;
    if (x2 < 4e-4)
    {
        return
            ((c[0] - x*c[1]) + x2*(c[2] - x*c[3]))
          + x4*((c[4] - x*c[5]) + x2*c[6]);
    }
    return
        ((c[0] - x*c[1]) + x2*(c[2] - x*c[3]))
      + x4
       *(
            ((c[4] - x*c[5]) + x2*(c[6] - x*c[7]))
          + x4*((c[8] - x*c[9]) + x2*c[10])
        );
}


//- (1 - exp(-x))/x
inline scalar phi1(const scalar x)
{
    if (x < seriesBelow)
    {
        return series(x, c1);
    }
    return -expm1(-x)/x;
}


//- (x - 1 + exp(-x))/x^2
inline scalar phi2(const scalar x)
{
    if (x < seriesBelow)
    {
        return series(x, c2);
    }
    return (x + expm1(-x))/(x*x);
}


//- phi1 and phi2 as above (the same values), one expm1 for both
inline void phi12
(
    const scalar x,
    scalar& p1,
    scalar& p2
)
{
    if (x < seriesBelow)
    {
        p1 = series(x, c1);
        p2 = series(x, c2);
        return;
    }
    const scalar e = expm1(-x);
    p1 = -e/x;
    p2 = (x + e)/(x*x);
}

} // End namespace exponentialFactors
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
