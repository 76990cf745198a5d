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
