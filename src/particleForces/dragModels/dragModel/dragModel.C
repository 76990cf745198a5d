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

#include "dragModel.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(dragModel, 0);
    defineRunTimeSelectionTable(dragModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dragModel::dragModel(const dictionary& dict)
:
    dict_(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::dragModel::CdRe(const scalar Re, const scalar Mach) const
{
    return Cd(Re, Mach)*Re;
}


Foam::scalar Foam::dragModel::relaxationRate
(
    const scalar magUr,
    const scalar r,
    const scalar rhop,
    const scalar rho,
    const scalar mu,
    const scalar c
) const
{
    // Floor of the slip speed: keeps the ratio Mach/Re of the zero-slip
    // limit (see the class description)
    const scalar U = max(magUr, scalar(1e-30));

    const scalar Re = 2*rho*U*r/mu;
    const scalar Mach = U/c;

    return 3*mu*CdRe(Re, Mach)/(16*rhop*r*r);
}


void Foam::dragModel::prepare
(
    const scalar r,
    const scalar rhop,
    const scalar rho,
    const scalar mu,
    const scalar c,
    prepared& pd
) const
{
    pd.r = r;
    pd.rhop = rhop;
    pd.rho = rho;
    pd.mu = mu;
    pd.c = c;
    for (scalar& x : pd.coeffs)
    {
        x = 0;
    }
}


Foam::scalar Foam::dragModel::preparedRelaxationRate
(
    const scalar magUr,
    const prepared& pd
) const
{
    return relaxationRate(magUr, pd.r, pd.rhop, pd.rho, pd.mu, pd.c);
}


Foam::vector Foam::dragModel::force
(
    const vector& Ur,
    const scalar r,
    const scalar rho,
    const scalar mu,
    const scalar c
) const
{
    // f = 1/2 C_D pi r^2 rho |Ur| Ur, written through C_D Re so that it is
    // finite at zero slip:  1/2 C_D pi r^2 rho |Ur| = (pi/4) mu r (C_D Re)
    const scalar U = max(mag(Ur), scalar(1e-30));

    const scalar Re = 2*rho*U*r/mu;
    const scalar Mach = U/c;

    return (0.25*constant::mathematical::pi*mu*r*CdRe(Re, Mach))*Ur;
}


// ************************************************************************* //
