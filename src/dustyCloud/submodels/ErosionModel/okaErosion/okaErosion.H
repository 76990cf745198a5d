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
    Foam::okaErosion

Description
    Oka's erosion correlation (Oka, Okamura & Yoshida, Wear 259, 2005), in
    the form of Fluent's DPM: the wall mass removed per particle mass
    \f[
        E = E_{90} \left(\frac{V}{V_{ref}}\right)^{k_2}
            \left(\frac{d}{d_{ref}}\right)^{k_3}
            (\sin\alpha)^{n_1} \left[1 + H_v (1 - \sin\alpha)\right]^{n_2}
    \f]
    (E_90: the mass ratio at normal impact at V_ref and d_ref; H_v: the
    wall's Vickers hardness in GPa).

    Defaults for quartz (sand) particles, d_ref = 326 um, V_ref = 104 m/s,
    k_3 = 0.19:
    - steel: Fluent's sand-steel constants (Fluent Theory Guide, table of
      the Oka model): E_90 = 6.154e-4, H_v = 1.8 GPa, n_1 = 0.8,
      n_2 = 1.3, k_2 = 2.35;
    - aluminium (6061-T6, H_v = 1.05 GPa): Oka's hardness correlations for
      SiO2 particles, n_1 = 0.71 H_v^0.14 = 0.715,
      n_2 = 2.4 H_v^-0.94 = 2.29, k_2 = 2.3 H_v^0.038 = 2.30,
      E_90 = 65 H_v^-0.12 mm^3/kg times rho_w = 1.745e-4 (the same
      correlations give n_1 = 0.77, n_2 = 1.38, k_2 = 2.35 for the steel's
      1.8 GPa, close to Fluent's table).

Usage
    \verbatim
    okaCoeffs
    {
        E90 6.154e-4; Hv 1.8; n1 0.8; n2 1.3; k2 2.35; k3 0.19;
        dRef 326e-6; VRef 104;      // [kg/kg, GPa, -, -, -, -, m, m/s]
    }
    \endverbatim

SourceFiles
    okaErosion.C

\*---------------------------------------------------------------------------*/

#ifndef okaErosion_H
#define okaErosion_H

#include "erosionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class okaErosion Declaration
\*---------------------------------------------------------------------------*/

class okaErosion
:
    public erosionModel
{
    // Private Data

        const scalar E90_;
        const scalar Hv_;
        const scalar n1_;
        const scalar n2_;
        const scalar k2_;
        const scalar k3_;
        const scalar dRef_;
        const scalar VRef_;


public:

    //- Runtime type information
    TypeName("oka");


    // Constructors

        okaErosion(const dictionary& dict, const word& type);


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
