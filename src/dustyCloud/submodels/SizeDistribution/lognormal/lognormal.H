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
    Foam::sizeDistributions::lognormal

Description
    The lognormal law of the particle size of eq. (20) of Tsirkunov,
    Romanyuk & Panfilov, natural logarithms:
    \f[
        g(d) = \frac{1}{\sqrt{2\pi}\, d \ln\sigma}
            \exp\left[-\left(\frac{\ln d - \ln d_g}{\sqrt2 \ln\sigma}\right)^2
            \right], \qquad d_g = d_{pm} \exp(\ln^2\sigma)
    \f]
    with the most probable size d_pm and sigma > 1 (the paper: 1.2 and
    1.728). Sampled as d = d_g exp(ln(sigma) N(0,1)), optionally truncated
    to [minD, maxD] by rejection.

Usage
    \verbatim
    sizeDistribution
    {
        type            lognormal;
        mostProbable    10e-6;      // d_pm > 0 [m]
        sigma           1.2;        // > 1
        minD            1e-7;       // optional truncation [m]
        maxD            1e-4;
    }
    \endverbatim

SourceFiles
    lognormal.C

\*---------------------------------------------------------------------------*/

#ifndef lognormal_H
#define lognormal_H

#include "sizeDistribution.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sizeDistributions
{

class lognormal
:
    public sizeDistribution
{
    scalar dpm_;
    scalar lnSigma_;
    scalar dg_;
    scalar minD_;
    scalar maxD_;

public:

    TypeName("lognormal");

    explicit lognormal(const dictionary& dict);

    //- The median d_g
    scalar dg() const { return dg_; }

    virtual scalar sample(Random& rnd) const;
};

} // End namespace sizeDistributions
} // End namespace Foam

#endif

// ************************************************************************* //
