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
inline void Foam::DustyCloud<ParcelType>::prepareRates
(
    const parcelType& p,
    const frozenGas::state& g,
    preparedRates& pr
) const
{
    // Forces of the volume-equivalent sphere (the paper's choice, sect. 4)
    const scalar r = radius(p);

    // Mass and moment of inertia of the volume-equivalent sphere
    const scalar mEq = p.rho()*constant::mathematical::pi*4.0/3.0*r*r*r;

    pr.r = r;
    pr.rhop = p.rho();
    drag_->prepare(r, p.rho(), g.rho, g.mu, g.a, pr.drag);
    lift_->prepare(r, mEq, g.rho, g.mu, pr.lift);
    torque_->prepare(r, 0.4*mEq*r*r, g.rho, g.mu, pr.torque);
}


template<class ParcelType>
inline void Foam::DustyCloud<ParcelType>::rates
(
    const parcelType& p,
    const label celli,
    const frozenGas::state& g,
    const vector& U,
    const vector& omega,
    scalar& k,
    vector& aM,
    scalar& kOmega
) const
{
    preparedRates local;
    const preparedRates* pr = &local;
    if (cellRates_.size())
    {
        preparedRates& cached = cellRates_[celli];
        if (cached.r != radius(p) || cached.rhop != p.rho())
        {
            prepareRates(p, g, cached);
        }
        pr = &cached;
    }
    else
    {
        prepareRates(p, g, local);
    }

    const vector Ur(g.U - U);
    const vector OmegaR(g.Omega - omega);
    const scalar magUr = mag(Ur);
    const scalar magOmegaR = mag(OmegaR);

    k = drag_->preparedRelaxationRate(magUr, pr->drag);

    aM = lift_->preparedAcceleration(Ur, magUr, OmegaR, magOmegaR, pr->lift);

    // The volume-equivalent sphere's rate k/I_eq; a non-spherical parcel
    // scales it to its principal axes' rates k/J_i (DustyParcel::move)
    kOmega = torque_->preparedRelaxationRate(magOmegaR, pr->torque);
}


// ************************************************************************* //
