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

#include "RestitutionWall.H"
#include "checkedRead.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::RestitutionWall<CloudType>::RestitutionWall
(
    const dictionary& dict,
    CloudType& cloud
)
:
    DustyWallInteractionModel<CloudType>(dict, cloud, typeName),
    e_(readChecked(this->coeffDict(), "e", allowedScalars::unit())),
    mu_(readChecked(this->coeffDict(), "mu", allowedScalars::unit()))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
bool Foam::RestitutionWall<CloudType>::correct
(
    typename CloudType::parcelType& p,
    const vector& nw,
    label& nContacts
)
{
    const vector Un((p.U() & nw)*nw);
    p.U() = -e_*Un + mu_*(p.U() - Un);
    nContacts = 1;
    return true;
}


// ************************************************************************* //
