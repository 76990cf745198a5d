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
    Foam::sizeDistributions::fixedSize

Description
    All particles of one size.

Usage
    \verbatim
    sizeDistribution { type fixed; d 10e-6; }   // d > 0 [m]
    \endverbatim

SourceFiles
    fixedSize.C

\*---------------------------------------------------------------------------*/

#ifndef fixedSize_H
#define fixedSize_H

#include "sizeDistribution.H"
#include "checkedRead.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sizeDistributions
{

class fixedSize
:
    public sizeDistribution
{
    const scalar d_;

public:

    TypeName("fixed");

    explicit fixedSize(const dictionary& dict)
    :
        d_(readChecked(dict, "d", allowedScalars::positive()))
    {}

    virtual scalar sample(Random&) const { return d_; }
};

} // End namespace sizeDistributions
} // End namespace Foam

#endif

// ************************************************************************* //
