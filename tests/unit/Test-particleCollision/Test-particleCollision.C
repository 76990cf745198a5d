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
    Test-particleCollision

Description
    Unit test of roughSphereCollision (librigidParticle, eqs. 13-15).

    Without options: self-checks on random pairs of unequal spheres, exit
    code 1 on any failure:
    - linear momentum conserved to round-off;
    - angular momentum about the contact point (and about the origin)
      conserved to round-off;
    - post-collision contact velocity = eq. (15);
    - energy change equal to the analytic value, never positive;
    - elastic smooth (a_pn = 1, a_pt = 1) and elastic perfectly rough
      (a_pn = 1, a_pt = -1) spheres conserve energy;
    - receding pairs are left unchanged;
    - sampleContactNormal: g.n < 0 and <cos theta> = 2/3.

    -pairs file.json: write random unequal pairs before/after (for the
    independent Python reference, tests/test_particle_collision.py).

    -sample N: Monte Carlo average over N collisions of identical spheres
    drawn from Maxwellian translational (T_tr = 1) and rotational
    (-Trot, default 1) distributions, collision-weighted (pairs with
    probability ~ |g|, normals ~ |g.n|): prints JSON of the mean
    translational and rotational energy changes per collision and their
    standard errors (m = 1, d = 1, I = q m d^2/4, -q default 0.4).
    Coefficients from -dict 'apn ..; apt ..;'; -seed for the random stream.

    -dict 'text' alone: construct the kernel from a dictionary (bad input
    must stop with a FatalIOError naming the entry).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IStringStream.H"
#include "Random.H"
#include "mathematicalConstants.H"
#include "roughSphereCollision.H"

#include <fstream>
#include <iomanip>
#include <sstream>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

static label nFail = 0;

