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
    Foam::NonSphericalRebound

Description
    Rebound of one rigid particle of any Foam::particleShape from a flat
    wall with the three-dimensional hard-particle model of Tsirkunov,
    Romanyuk & Panfilov ("Modeling and simulation of dusty gas flow in
    aerodynamics", ICAS), section 2, eqs. (1)-(5), with the readings of
    doc/model-readings.md sects. 1-6.  Free of the mesh: the cloud's
    wall-interaction model nonSphericalRebound, the reboundStatistics
    utility and the unit tests call this same code.

    One contact (impulse S at the contact point r_c, the body's lowest
    point, centre of an edge/face where one touches):
      (1)  m dV_p = S,    J dOmega_p = r_c x S
      (2)  V_c = V_p + Omega_p x r_c
      (3)  dV_c = dV_p + dOmega_p x r_c,  i.e.  dV_c = K dV_p with
           K = I - m [r_c]x J^-1 [r_c]x
      (5)  du_p = -C_f dv_p (u_c^- + 0.5 du_c)/|V_c^-|   (and w likewise)
           dv_c = -(1 + a_n) v_c^-
    with v the component along the wall normal n (from the wall into the
    gas, so v_c^- < 0 towards the wall), u, w tangential.  Eqs. (3)-(5)
    are nonlinear through 0.5 du_c: for a given normal velocity change
    dv_p the tangential equations are linear in du_p, dw_p (a 2x2 system
    M(dv_p)), so the normal equation times det M is a cubic in dv_p, solved
    by Newton's method from the frictionless value until the relative
    change is below 'tolerance' (det M > 0 for dv_p >= 0: the same roots).
    Where that fails, successive substitution on dv_p accelerated by the
    secant method is tried.  Where neither converges within
    'maxIterations', or
    lands on dv_p <= 0 (a wall pulling the body, which the equations admit
    and which gains energy), the root with dv_p > 0 is bracketed (the
    residual is negative at dv_p = 0 and grows like the Schur complement of
    K) and found by regula falsi; with dv_p > 0 every contact dissipates
    (the impulse works against the mean contact-point velocity).  A contact
    that still fails is reported (reboundResult::converged), never hidden.

    Coefficient laws (dictionary entries, defaults as in doc/model-readings.md):
      - normalRestitution lashkov:
            a_n = 1 - [1 - exp(-A |V_c^-|^n)] |v_c^-|/|V_c^-|
        A = 0.1, n = 0.61, speeds in m/s (doc/model-readings.md sect. 1: tends to 1 at
        low speed and to 1 - sin(alpha) at high speed, 0.19 at 100 m/s
        normal impact).  The OCR'd text's literal exponent is n = -0.61.
        normalRestitution constant: a_n = 'an'.
      - friction exponential (paper):
            C_f = exp[(r_c & V_p^-)/(|r_c| |V_p^-|)]
        friction constant: C_f = 'Cf';  friction none: no tangential
        impulse (dv_p along n only).

    Several contacts per rebound (doc/model-readings.md sect. 5): after each impulse
    the body moves and turns freely (no gravity, no gas forces during the
    rebound) until another point of it reaches the wall while approaching
    it; then the contact model is applied again.  The rebound ends when the
    body separates for good: its centre moves away from the wall and its
    lowest point can never come back to it.  The lowest point's depth
    sigma below the centre changes at most at omega_max sqrt(Rb^2 -
    sigma^2) (Rb the bounding radius, omega_max the largest |Omega| the
    torque-free motion can reach with its conserved |L| and rotational
    energy, at most |L|/J_min), so sigma <= Rb sin(phi0 + omega_max t),
    sigma0 = Rb sin(phi0), and the test is that the centre's rise
    V_n t stays above that bound; it is also tried from the end of the
    longest step (below), with the largest sink the gap bound allows
    there, so the rebound can end without that step.

    Free flight is integrated with the classical fourth-order Runge-Kutta
    method for Euler's equations dL_b/dt = L_b x J^-1 L_b and the
    orientation q' = 1/2 q (0, Omega); then q is normalised, the body-frame
    angular momentum is taken as R^T L_w from the constant world one
    (conserved exactly), and q is turned in the body frame by the small
    rotation along L_b x Omega that brings the rotational energy back to
    its value (projection onto the invariant, which keeps the fourth
    order; one Newton step, ~1e-15).  The body's height above the wall is
    followed with the longest of: (i) the time the lowest point needs to
    reach the wall at the largest rate it can have (conservative
    advancement: |V_n| plus 1.2 |Omega| (at most omega_max) times the
    bounding radius); (ii) the time dt_min to move minStepFraction of the
    bounding radius at that rate; (iii) the longest step T, up to
    maxStepAngle/omega_max, over which the third-order lower bound of the
    gap
        g(t) = z + V_n t - h(d0 + t d0' + t^2/2 d0'') - E t^3
    (h the support function, d0 = -n_b, d0' = d0 x Omega, d0'' from
    Euler's equations, E = 1.25 omega_max^3 (1 + sqrt(3) kappa + kappa^2)
    Rb/6 bounds Rb |d'''|/6, kappa = max |J_j - J_k|/J_i) stays above the
    touch level, proven by the Bernstein coefficients of its Bezier bound
    on [0, T] (h convex), followed by at most dt_min beyond T (unproven,
    as a minimum step); (i) and (ii) at most maxStepAngle/min(omega_max,
    1.2 |Omega|).  A penetration deeper than contactTolerance times the
    bounding radius at the end of a step is located by Newton's method on
    the step length (bracketed), from the root of the cubic Hermite
    interpolant of the height of the step's final lowest point, on the
    quintic Hermite interpolant of the step's quaternion (values, rates and
    second rates at both ends: sixth order, no new Runge-Kutta steps), and
    the impulse is applied there.  A touch that dips in and out of the
    wall within one minimum step (depth below ~minStepFraction^2/8 of the
    bounding radius, grazing) can be missed; the final state is always
    outside the wall and moving away (or reported as not separated).
    Against a fine reference (minStepFraction 0.005, maxStepAngle 0.02,
    contactTolerance 1e-9: benchmarks/README.md, section Rebound) the
    defaults of the kernel before the third-order bound shifted the mean v
    of the ellipsoid at 30 deg by -1.2e-6 (the mid-point rule before:
    -2.8e-5).  The number of contacts is reported.  The bounds that
    depend only on the conserved |L| and rotational energy (omega_max, the
    longest step, E, the sink rate) are computed once per contact, not per
    step.

    Compilation: the kernel is compiled once per shape type (no dispatch
    on the type in the support functions).  With GCC >= 11 on x86-64 it
    (rebound with contact inlined into it, and the touch location, with
    everything they call from this file and from Foam::particleShape
    flattened into them) is compiled twice by function multi-versioning,
    for x86-64-v3 (AVX2, FMA) and for the baseline, the dynamic loader
    choosing the clone the processor can run.  The fused
    multiply-adds of the x86-64-v3 clone round once where the baseline
    rounds twice: the two clones' results differ by round-off (the same
    statistics: benchmarks/README.md, section Rebound), and on one machine
    they are the same for any number of threads.

    Batches: reboundBatch follows many bodies of one shape type (the
    reboundStatistics Monte Carlo) four at a time in the four double lanes
    of the AVX2 registers (NonSphericalReboundLanes.C): the same algorithm
    phase by phase (contact with Newton's iteration - Halley's step - and
    the secant-accelerated substitution where it fails, flight bounds,
    separation tests, steps, touch location), a lane taking the next body
    when its body has separated, and a body that leaves the common path (a
    regula falsi contact, a touch not located, the caps) handed to
    rebound() from its impact.  Its results are rebound()'s to round-off
    (the same contacts; tests/unit/Test-rigidParticle, section Batch), the
    rebound Monte Carlo's mixture 1.2-1.6 times less CPU at 45 deg and
    1.5-1.6 at 90 deg (benchmarks/README.md, section Rebound).  The lanes are a second rendering of the algorithm
    of this file: a change to one is a change to both, which the Batch
    test holds together body by body.

    Frames and orientation: U, omega and wallNormal are in the world
    frame; the quaternion q maps body to world coordinates
    (x_world = q.R() & x_body = q.transform(x_body), OpenFOAM's
    convention), the body frame being the shape's principal axes
    (Foam::particleShape).  On entry the body is taken to touch the wall
    with its lowest point (the caller places it); rebound() updates U,
    omega and q in place to their values when the body has left the wall.
    The whole rebound is independent of the density and of the size at a
    given speed except through a_n; rho only scales the energies.

Usage
    \verbatim
    nonSphericalReboundCoeffs
    {
        normalRestitution   lashkov;    // lashkov | constant
        A                   0.1;        // lashkov: A > 0
        n                   0.61;       // lashkov: exponent (-0.61 literal)
        an                  0.5;        // constant: 0 <= an <= 1
        friction            exponential;    // exponential | constant | none
        Cf                  0.5;        // constant: Cf >= 0
        tolerance           1e-12;      // relative, (0, 1e-3]
        maxIterations       50;         // per contact, >= 1
        maxContacts         1000;       // per rebound, >= 1
        maxFlightSteps      100000;     // per rebound, >= 10
        maxStepAngle        0.25;       // rad per free-flight step, (0, 1]
        minStepFraction     0.1;        // of the bounding radius, (0, 0.5]
        contactTolerance    1e-7;       // of the bounding radius, (0, 1e-3]
    }
    \endverbatim
    All entries are optional (defaults shown; 'an' defaults to 1, 'Cf' to
    1).  A bad value raises a FatalIOError naming the entry and its
    allowed range.  maxContacts: an ellipsoid hitting at >= 1000 m/s near
    the normal (a_n -> 0) rocks through hundreds of contacts before it
    separates (up to ~740 at 3000 m/s, 90 deg; tests/test_stress.py); with
    100 over half of those rebounds stopped unseparated.

SourceFiles
    NonSphericalRebound.C
    NonSphericalReboundLanes.C
    closedFormSphereRebound.C

\*---------------------------------------------------------------------------*/

#ifndef NonSphericalRebound_H
#define NonSphericalRebound_H

#include "particleShape.H"
#include "quaternion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Struct reboundResult Declaration
\*---------------------------------------------------------------------------*/

//- What one rebound did
struct reboundResult
{
    //- Number of contacts (impulses) during the rebound
    label nContacts = 0;

    //- Every contact's iteration converged
    bool converged = true;

    //- The body left the wall for good (false: stopped by maxContacts or
    //  maxFlightSteps; the velocities are those at the stop)
    bool separated = false;

    //- Largest number of iterations of one contact
    label maxIterations = 0;

    //- Kinetic energy, translational + rotational [J], before and after
    scalar kineticEnergyBefore = 0;
    scalar kineticEnergyAfter = 0;

    //- Time from the first touch to the final separation [s]
    scalar duration = 0;

    //- Displacement of the centre of mass over that time (world) [m]
    vector displacement = Zero;

    //- Number of free-flight steps taken
    label nFlightSteps = 0;

    //- Number of iterations (evaluations of a step's interpolant) taken
    //  to locate touches
    label nRootSteps = 0;
};


//- The bodies of a batch of rebounds (NonSphericalRebound::reboundBatch):
//  their shapes and orientations, and where their results go
struct reboundBodies
{
    label n;
    const particleShape* shapes;
    const quaternion* orientations;
    vector* U;
    vector* omega;
    reboundResult* results;
};


/*---------------------------------------------------------------------------*\
                     Class NonSphericalRebound Declaration
\*---------------------------------------------------------------------------*/

class NonSphericalRebound
{
public:

    // Public Data Types

        enum class normalRestitutionType { lashkov, constant };
        enum class frictionType { exponential, constant, none };

        static const Enum<normalRestitutionType> normalRestitutionNames;
        static const Enum<frictionType> frictionNames;


    // Public Constants (of rebound() and of the lanes alike)

        //- A contact point moving towards the wall slower than this
        //  fraction of its speed counts as not approaching (guards a_n = 0
        //  against looping)
        static constexpr scalar approachTolerance = 1e-10;

        //- Relative tolerance of the energy projection of a free-flight
        //  step
        static constexpr scalar flightTolerance = 1e-15;


private:

    // Private Data

        normalRestitutionType normalRestitution_;
        scalar A_;
        scalar n_;
        scalar an_;

        frictionType friction_;
        scalar Cf_;

        scalar tolerance_;
        label maxIterations_;
        label maxContacts_;
        label maxFlightSteps_;
        scalar maxStepAngle_;
        scalar minStepFraction_;
        scalar contactTolerance_;


    // Private Member Functions

        //- Apply one contact in the body frame if the lowest point r
        //  approaches the wall.  Vb: centre velocity, Lb: angular momentum
        //  per unit mass, invJm: inverse inertia per unit mass, nb: wall
        //  normal.  Returns false (and changes nothing) if not approaching.
        bool contact
        (
            const vector& r,
            const vector& nb,
            const vector& invJm,
            vector& Vb,
            vector& Lb,
            label& nIterations,
            bool& converged
        ) const;

        //- Free-flight step of conservative advancement: no longer than
        //  the lowest point needs to reach the wall, within [dtMin, dtCap]
        //  (see Description; rebound() takes the longer of it and the step
        //  of the gap's lower bound plus dtMin, at most dtCap; both are
        //  returned).  Lb: angular momentum per unit mass
        //  (body frame), gap: height of the lowest point, Vn: normal
        //  velocity of the centre, omegaMax: the largest |Omega| of the
        //  torque-free motion, Rb: bounding radius
        scalar flightStep
        (
            const vector& Lb,
            const scalar gap,
            const scalar Vn,
            const vector& invJm,
            const scalar omegaMax,
            const scalar Rb,
            scalar& dtMin,
            scalar& dtCap
        ) const;

        //- The coefficient of the gap bound's third-order term per
        //  omegaMax^3 Rb/6 (the sink's jerk bound with its margin), from
        //  the body's inertia per unit mass Jm and its inverse
        static inline scalar sinkJerkFactor
        (
            const vector& Jm,
            const vector& invJm
        );

        //- The separation test's factor k of the sink rate and 1/k
        //  (sqrt(1 - c^2/a^2) for the ellipsoid, 1 for the others)
        static inline void separationFactor
        (
            const particleShape& shape,
            scalar& k,
            scalar& invK
        );

        //- reboundBatch() of bodies of type Type in the AVX2 lanes
        //  (NonSphericalReboundLanes.C)
        template<particleShape::shapeType Type>
        void reboundLanes
        (
            const reboundBodies& bodies,
            const vector& U0,
            const vector& omega0,
            const vector& wallNormal,
            const scalar rho
        ) const;

        //- rebound() for a shape of type Type (the kernel compiled once
        //  per type: no dispatch on the type in its support functions)
        template<particleShape::shapeType Type>
        reboundResult reboundOf
        (
            const particleShape& shape,
            const scalar rho,
            vector& U,
            vector& omega,
            quaternion& orientation,
            const vector& wallNormal
        ) const;


public:

    // Constructors

        //- Construct with the defaults of the Usage section
        NonSphericalRebound();

        //- Construct from a dictionary of coefficients (see Usage)
        explicit NonSphericalRebound(const dictionary& dict);


    // Member Functions

        // Coefficient laws

            //- a_n for the contact point's speed |V_c^-| and the magnitude
            //  of its normal component |v_c^-| (m/s)
            inline scalar normalRestitution
            (
                const scalar magVc,
                const scalar magvc
            ) const;

            //- C_f for the contact point r_c and centre velocity V_p^-
            inline scalar frictionCoefficient
            (
                const vector& rc,
                const vector& Vp
            ) const;


        // Rebound

            //- Rebound of a body touching the wall of unit normal
            //  wallNormal (world, pointing into the gas): updates the
            //  centre velocity U, angular velocity omega (world) and the
            //  body-to-world orientation q in place over all contacts
            reboundResult rebound
            (
                const particleShape& shape,
                const scalar rho,
                vector& U,
                vector& omega,
                quaternion& orientation,
                const vector& wallNormal
            ) const;

            //- The rebounds of bodies.n bodies, each from the impact
            //  velocity U0 and angular velocity omega0 (world) in its own
            //  orientation: U[i], omega[i] and results[i] as rebound()
            //  gives them, to round-off.  Bodies of one shape type (not
            //  spheres) are followed four at a time in the AVX2 lanes where
            //  the processor has them (NonSphericalReboundLanes.C).  For
            //  the bodies the lanes finish, nRootSteps, maxIterations,
            //  duration and displacement are not counted (0)
            void reboundBatch
            (
                const reboundBodies& bodies,
                const vector& U0,
                const vector& omega0,
                const vector& wallNormal,
                const scalar rho
            ) const;

            //- reboundBatch uses the AVX2 lanes (the processor has AVX2
            //  and FMA, and the library was built with GCC on x86-64)
            static bool lanesAvailable();

            //- Closed-form rebound of a sphere of the given radius,
            //  eqs. (1)-(5) solved by hand (doc/derivations.md sect. 1;
            //  always one contact:
            //  K = diag(1, 7/2, 7/2) in the wall frame):
            //      dv_p = -(1 + a_n) v_c^-,  lambda = C_f dv_p/|V_c^-|,
            //      du_p,t = -lambda V_c,t^-/(1 + 7/4 lambda),
            //      dOmega = -(5/(2 radius)) n x du_p,t
            //  Returns false (nothing changed) when the sphere does not
            //  approach the wall
            bool reboundSphere
            (
                const scalar radius,
                vector& U,
                vector& omega,
                const vector& wallNormal
            ) const;


        // Access

            frictionType friction() const { return friction_; }
            normalRestitutionType normalRestitutionLaw() const
            {
                return normalRestitution_;
            }
            scalar tolerance() const { return tolerance_; }
            label maxContacts() const { return maxContacts_; }


        // Write

            //- Write the coefficients as dictionary entries
            void writeEntries(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "NonSphericalReboundI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
