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
    Foam::finnieErosion

Description
    Finnie's (1960) erosion of ductile walls, in the form of stock
    OpenFOAM's particleErosion: the volume a particle of mass m removes at
    speed V and impact angle alpha is
    \f[
        Q = \frac{m V^2}{p \psi K} f(\alpha), \quad
        f = \sin 2\alpha - \frac{6}{K}\sin^2\alpha
            \ \ (\tan\alpha < K/6), \quad
        f = \frac{K}{6}\cos^2\alpha \ \ \text{otherwise}
    \f]
    (p: the wall's plastic flow stress, K: ratio of the normal to the
    tangential force on the particle, psi: ratio of the contact depth to
    the cut depth), so the mass ratio is rho_w V^2 f(alpha)/(p psi K). It
    removes nothing at normal impact.

    Defaults: K = 2, psi = 2 (Finnie's, stock OpenFOAM's); p the Vickers
    hardness of the wall, the plastic flow pressure of an indentation:
    aluminium alloy 6061-T6, 107 HV = 1.05 GPa; steel, 1.8 GPa (the
    hardness of Fluent's sand-steel Oka constants, so the two models
    describe the same wall).

Usage
    \verbatim
    finnieCoeffs { flowStress 1.05e9; K 2; psi 2; }   // [Pa, -, -]
    \endverbatim

SourceFiles
    finnieErosion.C

\*---------------------------------------------------------------------------*/

#ifndef finnieErosion_H
#define finnieErosion_H

#include "erosionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class finnieErosion Declaration
\*---------------------------------------------------------------------------*/

class finnieErosion
:
    public erosionModel
{
    // Private Data

        //- Plastic flow stress p [Pa]
        const scalar flowStress_;

        const scalar K_;

        const scalar psi_;


public:

    //- Runtime type information
    TypeName("finnie");


    // Constructors

        finnieErosion(const dictionary& dict, const word& type);


    // Member Functions

        virtual scalar massRatio
        (
            const scalar V,
            const scalar alpha,
            const scalar d
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
