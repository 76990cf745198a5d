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
    Test-particleForces

Description
    Unit test of libparticleForces (drag, lift and torque models).

    Without options: self-checks against the values of
    doc/model-readings.md sect. 8, exit code 1 on any failure:
    - henderson C_D at the six check values (six significant digits);
    - continuity of henderson C_D in M at M = 1 and 1.75;
    - henderson C_D Re finite and continuous as the slip vanishes;
    - dennis torque -> 8 pi mu r^3 (Omega - Omega_p) at low Re_pw;
    - magnus force -> pi r^3 rho (Omega - Omega_p) x (v - v_p) at low spin
      (Rubinow & Keller);
    - the run-time selection of every model, including none.

    -output file.json: also write the models' values on grids of inputs
    (for the comparison with the independent Python implementation,
    tests/test_particle_forces.py).

    -benchmark N: time N calls of each model through the base class
    (nanoseconds per call, JSON).

    -drag|-lift|-torque 'dictionary text': construct that model from the
    dictionary (bad input must stop with a FatalIOError naming the entry).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IStringStream.H"
#include "Random.H"
#include "mathematicalConstants.H"
#include "dragModel.H"
#include "liftModel.H"
#include "torqueModel.H"
#include "magnus.H"
#include "dennis.H"

#include <chrono>
#include <fstream>
#include <iomanip>
#include <sstream>

using namespace Foam;
using constant::mathematical::pi;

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


static std::string str(const scalar x)
{
    std::ostringstream os;
    os << std::setprecision(17) << x;
    return os.str();
}


static std::string str(const vector& v)
{
    return "[" + str(v.x()) + ", " + str(v.y()) + ", " + str(v.z()) + "]";
}


static dictionary makeDict(const std::string& text)
{
    IStringStream is(text);
    return dictionary(is);
}


// Round to six significant digits
static scalar round6(const scalar x)
{
    std::ostringstream os;
    os << std::setprecision(6) << x;
    return std::stod(os.str());
}


// * * * * * * * * * * * * * * * * Self-checks * * * * * * * * * * * * * * * //

