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

namespace Foam
{
namespace dustyParcelPhi
{

// Below this x, phi1 and phi2 are their Taylor series to x^10: the
// truncation is below 5e-17 of the value (x^11/12!) and the alternating
// series' round-off about an ulp, more accurate than the expm1 forms (the
// phi2 one loses about 2/x ulp to cancellation) and cheaper
constexpr scalar seriesBelow = 0.2;

// 1/(n + 1)! and 1/(n + 2)!, n = 0..10
constexpr scalar c1[11] =
    {
        1, 0.5, 0.16666666666666666,
        0.041666666666666664, 0.0083333333333333332, 0.0013888888888888889,
        0.00019841269841269841, 2.4801587301587302e-05, 2.7557319223985893e-06,
        2.7557319223985888e-07, 2.505210838544172e-08
    };
constexpr scalar c2[11] =
    {
        0.5, 0.16666666666666666, 0.041666666666666664,
        0.0083333333333333332, 0.0013888888888888889, 0.00019841269841269841,
        2.4801587301587302e-05, 2.7557319223985893e-06, 2.7557319223985888e-07,
        2.505210838544172e-08, 2.08767569878681e-09
    };

// sum_n c[n] (-x)^n by Estrin's scheme (a shorter dependency chain than
// Horner's)
inline scalar series(const scalar x, const scalar c[11])
{
    const scalar x2 = x*x;
    const scalar x4 = x2*x2;
    return
        ((c[0] - x*c[1]) + x2*(c[2] - x*c[3]))
      + x4
       *(
            ((c[4] - x*c[5]) + x2*(c[6] - x*c[7]))
          + x4*((c[8] - x*c[9]) + x2*c[10])
        );
}

} // End namespace dustyParcelPhi
} // End namespace Foam


template<class ParcelType>
inline Foam::scalar Foam::DustyParcel<ParcelType>::phi1(const scalar x)
{
    // (1 - exp(-x))/x
    if (x < dustyParcelPhi::seriesBelow)
    {
        return dustyParcelPhi::series(x, dustyParcelPhi::c1);
    }
    return -expm1(-x)/x;
}


template<class ParcelType>
inline Foam::scalar Foam::DustyParcel<ParcelType>::phi2(const scalar x)
{
    // (x - 1 + exp(-x))/x^2
    if (x < dustyParcelPhi::seriesBelow)
    {
        return dustyParcelPhi::series(x, dustyParcelPhi::c2);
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
    if (x < dustyParcelPhi::seriesBelow)
    {
        p1 = dustyParcelPhi::series(x, dustyParcelPhi::c1);
        p2 = dustyParcelPhi::series(x, dustyParcelPhi::c2);
        return;
    }
    const scalar e = expm1(-x);
    p1 = -e/x;
    p2 = (x + e)/(x*x);
}


template<class ParcelType>
inline Foam::vector Foam::DustyParcel<ParcelType>::predictSpin
(
    const vector& J,
    const vector& kAxes,
    const vector& OmegaGas,
    const scalar kOmega,
    const scalar t
) const
{
    return
        shape_
      ? predictBodySpin(J, kAxes, OmegaGas, t)
      : omega_ + kOmega*(OmegaGas - omega_)*t*phi1(t*kOmega);
}


template<class ParcelType>
inline void Foam::DustyParcel<ParcelType>::rotate
(
    const vector& J,
    const vector& kAxes,
    const vector& OmegaGas,
    const scalar kOmega,
    const scalar t
)
{
    if (shape_)
    {
        rotateBody(J, kAxes, OmegaGas, t);
    }
    else
    {
        omega_ += kOmega*(OmegaGas - omega_)*t*phi1(t*kOmega);
    }
}


template<class ParcelType>
inline void Foam::DustyParcel<ParcelType>::constrainDirection
(
    const Vector<label>& solutionD,
    vector& d
)
{
    for (direction cmpt = 0; cmpt < vector::nComponents; ++cmpt)
    {
        if (solutionD[cmpt] == -1)
        {
            d[cmpt] = 0.0;
        }
    }
}


// ************************************************************************* //
