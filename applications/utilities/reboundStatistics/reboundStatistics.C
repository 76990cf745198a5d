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
    reboundStatistics

Group
    grpPostProcessingUtilities

Description
    Monte Carlo statistics of particles rebounding from a flat wall (paper
    sections 2-3, Figs. 4, 5 and 7): for each impact angle alpha1 and each
    shape of a population, N rebounds of particles with random, uniformly
    distributed orientation (Foam::uniformRandomOrientation) and shape
    ratios drawn from the population, all with the same impact speed
    |V_p^-| and angular velocity Omega_p^-, through the multi-contact model
    Foam::NonSphericalRebound.

    Impact frame (doc/model-readings.md sect. 6, Fig. 6): Y the wall normal (into the
    gas), X the incident velocity's forward tangential direction (for
    alpha1 = 90 deg the fixed X axis), Z = X x Y;
    V_p^- = |V_p^-| (cos alpha1, -sin alpha1, 0).  Rebound angles:
    alpha2 = atan2(v, u) in [0, pi] (in the plane of impact, from the wall
    on the forward side), beta2 = asin(w/|V_p^+|) in [-pi/2, pi/2].

    Output in postProcessing/reboundStatistics/ of the case:
    - summary.csv, one row per angle and shape and 'mixture' rows: columns
      alpha1_deg,shape,speed_m_s,N,mean_V,mean_v,mean_u,mode_V,mode_v,
      mode_u,mean_contacts,se_V,se_v,se_u,mean_w,mean_energy_ratio,
      mean_spin,n_unseparated,n_unconverged
      (ratios to |V_p^-|: V = |V_p^+|, v normal, u tangential in the plane
      of impact; mode = vertex of the parabola through the fullest bin of
      width binWidth and its neighbours (nan beyond +-1.2); se =
      standard error of the mean; energy ratio = kinetic energy after over
      before, rotation included; spin = |Omega_p^+| a/|V_p^-|).
    - contacts.csv: alpha1_deg,shape,contacts,fraction.
    - indicatrix2D_<alpha1>.csv: shape,alpha2_deg,F with
      F_i = sum_j N_ij/(N dalpha2) on the 1 deg grid (bin centres, rad^-1).
    - indicatrix3D_<alpha1>.csv: shape,alpha2_deg,beta2_deg,I with
      I_ij = N_ij/(N dalpha2 dbeta2 cos beta2_j) (doc/model-readings.md sect. 6, reading of the
      cosine's index; doc/derivations.md sect. 6).
    Mixture rows combine the shapes' results with the population's
    fractions (the same as drawing the shape per trial, with N trials per
    shape), so every shape has its own N rebounds per angle.

    Random streams: the trials of every (angle, shape) are cut into blocks
    of blockSize trials; block b draws from its own Foam::Random seeded by
    a hash of (seed, angle index, shape index, b).  Blocks are shared out
    to the worker threads and reduced in block order, so the results
    depend on the seed and blockSize only, never on the number of threads.

    -single: one rebound of one given particle, printed as one JSON line
    (post-rebound U, omega and orientation, contacts, convergence,
    separation, energies).

Usage
    \b reboundStatistics [OPTION]

    Options:
      - \par -dict \<file\>
        The dictionary (default system/reboundStatisticsDict)
      - \par -threads \<N\>
        Worker threads (default: the dictionary's nThreads, 0 = all cores)
      - \par -nTrials \<N\>
        Override nTrials
      - \par -seed \<N\>
        Override seed
      - \par -single
        One rebound: -shape, -halfAxes, -cut, -orientation '(w (x y z))',
        -U, -omega, -normal (world frame, defaults U (0 -100 0), omega 0,
        normal (0 1 0), orientation identity, shape sphere, halfAxes
        (5e-6 5e-6 5e-6)); coefficients from the dictionary's 'rebound'
        if it exists

    Dictionary (a copy is in this folder, reboundStatisticsDict):
    \verbatim
    speed           100;            // |V_p^-| [m/s]
    omega           (0 0 0);        // Omega_p^- [rad/s], impact frame
    alpha1          (15 30 45 60 70 80 90);    // impact angles [deg]
    nTrials         100000;         // rebounds per angle and shape
    seed            1;
    density         2650;           // [kg/m^3], energies only
    blockSize       16384;          // trials per random stream
    nThreads        0;              // 0: all hardware threads
    binWidth        0.01;           // of the velocity-ratio histograms
    indicatrix3D    true;           // write indicatrix3D_<alpha1>.csv
    population { ... }              // Foam::particleShapePopulation
    rebound { ... }                 // Foam::NonSphericalRebound
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IFstream.H"
#include "scalarList.H"
#include "OSspecific.H"
#include "mathematicalConstants.H"
#include "particleShapePopulation.H"
#include "randomOrientation.H"
#include "NonSphericalRebound.H"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <thread>
#include <vector>

using namespace Foam;
using constant::mathematical::pi;

// * * * * * * * * * * * * * * * Local Types * * * * * * * * * * * * * * * //

//- Sums of one block (reduced in block order: thread-count independent)
struct blockSums
{
    scalar V = 0, v = 0, u = 0, w = 0;
    scalar V2 = 0, v2 = 0, u2 = 0;
    scalar energyRatio = 0, spin = 0, contacts = 0;
    label n = 0, nUnseparated = 0, nUnconverged = 0;

    void operator+=(const blockSums& b)
    {
        V += b.V; v += b.v; u += b.u; w += b.w;
        V2 += b.V2; v2 += b.v2; u2 += b.u2;
        energyRatio += b.energyRatio; spin += b.spin;
        contacts += b.contacts;
        n += b.n; nUnseparated += b.nUnseparated;
        nUnconverged += b.nUnconverged;
    }
};

//- Integer histograms of one (angle, shape) (exact: any order)
struct histograms
{
    static constexpr label nAngleBins = 180;

    std::vector<int64_t> angles;        // [i*nAngleBins + j]: alpha2, beta2
    std::vector<int64_t> contacts;      // [nContacts]
    std::vector<int64_t> V, v, u;       // velocity-ratio bins

    histograms(const label nContactBins, const label nVelocityBins)
    :
        angles(nAngleBins*nAngleBins, 0),
        contacts(nContactBins, 0),
        V(nVelocityBins, 0),
        v(nVelocityBins, 0),
        u(nVelocityBins, 0)
    {}

    void operator+=(const histograms& h)
    {
        auto add = [](std::vector<int64_t>& a, const std::vector<int64_t>& b)
        {
            for (size_t i = 0; i < a.size(); ++i) a[i] += b[i];
        };
        add(angles, h.angles);
        add(contacts, h.contacts);
        add(V, h.V);
        add(v, h.v);
        add(u, h.u);
    }
};


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

//- SplitMix64 finaliser: a well-mixed 64-bit hash
static uint64_t mix64(uint64_t x)
{
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30))*0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27))*0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

