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
