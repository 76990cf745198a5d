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

#include "NonSphericalRebound.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::NonSphericalRebound::reboundSphere
(
    const scalar radius,
    vector& U,
    vector& omega,
    const vector& wallNormal
) const
{
    const vector n(wallNormal/mag(wallNormal));

    // Contact point below the centre, eq. (2)
    const vector rc(-radius*n);
    const vector Vc(U + (omega ^ rc));
    const scalar vn = n & Vc;
    if (!(vn < 0))
    {
        return false;
    }
    const scalar magVc = mag(Vc);
    const vector Vct(Vc - vn*n);

    // Eq. (5) normal; for a sphere dv_p = dv_c (K n = n)
    const scalar an = normalRestitution(magVc, -vn);
    const scalar dvp = -(1 + an)*vn;

    // Eq. (5) tangential with du_c = 7/2 du_p (K t = 7/2 t)
    const scalar lambda = frictionCoefficient(rc, U)*dvp/magVc;
    const vector dUt(-lambda/(1 + 1.75*lambda)*Vct);

    // Eq. (1) with J = 2/5 m radius^2
    U += dvp*n + dUt;
    omega += (-2.5/radius)*(n ^ dUt);

    return true;
}


// ************************************************************************* //
