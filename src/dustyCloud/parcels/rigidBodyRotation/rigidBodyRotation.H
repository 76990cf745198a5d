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

Class
    Foam::rigidBodyRotation

Description
    Rotation in flight of a rigid body with principal moments of inertia
    J = (J_xi, J_eta, J_zeta) under the gas torque of eq. (6) of
    Tsirkunov, Romanyuk & Panfilov (ICAS), applied in the body frame
    (Euler's equations, gyroscopic term included):
    \f[
        J \dot{\omega}_b + \omega_b \times (J \omega_b)
          = k (\Omega_b - \omega_b), \qquad
        \dot{q} = \frac{1}{2} q \otimes (0, \omega_b)
    \f]
    with omega_b and Omega_b the parcel's and the gas's angular velocity in
    the body frame, q the orientation (unit quaternion, body to world) and
    k the rotational drag coefficient of eqs. (6), (9) and Table 1 (that of
    the volume-equivalent sphere, doc/model-readings.md sect. 7).

    One step of length dt (doc/derivations.md sect. 7), symmetric (Strang)
    splitting into
      - the torque: per body axis the exact solution of
        \f$ \dot{\omega}_i = (k/J_i)(\Omega_{b,i} - \omega_i) \f$ over dt/2,
        orientation and rates frozen;
      - the free body over dt: the implicit midpoint rule for the body-frame
        angular momentum L = J omega_b,
        \f$ L_1 = L_0 + dt\, L_m \times J^{-1} L_m \f$,
        \f$ L_m = (L_0 + L_1)/2 \f$ (Newton iterations), which conserves
        \f$ |L|^2 \f$ and the energy \f$ L \cdot J^{-1} L/2 \f$ exactly,
        with the orientation turned by the Cayley rotation of
        \f$ dt\, J^{-1} L_m \f$ in the body frame,
        \f$ q_1 = q_0 \otimes (1, dt\, J^{-1} L_m/2)/|\cdot| \f$, the
        rotation that carries L_0 into L_1, so the world-frame angular
        momentum R(q) L is conserved exactly as well;
      - the torque over dt/2 again, with the gas rotation in the new body
        frame.
    Second order in dt for rates frozen at the mid-step state; without
    torque the energy and the world-frame angular momentum are conserved to
    round-off for any dt.  A free step turning the body by more than
    maxStepAngle is divided into equal parts (Newton's convergence, not
    accuracy).

    predict() gives the first-order estimate of the spin after dt that the
    exponential midpoint's predictor needs (no Newton solve).

    Header only: used by DustyParcel::move (non-spherical parcels; spheres
    keep the scalar exponential step) and by tests/unit/Test-rigidBodySpin.

SourceFiles
    rigidBodyRotation.H

\*---------------------------------------------------------------------------*/

#ifndef rigidBodyRotation_H
#define rigidBodyRotation_H

#include "vector.H"
#include "tensor.H"
#include "quaternion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class rigidBodyRotation Declaration
\*---------------------------------------------------------------------------*/

class rigidBodyRotation
{
public:

    // Static Data Members

        //- Largest turn of one free (Cayley) step [rad]; longer free steps
        //  are divided
        static constexpr scalar maxStepAngle = 0.25;

        //- Newton iterations stop when the correction is below this
        //  fraction of |L| (the next one would be round-off)
        static constexpr scalar newtonTolerance = 1e-12;

        //- At most this many Newton iterations
        static constexpr label maxNewtonIter = 20;


    // Static Member Functions

        //- Cross-product matrix: skew(a) & b = a ^ b
        static inline tensor skew(const vector& a)
        {
            return tensor
            (
                 0,      -a.z(),  a.y(),
                 a.z(),   0,     -a.x(),
                -a.y(),   a.x(),  0
            );
        }

        //- Torque-free motion over dt: body-frame angular velocity omegaB
        //  and orientation q (body to world) for principal moments J (any
        //  common factor of J, e.g. per unit mass)
        static inline void freeStep
        (
            const vector& J,
            vector& omegaB,
            quaternion& q,
            const scalar dt
        )
        {
            vector L0(cmptMultiply(J, omegaB));
            const scalar magL = mag(L0);
            if (magL < VSMALL)
            {
                return;
            }

            const vector invJ(1/J.x(), 1/J.y(), 1/J.z());

            // |omega_b| <= |L|/J_min over the whole free motion
            const label n =
                max(label(1), label(ceil(magL/cmptMin(J)*dt/maxStepAngle)));
            const scalar h = dt/n;

            for (label stepi = 0; stepi < n; ++stepi)
            {
                // Explicit guess, then Newton on
                // F(Lm) = Lm - L0 - h/2 Lm x J^-1 Lm = 0
                vector Lm(L0 + 0.5*h*(L0 ^ vector(cmptMultiply(invJ, L0))));
                for (label iter = 0; iter < maxNewtonIter; ++iter)
                {
                    const vector wm(cmptMultiply(invJ, Lm));
                    const vector F(Lm - L0 - 0.5*h*(Lm ^ wm));
                    const tensor dF
                    (
                        tensor::I
                      - 0.5*h
                       *(
                            (skew(Lm) & tensor(invJ.x(), 0, 0, 0, invJ.y(), 0,
                                               0, 0, invJ.z()))
                          - skew(wm)
                        )
                    );
                    const vector dL(inv(dF) & F);
                    Lm -= dL;
                    if (mag(dL) <= newtonTolerance*magL)
                    {
                        break;
                    }
                }

                // Cayley rotation of h wm: carries L0 into L1 = 2 Lm - L0
                q = q*quaternion(1, 0.5*h*vector(cmptMultiply(invJ, Lm)));
                q.normalize();
                L0 = 2*Lm - L0;
            }

            omegaB = cmptMultiply(invJ, L0);
        }

        //- Torque over dt: exact relaxation of each body-frame component
        //  of omegaB towards OmegaB at the axis' rate kB_i = k/J_i [1/s]
        static inline void relax
        (
            const vector& kB,
            const vector& OmegaB,
            vector& omegaB,
            const scalar dt
        )
        {
            for (direction i = 0; i < vector::nComponents; ++i)
            {
                if (kB[i] > 0)
                {
                    omegaB[i] =
                        OmegaB[i] + (omegaB[i] - OmegaB[i])*exp(-kB[i]*dt);
                }
            }
        }

        //- A first-order estimate of the world-frame angular velocity
        //  after dt (the exponential midpoint's predictor): the torque
        //  exactly per axis, the gyroscopic term by one explicit step. A
        //  turn |omega| dt beyond maxStepAngle is not resolved by the step
        //  anyway: then the angular velocity itself
        static inline vector predict
        (
            const vector& J,
            const vector& kB,
            const vector& Omega,
            const vector& omega,
            const quaternion& q,
            const scalar dt
        )
        {
            if (mag(omega)*dt > maxStepAngle)
            {
                return omega;
            }
            vector omegaB(q.invTransform(omega));
            const vector gyro
            (
                cmptDivide(vector(cmptMultiply(J, omegaB)) ^ omegaB, J)
            );
            relax(kB, q.invTransform(Omega), omegaB, dt);
            return q.transform(omegaB + dt*gyro);
        }

        //- One step of dt: world-frame angular velocity omega and gas
        //  rotation Omega, orientation q (body to world), principal moments
        //  J and per-axis rates kB = k/J_i (see Description)
        static inline void step
        (
            const vector& J,
            const vector& kB,
            const vector& Omega,
            vector& omega,
            quaternion& q,
            const scalar dt
        )
        {
            vector omegaB(q.invTransform(omega));
            relax(kB, q.invTransform(Omega), omegaB, 0.5*dt);
            freeStep(J, omegaB, q, dt);
            relax(kB, q.invTransform(Omega), omegaB, 0.5*dt);
            omega = q.transform(omegaB);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