//- Seed of one block's random stream
static label blockSeed
(
    const label seed,
    const label angleI,
    const label shapeI,
    const label blockI
)
{
    uint64_t h = mix64(uint64_t(seed));
    h = mix64(h ^ (uint64_t(angleI) << 48) ^ (uint64_t(shapeI) << 40)
        ^ uint64_t(blockI));
    return label(h & 0x7fffffffULL);
}

static std::string fmt(const scalar x)
{
    std::ostringstream os;
    os << std::setprecision(8) << x;
    return os.str();
}

static std::string angleName(const scalar alphaDeg)
{
    return std::string(Foam::name(alphaDeg).c_str());
}

//- Most probable value of a velocity-ratio histogram on [-ratioRange,
//  ratioRange]: the vertex of the parabola through the fullest bin and its
//  two neighbours (resolution: a fraction of binWidth for a smooth law, the
//  bin width at worst). The two end bins also hold the values beyond the
//  range: a mode there is not resolved and is written as nan.
static scalar modeOf
(
    const std::vector<scalar>& weights,
    const scalar binWidth,
    const scalar ratioRange
)
{
    const size_t n = weights.size();
    size_t best = 0;
    for (size_t i = 1; i < n; ++i)
    {
        if (weights[i] > weights[best]) best = i;
    }
    if (best == 0 || best + 1 >= n)
    {
        return std::numeric_limits<scalar>::quiet_NaN();
    }
    const scalar wm = weights[best - 1];
    const scalar w0 = weights[best];
    const scalar wp = weights[best + 1];
    const scalar curvature = wm - 2*w0 + wp;
    const scalar shift =
        curvature < 0 ? max(min(0.5*(wm - wp)/curvature, 0.5), -0.5) : 0;
    return -ratioRange + (best + 0.5 + shift)*binWidth;
}


