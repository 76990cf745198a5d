/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | dustyFoam: supersonic dusty-gas flow
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2026 dustyFoam authors
-------------------------------------------------------------------------------
License
    This file is part of dustyFoam, built on OpenFOAM.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    OpenFOAM is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with OpenFOAM.  If not, see <http://www.gnu.org/licenses/>.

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
