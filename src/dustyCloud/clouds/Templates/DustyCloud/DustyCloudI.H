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

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class ParcelType>
inline Foam::particleShape Foam::DustyCloud<ParcelType>::shape
(
    const parcelType& p
) const
{
    return particleShape(p.shape(), p.halfAxes(), cutDepth_);
}


template<class ParcelType>
inline Foam::scalar Foam::DustyCloud<ParcelType>::radius
(
    const parcelType& p
) const
{
    return p.rEq();
}


template<class ParcelType>
inline Foam::scalar Foam::DustyCloud<ParcelType>::mass
(
    const parcelType& p
) const
{
    return p.rho()*shape(p).volume();
}


template<class ParcelType>
inline Foam::tensor Foam::DustyCloud<ParcelType>::inertia
(
    const parcelType& p
) const
{
    const vector J(shape(p).momentOfInertia(p.rho()));
    const tensor R(p.orientation().R());
    return R & tensor(J.x(), 0, 0, 0, J.y(), 0, 0, 0, J.z()) & R.T();
}


template<class ParcelType>
inline Foam::scalar Foam::DustyCloud<ParcelType>::kineticEnergy
(
    const parcelType& p
) const
{
    return
        0.5*mass(p)*magSqr(p.U())
      + 0.5*(p.omega() & (inertia(p) & p.omega()));
}


template<class ParcelType>
inline void Foam::DustyCloud<ParcelType>::rates
(
    const parcelType& p,
    const frozenGas::state& g,
    const vector& U,
    const vector& omega,
    scalar& k,
    vector& aM,
    scalar& kOmega
) const
{
    // Forces of the volume-equivalent sphere (the paper's choice, sect. 4)
    const scalar r = radius(p);
    const vector Ur(g.U - U);
    const vector OmegaR(g.Omega - omega);

    k = drag_->relaxationRate(mag(Ur), r, p.rho(), g.rho, g.mu, g.a);

    // Mass and moment of inertia of the volume-equivalent sphere
    const scalar mEq = p.rho()*constant::mathematical::pi*4.0/3.0*r*r*r;

    aM = lift_->force(g.rho, g.mu, r, Ur, OmegaR)/mEq;

    // The volume-equivalent sphere's rate k/I_eq; a non-spherical parcel
    // scales it to its principal axes' rates k/J_i (DustyParcel::move)
    kOmega = torque_->relaxationRate(g.rho, g.mu, r, mag(OmegaR), 0.4*mEq*r*r);
}


// ************************************************************************* //