static void selfChecks()
{
    Info<< "Henderson check values (doc/model-readings.md sect. 8)" << nl;

    autoPtr<dragModel> hend(dragModel::New(makeDict("type henderson;")));

    const scalar table[6][3] =
    {
        {1, 0.1, 20.4921},
        {100, 0.5, 1.08937},
        {1000, 0.8, 0.583900},
        {100, 2, 1.45026},
        {10, 3, 1.83403},
        {50, 1.75, 1.63752}
    };

    for (const auto& row : table)
    {
        const scalar Cd = hend->Cd(row[0], row[1]);
        check
        (
            mag(round6(Cd) - row[2]) < 1e-9*row[2],
            "Cd(" + str(row[0]) + ", " + str(row[1]) + ") = " + str(Cd)
          + " ~ " + str(row[2])
        );
    }

    Info<< "Henderson continuity at M = 1 and 1.75" << nl;
    for (const scalar Re : {0.01, 1.0, 30.0, 1000.0, 1e5})
    {
        for (const scalar M : {1.0, 1.75})
        {
            const scalar lo = hend->Cd(Re, M*(1 - 1e-10));
            const scalar hi = hend->Cd(Re, M*(1 + 1e-10));
            check
            (
                mag(hi - lo) < 1e-8*mag(lo),
                "Re " + str(Re) + " M " + str(M) + ": " + str(lo) + " | "
              + str(hi)
            );
        }
    }

    Info<< "Zero-slip limit of the relaxation rate" << nl;
    {
        // 1 um quartz in the free stream of the cylinder case
        const scalar r = 0.5e-6, rhop = 2650;
        const scalar rho = 0.03351, mu = 5.755e-6, c = 188.8;
        const scalar rate0 = hend->relaxationRate(0, r, rhop, rho, mu, c);
        const scalar rate1 = hend->relaxationRate(1e-6, r, rhop, rho, mu, c);
        const scalar rateS =
            dragModel::New(makeDict("type stokes;"))
           ->relaxationRate(0, r, rhop, rho, mu, c);
        check
        (
            std::isfinite(rate0) && rate0 > 0
         && mag(rate0 - rate1) < 1e-6*rate0,
            "1/tau(0) = " + str(rate0) + " ~ 1/tau(1 um/s) = " + str(rate1)
        );
        check
        (
            mag(rateS - 18*mu/(rhop*sqr(2*r))) < 1e-12*rateS,
            "stokes 1/tau = 18 mu/(rho_p d^2) = " + str(rateS)
        );
        Info<< "    henderson/stokes zero-slip relaxation-rate ratio "
            << rate0/rateS << nl;
    }

    Info<< "Torque at low Re_pw (Stokes: 8 pi mu r^3 dOmega)" << nl;
    {
        autoPtr<torqueModel> tq(torqueModel::New(makeDict("type dennis;")));
        const scalar rho = 1.2, mu = 1.8e-5, r = 1e-5;
        for (const scalar w : {0.0, 1.0, 1e3, 1e5})
        {
            const vector dOmega(0.3*w, -0.4*w, 0.866*w);
            const vector l(tq->torque(rho, mu, r, dOmega));
            const vector lStokes(8*pi*mu*pow3(r)*dOmega);
            check
            (
                mag(l - lStokes) <= 1e-12*mag(lStokes)
             && mag(tq->coeff(rho, mu, r, mag(dOmega)) - 8*pi*mu*pow3(r))
                < 1e-12*8*pi*mu*pow3(r),
                "|Omega - Omega_p| = " + str(mag(dOmega)) + " Re_pw = "
              + str(rho*mag(dOmega)*r*r/mu)
            );
        }
    }

    Info<< "Magnus at low spin (Rubinow & Keller: pi r^3 rho dOmega x Ur)"
        << nl;
    {
        autoPtr<liftModel> lf(liftModel::New(makeDict("type magnus;")));
        const scalar rho = 1.2, mu = 1.8e-5, r = 1e-5;
        const vector Ur(3, -1, 0.5);
        const vector dOmega(100, 2000, -500);
        const vector F(lf->force(rho, mu, r, Ur, dOmega));
        const vector FRK(pi*pow3(r)*rho*(dOmega ^ Ur));
        check
        (
            mag(F - FRK) <= 1e-12*mag(FRK),
            "F = " + str(F) + " ~ " + str(FRK)
        );
        check
        (
            mag(lf->force(rho, mu, r, Zero, dOmega)) == 0
         && mag(lf->force(rho, mu, r, Ur, Zero)) == 0,
            "zero force at zero slip or zero relative rotation"
        );
    }

    Info<< "Run-time selection" << nl;
    for (const word t : {"henderson", "stokes", "schillerNaumann", "none"})
    {
        autoPtr<dragModel> m(dragModel::New(makeDict("type " + t + ";")));
        check(m->type() == t, "dragModel " + t);
    }
    for (const word t : {"magnus", "none"})
    {
        autoPtr<liftModel> m(liftModel::New(makeDict("type " + t + ";")));
        check(m->type() == t, "liftModel " + t);
    }
    for (const word t : {"dennis", "none"})
    {
        autoPtr<torqueModel> m(torqueModel::New(makeDict("type " + t + ";")));
        check(m->type() == t, "torqueModel " + t);
    }
}


// * * * * * * * * * * * * * * * * JSON output * * * * * * * * * * * * * * * //

