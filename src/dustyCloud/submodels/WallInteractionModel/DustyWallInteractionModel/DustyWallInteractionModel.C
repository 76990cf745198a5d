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

#include "DustyWallInteractionModel.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::DustyWallInteractionModel<CloudType>::DustyWallInteractionModel
(
    const dictionary& dict,
    CloudType& owner,
    const word& type
)
:
    DustyCloudSubModel<CloudType>(owner, dict, "wallInteraction", type)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::wallImpactResult Foam::DustyWallInteractionModel<CloudType>::impact
(
    typename CloudType::parcelType& p,
    const vector& nw
)
{
    wallImpactResult r;
    r.Uin = p.U();
    r.omegaIn = p.omega();
    r.mass = this->owner_.mass(p);
    r.Ein = this->owner_.kineticEnergy(p);

    r.nContacts = 0;
    r.keep = correct(p, nw, r.nContacts);
    p.nContacts() = r.nContacts;

    r.Uout = r.keep ? p.U() : vector::zero;
    r.omegaOut = r.keep ? p.omega() : vector::zero;
    r.Eout = r.keep ? this->owner_.kineticEnergy(p) : 0;
    r.impulse = r.mass*(r.Uout - r.Uin);
    return r;
}


// ************************************************************************* //
