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

#include "okaErosion.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(okaErosion, 0);
    addToRunTimeSelectionTable(erosionModel, okaErosion, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::okaErosion::okaErosion(const dictionary& dict, const word& type)
:
    erosionModel(dict, type),
    E90_(readCoeff("E90", 1.745e-4, 6.154e-4, 0, 1)),
    Hv_(readCoeff("Hv", 1.05, 1.8, 1e-3, 100)),
    n1_(readCoeff("n1", 0.715, 0.8, 0, 10)),
    n2_(readCoeff("n2", 2.29, 1.3, -10, 10)),
    k2_(readCoeff("k2", 2.30, 2.35, 0, 10)),
    k3_(readCoeff("k3", 0.19, 0.19, -10, 10)),
    dRef_(readCoeff("dRef", 326e-6, 326e-6, 1e-9, 1)),
    VRef_(readCoeff("VRef", 104, 104, 1e-3, 1e5))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::okaErosion::massRatio
(
    const scalar V,
    const scalar alpha,
    const scalar d
) const
{
    const scalar s = sin(alpha);
    return
        E90_*pow(V/VRef_, k2_)*pow(d/dRef_, k3_)
       *pow(s, n1_)*pow(1 + Hv_*(1 - s), n2_);
}


// ************************************************************************* //
