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

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class ParcelType>
inline Foam::DustyParcel<ParcelType>::DustyParcel
(
    const polyMesh& mesh,
    const vector& position,
    const label celli,
    const vector& U,
    const vector& omega,
    const quaternion& orientation,
    const vector& halfAxes,
    const scalar rho,
    const scalar rEq,
    const scalar nParticle,
    const label shape
)
:
    ParcelType(mesh, position, celli),
    U_(U),
    omega_(omega),
    orientation_(orientation),
    halfAxes_(halfAxes),
    rho_(rho),
    rEq_(rEq),
    nParticle_(nParticle),
    shape_(shape),
    nContacts_(0),
    nImpacts_(0)
{}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

template<class ParcelType>
inline Foam::scalar Foam::DustyParcel<ParcelType>::phi1(const scalar x)
{
    // (1 - exp(-x))/x, series below 1e-4 keeps full precision
    if (x < 1e-4)
    {
        return 1 - x*(0.5 - x/6);
    }
    return -expm1(-x)/x;
}


template<class ParcelType>
inline Foam::scalar Foam::DustyParcel<ParcelType>::phi2(const scalar x)
{
    // (x - 1 + exp(-x))/x^2
    if (x < 1e-3)
    {
        return 0.5 - x*(1.0/6 - x/24);
    }
    return (x + expm1(-x))/(x*x);
}


template<class ParcelType>
inline void Foam::DustyParcel<ParcelType>::phi12
(
    const scalar x,
    scalar& p1,
    scalar& p2
)
{
    // phi1 and phi2 as above (the same values), one expm1 for both
    const scalar e = (x < 1e-4) ? 0 : expm1(-x);
    p1 = (x < 1e-4) ? 1 - x*(0.5 - x/6) : -e/x;
    p2 = (x < 1e-3) ? 0.5 - x*(1.0/6 - x/24) : (x + e)/(x*x);
}


// ************************************************************************* //
