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

#include "reboundSampler.H"
#include "checkedRead.H"
#include "randomOrientation.H"
#include "streamSeed.H"
#include "blockRandom.H"
#include "mathematicalConstants.H"

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

using Foam::constant::mathematical::pi;


// * * * * * * * * * * * * * * * Local Classes * * * * * * * * * * * * * * * //

namespace
{

//- The bins of the angles (alpha2, beta2) of the tallies without atan2 and
//  asin: alpha2 = atan2(y, x) (y >= 0) is monotonic in the pseudo-angle
//  p = 1 - x/(|x| + y) in [0, 2], and beta2 = asin(w) in w, so a bin is
//  found by comparing p (w) with its values at the bins' edges (a grid of
//  cells gives the first candidate).  Within tieTolerance of an edge the
//  bin is left to the exact formula of the tally (atan2, asin, division),
//  so the bins are the same to the bit: beyond it p (w) and the edges'
//  values (errors of a few 1e-16) cannot be on different sides of the edge
//  than the exact angle (errors below 1e-15 rad; dp/dalpha2 >= 1/2, and
//  dw/dbeta2 >= sin(1 deg) next to the poles)
struct angleBinTables
{
    static constexpr Foam::label nBins = Foam::reboundSampler::nAngleBins;
    static constexpr Foam::label nCells = 4096;
    static constexpr Foam::scalar tieTolerance = 1e-11;

    //- p and w at the edges 0..nBins
    Foam::scalar pEdge[nBins + 1], wEdge[nBins + 1];
    //- The bin of each cell's lower end
    short pFirst[nCells], wFirst[nCells];

    static Foam::scalar pseudoAngle(const Foam::scalar x, const Foam::scalar y)
    {
        return 1 - x/(Foam::mag(x) + y);
    }

    angleBinTables()
    {
        const Foam::scalar d = pi/nBins;
        for (Foam::label k = 0; k <= nBins; ++k)
        {
            pEdge[k] = pseudoAngle(std::cos(k*d), std::sin(k*d));
            wEdge[k] = std::sin(k*d - 0.5*pi);
        }
        pEdge[0] = 0;
        pEdge[nBins] = 2;
        wEdge[0] = -1;
        wEdge[nBins] = 1;
        Foam::label kp = 0, kw = 0;
        for (Foam::label c = 0; c < nCells; ++c)
        {
            const Foam::scalar p = 2.0*c/nCells;
            const Foam::scalar w = -1 + 2.0*c/nCells;
            while (kp < nBins - 1 && p >= pEdge[kp + 1]) ++kp;
            while (kw < nBins - 1 && w >= wEdge[kw + 1]) ++kw;
            pFirst[c] = short(kp);
            wFirst[c] = short(kw);
        }
    }

    //- The bin of p (value in [0, 2]) or -1 if next to an edge
    static Foam::label find
    (
        const Foam::scalar v,
        const Foam::scalar lo,
        const Foam::scalar* edge,
        const short* first
    )
    {
        const Foam::scalar u = (v - lo)*(0.5*nCells);
        if (!(u >= 0 && u < nCells))
        {
            return -1;
        }
        Foam::label k = first[Foam::label(u)];
        while (k < nBins - 1 && v >= edge[k + 1]) ++k;
        if
        (
            Foam::mag(v - edge[k]) <= tieTolerance
         || Foam::mag(v - edge[k + 1]) <= tieTolerance
        )
        {
            return -1;
        }
        return k;
    }

    Foam::label alphaBin(const Foam::scalar x, const Foam::scalar y) const
    {
        return find(pseudoAngle(x, y), 0, pEdge, pFirst);
    }

    Foam::label betaBin(const Foam::scalar w) const
    {
        return find(w, -1, wEdge, wFirst);
    }
};

const angleBinTables& angleBins()
{
    static const angleBinTables tables;
    return tables;
}

} // End anonymous namespace

// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

constexpr Foam::label Foam::reboundSampler::nAngleBins;

const Foam::scalar Foam::reboundSampler::ratioRange = 1.2;


// * * * * * * * * * * * * * * * Tally Operators  * * * * * * * * * * * * * //

