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

#include "CloudBlockInjection.H"
#include "checkedRead.H"
#include "meshSearch.H"
#include "randomOrientation.H"
#include "clockTime.H"
#include "SortableList.H"
#include "streamSeed.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::CloudBlockInjection<CloudType>::CloudBlockInjection
(
    const dictionary& dict,
    CloudType& cloud
)
:
    CloudBlockInjection<CloudType>(dict, cloud, typeName)
{}


template<class CloudType>
Foam::CloudBlockInjection<CloudType>::CloudBlockInjection
(
    const dictionary& dict,
    CloudType& cloud,
    const word& type
)
:
    DustyInjectionModel<CloudType>(dict, cloud, type),
    SOI_(this->coeffDict().template getOrDefault<scalar>("SOI", 0)),
    origin_(this->coeffDict().template get<vector>("origin")),
    length_
    (
        readChecked(this->coeffDict(), "length", allowedScalars::positive())
    ),
    width_
    (
        readChecked(this->coeffDict(), "width", allowedScalars::positive())
    ),
    volumeFraction_
    (
        readChecked
        (
            this->coeffDict(), "volumeFraction", allowedScalars::open(0, 1)
        )
    ),
    nParcels_
    (
        readChecked
        (
            this->coeffDict(), "nParcels", allowedLabels::above(1, true)
        )
    ),
    density_
    (
        readChecked(this->coeffDict(), "density", allowedScalars::positive())
    ),
    gasVelocity_(true),
    U0_(Zero),
    omega0_(this->coeffDict().template getOrDefault<vector>("omega", Zero)),
    seed_
    (
        readCheckedOrDefault
        (
            this->coeffDict(), "seed", 1, allowedLabels::nonNegative()
        )
    ),
    stratified_(false),
    size_(sizeDistribution::New(this->coeffDict().subDict("sizeDistribution"))),
    shapes_(this->coeffDict().subDict("shapes")),
    injected_(false),
    realisation_(0),
    locateTime_(0),
    nParticle_(0)
{
    const dictionary& coeffs = this->coeffDict();

    if (coeffs.subDict("shapes").found("a"))
    {
        FatalIOErrorInFunction(coeffs.subDict("shapes"))
            << "entry a: the particle size comes from sizeDistribution"
            << " (size = 2a); remove a from shapes" << exit(FatalIOError);
    }

    const entry& e = coeffs.lookupEntry("velocity", keyType::LITERAL);
    ITstream& is = e.stream();
    if (is.size() && is[0].isWord())
    {
        const word w(is[0].wordToken());
        if (w != "gas")
        {
            FatalIOErrorInFunction(coeffs)
                << "entry velocity: 'gas' or a vector, not " << w
                << exit(FatalIOError);
        }
    }
    else
    {
        gasVelocity_ = false;
        U0_ = coeffs.template get<vector>("velocity");
    }

    stratified_ =
        readCheckedOrDefault
        (
            coeffs, "positionSampling", "random", {"random", "stratified"}
        ) == "stratified";

    cloud.setCutDepth(shapes_.cut());

    injected_ =
        this->template getBaseProperty<bool>("injected", false);
    realisation_ = this->template getBaseProperty<label>("realisation", 0);
    this->getBaseProperty("SOI", SOI_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::CloudBlockInjection<CloudType>::findCell
(
    const point& x,
    const label seedCell
) const
{
    const fvMesh& mesh = this->owner().mesh();
    if (!mesh.bounds().contains(x))
    {
        return -1;
    }
    if (!search_.valid())
    {
        search_.reset(new meshSearch(mesh));
    }
    label celli = -1;
    if (seedCell >= 0)
    {
        celli = search_->findCell(x, seedCell);
    }
    if (celli < 0)
    {
        celli = search_->findCell(x, -1, true);
    }
    return celli;
}


template<class CloudType>
void Foam::CloudBlockInjection<CloudType>::blockExtent
(
    const direction d,
    scalar& lo,
    scalar& span
) const
{
    if (d == vector::X)
    {
        lo = origin_.x();
        span = length_;
    }
    else if (d == vector::Y)
    {
        lo = origin_.y();
        span = width_;
    }
    else
    {
        lo = globalBounds_.min()[d];
        span = globalBounds_.span()[d];
    }
}


template<class CloudType>
void Foam::CloudBlockInjection<CloudType>::drawCandidate
(
    const label i,
    point& x,
    label& shapeType,
    vector& halfAxes,
    quaternion& orientation
) const
{
    const fvMesh& mesh = this->owner().mesh();

    // The global bounds: a candidate is the same on every rank
    const boundBox& bb = globalBounds_;

    // The stream's first draw places the candidate in y, the second in x
    // (the order GCC gave the arguments of the point constructor that did
    // this before: kept, so the clouds stay those of earlier versions)
    Random rnd(streamSeed(seed_, i, realisation_));
    scalar lo, span;
    blockExtent(vector::Y, lo, span);
    x.y() = lo + span*rnd.sample01<scalar>();
    blockExtent(vector::X, lo, span);
    x.x() = lo + span*rnd.sample01<scalar>();
    x.z() = 0.5*(bb.min().z() + bb.max().z());
    const scalar zRand = rnd.sample01<scalar>();
    if (mesh.nSolutionD() != 2)
    {
        blockExtent(vector::Z, lo, span);
        x.z() = lo + span*zRand;
    }

    const particleShape::shapeType type = shapes_.sampleType(rnd);
    const scalar d = size_->sample(rnd);
    halfAxes = shapes_.sampleHalfAxes(type, 0.5*d, rnd);
    shapeType = static_cast<label>(type);
    orientation = uniformRandomOrientation(rnd);
}


template<class CloudType>
void Foam::CloudBlockInjection<CloudType>::generate()
{
    const fvMesh& mesh = this->owner().mesh();
    globalBounds_ = boundBox(mesh.points(), true);
    const scalar Vblock = length_*width_*globalBounds_.span().z();

    positions_.setSize(nParcels_);
    scalar sumVp = 0;
    scalar maxSize = 0;
    label type;
    vector halfAxes;
    quaternion q;

    for (label i = 0; i < nParcels_; ++i)
    {
        drawCandidate(i, positions_[i], type, halfAxes, q);
        sumVp += particleShape(type, halfAxes, shapes_.cut()).volume();
        maxSize = max(maxSize, 2*cmptMax(halfAxes));
    }

    nParticle_ = volumeFraction_*Vblock/sumVp;

    if (stratified_)
    {
        stratify();
    }

    checkSizes(maxSize);
}


template<class CloudType>
void Foam::CloudBlockInjection<CloudType>::stratify()
{
    const fvMesh& mesh = this->owner().mesh();
    const label n = positions_.size();

    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (d == vector::Z && mesh.nSolutionD() == 2)
        {
            continue;
        }
        scalar lo, span;
        blockExtent(d, lo, span);

        // The slice of each candidate: a random permutation (Fisher-Yates)
        // from the direction's own stream, the same on every rank
        labelList slice(identity(n));
        Random rnd(streamSeed(seed_, -1 - label(d), realisation_));
        for (label i = n - 1; i > 0; --i)
        {
            Swap(slice[i], slice[rnd.position<label>(0, i)]);
        }

        forAll(positions_, i)
        {
            const scalar u = (positions_[i][d] - lo)/span;
            positions_[i][d] = lo + span*((slice[i] + u)/n);
        }
    }
}


template<class CloudType>
void Foam::CloudBlockInjection<CloudType>::checkSizes
(
    const scalar maxSize
) const
{
    const dictionary& coeffs = this->coeffDict();
    const fvMesh& mesh = this->owner().mesh();

    // The smallest extent of the mesh in the solved directions
    scalar extent = GREAT;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (mesh.solutionD()[d] == 1)
        {
            extent = min(extent, globalBounds_.span()[d]);
        }
    }
    const scalar limit =
        coeffs.getOrDefault<scalar>("maxParticleSize", 0.01*extent);

    if (maxSize > limit)
    {
        FatalIOErrorInFunction(coeffs.subDict("sizeDistribution"))
            << "sizeDistribution gives particles up to " << maxSize
            << " m, more than maxParticleSize " << limit << " m (default:"
            << " 1 % of the smallest extent of the mesh, " << extent
            << " m): a particle of the size of the body or the domain is"
            << " outside the model. Check the size law (sigma, mostProbable,"
            << " d; SI units: metres), or set maxParticleSize in "
            << coeffs.dictName() << " if you mean it" << exit(FatalIOError);
    }

    if (nParticle_ < 1)
    {
        WarningInFunction
            << "nParcels " << nParcels_ << " gives " << nParticle_
            << " real particles per parcel (< 1): the cloud of"
            << " volumeFraction " << volumeFraction_ << " holds fewer real"
            << " particles than parcels; a parcel stands for a fraction of a"
            << " particle. Use fewer parcels (at most about "
            << label(nParcels_*nParticle_) << ")" << endl;
    }
}


