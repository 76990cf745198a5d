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
    Foam::torqueModel

Description
    Base class of the models of the torque exerted by a gas on a rotating
    sphere, run-time selectable (seed paper eq. 6):

    \f[
        \vec{l}_p = \frac{1}{2} C_l r_p^5 \rho |\vec{\Omega} - \vec{\Omega}_p|
                    (\vec{\Omega} - \vec{\Omega}_p) \equiv k\,
                    (\vec{\Omega} - \vec{\Omega}_p)
    \f]

    with \f$ \vec{\Omega} = \frac{1}{2} \nabla \times \vec{v} \f$ of the gas.
    The models provide the rotational drag coefficient
    \f$ k = \frac{1}{2} C_l r_p^5 \rho |\vec{\Omega} - \vec{\Omega}_p| \f$
    [N m s], finite as the relative rotation vanishes, so that the cloud
    can integrate the spin exactly over a step much longer than the
    rotational response time, with k linearised (frozen) over the step:

    \f[
        \vec{\Omega}_p(t + \Delta t) = \vec{\Omega}
            + (\vec{\Omega}_p(t) - \vec{\Omega}) \exp(-k \Delta t/I_p)
    \f]

    relaxationRate() returns k/I_p; for a sphere of density rho_p,
    \f$ I_p = \frac{8}{15}\pi\rho_p r_p^5 \f$ and at low Re_pw
    \f$ k/I_p = 15 \mu/(\rho_p r_p^2) \f$.

Usage
    \verbatim
    torque
    {
        type    dennis;     // dennis | none
    }
    \endverbatim

SourceFiles
    torqueModel.C
    torqueModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef torqueModel_H
#define torqueModel_H

#include "dictionary.H"
#include "vector.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class torqueModel Declaration
\*---------------------------------------------------------------------------*/

class torqueModel
{
protected:

    // Protected Data

        //- The model's dictionary (coefficients)
        const dictionary dict_;


public:

    //- Runtime type information
    TypeName("torqueModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            torqueModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the model's dictionary
        explicit torqueModel(const dictionary& dict);


    // Selectors

        //- Select the model named by the \c type entry of dict
        static autoPtr<torqueModel> New(const dictionary& dict);


    //- Destructor
    virtual ~torqueModel() = default;


    // Member Functions

        //- The model's dictionary
        const dictionary& dict() const
        {
            return dict_;
        }

        //- Rotational drag coefficient k [N m s] of a sphere of radius r
        //  [m] in gas of density rho [kg/m^3] and dynamic viscosity mu
        //  [Pa s] at relative rotation speed magOmegar = |Omega - Omega_p|
        //  [rad/s]: torque = k (Omega - Omega_p)
        virtual scalar coeff
        (
            const scalar rho,
            const scalar mu,
            const scalar r,
            const scalar magOmegar
        ) const = 0;

        //- Torque [N m] for relative rotation Omegar = Omega - Omega_p
        vector torque
        (
            const scalar rho,
            const scalar mu,
            const scalar r,
            const vector& Omegar
        ) const
        {
            return coeff(rho, mu, r, mag(Omegar))*Omegar;
        }

        //- Rotational relaxation rate k/I [1/s] of a body of moment of
        //  inertia I [kg m^2]: dOmega_p/dt = (Omega - Omega_p) k/I
        scalar relaxationRate
        (
            const scalar rho,
            const scalar mu,
            const scalar r,
            const scalar magOmegar,
            const scalar I
        ) const
        {
            return coeff(rho, mu, r, magOmegar)/I;
        }

        //- The slip-independent part of the torque on one body (radius r
        //  of the sphere, moment of inertia I) in one gas state (rho, mu):
        //  filled once by prepare(), then preparedRelaxationRate() for
        //  any relative rotation
        struct prepared
        {
            scalar r, I, rho, mu;

            //- The model's own values (see the model's prepare)
            scalar coeffs[2];
        };

        //- Prepare the slip-independent part; the base class stores the
        //  inputs
        virtual void prepare
        (
            const scalar r,
            const scalar I,
            const scalar rho,
            const scalar mu,
            prepared& pd
        ) const
        {
            pd.r = r;
            pd.I = I;
            pd.rho = rho;
            pd.mu = mu;
            pd.coeffs[0] = pd.coeffs[1] = 0;
        }

        //- relaxationRate(rho, mu, r, magOmegar, I) from the prepared part
        //  (equal to round-off; the base class calls relaxationRate:
        //  bit-identical)
        virtual scalar preparedRelaxationRate
        (
            const scalar magOmegar,
            const prepared& pd
        ) const
        {
            return relaxationRate(pd.rho, pd.mu, pd.r, magOmegar, pd.I);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
