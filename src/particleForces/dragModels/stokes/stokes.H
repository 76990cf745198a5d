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
    Foam::dragModels::stokes

Description
    Stokes drag of a sphere in creeping flow, \f$ C_D = 24/Re \f$, i.e.
    \f$ C_D Re = 24 \f$ and \f$ \tau_p = \rho_p d_p^2/(18 \mu) \f$
    (Stokes 1851).  For tests (the exponential relaxation in a uniform gas)
    and comparisons; independent of the Mach number.

Usage
    \verbatim
    drag
    {
        type    stokes;
    }
    \endverbatim

    \table
        Property | Description                          | Required | Default
        type     | stokes                               | yes      |
    \endtable

SourceFiles
    stokes.C

\*---------------------------------------------------------------------------*/

#ifndef dragModels_stokes_H
#define dragModels_stokes_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                           Class stokes Declaration
\*---------------------------------------------------------------------------*/

class stokes
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("stokes");


    // Constructors

        //- Construct from the model's dictionary
        explicit stokes(const dictionary& dict);


    //- Destructor
    virtual ~stokes() = default;


    // Member Functions

        //- C_D = 24/Re
        virtual scalar Cd(const scalar Re, const scalar Mach) const;

        //- C_D Re = 24
        virtual scalar CdRe(const scalar Re, const scalar Mach) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
