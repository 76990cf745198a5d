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
    Foam::liftModels::noLift

Description
    The null lift model: no force (selected as \c none).

Usage
    \verbatim
    lift
    {
        type    none;
    }
    \endverbatim

SourceFiles
    noLift.C

\*---------------------------------------------------------------------------*/

#ifndef liftModels_noLift_H
#define liftModels_noLift_H

#include "liftModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace liftModels
{

/*---------------------------------------------------------------------------*\
                           Class noLift Declaration
\*---------------------------------------------------------------------------*/

class noLift
:
    public liftModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from the model's dictionary
        explicit noLift(const dictionary& dict);


    //- Destructor
    virtual ~noLift() = default;


    // Member Functions

        //- Zero force
        virtual vector force
        (
            const scalar,
            const scalar,
            const scalar,
            const vector&,
            const vector&
        ) const
        {
            return Zero;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace liftModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