static void writeJson(const fileName& file)
{
    std::ofstream os(file.c_str());
    os << "{\n";

    // Henderson on a grid, two gases and two temperature ratios
    os << "  \"henderson\": [\n";
    {
        const List<scalar> Res
        ({1e-3, 0.01, 0.1, 0.5, 1, 3, 10, 30, 50, 100, 300, 1000, 3000, 1e4,
          1e5});
        const List<scalar> Ms
        ({0, 1e-3, 0.05, 0.1, 0.3, 0.5, 0.8, 0.99, 1 - 1e-9, 1, 1 + 1e-9,
          1.01, 1.2, 1.5, 1.74, 1.75*(1 - 1e-9), 1.75, 1.75*(1 + 1e-9), 1.76,
          2, 3, 3.178, 5, 10});
        const List<std::string> gases
        ({"gamma 1.4; TpByT 1;", "gamma 1.6666667; TpByT 1;",
          "gamma 1.4; TpByT 2.5;", "gamma 1.3; TpByT 0.4;"});

        bool first = true;
        for (const std::string& g : gases)
        {
            const dictionary d(makeDict("type henderson; " + g));
            autoPtr<dragModel> m(dragModel::New(d));
            const scalar gamma = d.get<scalar>("gamma");
            const scalar TpByT = d.get<scalar>("TpByT");
            for (const scalar Re : Res)
            {
                for (const scalar M : Ms)
                {
                    if (M == 0 && Re == 0) continue;
                    os  << (first ? "" : ",\n") << "    {\"Re\": " << str(Re)
                        << ", \"M\": " << str(M) << ", \"gamma\": "
                        << str(gamma) << ", \"TpByT\": " << str(TpByT)
                        << ", \"Cd\": " << str(m->Cd(Re, M))
                        << ", \"CdRe\": " << str(m->CdRe(Re, M)) << "}";
                    first = false;
                }
            }
        }
    }
    os << "\n  ],\n";

    // Henderson in the free-molecular limit Re = 0 (M > 0)
    os << "  \"hendersonRe0\": [\n";
    {
        autoPtr<dragModel> m(dragModel::New(makeDict("type henderson;")));
        bool first = true;
        for (const scalar M : {0.01, 0.1, 0.5, 1.0, 1.3, 1.75, 2.0, 5.0})
        {
            os  << (first ? "" : ",\n") << "    {\"M\": " << str(M)
                << ", \"Cd\": " << str(m->Cd(0, M))
                << ", \"CdRe\": " << str(m->CdRe(0, M)) << "}";
            first = false;
        }
    }
    os << "\n  ],\n";

    // Relaxation rates of a 1 um and a 10 um quartz sphere at several slips
    os << "  \"relaxationRate\": [\n";
    {
        bool first = true;
        for (const word t : {"henderson", "stokes", "schillerNaumann", "none"})
        {
            autoPtr<dragModel> m(dragModel::New(makeDict("type " + t + ";")));
            for (const scalar r : {0.5e-6, 5e-6})
            {
                for (const scalar U : {0.0, 1e-3, 1.0, 100.0, 450.0})
                {
                    const scalar rho = 0.03351, mu = 5.755e-6, c = 188.8;
                    const scalar rhop = 2650;
                    const vector Ur(0.6*U, 0, -0.8*U);
                    os  << (first ? "" : ",\n") << "    {\"model\": \"" << t
                        << "\", \"r\": " << str(r) << ", \"U\": " << str(U)
                        << ", \"rho\": " << str(rho) << ", \"mu\": "
                        << str(mu) << ", \"c\": " << str(c) << ", \"rhop\": "
                        << str(rhop) << ", \"rate\": "
                        << str(m->relaxationRate(U, r, rhop, rho, mu, c))
                        << ", \"Ur\": " << str(Ur) << ", \"F\": "
                        << str(m->force(Ur, r, rho, mu, c)) << "}";
                    first = false;
                }
            }
        }
    }
    os << "\n  ],\n";

    // Continuum models
    os << "  \"continuum\": [\n";
    {
        autoPtr<dragModel> st(dragModel::New(makeDict("type stokes;")));
        autoPtr<dragModel> sn
        (
            dragModel::New(makeDict("type schillerNaumann;"))
        );
        autoPtr<dragModel> sn2
        (
            dragModel::New
            (
                makeDict("type schillerNaumann; ReCrit 500; CdInf 0.5;")
            )
        );
        bool first = true;
        for
        (
            const scalar Re
          : {1e-3, 0.1, 1.0, 10.0, 100.0, 499.0, 501.0, 999.0, 1001.0, 1e4}
        )
        {
            os  << (first ? "" : ",\n") << "    {\"Re\": " << str(Re)
                << ", \"stokes\": " << str(st->Cd(Re, 0.5))
                << ", \"schillerNaumann\": " << str(sn->Cd(Re, 0.5))
                << ", \"schillerNaumann500\": " << str(sn2->Cd(Re, 0.5))
                << "}";
            first = false;
        }
    }
    os << "\n  ],\n";

    Random rnd(1234);

    // Magnus force at random inputs over many decades of spin ratio
    os << "  \"magnus\": [\n";
    {
        autoPtr<liftModel> m(liftModel::New(makeDict("type magnus;")));
        for (label i = 0; i < 200; ++i)
        {
            const scalar rho = pow(10, rnd.position<scalar>(-2, 0.5));
            const scalar mu = pow(10, rnd.position<scalar>(-5.5, -4.5));
            const scalar r = pow(10, rnd.position<scalar>(-6.5, -4));
            const vector Ur
            (
                pow(10, rnd.position<scalar>(-2, 2.7))
               *rnd.sample01<vector>().normalise()
            );
            const vector dOmega
            (
                pow(10, rnd.position<scalar>(2, 7))
               *(rnd.sample01<vector>() - vector::uniform(0.5))
            );
            os  << (i ? ",\n" : "") << "    {\"rho\": " << str(rho)
                << ", \"mu\": " << str(mu) << ", \"r\": " << str(r)
                << ", \"Ur\": " << str(Ur) << ", \"dOmega\": " << str(dOmega)
                << ", \"F\": " << str(m->force(rho, mu, r, Ur, dOmega)) << "}";
        }
    }
    os << "\n  ],\n";

    // Magnus coefficient on a grid
    os << "  \"Comega\": [\n";
    {
        bool first = true;
        for (const scalar g : {0.01, 0.1, 0.2249, 0.225, 0.2251, 0.5, 1.0, 3.0})
        {
            for (const scalar Re : {0.1, 1.0, 10.0, 100.0, 1000.0})
            {
                os  << (first ? "" : ",\n") << "    {\"gammaOmega\": "
                    << str(g) << ", \"Re\": " << str(Re) << ", \"Comega\": "
                    << str(liftModels::magnus::Comega(g, Re)) << "}";
                first = false;
            }
        }
    }
    os << "\n  ],\n";

    // Torque coefficient over Table 1 and its range boundaries
    os << "  \"Cl\": [\n";
    {
        bool first = true;
        for
        (
            const scalar Re
          : {1e-3, 1.0, 5.999999, 6.0, 10.0, 19.99999, 20.0, 35.0, 49.99999,
             50.0, 1e3, 4e4, 1e5}
        )
        {
            os  << (first ? "" : ",\n") << "    {\"ReOmega\": " << str(Re)
                << ", \"Cl\": " << str(torqueModels::dennis::Cl(Re)) << "}";
            first = false;
        }
    }
    os << "\n  ],\n";

    // Torque at random inputs
    os << "  \"torque\": [\n";
    {
        autoPtr<torqueModel> m(torqueModel::New(makeDict("type dennis;")));
        for (label i = 0; i < 200; ++i)
        {
            const scalar rho = pow(10, rnd.position<scalar>(-2, 0.5));
            const scalar mu = pow(10, rnd.position<scalar>(-5.5, -4.5));
            const scalar r = pow(10, rnd.position<scalar>(-6, -2.5));
            const vector dOmega
            (
                pow(10, rnd.position<scalar>(0, 7))
               *(rnd.sample01<vector>() - vector::uniform(0.5))
            );
            const scalar I = 0.4*(4.0/3.0*pi*pow3(r)*2650)*sqr(r);
            os  << (i ? ",\n" : "") << "    {\"rho\": " << str(rho)
                << ", \"mu\": " << str(mu) << ", \"r\": " << str(r)
                << ", \"dOmega\": " << str(dOmega)
                << ", \"l\": " << str(m->torque(rho, mu, r, dOmega))
                << ", \"I\": " << str(I)
                << ", \"rate\": "
                << str(m->relaxationRate(rho, mu, r, mag(dOmega), I)) << "}";
        }
    }
    os << "\n  ]\n";

    os << "}\n";
}


