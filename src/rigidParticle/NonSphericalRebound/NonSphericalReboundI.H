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

inline Foam::scalar Foam::NonSphericalRebound::sinkJerkFactor
(
    const vector& Jm,
    const vector& invJm
)
{
    // The lowest point's sink sigma(t) = max_x x.d(t), d = -nb: with
    // Euler's equations dOmega_i/dt = (J_j - J_k)/J_i Omega_j Omega_k,
    // |dOmega/dt| <= kappa omegaMax^2/sqrt(3), |d2Omega/dt2| <= kappa^2
    // omegaMax^3, so
    scalar kappa = 0;
    for (direction i = 0; i < 3; ++i)
    {
        kappa = max
        (
            kappa,
            mag(Jm[(i + 1) % 3] - Jm[(i + 2) % 3])*invJm[i]
        );
    }
    // |d'''| <= |Omega| |d''| + 2 |d'| |dOmega/dt| + |d2Omega/dt2|
    // <= omegaMax^3 (1 + sqrt(3) kappa + kappa^2), with a margin for the
    // discrete rotation of a step
    return 1.25*(1 + Foam::sqrt(3.0)*kappa + sqr(kappa));
}


inline void Foam::NonSphericalRebound::separationFactor
(
    const particleShape& shape,
    scalar& k,
    scalar& invK
)
{
    k = 1;
    invK = 1;
    if (shape.type() == particleShape::shapeType::ellipsoid)
    {
        // sqrt(1 - c^2/a^2), a = Rb (separationRate, NonSphericalRebound.C)
        const scalar ca = shape.c()*(1/shape.boundingRadius());
        k = Foam::sqrt(max(1 - sqr(ca), 0));
        invK = k > 0 ? 1/k : 0;
    }
}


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
