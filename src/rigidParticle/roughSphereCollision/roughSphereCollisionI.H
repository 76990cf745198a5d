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

inline Foam::vector Foam::roughSphereCollision::contactVelocity
(
    const scalar ri,
    const vector& vi,
    const vector& Omegai,
    const scalar rj,
    const vector& vj,
    const vector& Omegaj,
    const vector& nij
)
{
    return vj - vi - ((ri*Omegai + rj*Omegaj) ^ nij);
}


inline void Foam::roughSphereCollision::effectiveMasses
(
    const scalar mi,
    const scalar ri,
    const scalar Ii,
    const scalar mj,
    const scalar rj,
    const scalar Ij,
    scalar& mStar,
    scalar& mt
)
{
    const scalar invMStar = 1/mi + 1/mj;
    mStar = 1/invMStar;
    mt = 1/(invMStar + ri*ri/Ii + rj*rj/Ij);
}


inline Foam::vector Foam::roughSphereCollision::impulse
(
    const scalar mi,
    const scalar ri,
    const scalar Ii,
    const vector& vi,
    const vector& Omegai,
    const scalar mj,
    const scalar rj,
    const scalar Ij,
    const vector& vj,
    const vector& Omegaj,
    const vector& nij
) const
{
    const scalar gn = (vj - vi) & nij;

    if (gn >= 0)
    {
        return Zero;
    }

    const vector U(contactVelocity(ri, vi, Omegai, rj, vj, Omegaj, nij));
    const vector Un(gn*nij);
    const vector Ut(U - Un);

    scalar mStar, mt;
    effectiveMasses(mi, ri, Ii, mj, rj, Ij, mStar, mt);

    return -(1 + apn_)*mStar*Un - (1 - apt_)*mt*Ut;
}


inline void Foam::roughSphereCollision::applyImpulse
(
    const vector& P,
    const scalar mi,
    const scalar ri,
    const scalar Ii,
    vector& vi,
    vector& Omegai,
    const scalar mj,
    const scalar rj,
    const scalar Ij,
    vector& vj,
    vector& Omegaj,
    const vector& nij
)
{
    // I_k dOmega_k = (r_k e_k) x (impulse on k), e_i = n, e_j = -n
    const vector nxP(nij ^ P);

    vi -= P/mi;
    vj += P/mj;
    Omegai -= (ri/Ii)*nxP;
    Omegaj -= (rj/Ij)*nxP;
}


inline bool Foam::roughSphereCollision::collide
(
    const scalar mi,
    const scalar ri,
    const scalar Ii,
    vector& vi,
    vector& Omegai,
    const scalar mj,
    const scalar rj,
    const scalar Ij,
    vector& vj,
    vector& Omegaj,
    const vector& nij
) const
{
    if (((vj - vi) & nij) >= 0)
    {
        return false;
    }

    const vector P
    (
        impulse(mi, ri, Ii, vi, Omegai, mj, rj, Ij, vj, Omegaj, nij)
    );

    applyImpulse(P, mi, ri, Ii, vi, Omegai, mj, rj, Ij, vj, Omegaj, nij);

    return true;
}


inline Foam::scalar Foam::roughSphereCollision::energyChange
(
    const scalar mi,
    const scalar ri,
    const scalar Ii,
    const vector& vi,
    const vector& Omegai,
    const scalar mj,
    const scalar rj,
    const scalar Ij,
    const vector& vj,
    const vector& Omegaj,
    const vector& nij
) const
{
    const scalar gn = (vj - vi) & nij;

    if (gn >= 0)
    {
        return 0;
    }

    const vector U(contactVelocity(ri, vi, Omegai, rj, vj, Omegaj, nij));
    const scalar Un2 = sqr(gn);
    const scalar Ut2 = max(magSqr(U) - Un2, scalar(0));

    scalar mStar, mt;
    effectiveMasses(mi, ri, Ii, mj, rj, Ij, mStar, mt);

    return -0.5*(mStar*(1 - sqr(apn_))*Un2 + mt*(1 - sqr(apt_))*Ut2);
}


// ************************************************************************* //
