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

#include "SphereRebound.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::SphereRebound<CloudType>::SphereRebound
(
    const dictionary& dict,
    CloudType& cloud
)
:
    DustyWallInteractionModel<CloudType>(dict, cloud, typeName),
    model_(this->coeffDict())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
bool Foam::SphereRebound<CloudType>::correct
(
    typename CloudType::parcelType& p,
    const vector& nw,
    label& nContacts
)
{
    // Sphere of the parcel's radius; wall normal into the gas
    const bool hit = model_.reboundSphere(p.rEq(), p.U(), p.omega(), -nw);
    nContacts = hit ? 1 : 0;
    return true;
}


// ************************************************************************* //
