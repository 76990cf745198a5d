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

\*---------------------------------------------------------------------------*/

#include "CloudFunction.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::CloudFunction<CloudType>::CloudFunction
(
    const dictionary& dict,
    CloudType& owner,
    const word& name
)
:
    name_(name),
    owner_(owner),
    dict_(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::fileName Foam::CloudFunction<CloudType>::outputDir() const
{
    return owner_.mesh().time().globalPath()/"postProcessing"/name_;
}


// ************************************************************************* //
