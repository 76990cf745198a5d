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
\*---------------------------------------------------------------------------*/

#include "lognormal.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sizeDistributions
{
    defineTypeNameAndDebug(lognormal, 0);
    addToRunTimeSelectionTable(sizeDistribution, lognormal, dictionary);
}
}


Foam::sizeDistributions::lognormal::lognormal(const dictionary& dict)
:
    dpm_(readChecked(dict, "mostProbable", allowedScalars::positive())),
    lnSigma_(0),
    dg_(0),
    minD_(readCheckedOrDefault(dict, "minD", 0, allowedScalars::nonNegative())),
    maxD_
    (
        readCheckedOrDefault(dict, "maxD", GREAT, allowedScalars::above(minD_))
    )
{
    const scalar sigma = readChecked(dict, "sigma", allowedScalars::above(1));
    lnSigma_ = log(sigma);
    dg_ = dpm_*exp(sqr(lnSigma_));
}


Foam::scalar Foam::sizeDistributions::lognormal::sample(Random& rnd) const
{
    for (label i = 0; i < 1000; ++i)
    {
        const scalar d = dg_*exp(lnSigma_*rnd.GaussNormal<scalar>());
        if (d >= minD_ && d <= maxD_)
        {
            return d;
        }
    }
    FatalErrorInFunction
        << "1000 draws outside [minD, maxD] = [" << minD_ << ", " << maxD_
        << "]: the truncation leaves almost nothing of the law"
        << exit(FatalError);
    return dg_;
}


// ************************************************************************* //
