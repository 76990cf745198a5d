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

#include "DustyCloudSubModel.H"

// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::dictionary Foam::DustyCloudSubModel<CloudType>::withCoeffs
(
    const dictionary& dict,
    const word& type
)
{
    dictionary d(dict);
    const word coeffs(type + "Coeffs");
    if (!d.isDict(coeffs))
    {
        d.add(coeffs, dictionary());
    }
    return d;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::DustyCloudSubModel<CloudType>::DustyCloudSubModel
(
    CloudType& owner,
    const dictionary& dict,
    const word& baseName,
    const word& modelType
)
:
    subModelBase
    (
        owner.state(), withCoeffs(dict, modelType), baseName, modelType
    ),
    owner_(owner)
{}


template<class CloudType>
Foam::DustyCloudSubModel<CloudType>::DustyCloudSubModel
(
    const word& modelName,
    CloudType& owner,
    const dictionary& dict,
    const word& baseName,
    const word& modelType
)
:
    subModelBase(modelName, owner.state(), dict, baseName, modelType),
    owner_(owner)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
bool Foam::DustyCloudSubModel<CloudType>::writeTime() const
{
    return owner_.mesh().time().writeTime();
}


template<class CloudType>
Foam::fileName Foam::DustyCloudSubModel<CloudType>::localPath() const
{
    return
        owner_.mesh().time().globalPath()/"postProcessing"
       /(modelName_.size() ? modelName_ : modelType_);
}


// ************************************************************************* //
