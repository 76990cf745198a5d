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
Typedef
    Foam::dustyCloud

Description
    The concrete cloud: DustyCloud of dustyParcels.

\*---------------------------------------------------------------------------*/

#ifndef dustyCloud_H
#define dustyCloud_H

#include "DustyCloud.H"
#include "dustyParcel.H"

namespace Foam
{
    typedef DustyCloud<dustyParcel> dustyCloud;
}

#endif

// ************************************************************************* //
