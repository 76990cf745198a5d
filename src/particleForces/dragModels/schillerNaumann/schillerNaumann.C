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

#include "schillerNaumann.H"
#include "particleForcesCoeffs.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{
    defineTypeNameAndDebug(schillerNaumann, 0);
    addToRunTimeSelectionTable(dragModel, schillerNaumann, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dragModels::schillerNaumann::schillerNaumann(const dictionary& dict)
:
    dragModel(dict),
    ReCrit_(particleForces::readCoeff(dict, "ReCrit", 1000, 0, true)),
    CdInf_(particleForces::readCoeff(dict, "CdInf", 0.44, 0, false))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::dragModels::schillerNaumann::Cd
(
    const scalar Re,
    const scalar Mach
) const
{
    return CdRe(Re, Mach)/Re;
}


Foam::scalar Foam::dragModels::schillerNaumann::CdRe
(
    const scalar Re,
    const scalar
) const
{
    if (Re < ReCrit_)
    {
        return 24*(1 + 0.15*pow(Re, 0.687));
    }

    return CdInf_*Re;
}


// ************************************************************************* //
