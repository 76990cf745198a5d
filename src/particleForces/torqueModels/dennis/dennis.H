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
    Foam::torqueModels::dennis

Description
    Torque on a sphere rotating relative to the gas, eq. (6) of the seed
    paper with the coefficient C_l of its eq. (9) and Table 1, after Dennis,
    Singh & Ingham (1980):

    \f[
        \vec{l}_p = \frac{1}{2} C_l r_p^5 \rho |\vec{\Omega} - \vec{\Omega}_p|
                    (\vec{\Omega} - \vec{\Omega}_p),
        \qquad
        C_l = \frac{C_{l1}}{\sqrt{Re_{p\omega}}} + \frac{C_{l2}}{Re_{p\omega}},
        \qquad
        Re_{p\omega} = \frac{\rho |\vec{\Omega} - \vec{\Omega}_p| r_p^2}{\mu}
    \f]

    Table 1:
    \table
        Re_pw         | C_l1  | C_l2
        [0, 6)        | 0     | 16 pi
        [6, 20)       | 5.32  | 37.2
        [20, 50)      | 6.44  | 32.2
        [50, 4e4]     | 6.45  | 32.1
    \endtable

    Each range includes its lower bound.  Above Re_pw = 4e4 the last row is
    extrapolated (no warning).  The first row is the exact Stokes-flow
    torque \f$ \vec{l}_p = 8\pi\mu r_p^3 (\vec{\Omega} - \vec{\Omega}_p) \f$.

    Table 1 is not continuous at the range boundaries (values of C_l from
    the lower/upper row): Re_pw = 6: 8.37758/8.37188 (-0.068%); 20:
    3.04959/3.05003 (+0.014%); 50: 1.55475/1.55417 (-0.038%).  The jumps
    are implemented as published; they are far below the scatter of the
    underlying data.

    The model returns the rotational drag coefficient
    \f$ k = \frac{1}{2} C_l r_p^5 \rho |\vec{\Omega} - \vec{\Omega}_p|
          = \frac{1}{2} C_{l1} r_p^4 \sqrt{\rho\mu|\vec{\Omega}
            - \vec{\Omega}_p|} + \frac{1}{2} C_{l2} \mu r_p^3 \f$,
    finite at zero relative rotation (\f$ 8\pi\mu r_p^3 \f$).

    Reference:
        Dennis, S.C.R., Singh, S.N., Ingham, D.B. (1980). The steady flow
        due to a rotating sphere at low and moderate Reynolds numbers.
        J. Fluid Mech. 101, 257-279.

Usage
    \verbatim
    torque
    {
        type    dennis;
    }
    \endverbatim

    \table
        Property | Description                          | Required | Default
        type     | dennis                               | yes      |
    \endtable

SourceFiles
    dennis.C

\*---------------------------------------------------------------------------*/

#ifndef torqueModels_dennis_H
#define torqueModels_dennis_H

#include "torqueModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace torqueModels
{

/*---------------------------------------------------------------------------*\
                           Class dennis Declaration
\*---------------------------------------------------------------------------*/

class dennis
:
    public torqueModel
{
    // Private Member Functions

        //- Row of Table 1 for Re_pw: C_l1 and C_l2
        static void coefficients
        (
            const scalar ReOmega,
            scalar& Cl1,
            scalar& Cl2
        );


public:

    //- Runtime type information
    TypeName("dennis");


    // Constructors

        //- Construct from the model's dictionary
        explicit dennis(const dictionary& dict);


    //- Destructor
    virtual ~dennis() = default;


    // Member Functions

        //- The torque coefficient C_l of eq. (9) at Re_pw > 0
        static scalar Cl(const scalar ReOmega);

        //- Rotational drag coefficient k [N m s]
        virtual scalar coeff
        (
            const scalar rho,
            const scalar mu,
            const scalar r,
            const scalar magOmegar
        ) const;

        //- The slip-independent factors: k/I = C_l1 coeffs[0]
        //  sqrt(|Omegar|) + C_l2 coeffs[1]
        virtual void prepare
        (
            const scalar r,
            const scalar I,
            const scalar rho,
            const scalar mu,
            prepared& pd
        ) const;

        //- The rotational relaxation rate k/I from the prepared factors
        //  (equal to round-off; the row of Table 1 chosen exactly as
        //  coeff does)
        virtual scalar preparedRelaxationRate
        (
            const scalar magOmegar,
            const prepared& pd
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace torqueModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
