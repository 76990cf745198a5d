/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dustyFoam: dusty-gas flow on OpenFOAM v1912
   \\    /   O peration     |
    \\  /    A nd           | Copyright (C) 2026 dustyFoam authors
     \\/     M anipulation  |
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