void Foam::reboundSampler::sums::operator+=(const sums& b)
{
    V += b.V; v += b.v; u += b.u; w += b.w;
    V2 += b.V2; v2 += b.v2; u2 += b.u2;
    energyRatio += b.energyRatio; spin += b.spin;
    contacts += b.contacts;
    n += b.n; nUnseparated += b.nUnseparated;
    nUnconverged += b.nUnconverged;
}


Foam::reboundSampler::histograms::histograms
(
    const label nContactBins,
    const label nVelocityBins
)
:
    angles(nAngleBins*nAngleBins, 0),
    contacts(nContactBins, 0),
    V(nVelocityBins, 0),
    v(nVelocityBins, 0),
    u(nVelocityBins, 0)
{}


void Foam::reboundSampler::histograms::operator+=(const histograms& h)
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


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::reboundSampler::reboundSampler(const dictionary& dict)
:
    speed_(readChecked(dict, "speed", allowedScalars::positive())),
    omega_(dict.getOrDefault<vector>("omega", Zero)),
    alpha1_(dict.get<scalarList>("alpha1")),
    nTrials_(readChecked(dict, "nTrials", allowedLabels::above(1, true))),
    seed_(dict.getOrDefault<label>("seed", 1)),
    rho_
    (
        readCheckedOrDefault(dict, "density", 2650, allowedScalars::positive())
    ),
    blockSize_
    (
        readCheckedOrDefault
        (
            dict, "blockSize", 16384, allowedLabels::above(1, true)
        )
    ),
    binWidth_
    (
        readCheckedOrDefault(dict, "binWidth", 0.01, allowedScalars::positive())
    ),
    population_(dict.subDict("population")),
    model_(dict.subOrEmptyDict("rebound")),
    shapes_(population_.shapeTypes()),
    nContactBins_(model_.maxContacts() + 1),
    nVelocityBins_(label(std::ceil(2*ratioRange/binWidth_))),
    sums_(),
    histograms_(),
    seconds_(0),
    targetError_(-1),
    reachedError_(-1)
{
    check(dict);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::reboundSampler::check(const dictionary& dict) const
{
    for (const scalar a : alpha1_)
    {
        checkInRange(dict, "alpha1", a, allowedScalars(0, 90, true));
    }
}


inline Foam::label Foam::reboundSampler::velocityBin(const scalar x) const
{
    return min
    (
        max(label((x + ratioRange)/binWidth_), label(0)),
        nVelocityBins_ - 1
    );
}


bool Foam::reboundSampler::sphereRebound
(
    const particleShape& shape,
    vector& U,
    vector& omega,
    reboundResult& r
) const
{
    const vector n(0, 1, 0);
    const scalar Jm = shape.inertiaPerMass().x();
    const scalar mass = shape.mass(rho_);
    const vector U0(U), omega0(omega);
    if
    (
        !model_.reboundSphere(shape.a(), U, omega, n)
     || !((U & n) > 0)
    )
    {
        // Not one contact and away: the general code decides
        U = U0;
        omega = omega0;
        return false;
    }
    r = reboundResult();
    r.nContacts = 1;
    r.maxIterations = 1;
    r.separated = true;
    r.converged = true;
    r.kineticEnergyBefore = 0.5*mass*(magSqr(U0) + Jm*magSqr(omega0));
    r.kineticEnergyAfter = 0.5*mass*(magSqr(U) + Jm*magSqr(omega));
    return true;
}


// The trials of a block (their draws, the kernel's call and the tallies)
// compiled for x86-64-v3 beside the baseline, as the kernel is (its fused
// multiply-adds round the draws' arithmetic once: round-off)
// (NonSphericalRebound.C)
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) \
 && (__GNUC__ >= 11)
