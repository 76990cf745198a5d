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

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::RestitutionWall<CloudType>::RestitutionWall
(
    const dictionary& dict,
    CloudType& cloud
)
:
    DustyWallInteractionModel<CloudType>(dict, cloud, typeName),
    e_(this->coeffDict().template get<scalar>("e")),
    mu_(this->coeffDict().template get<scalar>("mu"))
{
    for (const scalar v : {e_, mu_})
    {
        if (v < 0 || v > 1)
        {
            FatalIOErrorInFunction(this->coeffDict())
                << "restitution coefficients e = " << e_ << " and mu = " << mu_
                << " must lie in [0, 1]" << exit(FatalIOError);
        }
    }
}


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
