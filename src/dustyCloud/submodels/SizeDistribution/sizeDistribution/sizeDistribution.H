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
    Foam::sizeDistribution

Description
    Base of the particle size distributions of an injection: the size is
    the sphere's diameter, or the length L_xi = 2a of a non-spherical
    particle (Tsirkunov, Romanyuk & Panfilov, sect. 7). Models: fixed,
    lognormal (eq. 20).

Usage
    \verbatim
    sizeDistribution
    {
        type        lognormal;   // fixed | lognormal
        ...                      // the model's entries
    }
    \endverbatim

SourceFiles
    sizeDistribution.C

\*---------------------------------------------------------------------------*/

#ifndef sizeDistribution_H
#define sizeDistribution_H

#include "dictionary.H"
#include "Random.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*                      Class sizeDistribution Declaration
\*---------------------------------------------------------------------------*/

class sizeDistribution
{
public:

    //- Runtime type information
    TypeName("sizeDistribution");

    declareRunTimeSelectionTable
    (
        autoPtr,
        sizeDistribution,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        sizeDistribution() = default;

    //- Select from the dictionary's entry type
    static autoPtr<sizeDistribution> New(const dictionary& dict);

    //- Destructor
    virtual ~sizeDistribution() = default;


    // Member Functions

        //- Draw one size [m]
        virtual scalar sample(Random& rnd) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
