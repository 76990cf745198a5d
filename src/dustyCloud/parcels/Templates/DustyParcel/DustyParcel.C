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

#include "DustyParcel.H"
#include "meshTools.H"
#include "wallPolyPatch.H"
#include "frozenGas.H"
#include "particleShape.H"
#include "rigidBodyRotation.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class ParcelType>
Foam::scalar Foam::DustyParcel<ParcelType>::courantLimitedStep
(
    const polyMesh& mesh,
    const scalar maxLength,
    const scalar dtRemaining
) const
{
    vector Utrack(U_);
    meshTools::constrainDirection(mesh, mesh.solutionD(), Utrack);
    const scalar magU = mag(Utrack);
    return magU*dtRemaining > maxLength ? maxLength/magU : dtRemaining;
}


template<class ParcelType>
Foam::scalar Foam::DustyParcel<ParcelType>::timeAlongTrack
(
    const vector& s,
    const scalar remaining,
    const scalar h,
    const vector& dU,
    const scalar k
) const
{
    scalar t = (1 - remaining)*h;
    const scalar magS = mag(s);
    if (magS > VSMALL)
    {
        const vector sHat = s/magS;
        const scalar target = (1 - remaining)*magS;
        for (int iter = 0; iter < 2; ++iter)
        {
            const scalar g = sHat & (U_*t + dU*(t*t)*phi2(t*k));
            const scalar dg = sHat & (U_ + dU*t*phi1(t*k));
            if (mag(dg) < VSMALL) break;
            t = min(max(t - (g - target)/dg, 0), h);
        }
    }
    return t;
}


template<class ParcelType>
void Foam::DustyParcel<ParcelType>::bodyInertia
(
    const particleShape& shape,
    vector& J,
    vector& rateFactors
) const
{
    J = shape.inertiaPerMass();
    const scalar IeqPerMass =
        particleShape(particleShape::shapeType::sphere, rEq_, rEq_, rEq_)
       .inertiaPerMass().x();
    rateFactors = cmptDivide(vector::uniform(IeqPerMass), J);
}


template<class ParcelType>
Foam::vector Foam::DustyParcel<ParcelType>::predictSpin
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
      ? rigidBodyRotation::predict(J, kAxes, OmegaGas, omega_, orientation_, t)
      : omega_ + kOmega*(OmegaGas - omega_)*t*phi1(t*kOmega);
}


template<class ParcelType>
void Foam::DustyParcel<ParcelType>::rotate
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
        rigidBodyRotation::step(J, kAxes, OmegaGas, omega_, orientation_, t);
    }
    else
    {
        omega_ += kOmega*(OmegaGas - omega_)*t*phi1(t*kOmega);
    }
}


