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
