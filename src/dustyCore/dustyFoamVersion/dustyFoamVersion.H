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

Function
    Foam::dustyFoamVersion

Description
    The project's version: the first line of $DUSTYFOAM_DIR/VERSION
    ("unknown" without it). Printed in the solver's banner and written in
    every summary.

SourceFiles
    dustyFoamVersion.C

\*---------------------------------------------------------------------------*/

#ifndef dustyFoamVersion_H
#define dustyFoamVersion_H

#include "string.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    string dustyFoamVersion();
}

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
