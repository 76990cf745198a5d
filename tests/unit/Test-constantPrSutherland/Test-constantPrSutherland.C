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
Application
    Test-constantPrSutherland

Description
    Unit test of libconstantPrSutherlandThermo against the formulas, exit
    code 1 on any failure:
    - kappa = mu Cp/Pr and alphah = mu/Pr with mu = As sqrt(T)/(1 + Ts/T),
      evaluated here independently, at several temperatures (free stream to
      well above the stagnation temperature), to 1e-13;
    - mu equals OpenFOAM's sutherlandTransport with the same coefficients
      (only the conductivity differs), whose Eucken Prandtl number
      gammaAir/(1.32 + 1.77(gammaAir - 1)) is reproduced as the contrast;
    - the psiThermo package is in the run-time selection table under the
      name thermophysicalProperties uses;
    - a missing or non-positive Pr, As or Ts stops with a FatalIOError
      naming the entry.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IStringStream.H"
#include "dictionary.H"
#include "specie.H"
#include "perfectGas.H"
#include "hConstThermo.H"
#include "sensibleInternalEnergy.H"
#include "thermo.H"
#include "sutherlandTransport.H"
#include "constantPrSutherlandTransport.H"
#include "psiThermo.H"
#include "thermodynamicConstants.H"

using namespace Foam;

typedef species::thermo
<
    hConstThermo<perfectGas<specie>>,
    sensibleInternalEnergy
> gasThermo;

typedef constantPrSutherlandTransport<gasThermo> constPrGas;
typedef sutherlandTransport<gasThermo> euckenGas;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

static label nFail = 0;

static void check(const bool ok, const std::string& what)
{
    Info<< (ok ? "    pass: " : "    FAIL: ") << what.c_str() << nl;
    if (!ok)
    {
        ++nFail;
    }
}

static bool close(const scalar x, const scalar ref, const scalar relTol)
{
    return mag(x - ref) <= relTol*max(mag(ref), SMALL);
}

// Air of the cylinder case: R = 287, gammaAir = 1.4
static const scalar Rair = 287;
static const scalar gammaAir = 1.4;
static const scalar Cp = gammaAir*Rair/(gammaAir - 1);
static const scalar As = 1.417e-06;
static const scalar Ts = 117;
static const scalar Pr = 0.71;

static dictionary gasDict(const string& transport)
{
    const scalar W = constant::thermodynamic::RR/Rair;
    return dictionary
    (
        IStringStream
        (
            "specie { molWeight " + name(W) + "; }"
            "thermodynamics { Cp " + name(Cp) + "; Hf 0; }"
            "transport { " + transport + " }"
        )()
    );
}


static void checkFormula()
{
    Info<< "Conductivity against the formula" << nl;

    const dictionary dict
    (
        gasDict("As " + name(As) + "; Ts " + name(Ts) + "; Pr " + name(Pr) + ";")
    );
    const constPrGas gas(dict);
    const euckenGas stock(dict);
    const scalar p = 1e4;

    check(close(gas.Cp(p, 300), Cp, 1e-12), "Cp = gamma R/(gamma - 1)");
    check(gas.Pr() == Pr && gas.As() == As && gas.Ts() == Ts, "coefficients read");

    for (const scalar T : {88.7, 150.0, 256.8, 267.9, 300.0, 600.0, 1500.0})
    {
        const scalar mu = As*std::sqrt(T)/(1 + Ts/T);
        const scalar kappa = mu*Cp/Pr;
        check
        (
            close(gas.mu(p, T), mu, 1e-13)
         && close(gas.kappa(p, T), kappa, 1e-13)
         && close(gas.alphah(p, T), mu/Pr, 1e-13),
            "T = " + std::to_string(T) + " K: mu " + std::to_string(gas.mu(p, T))
          + ", kappa " + std::to_string(gas.kappa(p, T)) + " = mu Cp/Pr "
          + std::to_string(kappa)
        );
        check
        (
            gas.mu(p, T) == stock.mu(p, T),
            "  mu identical to sutherlandTransport"
        );
        const scalar PrStock = stock.mu(p, T)*Cp/stock.kappa(p, T);
        const scalar PrGas = gas.mu(p, T)*Cp/gas.kappa(p, T);
        const scalar Cv = Cp - gas.R();
        check
        (
            close(PrStock, Cp/(1.32*Cv + 1.77*gas.R()), 1e-13)
         && close(PrGas, Pr, 1e-13),
            "  Pr = mu Cp/kappa: " + std::to_string(gas.mu(p, T)*Cp/gas.kappa(p, T))
          + " (stock Eucken "
          + std::to_string(stock.mu(p, T)*Cp/stock.kappa(p, T)) + ")"
        );
    }

    const word name
    (
        "hePsiThermo<pureMixture<" + constPrGas::typeName() + ">>"
    );
    check
    (
        name
     == "hePsiThermo<pureMixture<constantPrSutherland<hConst<perfectGas<specie>>,"
        "sensibleInternalEnergy>>>",
        "package name " + name
    );
    check
    (
        psiThermo::fvMeshConstructorTablePtr_
     && psiThermo::fvMeshConstructorTablePtr_->found(name),
        "psiThermo selection table has it"
    );
}


static void checkBadEntries()
{
    Info<< "Bad entries" << nl;

    FatalError.throwExceptions();
    FatalIOError.throwExceptions();

    auto fails = [](const string& transport, const word& entry)
    {
        try
        {
            constPrGas gas(gasDict(transport));
        }
        catch (const Foam::IOerror& err)
        {
            const std::string msg(err.message());
            return msg.find(entry) != std::string::npos;
        }
        catch (const Foam::error& err)
        {
            const std::string msg(err.message());
            return msg.find(entry) != std::string::npos;
        }
        return false;
    };

    check(fails("As 1.417e-06; Ts 117;", "Pr"), "missing Pr stops naming 'Pr'");
    check(fails("As 1.417e-06; Ts 117; Pr -0.71;", "'Pr'"), "negative Pr stops naming 'Pr'");
    check(fails("As 1.417e-06; Ts 117; Pr 0;", "'Pr'"), "zero Pr stops naming 'Pr'");
    check(fails("As -1; Ts 117; Pr 0.71;", "'As'"), "negative As stops naming 'As'");
    check(fails("As 1.417e-06; Ts 0; Pr 0.71;", "'Ts'"), "zero Ts stops naming 'Ts'");
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList args(argc, argv, false, false, false);

    checkFormula();
    checkBadEntries();

    Info<< nl << (nFail ? "FAILED: " : "All passed: ") << nFail
        << " failure(s)" << nl;

    UPstream::exit(nFail ? 1 : 0);
    return 0;
}


// ************************************************************************* //