template<class CloudType>
void Foam::CloudBlockInjection<CloudType>::addCandidate
(
    const label i,
    const point& x,
    const label celli
)
{
    CloudType& cloud = this->owner();

    point x0;
    label type;
    vector halfAxes;
    quaternion q;
    drawCandidate(i, x0, type, halfAxes, q);

    const vector U = gasVelocity_ ? cloud.gas().cellState(celli).U : U0_;
    const particleShape shape(type, halfAxes, shapes_.cut());

    typename CloudType::parcelType* p = new typename CloudType::parcelType
    (
        cloud.mesh(), x, celli, U, omega0_, q, halfAxes, density_,
        shape.volumeEquivalentRadius(), nParticle_, type
    );

    // The parcel's identity is its candidate: the same on any number of
    // ranks (parcel histories, comparisons of decompositions)
    p->origProc() = 0;
    p->origId() = realisation_*nParcels_ + i;

    cloud.addParcel(p);
}


template<class CloudType>
void Foam::CloudBlockInjection<CloudType>::inject()
{
    CloudType& cloud = this->owner();
    const fvMesh& mesh = cloud.mesh();
    const Time& runTime = mesh.time();

    if (injected_ || runTime.value() + 0.5*runTime.deltaTValue() < SOI_)
    {
        return;
    }

    const clockTime clock;

    generate();

    // Walk order: strips across y, x alternating, so neighbours are close
    const scalar strip = max(width_/20, SMALL);
    SortableList<scalar> key(nParcels_);
    forAll(positions_, i)
    {
        const label s = label((positions_[i].y() - origin_.y())/strip);
        const scalar xi = (positions_[i].x() - origin_.x())/length_;
        key[i] = s + ((s % 2) ? 1 - xi : xi)*0.999;
    }
    key.sort();
    const labelList& order = key.indices();

    label seedCell = -1;
    label nFound = 0;

    for (const label i : order)
    {
        const point& x = positions_[i];
        const label celli = findCell(x, seedCell);
        if (celli < 0)
        {
            continue;
        }
        seedCell = celli;
        ++nFound;

        addCandidate(i, x, celli);
    }

    locateTime_ = clock.elapsedTime();

    const label nFoundTotal = returnReduce(nFound, sumOp<label>());
    if (Pstream::master())
    {
        for (label i = nFoundTotal; i < nParcels_; ++i)
        {
            cloud.recordLostInjection(origin_, "not located in the mesh");
        }
    }

    injected_ = true;
    this->setBaseProperty("injected", true);
    this->setBaseProperty("nParticle", nParticle_);

    Info<< "cloudBlock: " << nFoundTotal << " of " << nParcels_
        << " parcels injected at t = " << runTime.timeName()
        << ", " << nParticle_ << " particles per parcel, located in "
        << returnReduce(locateTime_, maxOp<scalar>()) << " s ("
        << 1e6*returnReduce(locateTime_, maxOp<scalar>())/max(nParcels_, 1)
        << " us per parcel)" << endl;

    // The candidates and the search are not needed any more
    search_.clear();
    positions_.clear();
}


template<class CloudType>
bool Foam::CloudBlockInjection<CloudType>::newRealisation()
{
    ++realisation_;
    SOI_ = this->owner().mesh().time().value();
    injected_ = false;
    positions_.clear();
    this->setBaseProperty("realisation", realisation_);
    this->setBaseProperty("SOI", SOI_);
    this->setBaseProperty("injected", false);
    return true;
}


// ************************************************************************* //
