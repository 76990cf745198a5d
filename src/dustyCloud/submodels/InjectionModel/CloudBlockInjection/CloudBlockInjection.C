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
#include "meshSearch.H"
#include "randomOrientation.H"
#include "clockTime.H"
#include "SortableList.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::CloudBlockInjection<CloudType>::readInRange
(
    const word& key,
    const scalar lo,
    const scalar hi,
    const bool closedHi
) const
{
    const scalar v = this->coeffDict().template get<scalar>(key);
    if (!(v > lo) || (closedHi ? v > hi : !(v < hi)))
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "entry " << key << " = " << v << " out of range ("
            << lo << ", " << hi << (closedHi ? "]" : ")")
            << exit(FatalIOError);
    }
    return v;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::CloudBlockInjection<CloudType>::CloudBlockInjection
(
    const dictionary& dict,
    CloudType& cloud
)
:
    InjectionModel<CloudType>(dict, cloud, typeName),
    SOI_(this->coeffDict().template getOrDefault<scalar>("SOI", 0)),
    origin_(this->coeffDict().template get<vector>("origin")),
    length_(readInRange("length", 0, GREAT)),
    width_(readInRange("width", 0, GREAT)),
    volumeFraction_(readInRange("volumeFraction", 0, 1)),
    nParcels_(this->coeffDict().template get<label>("nParcels")),
    density_(readInRange("density", 0, GREAT)),
    gasVelocity_(true),
    U0_(Zero),
    omega0_(this->coeffDict().template getOrDefault<vector>("omega", Zero)),
    seed_(this->coeffDict().template getOrDefault<label>("seed", 1)),
    size_(sizeDistribution::New(this->coeffDict().subDict("sizeDistribution"))),
    shapes_(this->coeffDict().subDict("shapes")),
    injected_(false),
    locateTime_(0)
{
    const dictionary& coeffs = this->coeffDict();

    if (nParcels_ < 1)
    {
        FatalIOErrorInFunction(coeffs)
            << "entry nParcels = " << nParcels_ << " must be >= 1"
            << exit(FatalIOError);
    }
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

    cloud.setCutDepth(shapes_.cut());

    injected_ =
        cloud.state().subOrEmptyDict("injection")
       .template getOrDefault<bool>("injected", false);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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

    const boundBox& bb = mesh.bounds();
    const bool twoD = mesh.nSolutionD() == 2;
    const scalar depth = bb.span().z();
    const scalar zMid = 0.5*(bb.min().z() + bb.max().z());
    const scalar Vblock = length_*width_*depth;

    // Candidates: the same on every rank, each from its own random stream
    List<point> positions(nParcels_);
    List<vector> halfAxes(nParcels_);
    List<quaternion> orientations(nParcels_);
    labelList shapes(nParcels_);
    scalar sumVp = 0;

    for (label i = 0; i < nParcels_; ++i)
    {
        Random rnd(label((seed_*2654435761u + i*40503u) % 2147483647u));
        point x
        (
            origin_.x() + length_*rnd.sample01<scalar>(),
            origin_.y() + width_*rnd.sample01<scalar>(),
            zMid
        );
        const scalar zRand = rnd.sample01<scalar>();
        if (!twoD)
        {
            x.z() = bb.min().z() + depth*zRand;
        }
        positions[i] = x;

        const particleShape::shapeType type = shapes_.sampleType(rnd);
        const scalar d = size_->sample(rnd);
        halfAxes[i] = shapes_.sampleHalfAxes(type, 0.5*d, rnd);
        shapes[i] = static_cast<label>(type);
        orientations[i] = uniformRandomOrientation(rnd);

        sumVp += particleShape(type, halfAxes[i], shapes_.cut()).volume();
    }

    const scalar nParticle = volumeFraction_*Vblock/sumVp;

    // Walk order: strips across y, x alternating, so neighbours are close
    const scalar strip = max(width_/20, SMALL);
    SortableList<scalar> key(nParcels_);
    forAll(positions, i)
    {
        const label s = label((positions[i].y() - origin_.y())/strip);
        const scalar xi = (positions[i].x() - origin_.x())/length_;
        key[i] = s + ((s % 2) ? 1 - xi : xi)*0.999;
    }
    key.sort();
    const labelList& order = key.indices();

    const meshSearch search(mesh);
    label seedCell = -1;
    label nFound = 0;

    for (const label i : order)
    {
        const point& x = positions[i];
        if (!bb.contains(x))
        {
            continue;
        }

        label celli = -1;
        if (seedCell >= 0)
        {
            celli = search.findCell(x, seedCell);
        }
        if (celli < 0)
        {
            celli = search.findCell(x, -1, true);
        }
        if (celli < 0)
        {
            continue;
        }
        seedCell = celli;
        ++nFound;

        const vector U =
            gasVelocity_ ? cloud.gas().cellState(celli).U : U0_;

        const particleShape shape(shapes[i], halfAxes[i], shapes_.cut());

        cloud.addParcel
        (
            new typename CloudType::parcelType
            (
                mesh, x, celli, U, omega0_, orientations[i], halfAxes[i],
                density_, shape.volumeEquivalentRadius(), nParticle,
                shapes[i]
            )
        );
    }

    locateTime_ = clock.elapsedTime();

    const label nFoundTotal = returnReduce(nFound, sumOp<label>());
    if (Pstream::master())
    {
        for (label i = nFoundTotal; i < nParcels_; ++i)
        {
            cloud.recordLostInjection(origin_);
        }
    }

    injected_ = true;
    dictionary& st = cloud.state();
    if (!st.found("injection"))
    {
        st.add("injection", dictionary());
    }
    st.subDict("injection").set("injected", true);
    st.subDict("injection").set("nParticle", nParticle);

    Info<< "cloudBlock: " << nFoundTotal << " of " << nParcels_
        << " parcels injected at t = " << runTime.timeName()
        << ", " << nParticle << " particles per parcel, located in "
        << returnReduce(locateTime_, maxOp<scalar>()) << " s ("
        << 1e6*returnReduce(locateTime_, maxOp<scalar>())/max(nParcels_, 1)
        << " us per parcel)" << endl;
}


// ************************************************************************* //
