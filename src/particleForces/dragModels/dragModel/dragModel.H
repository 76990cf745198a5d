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
    Foam::dragModel

Description
    Base class of the drag coefficient models of a spherical particle in a
    gas, run-time selectable (seed paper eq. 6):

    \f[
        \vec{f}_D = \frac{1}{2} C_D \pi r_p^2 \rho |\vec{v} - \vec{v}_p|
                    (\vec{v} - \vec{v}_p)
    \f]

    with the particle Reynolds and Mach numbers of the slip
    \f$ Re = 2 \rho |\vec{v} - \vec{v}_p| r_p / \mu \f$ (on the diameter)
    and \f$ M = |\vec{v} - \vec{v}_p| / c \f$, \f$ c \f$ the gas speed of
    sound.  For a sphere of density \f$ \rho_p \f$ the equation of motion
    \f$ m_p \dot{\vec{v}}_p = \vec{f}_D \f$ is a relaxation
    \f$ \dot{\vec{v}}_p = (\vec{v} - \vec{v}_p)/\tau_p \f$ with

    \f[
        \frac{1}{\tau_p} = \frac{3 \mu}{4 \rho_p d_p^2} (C_D Re)
                         = \frac{3 \mu}{16 \rho_p r_p^2} (C_D Re)
    \f]

    so the models provide \f$ C_D Re \f$ (CdRe), which stays finite as the
    slip vanishes, beside \f$ C_D \f$ (Cd).  relaxationRate() and force()
    evaluate both dimensional forms in one place; the cloud should use them.

    Zero slip: C_D Re of a rarefied-flow correlation (Henderson) depends on
    how Re and M go to zero together, through their ratio
    \f$ M/Re = \mu/(\rho d_p c) \f$, the Knudsen-like parameter of the
    particle.  relaxationRate() floors the slip speed at 1e-30 m/s so that
    the limit keeps this ratio; callers of CdRe() must pass Re and M of the
    same slip speed (CdRe(0, 0) returns the continuum value 24).

    All dimensional helpers take the particle RADIUS r (as the paper does),
    not the diameter.

Usage
    A family member is chosen by the \c type entry of the dictionary given
    to New(); the other entries are the model's coefficients:
    \verbatim
    drag
    {
        type    henderson;  // henderson | stokes | schillerNaumann | none
        gamma   1.4;        // henderson only
    }
    \endverbatim

SourceFiles
    dragModel.C
    dragModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef dragModel_H
#define dragModel_H

#include "dictionary.H"
#include "vector.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class dragModel Declaration
\*---------------------------------------------------------------------------*/

class dragModel
{
protected:

    // Protected Data

        //- The model's dictionary (coefficients)
        const dictionary dict_;


public:

    //- Runtime type information
    TypeName("dragModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            dragModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the model's dictionary
        explicit dragModel(const dictionary& dict);


    // Selectors

        //- Select the model named by the \c type entry of dict
        static autoPtr<dragModel> New(const dictionary& dict);


    //- Destructor
    virtual ~dragModel() = default;


    // Member Functions

        //- The model's dictionary
        const dictionary& dict() const
        {
            return dict_;
        }

        //- Does the coefficient depend on the Mach number?
        //  (If not, the caller may pass any Mach, e.g. 0.)
        virtual bool dependsOnMach() const
        {
            return false;
        }

        //- Drag coefficient C_D [-] at slip Reynolds number Re (on the
        //  diameter) and slip Mach number Mach; needs Re > 0 for the
        //  continuum models (henderson is finite at Re = 0 for Mach > 0)
        virtual scalar Cd(const scalar Re, const scalar Mach) const = 0;

        //- C_D Re [-], finite as Re -> 0 (default: Cd(Re, Mach)*Re,
        //  models override it with a form safe at Re = 0)
        virtual scalar CdRe(const scalar Re, const scalar Mach) const;

        //- Momentum relaxation rate 1/tau_p [1/s] of a sphere of radius r
        //  [m] and density rhop [kg/m^3] at slip speed magUr [m/s] in gas of
        //  density rho [kg/m^3], dynamic viscosity mu [Pa s] and speed of
        //  sound c [m/s]: dv_p/dt = (v - v_p)/tau_p
        scalar relaxationRate
        (
            const scalar magUr,
            const scalar r,
            const scalar rhop,
            const scalar rho,
            const scalar mu,
            const scalar c
        ) const;

        //- The slip-independent part of the drag of one particle (radius
        //  r, density rhop) in one gas state (rho, mu, c): filled once by
        //  prepare(), then preparedRelaxationRate() for any slip. With the
        //  gas frozen in a cell the cloud prepares it once per cell and
        //  particle size (see DustyCloud::rates)
        struct prepared
        {
            scalar r, rhop, rho, mu, c;

            //- The model's own values (see the model's prepare)
            scalar coeffs[8];
        };

        //- Prepare the slip-independent part; the base class stores the
        //  inputs, models with slip-independent factors override it
        virtual void prepare
        (
            const scalar r,
            const scalar rhop,
            const scalar rho,
            const scalar mu,
            const scalar c,
            prepared& pd
        ) const;

        //- relaxationRate(magUr, r, rhop, rho, mu, c) with the
        //  slip-independent part prepared (equal to round-off; the base
        //  class calls relaxationRate itself: bit-identical)
        virtual scalar preparedRelaxationRate
        (
            const scalar magUr,
            const prepared& pd
        ) const;

        //- Drag force [N] on a sphere of radius r [m] with slip
        //  Ur = v - v_p [m/s] (gas minus particle velocity)
        vector force
        (
            const vector& Ur,
            const scalar r,
            const scalar rho,
            const scalar mu,
            const scalar c
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
