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