__attribute__((target_clones("arch=x86-64-v3", "default")))
#endif
void Foam::reboundSampler::sampleBlock
(
    const label blockI,
    sums& b,
    histograms& h
) const
{
    const label runI = blockI/nBlocksPerRun();
    const label inRunI = blockI % nBlocksPerRun();
    const label angleI = runI/nShapes();
    const particleShape::shapeType type = shapes_[runI % nShapes()];
    const label nHere = min(blockSize_, nTrials_ - inRunI*blockSize_);

    // The draws of Random(streamSeed(...)), by its inline copy
    blockRandom rnd(streamSeed(seed_, runI, inRunI));

    const scalar alpha = alpha1_[angleI]*pi/180;
    const vector U0(speed_*Foam::cos(alpha), -speed_*Foam::sin(alpha), 0);
    const vector n(0, 1, 0);
    const scalar dAngle = pi/nAngleBins;

    const bool sphere = type == particleShape::shapeType::sphere;

    // A sphere's rebound does not depend on its orientation, and its size
    // and impact are the same in every trial (the population draws nothing
    // for it): the closed form once per block (the general code's result
    // to ~1e-15, tests/unit/Test-rigidParticle), no orientation drawn
    bool sphereClosed = false;
    vector sphereU(U0), sphereOmega(omega_);
    reboundResult sphereResult;
    scalar sphereA = 0;
    if (sphere)
    {
        const particleShape shape(population_.sampleOf(type, rnd));
        sphereA = shape.a();
        sphereClosed = sphereRebound(shape, sphereU, sphereOmega, sphereResult);
    }

    // What one trial adds to the sums and histograms (a sphere's, the same
    // in every trial, computed once per block)
    struct tally
    {
        scalar Vr, vr, ur, wr, energyRatio, spin;
        label nContacts;
        bool separated, converged;
        label binV, binv, binu, binAngles;
    };
    const angleBinTables& bins = angleBins();
    auto makeTally =
        [&](const vector& U, const vector& omega, const reboundResult& r,
            const scalar a)
    {
        tally t;
        const scalar magU = mag(U);
        t.Vr = magU/speed_;
        t.ur = U.x()/speed_;
        t.vr = U.y()/speed_;
        t.wr = U.z()/speed_;
        t.energyRatio = r.kineticEnergyAfter/r.kineticEnergyBefore;
        t.spin = mag(omega)*a/speed_;
        t.nContacts = r.nContacts;
        t.separated = r.separated;
        t.converged = r.converged;
        t.binV = velocityBin(t.Vr);
        t.binv = velocityBin(t.vr);
        t.binu = velocityBin(t.ur);
        t.binAngles = -1;
        if (magU > 0)
        {
            const scalar y = max(U.y(), 0);
            const scalar w = min(max(U.z()/magU, -1), 1);
            label i = bins.alphaBin(U.x(), y);
            if (i < 0)
            {
                const scalar alpha2 = std::atan2(y, U.x());
                i = min(label(alpha2/dAngle), nAngleBins - 1);
            }
            label j = bins.betaBin(w);
            if (j < 0)
            {
                const scalar beta2 = std::asin(w);
                j = min
                (
                    max(label((beta2 + 0.5*pi)/dAngle), label(0)),
                    nAngleBins - 1
                );
            }
            t.binAngles = i*nAngleBins + j;
        }
        return t;
    };
    auto add = [&](const tally& t)
    {
        ++b.n;
        b.V += t.Vr; b.v += t.vr; b.u += t.ur; b.w += t.wr;
        b.V2 += t.Vr*t.Vr; b.v2 += t.vr*t.vr; b.u2 += t.ur*t.ur;
        b.energyRatio += t.energyRatio;
        b.spin += t.spin;
        b.contacts += t.nContacts;
        if (!t.separated) ++b.nUnseparated;
        if (!t.converged) ++b.nUnconverged;

        ++h.contacts[min(t.nContacts, nContactBins_ - 1)];
        ++h.V[t.binV];
        ++h.v[t.binv];
        ++h.u[t.binu];
        if (t.binAngles >= 0)
        {
            ++h.angles[t.binAngles];
        }
    };

    if (sphereClosed)
    {
        // The same sums, added trial by trial in the same order, as the
        // loop below gives (to the bit); the population draws nothing for
        // a sphere, so no trial needs its own shape
        const tally t(makeTally(sphereU, sphereOmega, sphereResult, sphereA));
        for (label trial = 0; trial < nHere; ++trial)
        {
            add(t);
        }
        return;
    }

    // The trials in chunks: their shapes and orientations drawn in trial
    // order (the draws of one trial after another, as before), their
    // rebounds by reboundBatch (four at a time in the AVX2 lanes), the
    // tallies in trial order
    constexpr label chunk = 256;
    std::vector<particleShape> shapes;
    shapes.reserve(chunk);
    std::vector<quaternion> orientations(chunk);
    std::vector<vector> U(chunk), omega(chunk);
    std::vector<reboundResult> results(chunk);
    for (label first = 0; first < nHere; first += chunk)
    {
        const label m = min(chunk, nHere - first);
        shapes.clear();
        for (label i = 0; i < m; ++i)
        {
            shapes.push_back(population_.sampleOf(type, rnd));
            orientations[i] = uniformRandomOrientationMarsagliaOf(rnd);
        }
        model_.reboundBatch
        (
            reboundBodies
            {
                m, shapes.data(), orientations.data(), U.data(), omega.data(),
                results.data()
            },
            U0, omega_, n, rho_
        );
        for (label i = 0; i < m; ++i)
        {
            add(makeTally(U[i], omega[i], results[i], shapes[i].a()));
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::reboundSampler::run(label nThreads, const label firstBlock)
{
    if (nThreads <= 0)
    {
        nThreads = max(label(std::thread::hardware_concurrency()), 1);
    }

    const label nRuns = nAngles()*nShapes();
    const label nPer = nBlocksPerRun() - firstBlock;
    const label nWork = nRuns*nPer;
    const histograms empty(nContactBins_, nVelocityBins_);

    // Sums per block; histograms per thread and run
    std::vector<sums> blockSums(nWork);
    std::vector<std::vector<histograms>> threadHists
    (
        nThreads, std::vector<histograms>(nRuns, empty)
    );
    std::atomic<label> nextBlock(0);

    auto worker = [&](const label threadI)
    {
        for (label k = nextBlock++; k < nWork; k = nextBlock++)
        {
            const label runI = k/nPer;
            sampleBlock
            (
                runI*nBlocksPerRun() + firstBlock + k % nPer,
                blockSums[k],
                threadHists[threadI][runI]
            );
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
    seconds_ =
        (firstBlock > 0 ? seconds_ : 0)
      + std::chrono::duration<scalar>
        (
            std::chrono::steady_clock::now() - start
        ).count();

    // Reduce: histograms over threads, sums in block order (a continued
    // run adds its blocks after the earlier ones: the sums are those of
    // one run of all the blocks, to the bit)
    if (firstBlock == 0)
    {
        histograms_.assign(nRuns, empty);
        sums_.assign(nRuns, sums());
    }
    for (const std::vector<histograms>& th : threadHists)
    {
        for (label runI = 0; runI < nRuns; ++runI)
        {
            histograms_[runI] += th[runI];
        }
    }
    for (label k = 0; k < nWork; ++k)
    {
        sums_[k/nPer] += blockSums[k];
    }

    return nThreads;
}


Foam::scalar Foam::reboundSampler::maxRelativeError() const
{
    auto relative = [](const scalar mean, const scalar var)
    {
        return
            mag(mean) > VSMALL
          ? sqrt(max(var, scalar(0)))/mag(mean)
          : (var > 0 ? GREAT : 0);
    };
    scalar worst = 0;
    for (label angleI = 0; angleI < nAngles(); ++angleI)
    {
        for (label row = 0; row < nRows(); ++row)
        {
            const rowStatistics m(statistics(angleI, row));
            worst = max(worst, relative(m.meanV, m.varV));
            worst = max(worst, relative(m.meanv, m.varv));
        }
    }
    return worst;
}


Foam::label Foam::reboundSampler::runToError
(
    label nThreads,
    const scalar target,
    const label maxTrials
)
{
    targetError_ = target;
    nTrials_ = nBlocksPerRun()*blockSize_;
    label firstBlock = 0;
    for (;;)
    {
        nThreads = run(nThreads, firstBlock);
        reachedError_ = maxRelativeError();
        Info<< "reboundStatistics: " << nTrials_ << " trials per angle and"
            << " shape: largest relative standard error of mean V, v "
            << reachedError_ << " (target " << target << ")" << endl;
        if (reachedError_ <= target)
        {
            return nThreads;
        }
        if (2*nTrials_ > maxTrials)
        {
            WarningInFunction
                << "target error " << target << " NOT reached: maxTrials "
                << maxTrials << " would be exceeded; error " << reachedError_
                << " with " << nTrials_ << " trials" << endl;
            return nThreads;
        }
        firstBlock = nBlocksPerRun();
        nTrials_ *= 2;
    }
}


// ************************************************************************* //
