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
    nImpacts_(0),
    subSteps_(0)
{}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

template<class ParcelType>
inline Foam::scalar Foam::DustyParcel<ParcelType>::phi1(const scalar x)
{
    return exponentialFactors::phi1(x);
}


template<class ParcelType>
inline Foam::scalar Foam::DustyParcel<ParcelType>::phi2(const scalar x)
{
    return exponentialFactors::phi2(x);
}


template<class ParcelType>
inline void Foam::DustyParcel<ParcelType>::phi12
(
    const scalar x,
    scalar& p1,
    scalar& p2
)
{
    exponentialFactors::phi12(x, p1, p2);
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


template<class ParcelType>
inline void Foam::DustyParcel<ParcelType>::slideAlongFace
(
    const polyMesh& mesh,
    const label celli,
    const label facei,
    vector& s
)
{
    // The face's area vector points out of its owner
    vector n(normalised(mesh.faceAreas()[facei]));
    if (mesh.faceOwner()[facei] != celli)
    {
        n = -n;
    }
    const scalar ns = n & s;
    if (ns > 0)
    {
        s -= ns*n;
    }
}


// ************************************************************************* //
