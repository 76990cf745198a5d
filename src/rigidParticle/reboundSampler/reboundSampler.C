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
#include "mathematicalConstants.H"

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

using Foam::constant::mathematical::pi;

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

    Random rnd(streamSeed(seed_, runI, inRunI));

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
    if (sphere)
    {
        sphereClosed = sphereRebound
        (
            population_.sample(type, rnd), sphereU, sphereOmega, sphereResult
        );
    }

    for (label trial = 0; trial < nHere; ++trial)
    {
        const particleShape shape(population_.sample(type, rnd));
        vector U(U0);
        vector omega(omega_);
        reboundResult r;
        if (sphereClosed)
        {
            U = sphereU;
            omega = sphereOmega;
            r = sphereResult;
        }
        else
        {
            quaternion q(uniformRandomOrientationMarsaglia(rnd));
            U = U0;
            omega = omega_;
            r = model_.rebound(shape, rho_, U, omega, q, n);
        }

        const scalar magU = mag(U);
        const scalar Vr = magU/speed_;
        const scalar ur = U.x()/speed_;
        const scalar vr = U.y()/speed_;
        const scalar wr = U.z()/speed_;

        ++b.n;
        b.V += Vr; b.v += vr; b.u += ur; b.w += wr;
        b.V2 += Vr*Vr; b.v2 += vr*vr; b.u2 += ur*ur;
        b.energyRatio += r.kineticEnergyAfter/r.kineticEnergyBefore;
        b.spin += mag(omega)*shape.a()/speed_;
        b.contacts += r.nContacts;
        if (!r.separated) ++b.nUnseparated;
        if (!r.converged) ++b.nUnconverged;

        ++h.contacts[min(r.nContacts, nContactBins_ - 1)];
        ++h.V[velocityBin(Vr)];
        ++h.v[velocityBin(vr)];
        ++h.u[velocityBin(ur)];

        if (magU > 0)
        {
            const scalar alpha2 = std::atan2(max(U.y(), 0), U.x());
            const scalar beta2 = std::asin(min(max(U.z()/magU, -1), 1));
            const label i = min(label(alpha2/dAngle), nAngleBins - 1);
            const label j = min
            (
                max(label((beta2 + 0.5*pi)/dAngle), label(0)),
                nAngleBins - 1
            );
            ++h.angles[i*nAngleBins + j];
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
