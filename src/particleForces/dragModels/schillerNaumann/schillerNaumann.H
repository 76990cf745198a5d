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
    Foam::dragModels::schillerNaumann

Description
    Schiller & Naumann's drag coefficient of a sphere (Schiller, L.,
    Naumann, A. (1933). Ueber die grundlegenden Berechnungen bei der
    Schwerkraftaufbereitung. Z. Ver. Dtsch. Ing. 77, 318-320):

    \f[
        C_D = \frac{24}{Re}\left(1 + 0.15 Re^{0.687}\right), \quad
        Re < Re_{crit};
        \qquad C_D = C_{D\infty}, \quad Re \ge Re_{crit}
    \f]

    independent of the Mach number.  With the defaults (1000, 0.44) C_D is
    continuous to 0.4% at Re_crit (0.4383 below, 0.44 above).

Usage
    \verbatim
    drag
    {
        type    schillerNaumann;
        ReCrit  1000;   // optional
        CdInf   0.44;   // optional
    }
    \endverbatim

    \table
        Property | Description                          | Required | Default
        type     | schillerNaumann                      | yes      |
        ReCrit   | Reynolds number of the switch, > 0   | no       | 1000
        CdInf    | C_D above ReCrit, >= 0               | no       | 0.44
    \endtable

SourceFiles
    schillerNaumann.C

\*---------------------------------------------------------------------------*/

#ifndef dragModels_schillerNaumann_H
#define dragModels_schillerNaumann_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                       Class schillerNaumann Declaration
\*---------------------------------------------------------------------------*/

class schillerNaumann
:
    public dragModel
{
    // Private Data

        //- Reynolds number above which C_D = CdInf
        const scalar ReCrit_;

        //- C_D above ReCrit
        const scalar CdInf_;


public:

    //- Runtime type information
    TypeName("schillerNaumann");


    // Constructors

        //- Construct from the model's dictionary
        explicit schillerNaumann(const dictionary& dict);


    //- Destructor
    virtual ~schillerNaumann() = default;


    // Member Functions

        //- Drag coefficient C_D
        virtual scalar Cd(const scalar Re, const scalar Mach) const;

        //- C_D Re, finite at Re = 0 (-> 24)
        virtual scalar CdRe(const scalar Re, const scalar Mach) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
