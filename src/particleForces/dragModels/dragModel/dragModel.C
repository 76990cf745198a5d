/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | dustyFoam: supersonic dusty-gas flow
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2026 dustyFoam authors
-------------------------------------------------------------------------------
License
    This file is part of dustyFoam, built on OpenFOAM.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    OpenFOAM is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with OpenFOAM.  If not, see <http://www.gnu.org/licenses/>.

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
