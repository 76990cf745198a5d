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
    Test-fastRates

Description
    Unit test of the prepared (slip-independent parts computed once per
    particle and gas state) rates of libparticleForces against the models'
    direct formulas, which tests/test_particle_forces.py checks against an
    independent implementation:
    - every drag model: preparedRelaxationRate(U, prepare(r, rhop, rho, mu,
      c)) against relaxationRate(U, r, rhop, rho, mu, c) on a grid of
      Re 1e-3..1e5 (61 decades' points) and M 0..6 (step 0.025, with 1 and
      1.75 exactly) in four gas states, and at zero slip;
    - every lift model: preparedAcceleration against force/m at random
      inputs and on a grid of the spin ratio (across 2 gamma = 0.45) and Re;
    - every torque model: preparedRelaxationRate against relaxationRate on
      Re_pw 1e-3..1e5 (across Table 1's rows) and at random inputs.

    Writes JSON to stdout: per model the largest relative difference, where
    it is, and the number of points; the exit code is 1 if any exceeds
    -tol (default 1e-6).

    -sample file.json: also write henderson's prepared relaxation rate on
    a coarser (Re, M) grid with its inputs, for the comparison with the
    independent Python correlations (tests/test_fast_rates.py).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IStringStream.H"
#include "Random.H"
#include "mathematicalConstants.H"
#include "dragModel.H"
#include "liftModel.H"
#include "torqueModel.H"

#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

using namespace Foam;
using constant::mathematical::pi;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

static dictionary makeDict(const std::string& text)
{
    IStringStream is(text);
    return dictionary(is);
}


static std::string str(const scalar x)
{
    std::ostringstream os;
    os << std::setprecision(17) << x;
    return os.str();
}


//- Largest relative difference and where
struct worst
{
    scalar err = 0;
    std::string where = "\"none\"";
    label n = 0;

    void add(const scalar a, const scalar b, const std::string& at)
    {
        ++n;
        const scalar scale = max(mag(a), mag(b));
        const scalar e =
            (a == b) ? 0 : (scale > 0 ? mag(a - b)/scale : GREAT);
        if (!(e <= err))
        {
            err = std::isfinite(e) ? e : GREAT;
            where = at;
        }
    }
};


static void write
(
    bool& first,
    const std::string& name,
    const worst& w
)
{
    std::cout
        << (first ? "" : ",\n") << "  \"" << name << "\": {\"maxRelDiff\": "
        << str(w.err) << ", \"n\": " << w.n << ", \"at\": " << w.where << "}";
    first = false;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption("tol", "value", "Largest relative difference allowed");
    argList::addOption("sample", "file", "Write henderson's prepared rates");

    argList args(argc, argv, false, true);
    const scalar tol = args.getOrDefault<scalar>("tol", 1e-6);

    // Gas states (rho, mu, c): the cylinder case's free stream, behind the
    // normal shock, near the wall, and a dense cold gas
    const scalar gases[4][3] =
    {
        {0.03351, 5.755e-6, 188.8},
        {0.1327, 1.62e-5, 396.0},
        {0.2, 1.85e-5, 347.0},
        {1.2, 1.8e-5, 340.0}
    };
    const scalar rhop = 2650;

    if (args.found("sample"))
    {
        autoPtr<dragModel> m(dragModel::New(makeDict("type henderson;")));
        std::ofstream os(args.opt("sample"));
        os << "[\n";
        bool firstPt = true;
        for (const auto& g : gases)
        {
            const scalar rho = g[0], mu = g[1], c = g[2];
            for (label i = 0; i <= 32; ++i)
            {
                const scalar Re = pow(10, -3 + 8.0*i/32);
                for (label j = 0; j < 48; ++j)
                {
                    // M 0.125..6 and 1, 1.75 exactly among them
                    const scalar M = 0.125*(j + 1);
                    const scalar U = M*c;
                    const scalar r = Re*mu/(2*rho*U);
                    dragModel::prepared pd;
                    m->prepare(r, rhop, rho, mu, c, pd);
                    os  << (firstPt ? "" : ",\n") << "  {\"rho\": " << str(rho)
                        << ", \"mu\": " << str(mu) << ", \"c\": " << str(c)
                        << ", \"r\": " << str(r) << ", \"rhop\": "
                        << str(rhop) << ", \"U\": " << str(U)
                        << ", \"rate\": "
                        << str(m->preparedRelaxationRate(U, pd)) << "}";
                    firstPt = false;
                }
            }
        }
        os << "\n]\n";
    }

    std::cout << "{\n";
    bool first = true;
    scalar largest = 0;

    for
    (
        const word t
      : {"henderson", "stokes", "schillerNaumann", "none"}
    )
    {
        autoPtr<dragModel> m(dragModel::New(makeDict("type " + t + ";")));
        worst w;
        for (const auto& g : gases)
        {
            const scalar rho = g[0], mu = g[1], c = g[2];

            // Zero slip (the floored Knudsen limit) at several radii
            for (const scalar r : {1e-7, 0.5e-6, 5e-6, 5e-5})
            {
                dragModel::prepared pd;
                m->prepare(r, rhop, rho, mu, c, pd);
                w.add
                (
                    m->preparedRelaxationRate(0, pd),
                    m->relaxationRate(0, r, rhop, rho, mu, c),
                    "{\"U\": 0, \"r\": " + str(r) + "}"
                );
            }

            // (Re, M) grid: U = M c, r = Re mu/(2 rho U)
            for (label i = 0; i <= 480; ++i)
            {
                const scalar Re = pow(10, -3 + 8.0*i/480);
                for (label j = 1; j <= 242; ++j)
                {
                    const scalar M =
                        j == 241 ? 1.0 : (j == 242 ? 1.75 : 0.025*j);
                    const scalar U = M*c;
                    const scalar r = Re*mu/(2*rho*U);
                    dragModel::prepared pd;
                    m->prepare(r, rhop, rho, mu, c, pd);
                    w.add
                    (
                        m->preparedRelaxationRate(U, pd),
                        m->relaxationRate(U, r, rhop, rho, mu, c),
                        "{\"Re\": " + str(Re) + ", \"M\": " + str(M)
                      + ", \"rho\": " + str(rho) + "}"
                    );
                }
            }
        }
        write(first, "drag_" + t, w);
        largest = max(largest, w.err);
    }

    Random rnd(4321);

    for (const word t : {"magnus", "none"})
    {
        autoPtr<liftModel> m(liftModel::New(makeDict("type " + t + ";")));
        worst w;

        auto compare = [&]
        (
            const scalar rho,
            const scalar mu,
            const scalar r,
            const vector& Ur,
            const vector& dOmega,
            const std::string& at
        )
        {
            const scalar mass = rhop*pi*4.0/3.0*r*r*r;
            liftModel::prepared pd;
            m->prepare(r, mass, rho, mu, pd);
            const vector a
            (
                m->preparedAcceleration(Ur, mag(Ur), dOmega, mag(dOmega), pd)
            );
            const vector b(m->force(rho, mu, r, Ur, dOmega)/mass);
            const scalar scale = max(mag(a), mag(b));
            w.add(scale, scale, at);
            for (direction d = 0; d < 3; ++d)
            {
                // components relative to the vector's magnitude
                w.add
                (
                    scale + (a[d] - b[d]), scale, at
                );
            }
        };

        for (label i = 0; i < 2000; ++i)
        {
            const scalar rho = pow(10, rnd.position<scalar>(-2, 0.5));
            const scalar mu = pow(10, rnd.position<scalar>(-5.5, -4.5));
            const scalar r = pow(10, rnd.position<scalar>(-7, -4));
            const vector Ur
            (
                pow(10, rnd.position<scalar>(-3, 3))
               *rnd.sample01<vector>().normalise()
            );
            const vector dOmega
            (
                pow(10, rnd.position<scalar>(0, 9))
               *(rnd.sample01<vector>() - vector::uniform(0.5))
            );
            compare(rho, mu, r, Ur, dOmega, "{\"random\": " + str(i) + "}");
        }

        // Grid of the spin ratio and Re: Ur along x, dOmega along z
        for (const auto& g : gases)
        {
            const scalar rho = g[0], mu = g[1];
            for (label i = 0; i <= 160; ++i)
            {
                const scalar Re = pow(10, -3 + 8.0*i/160);
                for (label j = 0; j <= 100; ++j)
                {
                    const scalar gammaOmega =
                        j == 100 ? 0.225 : pow(10, -2 + 4.0*j/99);
                    const scalar r = 5e-6;
                    const scalar U = Re*mu/(2*rho*r);
                    compare
                    (
                        rho, mu, r, vector(U, 0, 0),
                        vector(0.3, -0.4, 0.866)*gammaOmega*U/r,
                        "{\"Re\": " + str(Re) + ", \"gammaOmega\": "
                      + str(gammaOmega) + "}"
                    );
                }
            }
        }
        write(first, "lift_" + t, w);
        largest = max(largest, w.err);
    }

    for (const word t : {"dennis", "none"})
    {
        autoPtr<torqueModel> m(torqueModel::New(makeDict("type " + t + ";")));
        worst w;

        auto compare = [&]
        (
            const scalar rho,
            const scalar mu,
            const scalar r,
            const scalar magOmegar,
            const std::string& at
        )
        {
            const scalar I = 0.4*(4.0/3.0*pi*pow3(r)*rhop)*sqr(r);
            torqueModel::prepared pd;
            m->prepare(r, I, rho, mu, pd);
            w.add
            (
                m->preparedRelaxationRate(magOmegar, pd),
                m->relaxationRate(rho, mu, r, magOmegar, I),
                at
            );
        };

        for (const auto& g : gases)
        {
            const scalar rho = g[0], mu = g[1];
            for (const scalar r : {0.5e-6, 5e-6, 5e-5})
            {
                compare(rho, mu, r, 0, "{\"Omega\": 0}");
                for (label i = 0; i <= 800; ++i)
                {
                    const scalar ReOmega = pow(10, -3 + 8.0*i/800);
                    compare
                    (
                        rho, mu, r, ReOmega*mu/(rho*sqr(r)),
                        "{\"ReOmega\": " + str(ReOmega) + "}"
                    );
                }
            }
        }
        for (label i = 0; i < 2000; ++i)
        {
            compare
            (
                pow(10, rnd.position<scalar>(-2, 0.5)),
                pow(10, rnd.position<scalar>(-5.5, -4.5)),
                pow(10, rnd.position<scalar>(-7, -2.5)),
                pow(10, rnd.position<scalar>(-2, 9)),
                "{\"random\": " + str(i) + "}"
            );
        }
        write(first, "torque_" + t, w);
        largest = max(largest, w.err);
    }

    std::cout << ",\n  \"tol\": " << str(tol) << ",\n  \"largest\": "
        << str(largest) << "\n}" << std::endl;

    return largest <= tol ? 0 : 1;
}


// ************************************************************************* //
