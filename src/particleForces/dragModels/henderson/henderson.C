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

\*---------------------------------------------------------------------------*/

#include "henderson.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{
    defineTypeNameAndDebug(henderson, 0);
    addToRunTimeSelectionTable(dragModel, henderson, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// exp(-a/b) for a, b >= 0, without dividing by zero: 0 once a/b > 700
inline Foam::scalar expMinusRatio(const Foam::scalar a, const Foam::scalar b)
{
    return (a >= 700*b) ? 0 : Foam::exp(-a/b);
}

// Mach numbers bounding the interpolated range of eq. (7)
constexpr Foam::scalar MachSub = 1.0;
constexpr Foam::scalar MachSup = 1.75;

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::scalar Foam::dragModels::henderson::CdSubsonic
(
    const scalar Re,
    const scalar Mach
) const
{
    const scalar S = Mach*sqrtHalfGamma_;
    const scalar sqrtRe = sqrt(Re);
    const scalar M2 = sqr(Mach);

    // Continuum-to-free-molecular viscous term
    const scalar viscous =
        24/(Re + S*(4.33 + wallFactor_*expMinusRatio(0.247*Re, S)));

    // Pressure/wake term, vanishing in free-molecular flow
    scalar pressure = 0;
    if (Re > 0)
    {
        const scalar a = 0.03*Re + 0.48*sqrtRe;
        pressure =
            ((4.5 + 0.38*a)/(1 + a) + 0.1*M2 + 0.2*sqr(sqr(M2)))
           *expMinusRatio(0.5*Mach, sqrtRe);
    }

    // Free-molecular term
    const scalar molecular = 0.6*S*(1 - expMinusRatio(Mach, Re));

    return viscous + pressure + molecular;
}


Foam::scalar Foam::dragModels::henderson::CdSupersonic
(
    const scalar Re,
    const scalar Mach
) const
{
    const scalar S = Mach*sqrtHalfGamma_;
    const scalar S2 = sqr(S);

    const scalar freeMolecular = 2 + 2/S2 + 1.058/S*sqrtTpByT_ - 1/sqr(S2);
    const scalar continuum = 0.9 + 0.34/sqr(Mach);

    // 1/(1 + 1.86 sqrt(M/Re)) written so that it is finite at Re = 0
    const scalar sqrtRe = sqrt(Re);
    const scalar w = sqrtRe/(sqrtRe + 1.86*sqrt(Mach));

    return w*continuum + (1 - w)*freeMolecular;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dragModels::henderson::henderson(const dictionary& dict)
:
    dragModel(dict),
    gamma_
    (
        readCheckedOrDefault(dict, "gamma", 1.4, allowedScalars::above(1))
    ),
    TpByT_
    (
        readCheckedOrDefault(dict, "TpByT", 1, allowedScalars::positive())
    ),
    sqrtHalfGamma_(sqrt(0.5*gamma_)),
    wallFactor_((3.65 - 1.53*TpByT_)/(1 + 0.353*TpByT_)),
    sqrtTpByT_(sqrt(TpByT_))
{
    // As CdSupersonic(Re, MachSup) computes them
    const scalar S = MachSup*sqrtHalfGamma_;
    const scalar S2 = sqr(S);
    freeMolecularSup_ = 2 + 2/S2 + 1.058/S*sqrtTpByT_ - 1/sqr(S2);
    continuumSup_ = 0.9 + 0.34/sqr(MachSup);
    sqrtMachSup_ = sqrt(MachSup);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::dragModels::henderson::Cd
(
    const scalar Re,
    const scalar Mach
) const
{
    if (Mach <= MachSub)
    {
        return CdSubsonic(Re, Mach);
    }
    else if (Mach >= MachSup)
    {
        return CdSupersonic(Re, Mach);
    }

    const scalar Cd1 = CdSubsonic(Re, MachSub);
    const scalar Cd2 = CdSupersonic(Re, MachSup);

    return Cd1 + (Mach - MachSub)/(MachSup - MachSub)*(Cd2 - Cd1);
}


Foam::scalar Foam::dragModels::henderson::CdRe
(
    const scalar Re,
    const scalar Mach
) const
{
    if (Re <= 0)
    {
        // Zero slip with Mach = 0: continuum (Stokes) limit; Re = 0 at
        // Mach > 0: C_D is finite (free-molecular), C_D Re = 0
        return (Mach <= 0) ? 24 : 0;
    }

    return Cd(Re, Mach)*Re;
}


void Foam::dragModels::henderson::prepare
(
    const scalar r,
    const scalar rhop,
    const scalar rho,
    const scalar mu,
    const scalar c,
    prepared& pd
) const
{
    dragModel::prepare(r, rhop, rho, mu, c, pd);

    // Re = ReByU U, M = MByU U, S = SByU U
    const scalar ReByU = 2*rho*r/mu;
    const scalar MByU = 1/c;
    const scalar SByU = MByU*sqrtHalfGamma_;

    if (!(ReByU > 0 && ReByU < VGREAT && MByU > 0 && MByU < VGREAT))
    {
        // Not a gas state the prepared form covers: the general formula
        pd.coeffs[0] = -1;
        return;
    }

    // exp(-0.247 Re/S) and exp(-M/Re), slip-independent
    const scalar eViscous = expMinusRatio(0.247*ReByU, SByU);
    const scalar eMolecular = expMinusRatio(MByU, ReByU);

    const scalar sqrtReByU = sqrt(ReByU);

    pd.coeffs[0] = ReByU;
    pd.coeffs[1] = MByU;
    pd.coeffs[2] = 3*mu/(16*rhop*r*r);
    // 24 Re/(Re + S [4.33 + f exp(-0.247 Re/S)]), U cancelled
    pd.coeffs[3] = 24*ReByU/(ReByU + SByU*(4.33 + wallFactor_*eViscous));
    // 0.6 S (1 - exp(-M/Re)) Re = coeffs[4] U^2
    pd.coeffs[4] = 0.6*SByU*ReByU*(1 - eMolecular);
    pd.coeffs[5] = sqrtReByU;
    // M/(2 sqrt(Re)) = coeffs[6] sqrt(U)
    pd.coeffs[6] = 0.5*MByU/sqrtReByU;
    // sqrt(Re)/(sqrt(Re) + 1.86 sqrt(M)), U cancelled
    pd.coeffs[7] = sqrtReByU/(sqrtReByU + 1.86*sqrt(MByU));
}


Foam::scalar Foam::dragModels::henderson::preparedRelaxationRate
(
    const scalar magUr,
    const prepared& pd
) const
{
    const scalar* cf = pd.coeffs;
    if (cf[0] < 0)
    {
        return relaxationRate(magUr, pd.r, pd.rhop, pd.rho, pd.mu, pd.c);
    }

    // The slip floor of dragModel::relaxationRate
    const scalar U = max(magUr, scalar(1e-30));
    const scalar Re = cf[0]*U;
    const scalar Mach = cf[1]*U;

    scalar CdRe;
    if (Mach <= MachSub)
    {
        const scalar sqrtU = sqrt(U);
        const scalar sqrtRe = cf[5]*sqrtU;
        const scalar a = 0.03*Re + 0.48*sqrtRe;
        const scalar M2 = sqr(Mach);
        const scalar x = cf[6]*sqrtU;
        const scalar pressure =
            ((4.5 + 0.38*a)/(1 + a) + 0.1*M2 + 0.2*sqr(sqr(M2)))
           *(x >= 700 ? 0 : exp(-x));

        CdRe = cf[3] + pressure*Re + cf[4]*sqr(U);
    }
    else if (Mach >= MachSup)
    {
        const scalar invS = 1/(Mach*sqrtHalfGamma_);
        const scalar invS2 = sqr(invS);
        const scalar freeMolecular =
            2 + 2*invS2 + 1.058*invS*sqrtTpByT_ - sqr(invS2);
        const scalar continuum = 0.9 + 0.34*sqr(invS*sqrtHalfGamma_);
        const scalar w = cf[7];

        CdRe = (w*continuum + (1 - w)*freeMolecular)*Re;
    }
    else
    {
        // Cd(Re, Mach) with CdSupersonic(Re, MachSup)'s slip-independent
        // parts from the constructor (the same arithmetic)
        const scalar Cd1 = CdSubsonic(Re, MachSub);
        const scalar sqrtRe = sqrt(Re);
        const scalar w = sqrtRe/(sqrtRe + 1.86*sqrtMachSup_);
        const scalar Cd2 = w*continuumSup_ + (1 - w)*freeMolecularSup_;

        CdRe = (Cd1 + (Mach - MachSub)/(MachSup - MachSub)*(Cd2 - Cd1))*Re;
    }

    return cf[2]*CdRe;
}


// ************************************************************************* //
