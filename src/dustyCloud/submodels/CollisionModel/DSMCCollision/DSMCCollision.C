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
#include "checkedRead.H"
#include "serialCellIndex.H"
#include "csvFile.H"
#include "volFields.H"
#include "zeroGradientFvPatchFields.H"
#include "meshTools.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "mathematicalConstants.H"
#include <time.h>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    //- CPU time of the calling thread [s] (the machine may be shared)
    inline double threadCpuTime()
    {
        timespec ts;
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        return ts.tv_sec + 1e-9*ts.tv_nsec;
    }
}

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
    cellOf_.setSize(cap);
    src_.setSize(cap);
    raw_.setSize(cap);
    P_.setSize(cap);
    touched_.setSize(cap);
    if (subcellParcels_ > 0)
    {
        xRaw_.setSize(cap);
        subOf_.setSize(cap);
        subP_.setSize(cap);
        subSrc_.setSize(cap);
        subStart_.setSize(cap + 1);
    }
}


template<class CloudType>
Foam::label Foam::DSMCCollision<CloudType>::sortSubcells
(
    const label celli,
    const label k0,
    const label n
)
{
    const polyMesh& mesh = this->owner().mesh();
    const Vector<label>& solD = mesh.solutionD();
    const label nD = mesh.nSolutionD();

    const label s =
        max(label(pow(n/subcellParcels_, 1.0/nD) + SMALL), label(1));
    if (s < 2)
    {
        return 1;
    }
    label nSub = 1;
    for (label d = 0; d < nD; ++d)
    {
        nSub *= s;
    }

    const point& x0 = cellMin_[celli];
    const vector& span = cellSpan_[celli];

    for (label a = 0; a <= nSub; ++a)
    {
        subStart_[a] = 0;
    }
    for (label k = 0; k < n; ++k)
    {
        const point& x = xRaw_[src_[k0 + k]];
        label idx = 0;
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (solD[d] == 1 && span[d] > 0)
            {
                const label id =
                    min(max(label((x[d] - x0[d])/span[d]*s), label(0)), s - 1);
                idx = idx*s + id;
            }
        }
        subOf_[k] = idx;
        ++subStart_[idx + 1];
    }
    for (label a = 0; a < nSub; ++a)
    {
        subStart_[a + 1] += subStart_[a];
    }

    // Stable counting sort of the cell's parcels by subcell (subStart_
    // used as the cursor, then shifted back)
    for (label k = 0; k < n; ++k)
    {
        const label t = subStart_[subOf_[k]]++;
        subP_[t] = P_[k0 + k];
        subSrc_[t] = src_[k0 + k];
    }
    for (label a = nSub; a > 0; --a)
    {
        subStart_[a] = subStart_[a - 1];
    }
    subStart_[0] = 0;
    for (label a = 0; a < nSub; ++a)
    {
        for (label t = subStart_[a]; t < subStart_[a + 1]; ++t)
        {
            P_[k0 + t] = subP_[t];
            src_[k0 + t] = subSrc_[t];
            subOf_[t] = a;
        }
    }

    return nSub;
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

    {
        autoPtr<OFstream> osPtr
        (
            appendCsv
            (
                cloud.mesh().time(), "granularTemperature.csv",
                "t,T_tr,T_rot,collisions"
            )
        );
        OFstream& os = osPtr();
        os  << t << ',' << Ttr << ',' << Trot << ','
            << collisionsPerParticle_ << nl;
    }
    {
        autoPtr<OFstream> osPtr
        (
            appendCsv
            (
                cloud.mesh().time(), "cloudMomentum.csv",
                "t,Px,Py,Pz,Lx,Ly,Lz,E"
            )
        );
        OFstream& os = osPtr();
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
    DustyCollisionModel<CloudType>(dict, cloud, typeName),
    kernel_(this->coeffDict()),
    seed_(0),
    streamCell_(serialCellIndex(cloud.mesh())),
    resetInterval_
    (
        readCheckedOrDefault
        (
            this->coeffDict(), "resetInterval", 1, allowedLabels::nonNegative()
        )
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
        readCheckedOrDefault
        (
            this->coeffDict(), "temperatureInterval", 1,
            allowedLabels::above(1, true)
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
    nSteps_(0),
    nCollisionStepsTotal_(0),
    stepsMax_(0),
    courantMax_(0),
    opticalDepthMax_(0),
    warnedDt_(false),
    warnedDepth_(false)
{
    const dictionary& coeffs = this->coeffDict();

    // 0: one collision step per time step
    maxCourant_ =
        readCheckedOrDefault
        (
            coeffs, "maxCourant", 0.25, allowedScalars::nonNegative()
        );

    // 0: no subcells
    subcellParcels_ =
        readCheckedOrDefault
        (
            coeffs, "subcellParcels", 0, allowedScalars::nonNegative()
        );
    if (subcellParcels_ != 0)
    {
        checkInRange
        (
            coeffs, "subcellParcels", subcellParcels_,
            allowedScalars::above(1, true)
        );
    }
    if (subcellParcels_ > 0)
    {
        const polyMesh& pm = cloud.mesh();
        cellMin_.setSize(pm.nCells());
        cellSpan_.setSize(pm.nCells());
        const labelListList& cp = pm.cellPoints();
        forAll(cp, celli)
        {
            const boundBox bb(pm.points(), cp[celli], false);
            cellMin_[celli] = bb.min();
            cellSpan_[celli] = bb.span();
        }
    }

    seed_ =
        uint64_t
        (
            readCheckedOrDefault
            (
                coeffs, "seed", 1, allowedLabels::nonNegative()
            )
        );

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

    // (a state written by 0.2 kept it in a dictionary dsmc)
    collisionsPerParticle_ =
        this->template getModelProperty<scalar>
        (
            "collisionsPerParticle",
            cloud.state().subOrEmptyDict("dsmc")
           .template getOrDefault<scalar>("collisionsPerParticle", 0)
        );

    Info<< "dsmc: a_pn " << kernel_.apn() << ", a_pt " << kernel_.apt()
        << " (beta = " << kernel_.beta() << "), seed " << seed_
        << ", resetInterval " << resetInterval_
        << ", maxCourant " << maxCourant_
        << ", subcells "
        << (subcellParcels_ > 0 ? word("adaptive") : word("none")) << endl;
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
            << " per parcel-step), collide CPU time " << t << " s, "
            << 1e9*t*Pstream::nProcs()/ps << " ns per parcel-step"
            << " (core time)" << endl;
        if (maxCourant_ > 0)
        {
            Info<< "dsmc: " << nCollisionStepsTotal_ << " collision steps in "
                << nSteps_ << " time steps (at most " << stepsMax_
                << " in one) for maxCourant " << maxCourant_
                << "; largest Courant number of a parcel in a"
                << " time step " << courantMax_ << endl;
        }
        Info<< "dsmc: largest optical depth of a parcel sharing its cell "
            << returnReduce(opticalDepthMax_, maxOp<scalar>()) << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::DSMCCollision<CloudType>::packByCell()
{
    CloudType& cloud = this->owner();
    const label nCells = cloud.mesh().nCells();
    const label nP = cloud.size();
    reserve(nP);

    cellStart_ = 0;
    {
        const scalar c = constant::mathematical::pi*4.0/3.0;
        label k = 0;
        for (parcelType& p : cloud)
        {
            const label celli = p.cell();
            parcels_[k] = &p;
            cellOf_[k] = celli;
            packedParcel& q = raw_[k];
            q.v = p.U();
            q.omega = p.omega();
            const scalar r = p.rEq();
            q.r = r;
            q.m = c*p.rho()*r*r*r;
            q.w = p.nParticle();
            if (subcellParcels_ > 0)
            {
                xRaw_[k] = p.position();
            }
            ++cellStart_[celli + 1];
            ++k;
        }
    }
    for (label celli = 0; celli < nCells; ++celli)
    {
        cellStart_[celli + 1] += cellStart_[celli];
        cursor_[celli] = cellStart_[celli];
    }
    for (label k = 0; k < nP; ++k)
    {
        const label s = cursor_[cellOf_[k]]++;
        P_[s] = raw_[k];
        src_[s] = k;
        touched_[s] = 0;
    }
}


template<class CloudType>
Foam::scalar Foam::DSMCCollision<CloudType>::sigmaGBound
(
    const label k0,
    const label n,
    const scalar rMax
) const
{
    // Strict bound: |v_i - v_j| <= 2 max |v_k - <v>|
    vector vMean(Zero);
    for (label k = k0; k < k0 + n; ++k)
    {
        vMean += P_[k].v;
    }
    vMean /= n;
    scalar dev2 = 0;
    for (label k = k0; k < k0 + n; ++k)
    {
        dev2 = max(dev2, magSqr(P_[k].v - vMean));
    }
    return constant::mathematical::pi*sqr(2*rMax)*2*sqrt(dev2);
}


template<class CloudType>
Foam::label Foam::DSMCCollision<CloudType>::partner
(
    const label i,
    const label k0,
    const label n,
    const label nSub,
    counterRandom& rnd
) const
{
    label j = -1;
    if (nSub > 1)
    {
        // The partner from i's subcell unless i is alone there
        const label a = subOf_[i - k0];
        const label s0 = subStart_[a];
        const label m = subStart_[a + 1] - s0;
        if (m >= 2)
        {
            j = k0 + s0 + label(rnd.sample01()*(m - 1));
        }
    }
    if (j < 0)
    {
        j = k0 + label(rnd.sample01()*(n - 1));
    }
    if (j >= i)
    {
        ++j;
    }
    return j;
}


template<class CloudType>
bool Foam::DSMCCollision<CloudType>::collidePair
(
    const label i,
    const label j,
    const vector& nij,
    const bool equalWeights,
    const scalar wPair,
    counterRandom& rnd,
    scalar& realColl
)
{
    const scalar mi = P_[i].m, ri = P_[i].r, Ii = 0.4*mi*ri*ri;
    const scalar mj = P_[j].m, rj = P_[j].r, Ij = 0.4*mj*rj*rj;

    if (equalWeights)
    {
        if
        (
            !kernel_.collide
            (
                mi, ri, Ii, P_[i].v, P_[i].omega,
                mj, rj, Ij, P_[j].v, P_[j].omega, nij
            )
        )
        {
            return false;
        }
        touched_[i] = 1;
        touched_[j] = 1;
        realColl += P_[i].w + P_[j].w;
        return true;
    }

    vector vi(P_[i].v), oi(P_[i].omega), vj(P_[j].v), oj(P_[j].omega);
    if (!kernel_.collide(mi, ri, Ii, vi, oi, mj, rj, Ij, vj, oj, nij))
    {
        return false;
    }

    // The lighter parcel always, the heavier one with probability
    // w_light/w_heavy
    const scalar pi_ = P_[j].w/wPair;
    const scalar pj_ = P_[i].w/wPair;
    const scalar u = rnd.sample01();
    if (pi_ >= 1 || u < pi_)
    {
        P_[i].v = vi;
        P_[i].omega = oi;
        touched_[i] = 1;
        realColl += P_[i].w;
    }
    if (pj_ >= 1 || u < pj_)
    {
        P_[j].v = vj;
        P_[j].omega = oj;
        touched_[j] = 1;
        realColl += P_[j].w;
    }
    return true;
}


template<class CloudType>
Foam::label Foam::DSMCCollision<CloudType>::collideInCell
(
    const label celli,
    const bool reset,
    const scalar dt,
    const uint64_t timeIndex
)
{
    using constant::mathematical::pi;

    const label k0 = cellStart_[celli];
    const label n = cellStart_[celli + 1] - k0;

    if (n < 2)
    {
        if (n == 1)
        {
            weightTimeAccum_[celli] += P_[k0].w*dt;
        }
        return 0;
    }

    scalar wMax = 0, wMin = GREAT, sw = 0, rMax = 0;
    for (label k = k0; k < k0 + n; ++k)
    {
        wMax = max(wMax, P_[k].w);
        wMin = min(wMin, P_[k].w);
        sw += P_[k].w;
        rMax = max(rMax, P_[k].r);
    }
    weightTimeAccum_[celli] += sw*dt;
    const bool equalWeights = (wMax - wMin) <= 1e-12*wMax;

    scalar sgMax = sigmaGMax_[celli];
    if (sgMax <= 0 || reset)
    {
        sgMax = sigmaGBound(k0, n, rMax);
        if (sgMax <= 0)
        {
            return 0;
        }
    }

    const label nSub =
        (subcellParcels_ > 0 && n >= 2*subcellParcels_)
      ? sortSubcells(celli, k0, n)
      : 1;

    counterRandom rnd(seed_, timeIndex, uint64_t(streamCell_[celli]));

    const scalar cand =
        min
        (
            0.5*n*(n - 1)*wMax*sgMax*dt/this->owner().mesh().V()[celli],
            scalar(labelMax/2)
        );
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
        const label j = partner(i, k0, n, nSub, rnd);

        const vector g(P_[j].v - P_[i].v);
        const scalar sg = pi*sqr(P_[i].r + P_[j].r)*mag(g);
        if (sg > sgMax)
        {
            sgMax = sg;
        }

        const scalar wPair = max(P_[i].w, P_[j].w);
        if (rnd.sample01()*sgMax*wMax >= sg*wPair)
        {
            continue;
        }

        const scalar u1 = rnd.sample01();
        const scalar u2 = rnd.sample01();
        const vector nij(roughSphereCollision::sampleContactNormal(g, u1, u2));

        if (collidePair(i, j, nij, equalWeights, wPair, rnd, realColl))
        {
            ++nColl;
        }
    }

    // Collisions per real particle in this step: above 1 the time step
    // does not resolve the collision time (warned once)
    if (realColl > sw && !warnedDt_)
    {
        warnedDt_ = true;
        WarningInFunction
            << "cell " << celli << " at t = "
            << this->owner().mesh().time().timeName()
            << ": " << realColl/sw << " collisions per particle in one"
            << " step (" << n << " parcels); a smaller time step"
            << " resolves the collision time better" << endl;
    }

    sigmaGMax_[celli] = sgMax;
    nCollAccum_[celli] += nColl;
    realCollAccum_[celli] += realColl;
    realCollSinceRow_ += realColl;
    return nColl;
}


template<class CloudType>
Foam::label Foam::DSMCCollision<CloudType>::nCollisionSteps(const scalar dt)
{
    CloudType& cloud = this->owner();
    const fvMesh& mesh = cloud.mesh();
    const cellList& cells = mesh.cells();
    const vectorField& Sf = mesh.faceAreas();
    const scalarField& V = mesh.V();
    const Vector<label>& solutionD = mesh.solutionD();

    // The parcels per cell (only those sharing a cell collide)
    cursor_ = 0;
    for (const parcelType& p : cloud)
    {
        ++cursor_[p.cell()];
    }

    // Per parcel, with A = (1/2) sum_f |S_f . v|/|v| its cell's area
    // projected along its velocity v:
    //  - the Courant number dt |v| A/V (the fraction of the cell crossed in
    //    dt), whose largest over all parcels sets the collision steps
    //    (every parcel: a fast parcel alone in its cell may cross a
    //    crowded one within the step);
    //  - for a parcel sharing its cell, its optical depth w pi (2 r)^2/A
    //    (the expected collisions of a particle crossing the cell with the
    //    parcel's w real particles spread over it)
    scalar coMax = 0;
    scalar depthMax = 0;
    label depthCell = -1;
    for (const parcelType& p : cloud)
    {
        const label celli = p.cell();
        // (the velocity in the solved directions: a 2D mesh's empty faces
        // are not crossed)
        vector U(p.U());
        meshTools::constrainDirection(mesh, solutionD, U);
        scalar flux = 0;
        for (const label facei : cells[celli])
        {
            flux += mag(Sf[facei] & U);
        }
        coMax = max(coMax, 0.5*flux*dt/V[celli]);

        if (cursor_[celli] >= 2 && flux > 0)
        {
            const scalar depth =
                p.nParticle()*constant::mathematical::pi*sqr(2*p.rEq())
               *2*mag(U)/flux;
            if (depth > depthMax)
            {
                depthMax = depth;
                depthCell = celli;
            }
        }
    }

    if (depthMax > opticalDepthMax_)
    {
        opticalDepthMax_ = depthMax;
    }
    if (depthMax > opticalDepthWarning && !warnedDepth_)
    {
        warnedDepth_ = true;
        WarningInFunction
            << "cell " << depthCell << " at t = " << mesh.time().timeName()
            << ": a parcel of optical depth " << depthMax << " (above "
            << opticalDepthWarning << ": its nParticle real particles"
            << " collide as one, so the collisions depend on the number of"
            << " parcels; about " << ceil(depthMax/opticalDepthWarning)
            << " times the parcels bring it below)" << endl;
    }

    if (maxCourant_ <= 0)
    {
        return 1;
    }

    reduce(coMax, maxOp<scalar>());
    courantMax_ = max(courantMax_, coMax);

    const scalar n = ceil(coMax/maxCourant_);
    const label nSteps =
        n < 1 ? 1 : (n > scalar(labelMax/2) ? labelMax/2 : label(n));
    stepsMax_ = max(stepsMax_, nSteps);
    return nSteps;
}


template<class CloudType>
void Foam::DSMCCollision<CloudType>::collide
(
    const scalar dt,
    const label subStep,
    const label nSteps
)
{
    CloudType& cloud = this->owner();
    const fvMesh& mesh = cloud.mesh();
    const Time& runTime = mesh.time();
    const bool lastSubStep = (subStep == nSteps - 1);

    // The random streams of (seed, time index, cell); a time step's
    // further collision steps mix their index in (the first one's stream
    // is that of an undivided step)
    const uint64_t timeIndex =
        uint64_t(runTime.timeIndex()) ^ (uint64_t(subStep) << 40);

    if (writeTemperature_ && runTime.timeIndex() == 1 && subStep == 0)
    {
        writeTemperatures(runTime.value() - runTime.deltaTValue(), true);
    }

    const double start = threadCpuTime();

    // 1. The parcels' data in cloud order, sorted by cell into P_
    packByCell();
    const label nP = cloud.size();

    // 2. NTC in every cell
    const bool reset =
        resetInterval_ > 0
     && (uint64_t(runTime.timeIndex()) % uint64_t(resetInterval_)) == 0;
    scalar nCollStep = 0;
    for (label celli = 0; celli < mesh.nCells(); ++celli)
    {
        nCollStep += collideInCell(celli, reset, dt, timeIndex);
    }

    // 3. Write the changed velocities back
    for (label k = 0; k < nP; ++k)
    {
        if (touched_[k])
        {
            parcelType& p = *parcels_[src_[k]];
            p.U() = P_[k].v;
            p.omega() = P_[k].omega;
        }
    }

    collideTime_ += threadCpuTime() - start;
    parcelSteps_ += nP;
    nCollisionsTotal_ += nCollStep;
    ++nCollisionStepsTotal_;
    if (!lastSubStep)
    {
        return;
    }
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

    Info<< "dsmc: " << returnReduce(sum(nCollAccum_), sumOp<scalar>())
        << " collisions in " << nStepsAccum_ << " steps since the last write"
        << endl;

    self.nCollAccum_ = 0;
    self.realCollAccum_ = 0;
    self.weightTimeAccum_ = 0;
    self.nStepsAccum_ = 0;

    self.setModelProperty("collisionsPerParticle", collisionsPerParticle_);
}


// ************************************************************************* //
