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
    Foam::dragModels::henderson

Description
    Henderson's drag coefficient of a sphere in continuum and rarefied,
    subsonic and supersonic flow: eq. (7) of the seed paper (Tsirkunov,
    Romanyuk & Panfilov), taken as printed in the original,

        Henderson, C.B. (1976). Drag coefficients of spheres in continuum
        and rarefied flows. AIAA Journal 14(6), 707-708.

    with the molecular speed ratio \f$ S = M \sqrt{\gamma/2} \f$ and the
    particle-to-gas temperature ratio \f$ T_p/T \f$ (the paper takes 1).

    Subsonic, \f$ M \le 1 \f$:
    \f[
        C_D^1 = \frac{24}{Re + S\left[4.33 + \frac{3.65 - 1.53 T_p/T}
                {1 + 0.353 T_p/T} \exp(-0.247 Re/S)\right]}
              + \exp\left(-\frac{M}{2\sqrt{Re}}\right)
                \left[\frac{4.5 + 0.38(0.03 Re + 0.48\sqrt{Re})}
                {1 + 0.03 Re + 0.48\sqrt{Re}} + 0.1 M^2 + 0.2 M^8\right]
              + 0.6 S \left[1 - \exp(-M/Re)\right]
    \f]

    Supersonic, \f$ M \ge 1.75 \f$:
    \f[
        C_D^2 = \frac{0.9 + 0.34/M^2 + 1.86\sqrt{M/Re}\,\left[2 + 2/S^2
                + 1.058/S \sqrt{T_p/T} - 1/S^4\right]}
                {1 + 1.86\sqrt{M/Re}}
    \f]

    The seed paper's printing of the supersonic branch has typos
    (\f$ 8/(\gamma M^2) \f$ for \f$ 2/S^2 = 4/(\gamma M^2) \f$ and
    \f$ 2.116/(\gamma M) \f$ for \f$ 1.058/S \f$); Henderson's original is
    implemented.  For \f$ 1 < M < 1.75 \f$, C_D is interpolated linearly in M
    between \f$ C_D^1(1, Re) \f$ and \f$ C_D^2(1.75, Re) \f$, each with its
    own S, so C_D is continuous in M (eq. 7).

    Limits and guards:
    - \f$ S \to 0 \f$ (incompressible): the exp(-0.247 Re/S) term is taken
      as 0 once 0.247 Re/S > 700, so C_D -> 24/Re + ... with no division
      by zero.
    - \f$ Re \to 0 \f$ at \f$ M > 0 \f$: C_D tends to Henderson's
      free-molecular value; CdRe() is computed without 0/0.  CdRe(0, 0)
      returns 24 (continuum limit), see dragModel.
    - The supersonic branch is written as a weighted mean with weight
      \f$ \sqrt{Re}/(\sqrt{Re} + 1.86\sqrt{M}) \f$, finite at Re = 0.

    Prepared form (prepare, preparedRelaxationRate): with
    \f$ Re = K U \f$, \f$ M = U/c \f$ and \f$ K = 2\rho r_p/\mu \f$ of one
    particle in one gas state, the ratios Re/S and M/Re do not depend on
    the slip U, nor do the exponentials of the viscous and free-molecular
    terms, and the subsonic \f$ C_D Re \f$ is
    \f[
        C_D Re = \frac{24 K}{K + (S/U)[4.33 + f e^{-0.247 Re/S}]}
               + Re\, P(Re, M)\, e^{-\frac{1}{2} M/\sqrt{Re}}
               + 0.6 (S/U) K \left(1 - e^{-M/Re}\right) U^2
    \f]
    (P the bracket of the pressure term), one exponential per slip instead
    of three; the supersonic weight \f$ 1/(1 + 1.86\sqrt{M/Re}) \f$ is
    slip-independent too. The same formula rearranged: equal to round-off
    (tests/test_fast_rates.py: Re 1e-3..1e5, M 0..6). Between M = 1 and
    1.75 Cd itself is evaluated.

    Check values with gamma = 1.4, Tp/T = 1 (doc/model-readings.md sect. 8), all
    reproduced to six digits: (Re, M) = (1, 0.1): 20.4921; (100, 0.5):
    1.08937; (1000, 0.8): 0.583900; (100, 2): 1.45026; (10, 3): 1.83403;
    (50, 1.75): 1.63752.

    Rarefaction at zero slip: C_D Re -> 24/(1 + (S/Re)[4.33 + f exp(-0.247
    Re/S)]) with S/Re = sqrt(gamma/2) mu/(rho d c) fixed by the gas and the
    particle.  In the paper's cylinder case this lengthens the response time
    of a 1 um sphere from Stokes's 25.6 us to 132 us in the free stream
    (9.4 -> 23.8 us behind the normal shock); 10 um: 2.56 -> 3.41 ms.

    gamma: the gas's ratio of specific heats enters only through S and is
    read from this model's dictionary (default 1.4, air); the cloud, which
    knows the gas thermophysical model, should set the entry from it when it
    builds the dictionary (for a frozen perfect gas gamma is a constant).
    The Mach number passed to Cd/CdRe is the caller's slip Mach number
    |v - v_p|/c with c from the same gas.

