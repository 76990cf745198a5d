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