template<class ParcelType>
template<class TrackCloudType>
bool Foam::DustyParcel<ParcelType>::move
(
    TrackCloudType& cloud,
    trackingData& td,
    const scalar trackTime
)
{
    typename TrackCloudType::parcelType& p =
        static_cast<typename TrackCloudType::parcelType&>(*this);

    td.switchProcessor = false;
    td.keepParticle = true;

    const polyMesh& mesh = cloud.pMesh();
    const scalar maxCo = cloud.maxCo();
    const label maxSubSteps = cloud.maxSubSteps();

    // A non-sphere's principal moments of inertia per unit mass J (body
    // frame), and the factors turning the rotational rate of the
    // volume-equivalent sphere, k/I_eq, into the axes' rates k/J_i
    vector J(Zero);
    vector rateFactors(Zero);
    if (shape_)
    {
        bodyInertia(cloud.shape(p), J, rateFactors);
    }

    // Rates of the motion (see DustyParcel.H): those of the previous
    // sub-step's mid-step state serve as the predictor's while the parcel
    // stays in its cell, so such a sub-step evaluates the rates once; they
    // are evaluated at the start state at the first sub-step, in a new cell
    // (the gas changes there, and a parcel continuing on another rank
    // starts afresh: any decomposition gives the serial result) and after
    // a wall interaction changed the velocity
    scalar k = 0, kOmega = 0;
    vector aM(Zero);
    label ratesCell = -1;

    // The 2D mesh's correction of the position's drift out of the mesh
    // centre plane (round-off only: the displacement is in the plane),
    // once per step
    vector deviation(p.deviationFromMeshCentre());

    label nSubSteps = 0;

    while (td.keepParticle && !td.switchProcessor && p.stepFraction() < 1)
    {
        if (++nSubSteps > maxSubSteps)
        {
            // Never dropped silently: counted and reported by the cloud
            cloud.recordLost(p, "no progress after maxSubSteps sub-steps");
            td.keepParticle = false;
            break;
        }

        const label celli = p.cell();
        const scalar dtRemaining = (1 - p.stepFraction())*trackTime;

        const scalar h =
            courantLimitedStep
            (
                mesh, maxCo*cloud.cellLength(celli), dtRemaining
            );

        const frozenGas& fg = cloud.gas();
        const frozenGas::state gas
        (
            fg.interpolation() == frozenGas::interpolationType::cell
          ? fg.cellState(celli)
          : fg.stateAt(p.coordinates(), p.currentTetIndices(), celli)
        );

        // Exponential midpoint: rates at the state predicted at h/2. The
        // predictor needs its rates to first order only: the previous
        // sub-step's, O(h) away, keep the step second order (doc/derivations.md
        // sect. 2)
        if (celli != ratesCell)
        {
            cloud.rates(p, gas, U_, omega_, k, aM, kOmega);
            ratesCell = celli;
        }

        const vector dU0 = k*(gas.U - U_) + aM;
        const vector Uh = U_ + dU0*(0.5*h)*phi1(0.5*h*k);
        const vector omegah
        (
            predictSpin(J, kOmega*rateFactors, gas.Omega, kOmega, 0.5*h)
        );

        cloud.rates(p, gas, Uh, omegah, k, aM, kOmega);

        const vector dU = k*(gas.U - U_) + aM;

        // Exact displacement over h, constrained for a reduced-D mesh
        scalar phi1h, phi2h;
        phi12(h*k, phi1h, phi2h);
        vector s = U_*h + dU*(h*h)*phi2h;
        meshTools::constrainDirection(mesh, mesh.solutionD(), s);
        s -= deviation;
        deviation = Zero;

        const scalar sf0 = p.stepFraction();
        const scalar remaining = p.trackToFace(s, h/trackTime);

        // Time actually used
        scalar t = h;
        if (remaining > 0)
        {
            t = timeAlongTrack(s, remaining, h, dU, k);
            p.stepFraction() = sf0 + t/trackTime;
        }

        rotate(J, kOmega*rateFactors, gas.Omega, kOmega, t);

        U_ += dU*t*(t == h ? phi1h : phi1(t*k));

        const vector U1(U_);
        p.hitFace(s, cloud, td);
        if (U_ != U1)
        {
            // A wall interaction: the rates of before the impact are not a
            // predictor for after it
            ratesCell = -1;
        }
    }

    return td.keepParticle;
}


template<class ParcelType>
template<class TrackCloudType>
bool Foam::DustyParcel<ParcelType>::hitPatch
(
    TrackCloudType& cloud,
    trackingData& td
)
{
    const polyPatch& pp = this->mesh().boundaryMesh()[this->patch()];

    // Plain patches (inlet, outlet, far field) take the parcel out
    if (pp.type() == polyPatch::typeName)
    {
        cloud.recordEscape
        (
            static_cast<typename TrackCloudType::parcelType&>(*this),
            this->patch()
        );
        td.keepParticle = false;
        return true;
    }

    return false;
}


template<class ParcelType>
template<class TrackCloudType>
void Foam::DustyParcel<ParcelType>::hitProcessorPatch
(
    TrackCloudType&,
    trackingData& td
)
{
    td.switchProcessor = true;
}


template<class ParcelType>
template<class TrackCloudType>
void Foam::DustyParcel<ParcelType>::hitWallPatch
(
    TrackCloudType& cloud,
    trackingData& td
)
{
    vector nw, Uwall;
    this->patchData(nw, Uwall);
    nw.normalise();

    // nw points out of the fluid, into the wall
    td.keepParticle =
        cloud.wallImpact
        (
            static_cast<typename TrackCloudType::parcelType&>(*this),
            this->patch(),
            nw
        );
}


template<class ParcelType>
void Foam::DustyParcel<ParcelType>::transformProperties(const tensor& T)
{
    ParcelType::transformProperties(T);
    U_ = transform(T, U_);

    if (det(T) > 0)
    {
        omega_ = transform(T, omega_);
        orientation_ = quaternion(T)*orientation_;
    }
    else
    {
        // A reflection (symmetry plane): omega is an axial vector, and the
        // mirrored body equals the body turned, its shapes being symmetric
        // about their principal planes: R' = T R diag(1, 1, -1)
        omega_ = -transform(T, omega_);
        const tensor R = orientation_.R();
        orientation_ = quaternion(T & R & tensor(1, 0, 0, 0, 1, 0, 0, 0, -1));
    }
    orientation_.normalize();
}


template<class ParcelType>
void Foam::DustyParcel<ParcelType>::transformProperties
(
    const vector& separation
)
{
    ParcelType::transformProperties(separation);
}


// * * * * * * * * * * * * * * * *  IOStream operators * * * * * * * * * * * //

#include "DustyParcelIO.C"

// ************************************************************************* //
