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
    Foam::liftModels::magnus

Description
    Magnus lift force on a spinning sphere, eq. (6) of the seed paper with
    the coefficient C_omega of its eq. (8):

    \f[
        \vec{f}_M = \frac{4}{3} C_\omega \pi r_p^3 \rho
                    \left[(\vec{\Omega} - \vec{\Omega}_p)
                    \times (\vec{v} - \vec{v}_p)\right],
        \qquad
        C_\omega = \begin{cases}
            3/4, & 2\gamma_\omega < 0.45 \\
            \frac{3}{8} \hat{C}_\omega, & 2\gamma_\omega \ge 0.45
        \end{cases}
    \f]

    \f[
        \hat{C}_\omega = \gamma_\omega^{-1}\left[0.45 + (2\gamma_\omega
            - 0.45)\exp(-0.075\gamma_\omega^{0.4} Re_p^{0.7})\right],
        \quad
        \gamma_\omega = \frac{|\vec{\Omega} - \vec{\Omega}_p| r_p}
                             {|\vec{v} - \vec{v}_p|},
        \quad
        Re_p = \frac{2 \rho |\vec{v} - \vec{v}_p| r_p}{\mu}
    \f]

    The low-spin branch is the exact low-Reynolds-number solution of
    Rubinow & Keller (1961), \f$ \vec{f}_M = \pi r_p^3 \rho
    (\vec{\Omega} - \vec{\Omega}_p) \times (\vec{v} - \vec{v}_p) \f$; the
    other branch is the fit of Oesterle & Bui Dinh (1998) to experiments at
    intermediate Re_p.  C_omega is continuous at 2 gamma_omega = 0.45
    (C_hat = 2 there).  Zero slip or zero relative rotation gives zero force.

    References:
        Rubinow, S.I., Keller, J.B. (1961). The transverse force on a
        spinning sphere moving in a viscous fluid. J. Fluid Mech. 11,
        447-459.
        Oesterle, B., Bui Dinh, T. (1998). Experiments on the lift of a
        spinning sphere in a range of intermediate Reynolds numbers.
        Exp. Fluids 25, 16-22.

    The published constants (0.45, 0.075, 0.4, 0.7) are fixed, not entries.

    Prepared form (prepare, preparedAcceleration): with
    \f$ Re_p = K |\vec{v} - \vec{v}_p| \f$, \f$ K = 2\rho r_p/\mu \f$,
    \f$ \gamma_\omega^{0.4} Re_p^{0.7} = \exp[0.4 \ln r_p + 0.7 \ln K
    + 0.1 \ln(|\vec{\Omega} - \vec{\Omega}_p|^4 |\vec{v} - \vec{v}_p|^3)] \f$:
    one logarithm per slip instead of two, the first two terms prepared
    once per particle and gas state; the acceleration is
    \f$ C_\omega (\rho/\rho_p) [(\vec{\Omega} - \vec{\Omega}_p) \times
    (\vec{v} - \vec{v}_p)] \f$ for the sphere. Equal to round-off
    (tests/test_fast_rates.py).

Usage
    \verbatim
    lift
    {
        type    magnus;
    }
    \endverbatim

    \table
        Property | Description                          | Required | Default
        type     | magnus                               | yes      |
    \endtable

SourceFiles
    magnus.C

\*---------------------------------------------------------------------------*/

#ifndef liftModels_magnus_H
#define liftModels_magnus_H

#include "liftModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace liftModels
{

/*---------------------------------------------------------------------------*\
                           Class magnus Declaration
\*---------------------------------------------------------------------------*/

class magnus
:
    public liftModel
{
public:

    //- Runtime type information
    TypeName("magnus");


    // Constructors

        //- Construct from the model's dictionary
        explicit magnus(const dictionary& dict);


    //- Destructor
    virtual ~magnus() = default;


    // Member Functions

        //- The coefficient C_omega of eq. (8) at spin ratio
        //  gammaOmega = |Omega - Omega_p| r/|v - v_p| and Re_p (on d)
        static scalar Comega(const scalar gammaOmega, const scalar Re);

        //- Lift force [N]
        virtual vector force
        (
            const scalar rho,
            const scalar mu,
            const scalar r,
            const vector& Ur,
            const vector& Omegar
        ) const;

        //- The slip-independent factors (see the class description)
        virtual void prepare
        (
            const scalar r,
            const scalar m,
            const scalar rho,
            const scalar mu,
            prepared& pd
        ) const;

        //- The acceleration from the prepared factors
        virtual vector preparedAcceleration
        (
            const vector& Ur,
            const scalar magUr,
            const vector& Omegar,
            const scalar magOmegar,
            const prepared& pd
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace liftModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