Usage
    \verbatim
    drag
    {
        type    henderson;
        gamma   1.4;    // optional, default 1.4
        TpByT   1;      // optional, default 1
    }
    \endverbatim

    \table
        Property | Description                          | Required | Default
        type     | henderson                            | yes      |
        gamma    | ratio of specific heats, > 1         | no       | 1.4
        TpByT    | particle/gas temperature ratio, > 0  | no       | 1
    \endtable

SourceFiles
    henderson.C

\*---------------------------------------------------------------------------*/

#ifndef dragModels_henderson_H
#define dragModels_henderson_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                          Class henderson Declaration
\*---------------------------------------------------------------------------*/

class henderson
:
    public dragModel
{
    // Private Data

        //- Ratio of specific heats of the gas
        const scalar gamma_;

        //- Particle to gas temperature ratio
        const scalar TpByT_;

        //- sqrt(gamma/2): S = M*sqrtHalfGamma_
        const scalar sqrtHalfGamma_;

        //- (3.65 - 1.53 Tp/T)/(1 + 0.353 Tp/T)
        const scalar wallFactor_;

        //- sqrt(Tp/T)
        const scalar sqrtTpByT_;

        //- C_D^2's free-molecular and continuum parts at M = 1.75, and
        //  sqrt(1.75) (the interpolated range's upper end)
        scalar freeMolecularSup_;
        scalar continuumSup_;
        scalar sqrtMachSup_;


    // Private Member Functions

        //- Subsonic C_D^1(Re, M), Re >= 0, M >= 0, not both zero
        scalar CdSubsonic(const scalar Re, const scalar Mach) const;

        //- Supersonic C_D^2(Re, M), Re >= 0, M > 0
        scalar CdSupersonic(const scalar Re, const scalar Mach) const;


public:

    //- Runtime type information
    TypeName("henderson");


    // Constructors

        //- Construct from the model's dictionary
        explicit henderson(const dictionary& dict);


    //- Destructor
    virtual ~henderson() = default;


    // Member Functions

        //- Ratio of specific heats used for S
        scalar gamma() const
        {
            return gamma_;
        }

        //- Depends on Mach
        virtual bool dependsOnMach() const
        {
            return true;
        }

        //- Drag coefficient C_D
        virtual scalar Cd(const scalar Re, const scalar Mach) const;

        //- C_D Re, finite at Re = 0
        virtual scalar CdRe(const scalar Re, const scalar Mach) const;

        //- The slip-independent factors (see the class description)
        virtual void prepare
        (
            const scalar r,
            const scalar rhop,
            const scalar rho,
            const scalar mu,
            const scalar c,
            prepared& pd
        ) const;

        //- The relaxation rate from the prepared factors
        virtual scalar preparedRelaxationRate
        (
            const scalar magUr,
            const prepared& pd
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
