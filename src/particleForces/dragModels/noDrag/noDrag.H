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
