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

#include "liftModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(liftModel, 0);
    defineRunTimeSelectionTable(liftModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::liftModel::liftModel(const dictionary& dict)
:
    dict_(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::liftModel::prepare
(
    const scalar r,
    const scalar m,
    const scalar rho,
    const scalar mu,
    prepared& pd
) const
{
    pd.r = r;
    pd.m = m;
    pd.rho = rho;
    pd.mu = mu;
    pd.coeffs[0] = pd.coeffs[1] = 0;
}


Foam::vector Foam::liftModel::preparedAcceleration
(
    const vector& Ur,
    const scalar magUr,
    const vector& Omegar,
    const scalar magOmegar,
    const prepared& pd
) const
{
    return force(pd.rho, pd.mu, pd.r, Ur, Omegar)/pd.m;
}


// ************************************************************************* //
