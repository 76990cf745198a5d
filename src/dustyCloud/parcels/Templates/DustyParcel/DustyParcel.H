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
    Foam::DustyParcel

Description
    A parcel of solid particles in a frozen gas field: full 3D translational
    velocity U and angular velocity omega, orientation (quaternion, body to
    world), shape (type and half-axes a >= b >= c), material density and
    statistical weight nParticle (real particles per parcel).

    Motion (Tsirkunov, Romanyuk & Panfilov, eqs. 6-9):
    \f[
        \frac{dU}{dt} = k(U) (v - U) + a_M, \qquad
        \frac{d\omega}{dt} = k_\omega(\omega) (\Omega - \omega)
    \f]
    with the drag rate k = 3 mu (C_D Re)/(16 rho_p r^2), the Magnus
    acceleration a_M = f_M/m and the rotational rate k_omega = l_p/(I |Omega -
    omega|) of the volume-equivalent sphere (doc/model-readings.md sect. 7). Each
    sub-step is integrated exactly for rates frozen at the predicted mid-step
    state (exponential midpoint rule): second order in the step and stable,
    bounded and exact in the limit for steps far beyond the response time
    (doc/derivations.md sect. 2).

    A non-spherical parcel (shape not sphere) rotates as a rigid body with
    its own principal moments of inertia J_i, computed from the shape's
    half-axes (particleShape, no stored field): Euler's equations with the
    gyroscopic term and the gas torque of eq. (6) in the body frame,
    \f[
        J \dot{\omega}_b + \omega_b \times (J \omega_b)
          = k (\Omega_b - \omega_b)
    \f]
    (the torque coefficient k that of the volume-equivalent sphere, so the
    axes' rates are k_omega I_eq/J_i), the orientation by quaternion
    (rigidBodyRotation, doc/derivations.md sect. 7): without torque the
    kinetic energy and the world-frame angular momentum are conserved to
    round-off. A sphere keeps the scalar exponential step above and its
    orientation is not turned (it is of no consequence).

    Only the tracking displacement is constrained to the plane of a 2D mesh;
    the out-of-plane velocity and all of the spin are kept. A sub-step
    crosses at most maxCo of the parcel's cell (Courant number on the
    parcel's own cell crossing). A partial track (face hit) is converted to
    the time actually used by inverting the exact displacement.

    With cell interpolation, inside convex cells with planar faces (all of
    an extruded 2D mesh's, see cellPlanes) a parcel is followed by its
    position and cell alone: each sub-step's straight track leaves the cell
    at the first face plane it crosses, an internal face leads to the
    neighbour, without the barycentric walk through the cell's tetrahedra
    (the same path, to round-off). The barycentric state is set directly
    from the position (locateAt) before a sub-step that reaches a boundary
    face (wall, outlet, processor patch: tracked and handed to hitFace as
    before) and at the end of the step. A track that would leave a cell at
    once through the face it has just entered by (the cell-constant gas of
    the two cells turning it back and forth across their face, a motion
    along the face) slides along the face for that sub-step: its
    displacement out through the face is dropped, so the step advances
    (without it such a parcel used up maxSubSteps at no progress and was
    lost: tests/test_stress.py, test_large_steps_courant_5). The same on
    the barycentric walk (non-convex cells, cellPoint interpolation,
    trackByPosition false), and for a parcel that has just come over from
    another rank through a processor face (it went from rank to rank and
    back without end: tests/test_parallel.py,
    test_track_turned_back_across_a_processor_face). maxSubSteps counts
    the sub-steps of the parcel's whole step, also across processor
    transfers (the count travels with the parcel), so a parallel run loses
    the parcels the serial run loses, and a parcel that would go from rank
    to rank without progress is lost after maxSubSteps sub-steps instead of
    keeping the run from ending (tests/test_parallel.py,
    test_max_sub_steps_across_ranks).

SourceFiles
    DustyParcelI.H
    DustyParcel.C
    DustyParcelIO.C

\*---------------------------------------------------------------------------*/

#ifndef DustyParcel_H
#define DustyParcel_H

#include "particle.H"
#include "IOstream.H"
#include "quaternion.H"
#include "autoPtr.H"
#include "particleShape.H"
#include "cellPlanes.H"
#include "exponentialFactors.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class ParcelType>
class DustyParcel;

template<class ParcelType>
Ostream& operator<<(Ostream&, const DustyParcel<ParcelType>&);

/*---------------------------------------------------------------------------*\
                         Class DustyParcel Declaration
\*---------------------------------------------------------------------------*/

template<class ParcelType>
class DustyParcel
:
    public ParcelType
{
public:

    //- Size in bytes of the fields
    static const std::size_t sizeofFields;

    typedef typename ParcelType::trackingData trackingData;


protected:

    // Protected Data

        //- Velocity [m/s] (3D also on a 2D mesh)
        vector U_;

        //- Angular velocity [rad/s], world frame (the body frame's is
        //  orientation_.invTransform(omega_))
        vector omega_;

        //- Orientation: rotation from the body frame to the world frame
        quaternion orientation_;

        //- Half-axes a >= b >= c along the body axes [m]
        vector halfAxes_;

        //- Material density [kg/m^3]
        scalar rho_;

        //- Volume-equivalent radius [m] (gas forces, collisions)
        scalar rEq_;

        //- Real particles represented by this parcel
        scalar nParticle_;

        //- Shape type (index in particleShape::shapeTypeNames)
        label shape_;

        //- Wall contacts of the last rebound
        label nContacts_;

        //- Wall impacts of this parcel so far
        label nImpacts_;

        //- Sub-steps of the current motion so far (reset by the cloud
        //  before each motion, carried across processor transfers, not
        //  written): maxSubSteps bounds the whole step on any number of
        //  ranks
        label subSteps_;


    // Protected Member Functions

        //- Exact solution of u' = k (w - u) + a over t, as an increment
        //  factor: u(t) = u0 + (k (w - u0) + a) t phi1(k t)
        static inline scalar phi1(const scalar x);

        //- Displacement factor: s(t) = u0 t + (k (w - u0) + a) t^2 phi2(k t)
        static inline scalar phi2(const scalar x);

        //- phi1(x) and phi2(x) together (one exponential)
        static inline void phi12(const scalar x, scalar& p1, scalar& p2);

        //- Zero the components of d not in the solution directions (as
        //  meshTools::constrainDirection, inline)
        static inline void constrainDirection
        (
            const Vector<label>& solutionD,
            vector& d
        );

        //- Drop the component of the displacement s out of cell celli
        //  through its face facei, if it points out through it (the slide
        //  along a face the track would leave by at once: see Description)
        static inline void slideAlongFace
        (
            const polyMesh& mesh,
            const label celli,
            const label facei,
            vector& s
        );

        //- The sub-step: dtRemaining, shortened so that the parcel moves at
        //  most maxLength (maxCo times its cell's length) in the solution
        //  directions
        scalar courantLimitedStep
        (
            const Vector<label>& solutionD,
            const scalar maxLength,
            const scalar dtRemaining
        ) const;

        //- The time in [0, h] at which the exact displacement of the
        //  sub-step, U t + dU t^2 phi2(k t), covers the fraction
        //  1 - remaining of the track s (two Newton steps from the linear
        //  estimate)
        scalar timeAlongTrack
        (
            const vector& s,
            const scalar remaining,
            const scalar h,
            const vector& dU,
            const scalar k
        ) const;

        //- Set the barycentric state (cell, tet, coordinates) to the point
        //  x of the convex cell c (cellPlanes)
        void locateAt
        (
            const cellPlanes& planes,
            const vector& x,
            const label c
        );

        //- particle::position() on a stationary mesh, the tet's points
        //  looked up once (the same value)
        vector stationaryPosition() const;

        //- A non-sphere's principal moments of inertia per unit mass J
        //  (body frame) and the factors turning the rotational rate of the
        //  volume-equivalent sphere, k/I_eq, into the axes' rates k/J_i
        void bodyInertia
        (
            const particleShape& shape,
            vector& J,
            vector& rateFactors
        ) const;

        //- The first-order spin after t (the exponential midpoint's
        //  predictor), arguments as rotate's
        inline vector predictSpin
        (
            const vector& J,
            const vector& kAxes,
            const vector& OmegaGas,
            const scalar kOmega,
            const scalar t
        ) const;

        //- Spin and orientation over t: Euler's equations for a non-sphere
        //  (the body-axis rates kAxes), the scalar exponential step for a
        //  sphere (whose orientation is of no consequence: not turned)
        inline void rotate
        (
            const vector& J,
            const vector& kAxes,
            const vector& OmegaGas,
            const scalar kOmega,
            const scalar t
        );

        //- predictSpin of a non-sphere (out of line)
        vector predictBodySpin
        (
            const vector& J,
            const vector& kAxes,
            const vector& OmegaGas,
            const scalar t
        ) const;

        //- rotate of a non-sphere (out of line)
        void rotateBody
        (
            const vector& J,
            const vector& kAxes,
            const vector& OmegaGas,
            const scalar t
        );


public:

    // Static Data Members

        //- Runtime type information
        TypeName("DustyParcel");

        //- String representation of properties
        AddToPropertyList
        (
            ParcelType,
            " (Ux Uy Uz) (omegax omegay omegaz) (qw qx qy qz)"
          + " (a b c) rho rEq nParticle shape nContacts nImpacts subSteps"
        );


    friend class Cloud<ParcelType>;


    // Constructors

        //- Construct from a position and a cell, the particle's search
        inline DustyParcel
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
        );

        //- Construct from Istream
        DustyParcel
        (
            const polyMesh& mesh,
            Istream& is,
            bool readFields = true,
            bool newFormat = true
        );

        //- Construct and return a clone
        virtual autoPtr<particle> clone() const
        {
            return autoPtr<particle>(new DustyParcel<ParcelType>(*this));
        }

        //- Factory class to read-construct particles used for
        //  parallel transfer
        class iNew
        {
            const polyMesh& mesh_;

        public:

            iNew(const polyMesh& mesh)
            :
                mesh_(mesh)
            {}

            autoPtr<DustyParcel<ParcelType>> operator()(Istream& is) const
            {
                return autoPtr<DustyParcel<ParcelType>>
                (
                    new DustyParcel<ParcelType>(mesh_, is, true)
                );
            }
        };


    // Member Functions

        // Access

            const vector& U() const { return U_; }
            vector& U() { return U_; }
            const vector& omega() const { return omega_; }
            vector& omega() { return omega_; }
            const quaternion& orientation() const { return orientation_; }
            quaternion& orientation() { return orientation_; }
            const vector& halfAxes() const { return halfAxes_; }
            scalar rho() const { return rho_; }
            scalar rEq() const { return rEq_; }
            scalar nParticle() const { return nParticle_; }
            scalar& nParticle() { return nParticle_; }
            label shape() const { return shape_; }
            label nContacts() const { return nContacts_; }
            label& nContacts() { return nContacts_; }
            label nImpacts() const { return nImpacts_; }
            label& nImpacts() { return nImpacts_; }
            label& subSteps() { return subSteps_; }


        // Tracking

            //- Move the parcel over trackTime
            template<class TrackCloudType>
            bool move
            (
                TrackCloudType& cloud,
                trackingData& td,
                const scalar trackTime
            );


        // Patch interactions

            //- Outflow (plain) patches remove the parcel and count it
            template<class TrackCloudType>
            bool hitPatch(TrackCloudType&, trackingData&);

            template<class TrackCloudType>
            void hitProcessorPatch(TrackCloudType&, trackingData&);

            //- Wall: the cloud's wall-interaction model and statistics
            template<class TrackCloudType>
            void hitWallPatch(TrackCloudType&, trackingData&);

            //- Transform the physical properties (rotating patches)
            virtual void transformProperties(const tensor& T);

            virtual void transformProperties(const vector& separation);


        // I-O

            static void readFields(Cloud<DustyParcel<ParcelType>>& c);

            static void writeFields(const Cloud<DustyParcel<ParcelType>>& c);


    // Ostream Operator

        friend Ostream& operator<< <ParcelType>
        (
            Ostream&,
            const DustyParcel<ParcelType>&
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "DustyParcelI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "DustyParcel.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