// * * * * * * * * * * * * * * * * Benchmark * * * * * * * * * * * * * * * * //

template<class Function>
static void timeIt
(
    bool& first,
    const label N,
    const std::string& name,
    const Function& f
)
{
    scalar sum = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (label k = 0; k < N; ++k)
    {
        sum += f(k & 1023);
    }
    const auto t1 = std::chrono::steady_clock::now();
    const scalar ns =
        std::chrono::duration<scalar, std::nano>(t1 - t0).count()/N;
    std::cout
        << (first ? "" : ", ") << "\"" << name << "_ns\": " << str(ns)
        << ", \"" << name << "_sum\": " << str(sum);
    first = false;
}


static void benchmark(const label N)
{
    // Inputs spread over the cylinder case's range, evaluated through the
    // base-class (virtual) interface as the cloud will
    const scalar rho = 0.0335*4, mu = 1.5e-5, c = 320, rhop = 2650;
    List<scalar> U(1024), r(1024);
    List<vector> Ur(1024), dOmega(1024);
    Random rnd(5);
    forAll(U, i)
    {
        U[i] = pow(10, rnd.position<scalar>(-2, 2.8));
        r[i] = pow(10, rnd.position<scalar>(-6.3, -5));
        Ur[i] = U[i]*(rnd.sample01<vector>() - vector::uniform(0.5));
        dOmega[i] = 1e5*(rnd.sample01<vector>() - vector::uniform(0.5));
    }

    std::cout << "{";
    bool first = true;

    for (const word t : {"henderson", "stokes", "schillerNaumann"})
    {
        autoPtr<dragModel> m(dragModel::New(makeDict("type " + t + ";")));
        const dragModel& dm = m();
        timeIt
        (
            first, N, t + "_relaxationRate",
            [&](const label i)
            {
                return dm.relaxationRate(U[i], r[i], rhop, rho, mu, c);
            }
        );
    }
    {
        autoPtr<liftModel> m(liftModel::New(makeDict("type magnus;")));
        const liftModel& lm = m();
        timeIt
        (
            first, N, "magnus_force",
            [&](const label i)
            {
                return lm.force(rho, mu, r[i], Ur[i], dOmega[i]).x();
            }
        );
    }
    {
        autoPtr<torqueModel> m(torqueModel::New(makeDict("type dennis;")));
        const torqueModel& tm = m();
        timeIt
        (
            first, N, "dennis_coeff",
            [&](const label i)
            {
                return tm.coeff(rho, mu, r[i], mag(dOmega[i]));
            }
        );
    }
    std::cout << "}" << std::endl;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption("output", "file", "Write model values as JSON");
    argList::addOption("drag", "dict", "Construct a drag model from text");
    argList::addOption("lift", "dict", "Construct a lift model from text");
    argList::addOption("torque", "dict", "Construct a torque model from text");
    argList::addOption("benchmark", "N", "Time N calls of each model (JSON)");

    argList args(argc, argv, false, true);

    if (args.found("benchmark"))
    {
        benchmark(args.opt<label>("benchmark"));
        return 0;
    }
    if (args.found("drag"))
    {
        autoPtr<dragModel> m(dragModel::New(makeDict(args.opt("drag"))));
        Info<< "constructed dragModel " << m->type()
            << ": Cd(100, 0.5) = " << m->Cd(100, 0.5) << nl;
        return 0;
    }
    if (args.found("lift"))
    {
        autoPtr<liftModel> m(liftModel::New(makeDict(args.opt("lift"))));
        Info<< "constructed liftModel " << m->type() << nl;
        return 0;
    }
    if (args.found("torque"))
    {
        autoPtr<torqueModel> m(torqueModel::New(makeDict(args.opt("torque"))));
        Info<< "constructed torqueModel " << m->type() << nl;
        return 0;
    }

    selfChecks();

    if (args.found("output"))
    {
        writeJson(args.opt<fileName>("output"));
        Info<< "wrote " << args.opt<fileName>("output") << nl;
    }

    if (nFail)
    {
        Info<< nFail << " check(s) FAILED" << nl;
        // Debian's v1912 ~argList() ends the process with status 0
        UPstream::exit(1);
    }

    Info<< "all checks passed" << nl;
    return 0;
}


// ************************************************************************* //
