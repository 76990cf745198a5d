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

#include "schillerNaumann.H"
#include "checkedRead.H"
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
    ReCrit_
    (
        readCheckedOrDefault(dict, "ReCrit", 1000, allowedScalars::positive())
    ),
    CdInf_
    (
        readCheckedOrDefault(dict, "CdInf", 0.44, allowedScalars::nonNegative())
    )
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
