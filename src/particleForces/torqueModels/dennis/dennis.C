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

#include "dennis.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace torqueModels
{
    defineTypeNameAndDebug(dennis, 0);
    addToRunTimeSelectionTable(torqueModel, dennis, dictionary);
}
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::torqueModels::dennis::coefficients
(
    const scalar ReOmega,
    scalar& Cl1,
    scalar& Cl2
)
{
    // Table 1 of the seed paper (Dennis, Singh & Ingham 1980)
    if (ReOmega < 6)
    {
        Cl1 = 0;
        Cl2 = 16*constant::mathematical::pi;
    }
    else if (ReOmega < 20)
    {
        Cl1 = 5.32;
        Cl2 = 37.2;
    }
    else if (ReOmega < 50)
    {
        Cl1 = 6.44;
        Cl2 = 32.2;
    }
    else
    {
        // 50 - 4e4, extrapolated beyond
        Cl1 = 6.45;
        Cl2 = 32.1;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::torqueModels::dennis::dennis(const dictionary& dict)
:
    torqueModel(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::torqueModels::dennis::Cl(const scalar ReOmega)
{
    scalar Cl1, Cl2;
    coefficients(ReOmega, Cl1, Cl2);

    return Cl1/sqrt(ReOmega) + Cl2/ReOmega;
}


Foam::scalar Foam::torqueModels::dennis::coeff
(
    const scalar rho,
    const scalar mu,
    const scalar r,
    const scalar magOmegar
) const
{
    const scalar ReOmega = rho*magOmegar*sqr(r)/mu;

    scalar Cl1, Cl2;
    coefficients(ReOmega, Cl1, Cl2);

    // k = 1/2 C_l r^5 rho |Omegar|, without dividing by Re_pw
    return 0.5*pow3(r)*(Cl1*r*sqrt(rho*mu*magOmegar) + Cl2*mu);
}


void Foam::torqueModels::dennis::prepare
(
    const scalar r,
    const scalar I,
    const scalar rho,
    const scalar mu,
    prepared& pd
) const
{
    torqueModel::prepare(r, I, rho, mu, pd);
    pd.coeffs[0] = 0.5*pow4(r)*sqrt(rho*mu)/I;
    pd.coeffs[1] = 0.5*pow3(r)*mu/I;
}


Foam::scalar Foam::torqueModels::dennis::preparedRelaxationRate
(
    const scalar magOmegar,
    const prepared& pd
) const
{
    // The row of Table 1 from Re_pw computed as in coeff (the table jumps)
    const scalar ReOmega = pd.rho*magOmegar*sqr(pd.r)/pd.mu;

    scalar Cl1, Cl2;
    coefficients(ReOmega, Cl1, Cl2);

    return
        (Cl1 == 0)
      ? Cl2*pd.coeffs[1]
      : Cl1*pd.coeffs[0]*sqrt(magOmegar) + Cl2*pd.coeffs[1];
}


// ************************************************************************* //
