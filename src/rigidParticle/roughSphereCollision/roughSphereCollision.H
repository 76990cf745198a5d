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
    Foam::roughSphereCollision

Description
    Binary collision of two rough, inelastic hard spheres: eqs. (13)-(15) of
    the seed paper (Tsirkunov, Romanyuk & Panfilov, section 5; after Volkov
    & Tsirkunov 2000), generalised to unequal radii and masses.

    Particles i and j with masses m_i, m_j, radii r_i, r_j, moments of
    inertia I_i, I_j (spheres: I = 2/5 m r^2), velocities v, angular
    velocities Omega, and n = n_ij the unit vector from the centre of i to
    the centre of j at contact.  The relative velocity of the contact
    points (eq. 14, generalised):

    \f[
        \vec{U}_{ij} = \vec{v}_j - \vec{v}_i
                     - (r_i \vec{\Omega}_i + r_j \vec{\Omega}_j)
                       \times \vec{n}
    \f]

    A collision is possible only if the spheres approach,
    \f$ \vec{g}_{ij} \cdot \vec{n} < 0 \f$ with
    \f$ \vec{g}_{ij} = \vec{v}_j - \vec{v}_i \f$
    (\f$ \vec{U}_{ij}\cdot\vec{n} = \vec{g}_{ij}\cdot\vec{n} \f$).
    The post-collisional contact velocity obeys eq. (15) as printed:

    \f[
        \vec{U}^+_{ij} = -a_{pn} \vec{U}^-_{ij(n)} + a_{pt} \vec{U}^-_{ij(t)},
        \qquad 0 \le a_{pn} \le 1, \quad -1 \le a_{pt} \le 1
    \f]

    Generalisation of eq. (13) to unequal spheres.  An impulse
    \f$ \vec{P} \f$ acts on j at the contact point and \f$ -\vec{P} \f$ on i:

    \f[
        m_i \Delta\vec{v}_i = -\vec{P}, \quad m_j \Delta\vec{v}_j = \vec{P},
        \qquad
        I_k \Delta\vec{\Omega}_k = m_k r_k \vec{e}_k \times \Delta\vec{v}_k,
        \quad \vec{e}_i = \vec{n}, \ \vec{e}_j = -\vec{n}, \ k = i, j
    \f]

    (for equal spheres this is eq. 13 exactly).  Then
    \f$ \Delta\vec{U}_n = \vec{P}_n/m^* \f$ and
    \f$ \Delta\vec{U}_t = \vec{P}_t/m_t \f$ with

    \f[
        \frac{1}{m^*} = \frac{1}{m_i} + \frac{1}{m_j}, \qquad
        \frac{1}{m_t} = \frac{1}{m^*} + \frac{r_i^2}{I_i} + \frac{r_j^2}{I_j}
    \f]

    and eq. (15) gives the impulse in closed form (doc/derivations.md
    sect. 4),

    \f[
        \vec{P} = -(1 + a_{pn}) m^* \vec{U}^-_{ij(n)}
                  -(1 - a_{pt}) m_t \vec{U}^-_{ij(t)}
    \f]

    Linear momentum and the angular momentum about the contact point (hence
    about any point) are conserved exactly; the kinetic energy changes by

    \f[
        \Delta E = -\frac{1}{2} m^* (1 - a_{pn}^2) |\vec{U}^-_{ij(n)}|^2
                   -\frac{1}{2} m_t (1 - a_{pt}^2) |\vec{U}^-_{ij(t)}|^2
                   \le 0
    \f]

    so elastic smooth spheres (a_pn = 1, a_pt = 1: tangential contact
    velocity unchanged, no tangential impulse) and elastic perfectly rough
    ones (a_pn = 1, a_pt = -1: tangential contact velocity reversed)
    conserve energy.

    Correspondence with the kinetic-theory literature (Lun 1991; Huthmann &
    Zippelius 1997; Luding, Huthmann, McNamara & Zippelius 1998), which
    writes \f$ \vec{n}\cdot\vec{g}' = -e_n \vec{n}\cdot\vec{g} \f$ and
    \f$ \vec{n}\times\vec{g}'_c = -\beta\, \vec{n}\times\vec{g}_c \f$ for
    the contact velocity:

    \f[
        e_n = a_{pn}, \qquad \beta = -a_{pt}
    \f]

    Eq. (15) keeps the sign of the tangential slip, so the paper's default
    a_pt = 0.9 is beta = -0.9: nearly smooth spheres (beta = -1 smooth,
    beta = +1 perfectly rough).  The literature's tangential factor is
    \f$ \eta = q(1 + \beta)/(2(1 + q)) = q(1 - a_{pt})/(2(1 + q)) \f$ with
    \f$ q = I/(m r^2) \f$ (2/5 for homogeneous spheres).

    The kernel is free of any mesh: the cloud's DSMC collision model, the
    unit tests and the Monte Carlo check against kinetic theory call this
    same code.  sampleContactNormal() draws n for a hard-sphere collision of
    given relative velocity (probability density proportional to
    |g.n| on the hemisphere g.n < 0), from two uniform random numbers.

