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

#include "DSMCCollision.H"
#include "volFields.H"
#include "zeroGradientFvPatchFields.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "mathematicalConstants.H"
#include <chrono>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::DSMCCollision<CloudType>::reserve(const label n)
{
    if (parcels_.size() >= n)
    {
        return;
    }
    const label cap = max(n, label(1.25*parcels_.size()) + 16);
    parcels_.setSize(cap);
    v_.setSize(cap);
    omega_.setSize(cap);
    r_.setSize(cap);
    m_.setSize(cap);
    w_.setSize(cap);
    touched_.setSize(cap);
}


template<class CloudType>
void Foam::DSMCCollision<CloudType>::writeTemperatures
(
    const scalar t,
    const bool before
)
{
    const CloudType& cloud = this->owner();

    // Sums: w, w m, w m v, w m |v|^2, w I |Omega|^2, w I Omega
    scalar sw = 0, swm = 0, swmv2 = 0, swIo2 = 0;
    vector swmv(Zero), swIo(Zero);
    for (const parcelType& p : cloud)
    {
        const scalar r = p.rEq();
        const scalar m = p.rho()*constant::mathematical::pi*4.0/3.0*r*r*r;
        const scalar I = 0.4*m*r*r;
        const scalar w = p.nParticle();
        sw += w;
        swm += w*m;
        swmv += w*m*p.U();
        swmv2 += w*m*magSqr(p.U());
        swIo2 += w*I*magSqr(p.omega());
        swIo += w*I*p.omega();
    }

    scalar coll = before ? 0 : realCollSinceRow_;
    reduce(sw, sumOp<scalar>());
    reduce(swm, sumOp<scalar>());
    reduce(swmv2, sumOp<scalar>());
    reduce(swIo2, sumOp<scalar>());
    reduce(swmv, sumOp<vector>());
    reduce(swIo, sumOp<vector>());
    reduce(coll, sumOp<scalar>());
    realCollSinceRow_ = 0;

    if (sw > 0)
    {
        collisionsPerParticle_ += coll/sw;
    }

    if (!Pstream::master())
    {
        return;
    }

    // sum w m |v - <v>|^2 = sum w m |v|^2 - |sum w m v|^2/sum w m
    const scalar Ttr =
        sw > 0 ? (swmv2 - (swm > 0 ? magSqr(swmv)/swm : 0))/(3*sw) : 0;
    const scalar Trot = sw > 0 ? swIo2/(3*sw) : 0;

    const fileName dir(cloud.mesh().time().globalPath()/"postProcessing");
    mkDir(dir);

    {
        const fileName file(dir/"granularTemperature.csv");
        const bool fresh = !isFile(file);
        OFstream os
        (
            file, IOstream::ASCII, IOstream::currentVersion,
            IOstream::UNCOMPRESSED, true
        );
        os.precision(12);
        if (fresh)
        {
            os  << "t,T_tr,T_rot,collisions" << nl;
        }
        os  << t << ',' << Ttr << ',' << Trot << ','
            << collisionsPerParticle_ << nl;
    }
    {
        const fileName file(dir/"cloudMomentum.csv");
        const bool fresh = !isFile(file);
        OFstream os
        (
            file, IOstream::ASCII, IOstream::currentVersion,
            IOstream::UNCOMPRESSED, true
        );
        os.precision(15);
        if (fresh)
        {
            os  << "t,Px,Py,Pz,Lx,Ly,Lz,E" << nl;
        }
        os  << t << ',' << swmv.x() << ',' << swmv.y() << ',' << swmv.z()
            << ',' << swIo.x() << ',' << swIo.y() << ',' << swIo.z()
            << ',' << 0.5*(swmv2 + swIo2) << nl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::DSMCCollision<CloudType>::DSMCCollision
(
    const dictionary& dict,
    CloudType& cloud
)
:
    CollisionModel<CloudType>(dict, cloud, typeName),
    kernel_(this->coeffDict()),
    seed_(0),
    resetInterval_
    (
        this->coeffDict().template getOrDefault<label>("resetInterval", 10)
    ),
    writeTemperature_
    (
        this->coeffDict().template getOrDefault<bool>
        (
            "writeGranularTemperature", false
        )
    ),
    temperatureInterval_
    (
        this->coeffDict().template getOrDefault<label>
        (
            "temperatureInterval", 1
        )
    ),
    sigmaGMax_(cloud.mesh().nCells(), Zero),
    nCollAccum_(cloud.mesh().nCells(), Zero),
    realCollAccum_(cloud.mesh().nCells(), Zero),
    weightTimeAccum_(cloud.mesh().nCells(), Zero),
    nStepsAccum_(0),
    realCollSinceRow_(0),
    collisionsPerParticle_(0),
    cellStart_(cloud.mesh().nCells() + 1, Zero),
    cursor_(cloud.mesh().nCells(), Zero),
    collideTime_(0),
    parcelSteps_(0),
    nCollisionsTotal_(0),
    nSteps_(0)
{
    const dictionary& coeffs = this->coeffDict();

    const label seed = coeffs.template getOrDefault<label>("seed", 1);
    if (seed < 0)
    {
        FatalIOErrorInFunction(coeffs)
            << "entry seed = " << seed << " out of range [0, "
            << labelMax << "]" << exit(FatalIOError);
    }
    seed_ = uint64_t(seed);

    if (resetInterval_ < 0)
    {
        FatalIOErrorInFunction(coeffs)
            << "entry resetInterval = " << resetInterval_
            << " out of range [0, " << labelMax << "] (0: never)"
            << exit(FatalIOError);
    }
    if (temperatureInterval_ < 1)
    {
        FatalIOErrorInFunction(coeffs)
            << "entry temperatureInterval = " << temperatureInterval_
            << " out of range [1, " << labelMax << "]"
            << exit(FatalIOError);
    }

    // Restart: the majorant and the cumulative collision count
    const fvMesh& mesh = cloud.mesh();
    IOobject io
    (
        "dsmcSigmaGMax",
        mesh.time().timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (io.typeHeaderOk<volScalarField>(true))
    {
        const volScalarField f(io, mesh);
        sigmaGMax_ = f.primitiveField();
    }

    collisionsPerParticle_ =
        cloud.state().subOrEmptyDict("dsmc")
       .template getOrDefault<scalar>("collisionsPerParticle", 0);

    Info<< "dsmc: a_pn " << kernel_.apn() << ", a_pt " << kernel_.apt()
        << " (beta = " << kernel_.beta() << "), seed " << seed_
        << ", resetInterval " << resetInterval_ << endl;
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

template<class CloudType>
Foam::DSMCCollision<CloudType>::~DSMCCollision()
{
    const scalar t = returnReduce(collideTime_, maxOp<scalar>());
    const scalar ps = returnReduce(parcelSteps_, sumOp<scalar>());
    const scalar nc = returnReduce(nCollisionsTotal_, sumOp<scalar>());
    if (ps > 0)
    {
        Info<< "dsmc: " << nSteps_ << " steps, " << ps << " parcel-steps, "
            << nc << " collisions (" << nc/ps
            << " per parcel-step), collide time " << t << " s, "
            << 1e9*t*Pstream::nProcs()/ps << " ns per parcel-step"
            << " (core time)" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::DSMCCollision<CloudType>::collide()
{
    using constant::mathematical::pi;

    CloudType& cloud = this->owner();
    const fvMesh& mesh = cloud.mesh();
    const Time& runTime = mesh.time();
    const label nCells = mesh.nCells();
    const scalarField& V = mesh.V();
    const scalar dt = runTime.deltaTValue();
    const uint64_t timeIndex = uint64_t(runTime.timeIndex());

    if (writeTemperature_ && runTime.timeIndex() == 1)
    {
        writeTemperatures(runTime.value() - dt, true);
    }

    const auto start = std::chrono::steady_clock::now();

    // 1. Counting sort of the parcels by cell into packed arrays
    const label nP = cloud.size();
    reserve(nP);

    cellStart_ = 0;
    for (const parcelType& p : cloud)
    {
        ++cellStart_[p.cell() + 1];
    }
    for (label celli = 0; celli < nCells; ++celli)
    {
        cellStart_[celli + 1] += cellStart_[celli];
        cursor_[celli] = cellStart_[celli];
    }
    {
        const scalar c = pi*4.0/3.0;
        for (parcelType& p : cloud)
        {
            const label k = cursor_[p.cell()]++;
            parcels_[k] = &p;
            v_[k] = p.U();
            omega_[k] = p.omega();
            const scalar r = p.rEq();
            r_[k] = r;
            m_[k] = c*p.rho()*r*r*r;
            w_[k] = p.nParticle();
            touched_[k] = 0;
        }
    }

    const bool reset =
        resetInterval_ > 0 && (timeIndex % uint64_t(resetInterval_)) == 0;

    // 2. NTC in every cell
    scalar nCollStep = 0;
    for (label celli = 0; celli < nCells; ++celli)
    {
        const label k0 = cellStart_[celli];
        const label n = cellStart_[celli + 1] - k0;

        if (n < 2)
        {
            if (n == 1)
            {
                weightTimeAccum_[celli] += w_[k0]*dt;
            }
            continue;
        }

        scalar wMax = 0, wMin = GREAT, sw = 0, rMax = 0;
        for (label k = k0; k < k0 + n; ++k)
        {
            wMax = max(wMax, w_[k]);
            wMin = min(wMin, w_[k]);
            sw += w_[k];
            rMax = max(rMax, r_[k]);
        }
        weightTimeAccum_[celli] += sw*dt;
        const bool equalWeights = (wMax - wMin) <= 1e-12*wMax;

        scalar sgMax = sigmaGMax_[celli];
        if (sgMax <= 0 || reset)
        {
            // Strict bound: |v_i - v_j| <= 2 max |v_k - <v>|
            vector vMean(Zero);
            for (label k = k0; k < k0 + n; ++k)
            {
                vMean += v_[k];
            }
            vMean /= n;
            scalar dev2 = 0;
            for (label k = k0; k < k0 + n; ++k)
            {
                dev2 = max(dev2, magSqr(v_[k] - vMean));
            }
            sgMax = pi*sqr(2*rMax)*2*sqrt(dev2);
            if (sgMax <= 0)
            {
                continue;
            }
        }

        counterRandom rnd(seed_, timeIndex, uint64_t(celli));

        const scalar cand = 0.5*n*(n - 1)*wMax*sgMax*dt/V[celli];
        label nCand = label(cand);
        if (rnd.sample01() < cand - nCand)
        {
            ++nCand;
        }

        label nColl = 0;
        scalar realColl = 0;

        for (label c = 0; c < nCand; ++c)
        {
            const label i = k0 + label(rnd.sample01()*n);
            label j = k0 + label(rnd.sample01()*(n - 1));
            if (j >= i)
            {
                ++j;
            }

            const vector g(v_[j] - v_[i]);
            const scalar sg = pi*sqr(r_[i] + r_[j])*mag(g);
            if (sg > sgMax)
            {
                sgMax = sg;
            }

            const scalar wPair = max(w_[i], w_[j]);
            if (rnd.sample01()*sgMax*wMax >= sg*wPair)
            {
                continue;
            }

            const scalar u1 = rnd.sample01();
            const scalar u2 = rnd.sample01();
            const vector nij(roughSphereCollision::sampleContactNormal(g, u1, u2));

            const scalar mi = m_[i], ri = r_[i], Ii = 0.4*mi*ri*ri;
            const scalar mj = m_[j], rj = r_[j], Ij = 0.4*mj*rj*rj;

            if (equalWeights)
            {
                if
                (
                    kernel_.collide
                    (
                        mi, ri, Ii, v_[i], omega_[i],
                        mj, rj, Ij, v_[j], omega_[j], nij
                    )
                )
                {
                    touched_[i] = 1;
                    touched_[j] = 1;
                    ++nColl;
                    realColl += w_[i] + w_[j];
                }
            }
            else
            {
                vector vi(v_[i]), oi(omega_[i]), vj(v_[j]), oj(omega_[j]);
                if
                (
                    !kernel_.collide
                    (
                        mi, ri, Ii, vi, oi, mj, rj, Ij, vj, oj, nij
                    )
                )
                {
                    continue;
                }
                ++nColl;

                // The lighter parcel always, the heavier one with
                // probability w_light/w_heavy
                const scalar pi_ = w_[j]/wPair;
                const scalar pj_ = w_[i]/wPair;
                const scalar u = rnd.sample01();
                if (pi_ >= 1 || u < pi_)
                {
                    v_[i] = vi;
                    omega_[i] = oi;
                    touched_[i] = 1;
                    realColl += w_[i];
                }
                if (pj_ >= 1 || u < pj_)
                {
                    v_[j] = vj;
                    omega_[j] = oj;
                    touched_[j] = 1;
                    realColl += w_[j];
                }
            }
        }

        sigmaGMax_[celli] = sgMax;
        nCollAccum_[celli] += nColl;
        realCollAccum_[celli] += realColl;
        realCollSinceRow_ += realColl;
        nCollStep += nColl;
    }

    // 3. Write the changed velocities back
    for (label k = 0; k < nP; ++k)
    {
        if (touched_[k])
        {
            parcels_[k]->U() = v_[k];
            parcels_[k]->omega() = omega_[k];
        }
    }

    collideTime_ +=
        std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - start
        ).count();
    parcelSteps_ += nP;
    nCollisionsTotal_ += nCollStep;
    ++nSteps_;
    ++nStepsAccum_;

    if
    (
        writeTemperature_
     && (runTime.timeIndex() % temperatureInterval_ == 0 || runTime.writeTime())
    )
    {
        writeTemperatures(runTime.value(), false);
    }
}


template<class CloudType>
void Foam::DSMCCollision<CloudType>::write() const
{
    DSMCCollision<CloudType>& self = const_cast<DSMCCollision<CloudType>&>(*this);
    CloudType& cloud = self.owner();
    const fvMesh& mesh = cloud.mesh();
    const word timeName(mesh.time().timeName());

    auto make = [&](const word& name, const dimensionSet& dims)
    {
        return volScalarField
        (
            IOobject
            (
                name, timeName, mesh, IOobject::NO_READ, IOobject::NO_WRITE,
                false
            ),
            mesh,
            dimensionedScalar(dims, Zero),
            zeroGradientFvPatchScalarField::typeName
        );
    };

    volScalarField sgm(make("dsmcSigmaGMax", dimVolume/dimTime));
    sgm.primitiveFieldRef() = sigmaGMax_;
    sgm.correctBoundaryConditions();
    sgm.write();

    volScalarField nc(make("dsmcCollisions", dimless));
    volScalarField nu(make("dsmcCollisionFrequency", dimless/dimTime));
    const scalar nSteps = max(nStepsAccum_, 1);
    forAll(nCollAccum_, celli)
    {
        nc[celli] = nCollAccum_[celli]/nSteps;
        nu[celli] =
            weightTimeAccum_[celli] > 0
          ? realCollAccum_[celli]/weightTimeAccum_[celli]
          : 0;
    }
    nc.correctBoundaryConditions();
    nu.correctBoundaryConditions();
    nc.write();
    nu.write();

    self.nCollAccum_ = 0;
    self.realCollAccum_ = 0;
    self.weightTimeAccum_ = 0;
    self.nStepsAccum_ = 0;

    dictionary st;
    st.add("collisionsPerParticle", collisionsPerParticle_);
    cloud.state().set("dsmc", st);
}


// ************************************************************************* //
