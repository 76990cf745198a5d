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
    Foam::torqueModels::noTorque

Description
    The null torque model: no torque (selected as \c none).

Usage
    \verbatim
    torque
    {
        type    none;
    }
    \endverbatim

SourceFiles
    noTorque.C

\*---------------------------------------------------------------------------*/

#ifndef torqueModels_noTorque_H
#define torqueModels_noTorque_H

#include "torqueModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace torqueModels
{

/*---------------------------------------------------------------------------*\
                          Class noTorque Declaration
\*---------------------------------------------------------------------------*/

class noTorque
:
    public torqueModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from the model's dictionary
        explicit noTorque(const dictionary& dict);


    //- Destructor
    virtual ~noTorque() = default;


    // Member Functions

        //- Zero coefficient
        virtual scalar coeff
        (
            const scalar,
            const scalar,
            const scalar,
            const scalar
        ) const
        {
            return 0;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace torqueModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