Usage
    \verbatim
    collision       // any dictionary, e.g. the cloud's collision model's
    {
        apn     0.5;    // normal restitution, [0, 1]
        apt     0.9;    // tangential restitution of eq. (15), [-1, 1]
    }
    \endverbatim

    \table
        Property | Description                                | Required | Default
        apn      | normal restitution a_pn, in [0, 1]         | no       | 0.5
        apt      | tangential restitution a_pt, in [-1, 1]    | no       | 0.9
    \endtable

    \verbatim
    roughSphereCollision coll(dict);
    // v, Omega of both spheres updated in place; false if not approaching
    coll.collide(mi, ri, Ii, vi, Omegai, mj, rj, Ij, vj, Omegaj, nij);
    \endverbatim

SourceFiles
    roughSphereCollision.C
    roughSphereCollisionI.H

\*---------------------------------------------------------------------------*/

#ifndef roughSphereCollision_H
#define roughSphereCollision_H

#include "dictionary.H"
#include "vector.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class roughSphereCollision Declaration
\*---------------------------------------------------------------------------*/

class roughSphereCollision
{
    // Private Data

        //- Normal restitution coefficient a_pn
        scalar apn_;

        //- Tangential restitution coefficient a_pt of eq. (15)
        scalar apt_;


    // Private Member Functions

        //- Check the ranges of coefficients given as numbers (those read
        //  from a dictionary are checked by the reader)
        void check() const;


public:

    //- Runtime type information
    ClassName("roughSphereCollision");


    // Constructors

        //- Construct from coefficients (range-checked)
        roughSphereCollision(const scalar apn = 0.5, const scalar apt = 0.9);

        //- Construct from a dictionary with the optional entries apn, apt
        explicit roughSphereCollision(const dictionary& dict);


    // Member Functions

        // Access

            //- Normal restitution coefficient a_pn
            scalar apn() const
            {
                return apn_;
            }

            //- Tangential restitution coefficient a_pt (paper's sign)
            scalar apt() const
            {
                return apt_;
            }

            //- The literature's tangential coefficient beta = -a_pt
            scalar beta() const
            {
                return -apt_;
            }


        // Kinematics

            //- Hard-sphere collision cross-section pi (r_i + r_j)^2 [m^2]
            //  (the DSMC collision rate of a pair is sigma |g|)
            static scalar crossSection(const scalar ri, const scalar rj)
            {
                return constant::mathematical::pi*sqr(ri + rj);
            }

            //- Relative velocity of the contact points, eq. (14)
            inline static vector contactVelocity
            (
                const scalar ri,
                const vector& vi,
                const vector& Omegai,
                const scalar rj,
                const vector& vj,
                const vector& Omegaj,
                const vector& nij
            );

            //- Effective masses: 1/m* = 1/m_i + 1/m_j and
            //  1/m_t = 1/m* + r_i^2/I_i + r_j^2/I_j
            inline static void effectiveMasses
            (
                const scalar mi,
                const scalar ri,
                const scalar Ii,
                const scalar mj,
                const scalar rj,
                const scalar Ij,
                scalar& mStar,
                scalar& mt
            );


        // Collision

            //- Impulse P on sphere j (-P on i) of eq. (15); zero when the
            //  spheres do not approach (g.n >= 0)
            inline vector impulse
            (
                const scalar mi,
                const scalar ri,
                const scalar Ii,
                const vector& vi,
                const vector& Omegai,
                const scalar mj,
                const scalar rj,
                const scalar Ij,
                const vector& vj,
                const vector& Omegaj,
                const vector& nij
            ) const;

            //- Apply impulse P to j (and -P to i) at the contact point
            inline static void applyImpulse
            (
                const vector& P,
                const scalar mi,
                const scalar ri,
                const scalar Ii,
                vector& vi,
                vector& Omegai,
                const scalar mj,
                const scalar rj,
                const scalar Ij,
                vector& vj,
                vector& Omegaj,
                const vector& nij
            );

            //- Collide: update (v_i, Omega_i, v_j, Omega_j) in place.
            //  Returns false (and changes nothing) if the spheres do not
            //  approach, g.n >= 0.  nij: unit vector from i to j.
            inline bool collide
            (
                const scalar mi,
                const scalar ri,
                const scalar Ii,
                vector& vi,
                vector& Omegai,
                const scalar mj,
                const scalar rj,
                const scalar Ij,
                vector& vj,
                vector& Omegaj,
                const vector& nij
            ) const;

            //- Analytic kinetic energy change of the collision (<= 0)
            inline scalar energyChange
            (
                const scalar mi,
                const scalar ri,
                const scalar Ii,
                const vector& vi,
                const vector& Omegai,
                const scalar mj,
                const scalar rj,
                const scalar Ij,
                const vector& vj,
                const vector& Omegaj,
                const vector& nij
            ) const;


        // Sampling

            //- Contact normal n (from i to j) of a hard-sphere collision
            //  with relative velocity g = v_j - v_i, from two uniform
            //  random numbers u1, u2 in [0, 1): density proportional to
            //  |g.n| on the hemisphere g.n < 0 (uniform impact parameter).
            //  Any unit vector for g = 0.
            static vector sampleContactNormal
            (
                const vector& g,
                const scalar u1,
                const scalar u2
            );


        // Write

            //- Write the coefficients as dictionary entries
            void write(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "roughSphereCollisionI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
