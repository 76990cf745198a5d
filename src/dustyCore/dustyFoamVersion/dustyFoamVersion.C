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

#include "dustyFoamVersion.H"
#include "IFstream.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::string Foam::dustyFoamVersion()
{
    string version("unknown");
    IFstream is(fileName(getEnv("DUSTYFOAM_DIR"))/"VERSION");
    if (is.good())
    {
        is.getLine(version);
    }
    return version;
}


// ************************************************************************* //
