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
    Foam::constantPrSutherlandTransport

Description
    Sutherland's viscosity with a constant Prandtl number: the thermal
    conductivity follows the viscosity exactly,

    \f[
        \mu = A_s \frac{\sqrt{T}}{1 + T_s/T}, \qquad
        \kappa = \frac{\mu c_p}{Pr}, \qquad
        \alpha_h = \frac{\kappa}{c_p} = \frac{\mu}{Pr}
    \f]

    The viscosity is the formula of OpenFOAM's sutherlandTransport (same
    coefficients, same values); only the conductivity differs. Stock
    sutherlandTransport sets kappa by the modified Eucken formula,
    kappa = mu Cv (1.32 + 1.77 R/Cv), i.e. Pr = gamma/(1.32 + 1.77(gamma - 1))
    = 0.690 for gamma = 1.4; the dusty-gas cylinder case of Tsirkunov,
    Romanyuk & Panfilov is run at Pr = 0.71.

    Templated into a thermodynamics package (for Cp). The psiThermo
    packages built on it are in constantPrSutherlandPsiThermos.C.

Usage
    In constant/thermophysicalProperties, with the library loaded by the
    controlDict entry libs ("libconstantPrSutherlandThermo.so"):
    \verbatim
    thermoType
    {
        type            hePsiThermo;
        mixture         pureMixture;
        transport       constantPrSutherland;
        thermo          hConst;
        equationOfState perfectGas;
        specie          specie;
        energy          sensibleInternalEnergy;
    }

    mixture
    {
        ...
        transport
        {
            As      1.417e-06;  // Sutherland coefficient [Pa s/K^0.5]
            Ts      117;        // Sutherland temperature [K]
            Pr      0.71;       // Prandtl number []
        }
    }
    \endverbatim

    \table
        Property | Description                         | Required | Default
        As       | Sutherland coefficient [Pa s/K^0.5] | yes      |
        Ts       | Sutherland temperature [K]          | yes      |
        Pr       | Prandtl number, > 0                 | yes      |
    \endtable

SourceFiles
    constantPrSutherlandTransportI.H
    constantPrSutherlandTransport.C

\*---------------------------------------------------------------------------*/

#ifndef constantPrSutherlandTransport_H
#define constantPrSutherlandTransport_H

#include "scalar.H"
#include "word.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

// Forward declarations of friend functions and operators

template<class Thermo> class constantPrSutherlandTransport;

template<class Thermo>
inline constantPrSutherlandTransport<Thermo> operator+
(
    const constantPrSutherlandTransport<Thermo>&,
    const constantPrSutherlandTransport<Thermo>&
);

template<class Thermo>
inline constantPrSutherlandTransport<Thermo> operator*
(
    const scalar,
    const constantPrSutherlandTransport<Thermo>&
);

template<class Thermo>
Ostream& operator<<
(
    Ostream&,
    const constantPrSutherlandTransport<Thermo>&
);


/*---------------------------------------------------------------------------*\
                Class constantPrSutherlandTransport Declaration
\*---------------------------------------------------------------------------*/

template<class Thermo>
class constantPrSutherlandTransport
:
    public Thermo
{
    // Private Data

        //- Sutherland coefficient [Pa s/K^0.5]
        scalar As_;

        //- Sutherland temperature [K]
        scalar Ts_;

        //- Prandtl number []
        scalar Pr_;


public:

    // Constructors

        //- Construct from components
        inline constantPrSutherlandTransport
        (
            const Thermo& t,
            const scalar As,
            const scalar Ts,
            const scalar Pr
        );

        //- Construct as named copy
        inline constantPrSutherlandTransport
        (
            const word& name,
            const constantPrSutherlandTransport&
        );

        //- Construct from the specie's dictionary (sub-dictionary transport)
        constantPrSutherlandTransport(const dictionary& dict);

        //- Construct and return a clone
        inline autoPtr<constantPrSutherlandTransport> clone() const;

        //- Selector from dictionary
        inline static autoPtr<constantPrSutherlandTransport> New
        (
            const dictionary& dict
        );


    // Member Functions

        //- Name of the transport package, as selected in thermoType
        static word typeName()
        {
            return "constantPrSutherland<" + Thermo::typeName() + '>';
        }

        //- Sutherland coefficient [Pa s/K^0.5]
        scalar As() const
        {
            return As_;
        }

        //- Sutherland temperature [K]
        scalar Ts() const
        {
            return Ts_;
        }

        //- Prandtl number []
        scalar Pr() const
        {
            return Pr_;
        }

        //- Dynamic viscosity [kg/m/s]
        inline scalar mu(const scalar p, const scalar T) const;

        //- Thermal conductivity [W/m/K]: mu Cp/Pr
        inline scalar kappa(const scalar p, const scalar T) const;

        //- Thermal diffusivity of enthalpy [kg/m/s]: mu/Pr
        inline scalar alphah(const scalar p, const scalar T) const;

        //- Write to Ostream
        void write(Ostream& os) const;


    // Member Operators

        inline void operator+=(const constantPrSutherlandTransport&);

        inline void operator*=(const scalar);


    // Friend Operators

        friend constantPrSutherlandTransport operator+ <Thermo>
        (
            const constantPrSutherlandTransport&,
            const constantPrSutherlandTransport&
        );

        friend constantPrSutherlandTransport operator* <Thermo>
        (
            const scalar,
            const constantPrSutherlandTransport&
        );


    // IOstream Operators

        friend Ostream& operator<< <Thermo>
        (
            Ostream&,
            const constantPrSutherlandTransport&
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "constantPrSutherlandTransportI.H"

#ifdef NoRepository
    #include "constantPrSutherlandTransport.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