static void check(const bool ok, const std::string& what)
{
    if (!ok)
    {
        Info<< "    FAIL: " << what.c_str() << nl;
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


static vector gaussVector(Random& rnd)
{
    const scalar x = rnd.GaussNormal<scalar>();
    const scalar y = rnd.GaussNormal<scalar>();
    const scalar z = rnd.GaussNormal<scalar>();
    return vector(x, y, z);
}


static vector unitVector(Random& rnd)
{
    vector v(gaussVector(rnd));
    return v/mag(v);
}


//- One random pair of unequal spheres
struct spherePair
{
    scalar mi, ri, Ii, mj, rj, Ij;
    vector vi, wi, vj, wj, n;
};


static spherePair randomPair(Random& rnd)
{
    spherePair p;
    p.ri = pow(10, rnd.position<scalar>(-6, -4));
    p.rj = p.ri*pow(10, rnd.position<scalar>(-1, 1));
    const scalar rhoi = rnd.position<scalar>(1000, 8000);
    const scalar rhoj = rnd.position<scalar>(1000, 8000);
    p.mi = 4.0/3.0*constant::mathematical::pi*pow3(p.ri)*rhoi;
    p.mj = 4.0/3.0*constant::mathematical::pi*pow3(p.rj)*rhoj;
    // Moments of inertia of homogeneous to hollow-ish spheres
    p.Ii = rnd.position<scalar>(0.3, 0.67)*p.mi*sqr(p.ri);
    p.Ij = rnd.position<scalar>(0.3, 0.67)*p.mj*sqr(p.rj);

    const scalar U = pow(10, rnd.position<scalar>(-1, 2.5));
    p.vi = U*gaussVector(rnd);
    p.vj = U*gaussVector(rnd);
    p.wi = (U/p.ri)*gaussVector(rnd);
    p.wj = (U/p.rj)*gaussVector(rnd);

    // An approaching normal
    p.n = unitVector(rnd);
    if (((p.vj - p.vi) & p.n) > 0)
    {
        p.n = -p.n;
    }
    return p;
}


static scalar kineticEnergy(const spherePair& p)
{
    return
        0.5*(p.mi*magSqr(p.vi) + p.mj*magSqr(p.vj)
      + p.Ii*magSqr(p.wi) + p.Ij*magSqr(p.wj));
}


// * * * * * * * * * * * * * * * * Self-checks * * * * * * * * * * * * * * * //

static void selfChecks()
{
    Random rnd(4321);

    const scalar cases[][2] =
    {
        {0.5, 0.9}, {1, 1}, {1, -1}, {0, 0}, {0.8, -0.3}, {0.3, 0.5},
        {1, 0}, {0, -1}
    };

    for (const auto& c : cases)
    {
        const roughSphereCollision coll(c[0], c[1]);
        Info<< "apn " << c[0] << " apt " << c[1] << ": 10000 random pairs"
            << nl;

        scalar maxP = 0, maxL = 0, maxLo = 0, maxU = 0, maxE = 0;
        scalar maxGain = -GREAT;

        for (label i = 0; i < 10000; ++i)
        {
            const spherePair p0(randomPair(rnd));
            spherePair p(p0);

            const scalar dEanalytic = coll.energyChange
            (
                p.mi, p.ri, p.Ii, p.vi, p.wi, p.mj, p.rj, p.Ij, p.vj, p.wj, p.n
            );
            const vector U0
            (
                roughSphereCollision::contactVelocity
                (
                    p.ri, p.vi, p.wi, p.rj, p.vj, p.wj, p.n
                )
            );

            const bool hit = coll.collide
            (
                p.mi, p.ri, p.Ii, p.vi, p.wi, p.mj, p.rj, p.Ij, p.vj, p.wj, p.n
            );
            check(hit, "approaching pair collides");

            // Contact point at the origin: centres at -ri n and +rj n
            const vector xi(-p.ri*p.n), xj(p.rj*p.n);
            const vector shift(1.3, -0.7, 2.1);   // an arbitrary other origin

            const vector P0(p0.mi*p0.vi + p0.mj*p0.vj);
            const vector P1(p.mi*p.vi + p.mj*p.vj);
            const vector L0
            (
                p0.mi*(xi ^ p0.vi) + p0.mj*(xj ^ p0.vj)
              + p0.Ii*p0.wi + p0.Ij*p0.wj
            );
            const vector L1
            (
                p.mi*(xi ^ p.vi) + p.mj*(xj ^ p.vj) + p.Ii*p.wi + p.Ij*p.wj
            );
            const vector Lo0
            (
                p0.mi*((xi + shift) ^ p0.vi) + p0.mj*((xj + shift) ^ p0.vj)
              + p0.Ii*p0.wi + p0.Ij*p0.wj
            );
            const vector Lo1
            (
                p.mi*((xi + shift) ^ p.vi) + p.mj*((xj + shift) ^ p.vj)
              + p.Ii*p.wi + p.Ij*p.wj
            );

            const scalar pScale = p0.mi*mag(p0.vi) + p0.mj*mag(p0.vj);
            const scalar lScale =
                p0.mi*p0.ri*mag(p0.vi) + p0.mj*p0.rj*mag(p0.vj)
              + p0.Ii*mag(p0.wi) + p0.Ij*mag(p0.wj);
            const scalar loScale = lScale + mag(shift)*pScale;

            maxP = max(maxP, mag(P1 - P0)/pScale);
            maxL = max(maxL, mag(L1 - L0)/lScale);
            maxLo = max(maxLo, mag(Lo1 - Lo0)/loScale);

            // eq. (15)
            const vector U1
            (
                roughSphereCollision::contactVelocity
                (
                    p.ri, p.vi, p.wi, p.rj, p.vj, p.wj, p.n
                )
            );
            const vector Un0((U0 & p.n)*p.n);
            const vector expected(-c[0]*Un0 + c[1]*(U0 - Un0));
            maxU = max(maxU, mag(U1 - expected)/mag(U0));

            const scalar E0 = kineticEnergy(p0);
            const scalar dE = kineticEnergy(p) - E0;
            maxE = max(maxE, mag(dE - dEanalytic)/E0);
            maxGain = max(maxGain, dE/E0);

            // Receding pair: nothing changes
            spherePair q(p0);
            q.n = -q.n;
            const bool hitBack = coll.collide
            (
                q.mi, q.ri, q.Ii, q.vi, q.wi, q.mj, q.rj, q.Ij, q.vj, q.wj, q.n
            );
            check
            (
                !hitBack && q.vi == p0.vi && q.wi == p0.wi && q.vj == p0.vj
             && q.wj == p0.wj,
                "receding pair unchanged"
            );
        }

        Info<< "    max relative error: momentum " << maxP
            << ", angular momentum (contact point) " << maxL
            << ", (other origin) " << maxLo
            << ", eq. 15 " << maxU << ", energy " << maxE
            << "; max dE/E " << maxGain << nl;

        check(maxP < 1e-13, "linear momentum to round-off");
        check(maxL < 1e-13, "angular momentum about the contact point");
        check(maxLo < 1e-13, "angular momentum about another origin");
        check(maxU < 1e-12, "eq. (15)");
        check(maxE < 1e-12, "energy change = analytic value");
        check(maxGain < 1e-13, "no energy gain");

        if (c[0] == 1 && mag(c[1]) == 1)
        {
            check(maxE < 1e-12 && maxGain > -1e-12, "elastic: energy kept");
        }
    }

    Info<< "Dictionary construction and defaults" << nl;
    {
        const roughSphereCollision d(dictionary::null);
        check(d.apn() == 0.5 && d.apt() == 0.9, "defaults 0.5, 0.9");
        check(d.beta() == -0.9, "beta = -a_pt");
        const roughSphereCollision e(makeDict("apn 0.7; apt -0.2;"));
        check(e.apn() == 0.7 && e.apt() == -0.2, "entries apn, apt read");
        check
        (
            mag(roughSphereCollision::crossSection(1, 2)
          - 9*constant::mathematical::pi) < 1e-14,
            "cross-section pi (r_i + r_j)^2"
        );
    }

    Info<< "sampleContactNormal" << nl;
    {
        scalar sumCos = 0;
        label bad = 0;
        const label N = 200000;
        for (label i = 0; i < N; ++i)
        {
            const vector g(gaussVector(rnd));
            const vector n
            (
                roughSphereCollision::sampleContactNormal
                (
                    g, rnd.sample01<scalar>(), rnd.sample01<scalar>()
                )
            );
            if ((g & n) >= 0 || mag(mag(n) - 1) > 1e-12)
            {
                ++bad;
            }
            sumCos += -(g & n)/mag(g);
        }
        const scalar meanCos = sumCos/N;
        Info<< "    <cos theta> = " << meanCos << " (2/3)" << nl;
        check(bad == 0, "g.n < 0 and |n| = 1");
        check(mag(meanCos - 2.0/3.0) < 4*0.236/Foam::sqrt(scalar(N)), "<cos> = 2/3");
    }
}


// * * * * * * * * * * * * * * * * JSON output * * * * * * * * * * * * * * * //

static void writePairs(const fileName& file)
{
    Random rnd(987);
    std::ofstream os(file.c_str());
    os << "[\n";

    const scalar cases[][2] = {{0.5, 0.9}, {1, 1}, {1, -1}, {0.2, -0.6}};
    bool first = true;
    for (const auto& c : cases)
    {
        const roughSphereCollision coll(c[0], c[1]);
        for (label i = 0; i < 50; ++i)
        {
            const spherePair p0(randomPair(rnd));
            spherePair p(p0);
            coll.collide
            (
                p.mi, p.ri, p.Ii, p.vi, p.wi, p.mj, p.rj, p.Ij, p.vj, p.wj, p.n
            );
            const scalar dE = coll.energyChange
            (
                p0.mi, p0.ri, p0.Ii, p0.vi, p0.wi,
                p0.mj, p0.rj, p0.Ij, p0.vj, p0.wj, p0.n
            );
            os  << (first ? "" : ",\n")
                << "  {\"apn\": " << str(c[0]) << ", \"apt\": " << str(c[1])
                << ", \"mi\": " << str(p.mi) << ", \"ri\": " << str(p.ri)
                << ", \"Ii\": " << str(p.Ii) << ", \"mj\": " << str(p.mj)
                << ", \"rj\": " << str(p.rj) << ", \"Ij\": " << str(p.Ij)
                << ", \"n\": " << str(p.n)
                << ", \"vi0\": " << str(p0.vi) << ", \"wi0\": " << str(p0.wi)
                << ", \"vj0\": " << str(p0.vj) << ", \"wj0\": " << str(p0.wj)
                << ", \"vi1\": " << str(p.vi) << ", \"wi1\": " << str(p.wi)
                << ", \"vj1\": " << str(p.vj) << ", \"wj1\": " << str(p.wj)
                << ", \"dE\": " << str(dE) << "}";
            first = false;
        }
    }
    os << "\n]\n";
}


// * * * * * * * * * * * * * * * * Monte Carlo * * * * * * * * * * * * * * * //

static void sample
(
    const roughSphereCollision& coll,
    const label N,
    const scalar Trot,
    const scalar q,
    const label seed
)
{
    // Identical spheres, m = 1, d = 1, T_tr = 1
    const scalar m = 1, r = 0.5, I = q*m*r*r, Ttr = 1;
    const scalar sg = Foam::sqrt(2*Ttr/m);        // relative velocity, per component
    const scalar sV = Foam::sqrt(Ttr/(2*m));      // centre-of-mass velocity
    const scalar sW = Foam::sqrt(Trot/I);         // angular velocity

    Random rnd(seed);

    scalar sumTr = 0, sumTr2 = 0, sumRot = 0, sumRot2 = 0;
    scalar maxEerr = 0;
    label nCollide = 0;

    for (label k = 0; k < N; ++k)
    {
        // Relative speed with density ~ g^3 exp(-g^2/(2 sg^2)): the
        // Maxwellian weighted by |g|; g^2/(2 sg^2) ~ Gamma(2, 1)
        const scalar u1 = 1 - rnd.sample01<scalar>();
        const scalar u2 = 1 - rnd.sample01<scalar>();
        const scalar magG = sg*Foam::sqrt(-2*Foam::log(u1*u2));
        const vector g(magG*unitVector(rnd));
        const vector V(sV*gaussVector(rnd));

        vector vi(V - 0.5*g), vj(V + 0.5*g);
        vector wi(sW*gaussVector(rnd)), wj(sW*gaussVector(rnd));

        const vector n
        (
            roughSphereCollision::sampleContactNormal
            (
                g, rnd.sample01<scalar>(), rnd.sample01<scalar>()
            )
        );

        const scalar Etr0 = 0.5*m*(magSqr(vi) + magSqr(vj));
        const scalar Erot0 = 0.5*I*(magSqr(wi) + magSqr(wj));
        const scalar dEan =
            coll.energyChange(m, r, I, vi, wi, m, r, I, vj, wj, n);

        if (coll.collide(m, r, I, vi, wi, m, r, I, vj, wj, n))
        {
            ++nCollide;
        }

        const scalar dTr = 0.5*m*(magSqr(vi) + magSqr(vj)) - Etr0;
        const scalar dRot = 0.5*I*(magSqr(wi) + magSqr(wj)) - Erot0;

        maxEerr = max(maxEerr, mag(dTr + dRot - dEan)/(Etr0 + Erot0));

        sumTr += dTr;
        sumTr2 += sqr(dTr);
        sumRot += dRot;
        sumRot2 += sqr(dRot);
    }

    const scalar meanTr = sumTr/N, meanRot = sumRot/N;
    const scalar seTr = Foam::sqrt(max(sumTr2/N - sqr(meanTr), 0)/(N - 1));
    const scalar seRot = Foam::sqrt(max(sumRot2/N - sqr(meanRot), 0)/(N - 1));

    std::cout
        << "{\"apn\": " << str(coll.apn()) << ", \"apt\": " << str(coll.apt())
        << ", \"q\": " << str(q) << ", \"m\": " << str(m)
        << ", \"d\": " << str(2*r) << ", \"T_tr\": " << str(Ttr)
        << ", \"T_rot\": " << str(Trot) << ", \"N\": " << N
        << ", \"collided\": " << nCollide
        << ", \"dE_tr\": " << str(meanTr) << ", \"dE_tr_se\": " << str(seTr)
        << ", \"dE_rot\": " << str(meanRot) << ", \"dE_rot_se\": "
        << str(seRot) << ", \"max_energy_error\": " << str(maxEerr) << "}"
        << std::endl;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption("pairs", "file", "Write random pairs as JSON");
    argList::addOption("sample", "N", "Monte Carlo energy changes (JSON)");
    argList::addOption("dict", "text", "Kernel coefficients (apn, apt)");
    argList::addOption("Trot", "value", "Rotational temperature (T_tr = 1)");
    argList::addOption("q", "value", "I/(m r^2) for -sample (default 0.4)");
    argList::addOption("seed", "label", "Random seed for -sample");

    argList args(argc, argv, false, true);

    const dictionary dict
    (
        args.found("dict") ? makeDict(args.opt("dict")) : dictionary()
    );

    if (args.found("sample"))
    {
        const roughSphereCollision coll(dict);
        sample
        (
            coll,
            args.opt<label>("sample"),
            args.opt<scalar>("Trot", 1),
            args.opt<scalar>("q", 0.4),
            args.opt<label>("seed", 1)
        );
        return 0;
    }

    if (args.found("dict"))
    {
        const roughSphereCollision coll(dict);
        Info<< "constructed roughSphereCollision: apn " << coll.apn()
            << " apt " << coll.apt() << nl;
        return 0;
    }

    selfChecks();

    if (args.found("pairs"))
    {
        writePairs(args.opt<fileName>("pairs"));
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
