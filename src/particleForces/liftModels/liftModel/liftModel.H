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
    Foam::liftModel

Description
    Base class of the lift (Magnus) force models of a spinning sphere in a
    gas, run-time selectable (seed paper eq. 6):

    \f[
        \vec{f}_M = \frac{4}{3} C_\omega \pi r_p^3 \rho
                    \left[(\vec{\Omega} - \vec{\Omega}_p)
                    \times (\vec{v} - \vec{v}_p)\right]
    \f]

    with \f$ \vec{\Omega} = \frac{1}{2} \nabla \times \vec{v} \f$ the gas's
    local angular velocity.  The models return the force for given gas
    density and viscosity, particle radius, slip velocity
    \f$ \vec{v} - \vec{v}_p \f$ and relative rotation
    \f$ \vec{\Omega} - \vec{\Omega}_p \f$.

Usage
    \verbatim
    lift
    {
        type    magnus;     // magnus | none
    }
    \endverbatim

SourceFiles
    liftModel.C
    liftModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef liftModel_H
#define liftModel_H

#include "dictionary.H"
#include "vector.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class liftModel Declaration
\*---------------------------------------------------------------------------*/

class liftModel
{
protected:

    // Protected Data

        //- The model's dictionary (coefficients)
        const dictionary dict_;


public:

    //- Runtime type information
    TypeName("liftModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            liftModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the model's dictionary
        explicit liftModel(const dictionary& dict);


    // Selectors

        //- Select the model named by the \c type entry of dict
        static autoPtr<liftModel> New(const dictionary& dict);


    //- Destructor
    virtual ~liftModel() = default;


    // Member Functions

        //- The model's dictionary
        const dictionary& dict() const
        {
            return dict_;
        }

        //- Lift force [N] on a sphere of radius r [m] in gas of density rho
        //  [kg/m^3] and dynamic viscosity mu [Pa s], with slip
        //  Ur = v - v_p [m/s] and relative rotation
        //  Omegar = Omega - Omega_p [rad/s], Omega = curl(v)/2 of the gas
        virtual vector force
        (
            const scalar rho,
            const scalar mu,
            const scalar r,
            const vector& Ur,
            const vector& Omegar
        ) const = 0;

        //- The slip-independent part of the lift on one particle (radius
        //  r, mass m) in one gas state (rho, mu): filled once by
        //  prepare(), then preparedAcceleration() for any slip and spin
        struct prepared
        {
            scalar r, m, rho, mu;

            //- The model's own values (see the model's prepare)
            scalar coeffs[2];
        };

        //- Prepare the slip-independent part; the base class stores the
        //  inputs
        virtual void prepare
        (
            const scalar r,
            const scalar m,
            const scalar rho,
            const scalar mu,
            prepared& pd
        ) const;

        //- force(rho, mu, r, Ur, Omegar)/m [m/s^2] from the prepared part,
        //  with magUr = |Ur| and magOmegar = |Omegar| (equal to round-off;
        //  the base class divides force() by m: bit-identical)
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

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
