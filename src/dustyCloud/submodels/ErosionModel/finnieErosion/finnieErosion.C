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

#include "finnieErosion.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(finnieErosion, 0);
    addToRunTimeSelectionTable(erosionModel, finnieErosion, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::finnieErosion::finnieErosion(const dictionary& dict, const word& type)
:
    erosionModel(dict, type),
    flowStress_(readCoeff("flowStress", 1.05e9, 1.8e9, 1e6, 1e11)),
    K_(readCoeff("K", 2, 2, 1e-3, 1e3)),
    psi_(readCoeff("psi", 2, 2, 1e-3, 1e3))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::finnieErosion::massRatio
(
    const scalar V,
    const scalar alpha,
    const scalar d
) const
{
    const scalar f =
        tan(alpha) < K_/6
      ? sin(2*alpha) - 6/K_*sqr(sin(alpha))
      : K_*sqr(cos(alpha))/6;

    return wallDensity_*sqr(V)*f/(flowStress_*psi_*K_);
}


// ************************************************************************* //
