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

#include "dustyParcel.H"
#include "DustyCloud.H"

namespace Foam
{
    defineTemplateTypeNameAndDebug(dustyParcel, 0);
    defineTemplateTypeNameAndDebug(Cloud<dustyParcel>, 0);
}

// ************************************************************************* //
