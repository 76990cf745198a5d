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


// ************************************************************************* //
