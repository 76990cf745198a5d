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

#include "NonSphericalReboundWall.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::NonSphericalReboundWall<CloudType>::NonSphericalReboundWall
(
    const dictionary& dict,
    CloudType& cloud
)
:
    DustyWallInteractionModel<CloudType>(dict, cloud, typeName),
    model_(this->coeffDict()),
    nNotConverged_(0),
    nNotSeparated_(0),
    nWarnings_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
bool Foam::NonSphericalReboundWall<CloudType>::correct
(
    typename CloudType::parcelType& p,
    const vector& nw,
    label& nContacts
)
{
    const particleShape shape(this->owner().shape(p));
    const reboundResult r =
        model_.rebound(shape, p.rho(), p.U(), p.omega(), p.orientation(), -nw);

    nContacts = r.nContacts;
    if (!r.converged)
    {
        ++nNotConverged_;
    }
    if (!r.separated)
    {
        ++nNotSeparated_;
    }
    if ((!r.converged || !r.separated) && nWarnings_++ < 10)
    {
        WarningInFunction
            << "rebound of parcel " << p.origProc() << ':' << p.origId()
            << (r.converged ? "" : ": contact iteration not converged")
            << (r.separated ? "" : ": stopped before separation")
            << " (" << r.nContacts << " contacts); so far "
            << nNotConverged_ << " not converged, " << nNotSeparated_
            << " not separated" << endl;
    }
    return true;
}


// ************************************************************************* //
