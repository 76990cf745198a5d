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
    Foam::dustyParcel

Description
    The concrete parcel: DustyParcel on OpenFOAM's particle.

SourceFiles
    dustyParcel.C

\*---------------------------------------------------------------------------*/

#ifndef dustyParcel_H
#define dustyParcel_H

#include "particle.H"
#include "DustyParcel.H"

namespace Foam
{
    typedef DustyParcel<particle> dustyParcel;
}

#endif

// ************************************************************************* //
