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

Class
    Foam::dragModels::noDrag

Description
    The null drag model: C_D = 0, no force (selected as \c none).

Usage
    \verbatim
    drag
    {
        type    none;
    }
    \endverbatim

SourceFiles
    noDrag.C

\*---------------------------------------------------------------------------*/

#ifndef dragModels_noDrag_H
#define dragModels_noDrag_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                           Class noDrag Declaration
\*---------------------------------------------------------------------------*/

class noDrag
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from the model's dictionary
        explicit noDrag(const dictionary& dict);


    //- Destructor
    virtual ~noDrag() = default;


    // Member Functions

        //- C_D = 0
        virtual scalar Cd(const scalar, const scalar) const
        {
            return 0;
        }

        //- C_D Re = 0
        virtual scalar CdRe(const scalar, const scalar) const
        {
            return 0;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
