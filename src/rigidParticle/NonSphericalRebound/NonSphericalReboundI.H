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

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline Foam::scalar Foam::NonSphericalRebound::normalRestitution
(
    const scalar magVc,
    const scalar magvc
) const
{
    if (normalRestitution_ == normalRestitutionType::constant)
    {
        return an_;
    }
    if (magVc < VSMALL)
    {
        return 1;
    }
    return 1 - (1 - Foam::exp(-A_*Foam::pow(magVc, n_)))*(magvc/magVc);
}


inline Foam::scalar Foam::NonSphericalRebound::frictionCoefficient
(
    const vector& rc,
    const vector& Vp
) const
{
    switch (friction_)
    {
        case frictionType::exponential:
        {
            const scalar denom = mag(rc)*mag(Vp);
            return denom > VSMALL ? Foam::exp((rc & Vp)/denom) : 1;
        }
        case frictionType::constant:
        {
            return Cf_;
        }
        case frictionType::none:
        {
            return 0;
        }
    }
    return 0;
}


// ************************************************************************* //