static void runSingle(const argList& args, const dictionary& dict)
{
    const particleShape shape
    (
        particleShape::shapeTypeNames.get
        (
            args.getOrDefault<word>("shape", "sphere")
        ),
        args.getOrDefault<vector>("halfAxes", vector(5e-6, 5e-6, 5e-6)),
        args.getOrDefault<scalar>("cut", particleShape::defaultCut)
    );
    quaternion q(args.getOrDefault<quaternion>("orientation", quaternion::I));
    vector U(args.getOrDefault<vector>("U", vector(0, -100, 0)));
    vector omega(args.getOrDefault<vector>("omega", Zero));
    const vector n(args.getOrDefault<vector>("normal", vector(0, 1, 0)));
    const scalar rho = dict.getOrDefault<scalar>("density", 2650);

    const NonSphericalRebound model
    (
        dict.subOrEmptyDict("rebound")
    );
    const reboundResult r = model.rebound(shape, rho, U, omega, q, n);

    std::ostringstream os;
    os << std::setprecision(17);
    auto vec = [&os](const vector& x)
    {
        os << '[' << x.x() << ", " << x.y() << ", " << x.z() << ']';
    };
    os << "{\"shape\": \"" << shape.typeName() << "\", \"U\": ";
    vec(U);
    os << ", \"omega\": ";
    vec(omega);
    os << ", \"orientation\": [" << q.w() << ", " << q.v().x() << ", "
       << q.v().y() << ", " << q.v().z() << "]"
       << ", \"contacts\": " << r.nContacts
       << ", \"converged\": " << (r.converged ? "true" : "false")
       << ", \"separated\": " << (r.separated ? "true" : "false")
       << ", \"kineticEnergyBefore\": " << r.kineticEnergyBefore
       << ", \"kineticEnergyAfter\": " << r.kineticEnergyAfter
       << ", \"duration\": " << r.duration << "}";
    std::cout << os.str() << std::endl;
}


