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
Namespace
    Foam::particleForces

Description
    Reading of model coefficients with a range check, shared by the drag,
    lift and torque models: an entry out of its range stops with a
    FatalIOError that names the entry, its value, the admissible range and
    the dictionary.

SourceFiles
    particleForcesCoeffs.C

\*---------------------------------------------------------------------------*/

#ifndef particleForcesCoeffs_H
#define particleForcesCoeffs_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace particleForces
{

//- Read the scalar entry \c key of \c dict (\c deflt when absent) and check
//  that it lies in [minVal, maxVal] (open at an end when the matching
//  \c strictMin / \c strictMax is true); FatalIOError otherwise.
scalar readCoeff
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar minVal,
    const bool strictMin,
    const scalar maxVal = VGREAT,
    const bool strictMax = false
);

} // End namespace particleForces
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
