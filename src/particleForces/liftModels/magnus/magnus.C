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

#include "magnus.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace liftModels
{
    defineTypeNameAndDebug(magnus, 0);
    addToRunTimeSelectionTable(liftModel, magnus, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::liftModels::magnus::magnus(const dictionary& dict)
:
    liftModel(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::liftModels::magnus::Comega
(
    const scalar gammaOmega,
    const scalar Re
)
{
    if (2*gammaOmega < 0.45)
    {
        // Rubinow & Keller (1961)
        return 0.75;
    }

    // Oesterle & Bui Dinh (1998)
    const scalar Chat =
        (
            0.45
          + (2*gammaOmega - 0.45)
           // gamma^0.4 Re^0.7 by one exp and two logs (not two pow's)
           *exp(-0.075*exp(0.4*log(gammaOmega) + 0.7*log(Re)))
        )/gammaOmega;

    return 0.375*Chat;
}


Foam::vector Foam::liftModels::magnus::force
(
    const scalar rho,
    const scalar mu,
    const scalar r,
    const vector& Ur,
    const vector& Omegar
) const
{
    const scalar magUr = mag(Ur);
    const scalar magOmegar = mag(Omegar);

    if (magUr < VSMALL || magOmegar < VSMALL)
    {
        return Zero;
    }

    const scalar Re = 2*rho*magUr*r/mu;
    const scalar gammaOmega = magOmegar*r/magUr;

    return
        (
            4.0/3.0*Comega(gammaOmega, Re)
           *constant::mathematical::pi*pow3(r)*rho
        )*(Omegar ^ Ur);
}


void Foam::liftModels::magnus::prepare
(
    const scalar r,
    const scalar m,
    const scalar rho,
    const scalar mu,
    prepared& pd
) const
{
    liftModel::prepare(r, m, rho, mu, pd);

    // force/m = coeffs[0] C_omega (Omegar ^ Ur)
    pd.coeffs[0] = 4.0/3.0*constant::mathematical::pi*pow3(r)*rho/m;
    // 0.4 log(r) + 0.7 log(2 rho r/mu)
    pd.coeffs[1] = 0.4*log(r) + 0.7*log(2*rho*r/mu);
}


Foam::vector Foam::liftModels::magnus::preparedAcceleration
(
    const vector& Ur,
    const scalar magUr,
    const vector& Omegar,
    const scalar magOmegar,
    const prepared& pd
) const
{
    if (magUr < VSMALL || magOmegar < VSMALL)
    {
        return Zero;
    }

    const scalar gammaOmega = magOmegar*pd.r/magUr;

    scalar Comega = 0.75;
    if (2*gammaOmega >= 0.45)
    {
        // gamma^0.4 Re^0.7 = exp(coeffs[1] + 0.1 log(|Omegar|^4 |Ur|^3)),
        // the product in the range of doubles (else two logarithms)
        const scalar X = sqr(sqr(magOmegar))*sqr(magUr)*magUr;
        const scalar lnPower =
            (X > 1e-300 && X < 1e300 && std::isfinite(pd.coeffs[1]))
          ? pd.coeffs[1] + 0.1*log(X)
          : 0.4*log(gammaOmega) + 0.7*log(2*pd.rho*magUr*pd.r/pd.mu);

        Comega =
            0.375
           *(0.45 + (2*gammaOmega - 0.45)*exp(-0.075*exp(lnPower)))
           /gammaOmega;
    }

    return (Comega*pd.coeffs[0])*(Omegar ^ Ur);
}


// ************************************************************************* //