// * * * * * * * * * * * * * * * * * * Main * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Monte Carlo statistics of non-spherical particles rebounding"
        " from a flat wall (or -single: one rebound as JSON)"
    );
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption("dict", "file", "default system/reboundStatisticsDict");
    argList::addOption("threads", "N", "worker threads (0: all cores)");
    argList::addOption("nTrials", "N", "override nTrials");
    argList::addOption("seed", "N", "override seed");
    argList::addBoolOption("single", "one rebound, printed as JSON");
    argList::addOption("shape", "name", "-single: shape type");
    argList::addOption("halfAxes", "vector", "-single: (a b c) [m]");
    argList::addOption("cut", "value", "-single: cutPrism cut depth");
    argList::addOption("orientation", "quaternion", "-single: (w (x y z))");
    argList::addOption("U", "vector", "-single: velocity [m/s]");
    argList::addOption("omega", "vector", "-single: angular velocity");
    argList::addOption("normal", "vector", "-single: wall normal");

    // -single prints nothing but its JSON line
    for (int argi = 1; argi < argc; ++argi)
    {
        if (std::string(argv[argi]) == "-single")
        {
            argList::noBanner();
        }
    }

    argList args(argc, argv);

    const fileName dictPath
    (
        args.getOrDefault<fileName>
        (
            "dict", args.path()/"system"/"reboundStatisticsDict"
        )
    );

    if (args.found("single"))
    {
        dictionary dict;
        if (isFile(dictPath))
        {
            IFstream is(dictPath);
            dict = dictionary(is);
        }
        runSingle(args, dict);
        return 0;
    }

    if (!isFile(dictPath))
    {
        FatalErrorInFunction
            << "No dictionary " << dictPath << exit(FatalError);
    }
    IFstream dictStream(dictPath);
    const dictionary dict(dictStream);

    const scalar speed = dict.get<scalar>("speed");
    const vector omega0(dict.getOrDefault<vector>("omega", Zero));
    const scalarList alpha1(dict.get<scalarList>("alpha1"));
    const label nTrials =
        args.getOrDefault<label>("nTrials", dict.get<label>("nTrials"));
    const label seed =
        args.getOrDefault<label>("seed", dict.getOrDefault<label>("seed", 1));
    const scalar rho = dict.getOrDefault<scalar>("density", 2650);
    const label blockSize = dict.getOrDefault<label>("blockSize", 16384);
    const scalar binWidth = dict.getOrDefault<scalar>("binWidth", 0.01);
    const bool write3D = dict.getOrDefault<bool>("indicatrix3D", true);
    label nThreads =
        args.getOrDefault<label>
        (
            "threads", dict.getOrDefault<label>("nThreads", 0)
        );
    if (nThreads <= 0)
    {
        nThreads = max(label(std::thread::hardware_concurrency()), 1);
    }

    if (!(speed > 0) || nTrials < 1 || blockSize < 1 || !(binWidth > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entries out of range: speed " << speed << " (> 0), nTrials "
            << nTrials << " (>= 1), blockSize " << blockSize
            << " (>= 1), binWidth " << binWidth << " (> 0)"
            << exit(FatalIOError);
    }
    for (const scalar a : alpha1)
    {
        if (!(a > 0 && a <= 90))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'alpha1' has " << a << "; allowed: 0 < alpha1 <= 90"
                << " [deg]" << exit(FatalIOError);
        }
    }

    const particleShapePopulation population(dict.subDict("population"));
    const NonSphericalRebound model(dict.subOrEmptyDict("rebound"));
    const List<particleShape::shapeType> shapes(population.shapeTypes());

    const label nAngles = alpha1.size();
    const label nShapes = shapes.size();
    const label nBlocksPerRun = (nTrials + blockSize - 1)/blockSize;
    const label nBlocks = nAngles*nShapes*nBlocksPerRun;
    const label nContactBins = model.maxContacts() + 1;
    const scalar ratioRange = 1.2;
    const label nVelocityBins = label(std::ceil(2*ratioRange/binWidth));
    const scalar dAngle = pi/histograms::nAngleBins;

    Info<< "reboundStatistics: " << nAngles << " angles x " << nShapes
        << " shapes x " << nTrials << " trials, " << nBlocks
        << " blocks of " << blockSize << ", " << nThreads << " threads"
        << nl << "population" << nl;
    population.writeEntries(Info);
    Info<< "rebound" << nl;
    model.writeEntries(Info);
    Info<< endl;

    // Per block sums; per thread histograms of every (angle, shape)
    std::vector<blockSums> sums(nBlocks);
    std::vector<std::vector<histograms>> threadHists
    (
        nThreads,
        std::vector<histograms>
        (
            nAngles*nShapes, histograms(nContactBins, nVelocityBins)
        )
    );

    std::atomic<label> nextBlock(0);

    auto worker = [&](const label threadI)
    {
        std::vector<histograms>& hists = threadHists[threadI];
        for (;;)
        {
            const label blockI = nextBlock++;
            if (blockI >= nBlocks)
            {
                break;
            }
            const label runI = blockI/nBlocksPerRun;
            const label inRunI = blockI % nBlocksPerRun;
            const label angleI = runI/nShapes;
            const label shapeI = runI % nShapes;
            const label first = inRunI*blockSize;
            const label nHere = min(blockSize, nTrials - first);

            Random rnd(blockSeed(seed, angleI, shapeI, inRunI));
            histograms& h = hists[runI];
            blockSums& b = sums[blockI];

            const scalar alpha = alpha1[angleI]*pi/180;
            const vector U0(speed*Foam::cos(alpha), -speed*Foam::sin(alpha), 0);
            const vector n(0, 1, 0);

            for (label trial = 0; trial < nHere; ++trial)
            {
                const particleShape shape
                (
                    population.sample(shapes[shapeI], rnd)
                );
                quaternion q(uniformRandomOrientation(rnd));
                vector U(U0);
                vector omega(omega0);
                const reboundResult r =
                    model.rebound(shape, rho, U, omega, q, n);

                const scalar magU = mag(U);
                const scalar Vr = magU/speed;
                const scalar ur = U.x()/speed;
                const scalar vr = U.y()/speed;
                const scalar wr = U.z()/speed;

                ++b.n;
                b.V += Vr; b.v += vr; b.u += ur; b.w += wr;
                b.V2 += Vr*Vr; b.v2 += vr*vr; b.u2 += ur*ur;
                b.energyRatio += r.kineticEnergyAfter/r.kineticEnergyBefore;
                b.spin += mag(omega)*shape.a()/speed;
                b.contacts += r.nContacts;
                if (!r.separated) ++b.nUnseparated;
                if (!r.converged) ++b.nUnconverged;

                ++h.contacts[min(r.nContacts, nContactBins - 1)];
                auto bin = [&](const scalar x)
                {
                    return min
                    (
                        max(label((x + ratioRange)/binWidth), label(0)),
                        nVelocityBins - 1
                    );
                };
                ++h.V[bin(Vr)];
                ++h.v[bin(vr)];
                ++h.u[bin(ur)];

                if (magU > 0)
                {
                    const scalar alpha2 = std::atan2(max(U.y(), 0), U.x());
                    const scalar beta2 = std::asin(min(max(U.z()/magU, -1), 1));
                    const label i = min
                    (
                        label(alpha2/dAngle), histograms::nAngleBins - 1
                    );
                    const label j = min
                    (
                        max(label((beta2 + 0.5*pi)/dAngle), label(0)),
                        histograms::nAngleBins - 1
                    );
                    ++h.angles[i*histograms::nAngleBins + j];
                }
            }
        }
    };

    const auto start = std::chrono::steady_clock::now();
    {
        std::vector<std::thread> pool;
        for (label t = 0; t < nThreads; ++t)
        {
            pool.emplace_back(worker, t);
        }
        for (std::thread& t : pool)
        {
            t.join();
        }
    }
    const scalar seconds = std::chrono::duration<scalar>
    (
        std::chrono::steady_clock::now() - start
    ).count();
    const scalar nRebounds = scalar(nAngles)*nShapes*nTrials;

    Info<< "Rebounds: " << nRebounds << " in " << seconds << " s = "
        << nRebounds/seconds << " rebounds/s on " << nThreads
        << " threads" << endl;

    // Reduce: histograms over threads, sums in block order
    std::vector<histograms> hists
    (
        nAngles*nShapes, histograms(nContactBins, nVelocityBins)
    );
    for (const std::vector<histograms>& th : threadHists)
    {
        for (label runI = 0; runI < nAngles*nShapes; ++runI)
        {
            hists[runI] += th[runI];
        }
    }
    std::vector<blockSums> runSums(nAngles*nShapes);
    for (label blockI = 0; blockI < nBlocks; ++blockI)
    {
        runSums[blockI/nBlocksPerRun] += sums[blockI];
    }

    // Output
    const fileName outDir(args.path()/"postProcessing"/"reboundStatistics");
    mkDir(outDir);

    std::ofstream summary((outDir/"summary.csv").c_str());
    summary
        << "alpha1_deg,shape,speed_m_s,N,mean_V,mean_v,mean_u,mode_V,mode_v,"
        << "mode_u,mean_contacts,se_V,se_v,se_u,mean_w,mean_energy_ratio,"
        << "mean_spin,n_unseparated,n_unconverged\n";
    std::ofstream contactsFile((outDir/"contacts.csv").c_str());
    contactsFile << "alpha1_deg,shape,contacts,fraction\n";

    const bool withMixture = nShapes > 1;
    const label nRows = nShapes + (withMixture ? 1 : 0);
    const label nA = histograms::nAngleBins;

    for (label angleI = 0; angleI < nAngles; ++angleI)
    {
        const std::string aName(angleName(alpha1[angleI]));
        std::ofstream f2((outDir/("indicatrix2D_" + aName + ".csv")).c_str());
        f2 << "shape,alpha2_deg,F\n";
        std::ofstream f3;
        if (write3D)
        {
            f3.open((outDir/("indicatrix3D_" + aName + ".csv")).c_str());
            f3 << "shape,alpha2_deg,beta2_deg,I\n";
        }

        for (label row = 0; row < nRows; ++row)
        {
            // Weights of the shapes in this row (a shape, or the mixture)
            std::vector<scalar> weight(nShapes, 0);
            word name;
            if (row < nShapes)
            {
                weight[row] = 1;
                name = particleShape::shapeTypeNames[shapes[row]];
            }
            else
            {
                for (label s = 0; s < nShapes; ++s)
                {
                    weight[s] = population.fraction(shapes[s]);
                }
                name = "mixture";
            }

            blockSums m;
            scalar meanV = 0, meanv = 0, meanu = 0, meanw = 0;
            scalar meanE = 0, meanSpin = 0, meanContacts = 0;
            scalar varV = 0, varv = 0, varu = 0;
            label nUnsep = 0, nUnconv = 0;
            std::vector<scalar> hV(nVelocityBins, 0), hv(nVelocityBins, 0),
                hu(nVelocityBins, 0), hc(nContactBins, 0), hA(nA*nA, 0);
            for (label s = 0; s < nShapes; ++s)
            {
                if (weight[s] == 0) continue;
                const blockSums& b = runSums[angleI*nShapes + s];
                const histograms& h = hists[angleI*nShapes + s];
                const scalar w = weight[s]/b.n;
                meanV += w*b.V; meanv += w*b.v; meanu += w*b.u;
                meanw += w*b.w; meanE += w*b.energyRatio;
                meanSpin += w*b.spin; meanContacts += w*b.contacts;
                // Variance of the (stratified) mean
                const scalar mV = b.V/b.n, mv = b.v/b.n, mu = b.u/b.n;
                varV += sqr(weight[s])*(b.V2/b.n - mV*mV)/b.n;
                varv += sqr(weight[s])*(b.v2/b.n - mv*mv)/b.n;
                varu += sqr(weight[s])*(b.u2/b.n - mu*mu)/b.n;
                nUnsep += b.nUnseparated;
                nUnconv += b.nUnconverged;
                for (label i = 0; i < nVelocityBins; ++i)
                {
                    hV[i] += w*h.V[i]; hv[i] += w*h.v[i]; hu[i] += w*h.u[i];
                }
                for (label i = 0; i < nContactBins; ++i)
                {
                    hc[i] += w*h.contacts[i];
                }
                for (label i = 0; i < nA*nA; ++i)
                {
                    hA[i] += w*h.angles[i];
                }
            }

            summary
                << fmt(alpha1[angleI]) << ',' << name << ',' << fmt(speed)
                << ',' << nTrials << ',' << fmt(meanV) << ',' << fmt(meanv)
                << ',' << fmt(meanu) << ','
                << fmt(modeOf(hV, binWidth, ratioRange)) << ','
                << fmt(modeOf(hv, binWidth, ratioRange)) << ','
                << fmt(modeOf(hu, binWidth, ratioRange)) << ','
                << fmt(meanContacts) << ','
                << fmt(Foam::sqrt(max(varV, 0))) << ','
                << fmt(Foam::sqrt(max(varv, 0))) << ','
                << fmt(Foam::sqrt(max(varu, 0))) << ','
                << fmt(meanw) << ',' << fmt(meanE) << ',' << fmt(meanSpin)
                << ',' << nUnsep << ',' << nUnconv << '\n';

            for (label c = 0; c < nContactBins; ++c)
            {
                if (hc[c] > 0)
                {
                    contactsFile
                        << fmt(alpha1[angleI]) << ',' << name << ',' << c
                        << ',' << fmt(hc[c]) << '\n';
                }
            }

            for (label i = 0; i < nA; ++i)
            {
                scalar F = 0;
                for (label j = 0; j < nA; ++j)
                {
                    F += hA[i*nA + j];
                }
                f2  << name << ',' << fmt((i + 0.5)) << ','
                    << fmt(F/dAngle) << '\n';
            }
            if (write3D)
            {
                for (label i = 0; i < nA; ++i)
                {
                    for (label j = 0; j < nA; ++j)
                    {
                        const scalar beta = -0.5*pi + (j + 0.5)*dAngle;
                        f3  << name << ',' << fmt(i + 0.5) << ','
                            << fmt(-90 + j + 0.5) << ','
                            << fmt
                               (
                                   hA[i*nA + j]
                                  /(dAngle*dAngle*Foam::cos(beta))
                               )
                            << '\n';
                    }
                }
            }
        }
    }

    Info<< "Written " << outDir << nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
