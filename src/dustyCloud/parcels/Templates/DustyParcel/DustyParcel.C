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

#include "DustyParcel.H"
#include "meshTools.H"
#include "wallPolyPatch.H"
#include "processorPolyPatch.H"
#include "frozenGas.H"
#include "particleShape.H"
#include "rigidBodyRotation.H"
#include "cellPlanes.H"
#include "barycentric.H"
#include "tetIndices.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class ParcelType>
Foam::scalar Foam::DustyParcel<ParcelType>::courantLimitedStep
(
    const Vector<label>& solutionD,
    const scalar maxLength,
    const scalar dtRemaining
) const
{
    vector Utrack(U_);
    constrainDirection(solutionD, Utrack);
    const scalar magU = mag(Utrack);
    return magU*dtRemaining > maxLength ? maxLength/magU : dtRemaining;
}


template<class ParcelType>
Foam::scalar Foam::DustyParcel<ParcelType>::timeAlongTrack
(
    const vector& s,
    const scalar remaining,
    const scalar h,
    const vector& dU,
    const scalar k
) const
{
    scalar t = (1 - remaining)*h;
    const scalar magS = mag(s);
    if (magS > VSMALL)
    {
        const vector sHat = s/magS;
        const scalar target = (1 - remaining)*magS;
        for (int iter = 0; iter < 2; ++iter)
        {
            scalar p1, p2;
            phi12(t*k, p1, p2);
            const scalar g = sHat & (U_*t + dU*(t*t)*p2);
            const scalar dg = sHat & (U_ + dU*t*p1);
            if (mag(dg) < VSMALL) break;
            t = min(max(t - (g - target)/dg, 0), h);
        }
    }
    return t;
}


template<class ParcelType>
void Foam::DustyParcel<ParcelType>::bodyInertia
(
    const particleShape& shape,
    vector& J,
    vector& rateFactors
) const
{
    J = shape.inertiaPerMass();
    const scalar IeqPerMass =
        particleShape(particleShape::shapeType::sphere, rEq_, rEq_, rEq_)
       .inertiaPerMass().x();
    rateFactors = cmptDivide(vector::uniform(IeqPerMass), J);
}


template<class ParcelType>
Foam::vector Foam::DustyParcel<ParcelType>::predictBodySpin
(
    const vector& J,
    const vector& kAxes,
    const vector& OmegaGas,
    const scalar t
) const
{
    return
        rigidBodyRotation::predict(J, kAxes, OmegaGas, omega_, orientation_, t);
}


template<class ParcelType>
void Foam::DustyParcel<ParcelType>::rotateBody
(
    const vector& J,
    const vector& kAxes,
    const vector& OmegaGas,
    const scalar t
)
{
    rigidBodyRotation::step(J, kAxes, OmegaGas, omega_, orientation_, t);
}


template<class ParcelType>
void Foam::DustyParcel<ParcelType>::locateAt
(
    const cellPlanes& planes,
    const vector& x,
    const label c
)
{
    const polyMesh& mesh = this->mesh();

    // The barycentric coordinates of x in the tets of the face of c whose
    // pyramid (apex: the cell centre) holds x; in the one where x is the
    // most inside, negative round-off clamped as particle's tracking does
    const point& cc = mesh.cellCentres()[c];
    const label facei = planes.pyramidFace(c, x, cc);
    const face& f = mesh.faces()[facei];
    const label nTets = f.size() - 2;

    // The tets of tetIndices(c, facei, tetPti).tet(mesh), without its
    // mesh look-ups per tet (tetIndices::faceTriIs: base point, then the
    // tetPti-th edge of the face, reversed for the neighbour)
    const pointField& points = mesh.points();
    const label faceBasePtI = max(mesh.tetBasePtIs()[facei], label(0));
    const bool owner = mesh.faceOwner()[facei] == c;
    const point& basePt = points[f[faceBasePtI]];

    barycentric yBest(Zero);
    scalar minBest = -VGREAT;
    label tetPtBest = -1;
    for (label tetPti = 1; tetPti <= nTets; ++tetPti)
    {
        label facePtI = (tetPti + faceBasePtI) % f.size();
        label faceOtherPtI = f.fcIndex(facePtI);
        if (!owner)
        {
            Swap(facePtI, faceOtherPtI);
        }
        const barycentric y
        (
            tetPointRef
            (
                cc, basePt, points[f[facePtI]], points[f[faceOtherPtI]]
            ).pointToBarycentric(x)
        );
        const scalar m = cmptMin(y);
        if (m > minBest)
        {
            minBest = m;
            yBest = y;
            tetPtBest = tetPti;
        }
        if (m >= 0)
        {
            break;
        }
    }

    barycentric& coordinates = const_cast<barycentric&>(this->coordinates());
    this->cell() = c;
    this->face() = -1;

    if (minBest > -1e-9)
    {
        for (direction i = 0; i < 4; ++i)
        {
            yBest.replace(i, max(yBest[i], scalar(0)));
        }
        // (particle's own coordinates are writable only through its
        // tracking; the object is not const)
        coordinates = yBest/cmptSum(yBest);
        this->tetFace() = facei;
        this->tetPt() = tetPtBest;
        return;
    }

    // Not found by the pyramid (not expected in a qualifying cell): as
    // particle::locate (private in v1912), from (almost) the centre of c
    // in its first tet, tracked to x
    coordinates = barycentric(1 - 3*SMALL, SMALL, SMALL, SMALL);
    this->tetFace() = mesh.cells()[c][0];
    this->tetPt() = 1;
    this->trackToFace(x - this->position(), 0);
}


template<class ParcelType>
Foam::vector Foam::DustyParcel<ParcelType>::stationaryPosition() const
{
    const polyMesh& mesh = this->mesh();
    if (mesh.moving())
    {
        return this->position();
    }

    // particle::position() (stationaryTetTransform() & coordinates())
    // with the tet's points looked up once (tetIndices::faceTriIs): the
    // same arithmetic, the same value
    const label facei = this->tetFace();
    const face& f = mesh.faces()[facei];
    const label faceBasePtI = max(mesh.tetBasePtIs()[facei], label(0));
    label facePtI = (this->tetPt() + faceBasePtI) % f.size();
    label faceOtherPtI = f.fcIndex(facePtI);
    if (mesh.faceOwner()[facei] != this->cell())
    {
        Swap(facePtI, faceOtherPtI);
    }

    const pointField& points = mesh.points();
    const vector& a = mesh.cellCentres()[this->cell()];
    const vector& b = points[f[faceBasePtI]];
    const vector& c = points[f[facePtI]];
    const vector& d = points[f[faceOtherPtI]];
    const barycentric& y = this->coordinates();

    return
        vector
        (
            a.x()*y.a() + b.x()*y.b() + c.x()*y.c() + d.x()*y.d(),
            a.y()*y.a() + b.y()*y.b() + c.y()*y.c() + d.y()*y.d(),
            a.z()*y.a() + b.z()*y.b() + c.z()*y.c() + d.z()*y.d()
        );
}


template<class ParcelType>
template<class TrackCloudType>
bool Foam::DustyParcel<ParcelType>::move
(
    TrackCloudType& cloud,
    trackingData& td,
    const scalar trackTime
)
{
    typename TrackCloudType::parcelType& p =
        static_cast<typename TrackCloudType::parcelType&>(*this);

    td.switchProcessor = false;
    td.keepParticle = true;

    const polyMesh& mesh = cloud.pMesh();
    const scalar maxCo = cloud.maxCo();
    const label maxSubSteps = cloud.maxSubSteps();

    // A non-sphere's principal moments of inertia per unit mass J (body
    // frame), and the factors turning the rotational rate of the
    // volume-equivalent sphere, k/I_eq, into the axes' rates k/J_i
    vector J(Zero);
    vector rateFactors(Zero);
    if (shape_)
    {
        bodyInertia(cloud.shape(p), J, rateFactors);
    }

    // Rates of the motion (see DustyParcel.H): those of the previous
    // sub-step's mid-step state serve as the predictor's while the parcel
    // stays in its cell, so such a sub-step evaluates the rates once; they
    // are evaluated at the start state at the first sub-step, in a new cell
    // (the gas changes there, and a parcel continuing on another rank
    // starts afresh: any decomposition gives the serial result) and after
    // a wall interaction changed the velocity
    scalar k = 0, kOmega = 0;
    vector aM(Zero);
    label ratesCell = -1;

    // The solution directions (a reduced-D mesh's others are constrained)
    const Vector<label>& solutionD = mesh.solutionD();

    // The 2D mesh's correction of the position's drift out of the mesh
    // centre plane (round-off only: the displacement is in the plane),
    // once per step (particle::deviationFromMeshCentre, its position kept
    // for the first sub-step followed by position)
    vector x0(stationaryPosition());
    vector deviation(Zero);
    if (cmptMin(mesh.geometricD()) == -1)
    {
        vector x0C(x0);
        meshTools::constrainToMeshCentre(mesh, x0C);
        deviation = x0 - x0C;
    }
    bool x0Valid = true;

    // Inside convex cells (cellPlanes) with cell interpolation the parcel
    // is followed by its position x and cell c alone: a sub-step's track
    // x -> x + s leaves the cell where it first crosses one of the cell's
    // face planes, and an internal face leads to the neighbour, without
    // OpenFOAM's barycentric walk through the cell's tetrahedra (the same
    // path: a convex cell with planar faces is the union of its tets).
    // The barycentric state is set from x before a sub-step that reaches a
    // boundary face (walls, outlets, processor patches: the ordinary track
    // and hitFace then handle it) and at the end of the step
    const cellPlanes& planes = cloud.planes();
    const bool cellInterpolation =
        cloud.gas().interpolation() == frozenGas::interpolationType::cell;
    const bool byPosition = cellInterpolation && cloud.trackByPosition();
    bool located = true;
    vector x(Zero);
    label c = -1;

    // The face through which the parcel entered its cell in this step's
    // previous sub-step (-1: none): an internal face, or the processor face
    // of a parcel that has just come over from another rank (it sits on
    // that face: particle::correctAfterParallelTransfer), so a track turned
    // back across a processor face slides along it as across an internal
    // face, on any number of ranks, instead of going back and forth
    // between the ranks without end
    label entryFace = -1;
    if
    (
        p.face() >= 0
     && !mesh.isInternalFace(p.face())
     && isA<processorPolyPatch>
        (
            mesh.boundaryMesh()[mesh.boundaryMesh().whichPatch(p.face())]
        )
    )
    {
        entryFace = p.face();
    }

    while (td.keepParticle && !td.switchProcessor && p.stepFraction() < 1)
    {
        if (++subSteps_ > maxSubSteps)
        {
            // Never dropped silently: counted and reported by the cloud
            if (!located)
            {
                locateAt(planes, x, c);
                located = true;
            }
            cloud.recordLost(p, "no progress after maxSubSteps sub-steps");
            td.keepParticle = false;
            break;
        }

        const label celli = located ? p.cell() : c;
        const scalar dtRemaining = (1 - p.stepFraction())*trackTime;

        const scalar h =
            courantLimitedStep
            (
                solutionD, maxCo*cloud.cellLength(celli), dtRemaining
            );

        const frozenGas& fg = cloud.gas();
        frozenGas::state interpolated;
        if (!cellInterpolation)
        {
            interpolated =
                fg.stateAt(p.coordinates(), p.currentTetIndices(), celli);
        }
        const frozenGas::state& gas =
            cellInterpolation ? fg.cellState(celli) : interpolated;

        // Exponential midpoint: rates at the state predicted at h/2. The
        // predictor needs its rates to first order only: the previous
        // sub-step's, O(h) away, keep the step second order (doc/derivations.md
        // sect. 2)
        if (celli != ratesCell)
        {
            cloud.rates(p, celli, gas, U_, omega_, k, aM, kOmega);
            ratesCell = celli;
        }

        const vector dU0 = k*(gas.U - U_) + aM;
        const vector Uh = U_ + dU0*(0.5*h)*phi1(0.5*h*k);
        const vector omegah
        (
            predictSpin(J, kOmega*rateFactors, gas.Omega, kOmega, 0.5*h)
        );

        cloud.rates(p, celli, gas, Uh, omegah, k, aM, kOmega);

        const vector dU = k*(gas.U - U_) + aM;

        // Exact displacement over h, constrained for a reduced-D mesh
        scalar phi1h, phi2h;
        phi12(h*k, phi1h, phi2h);
        vector s = U_*h + dU*(h*h)*phi2h;
        constrainDirection(solutionD, s);
        s -= deviation;
        deviation = Zero;

        if (byPosition && planes.convex(celli))
        {
            if (located)
            {
                x = x0Valid ? x0 : p.position();
                c = celli;
                located = false;
            }

            label facei = -1;
            scalar lambda = planes.exit(celli, x, s, facei);

            // Leaving at once through the face it has just entered by: the
            // gas of the two cells turns the track back and forth across
            // that face (a track along it), which would cost sub-steps of
            // no length until maxSubSteps. The parcel slides along the
            // face instead: the displacement's component out through it
            // is dropped for this sub-step (the velocity keeps its own)
            if (facei >= 0 && facei == entryFace && lambda < 1e-9)
            {
                slideAlongFace(mesh, celli, facei, s);
                lambda = planes.exit(celli, x, s, facei);
            }
            entryFace = -1;

            if (facei < 0)
            {
                // Ends inside the cell
                x += s;
                p.stepFraction() =
                    h < dtRemaining ? p.stepFraction() + h/trackTime : 1;
                rotate(J, kOmega*rateFactors, gas.Omega, kOmega, h);
                U_ += dU*h*phi1h;
                continue;
            }

            if (mesh.isInternalFace(facei))
            {
                const label own = mesh.faceOwner()[facei];
                const label next =
                    (own == c) ? mesh.faceNeighbour()[facei] : own;

                if (planes.convex(next))
                {
                    // Into the neighbour through an internal face
                    const scalar t = timeAlongTrack(s, 1 - lambda, h, dU, k);
                    x += lambda*s;
                    p.stepFraction() += t/trackTime;
                    rotate(J, kOmega*rateFactors, gas.Omega, kOmega, t);
                    U_ += dU*t*(t == h ? phi1h : phi1(t*k));
                    c = next;
                    entryFace = facei;
                    continue;
                }
            }

            // A boundary face, or a neighbour that does not qualify: this
            // sub-step is tracked as usual (and then the barycentric walk
            // until the parcel is in a qualifying cell again)
            locateAt(planes, x, c);
            located = true;
        }

        // Still on the face it has just crossed (or come over from another
        // rank by), and turned back out through it: the slide above, for
        // the barycentric track
        if (entryFace >= 0 && p.face() == entryFace)
        {
            slideAlongFace(mesh, p.cell(), entryFace, s);
        }
        entryFace = -1;

        const scalar sf0 = p.stepFraction();
        x0Valid = false;
        const scalar remaining = p.trackToFace(s, h/trackTime);

        // Time actually used
        scalar t = h;
        if (remaining > 0)
        {
            t = timeAlongTrack(s, remaining, h, dU, k);
            p.stepFraction() = sf0 + t/trackTime;
        }

        rotate(J, kOmega*rateFactors, gas.Omega, kOmega, t);

        U_ += dU*t*(t == h ? phi1h : phi1(t*k));

        const vector U1(U_);
        p.hitFace(s, cloud, td);
        if (U_ != U1)
        {
            // A wall interaction: the rates of before the impact are not a
            // predictor for after it
            ratesCell = -1;
        }

        // The internal face the track crossed into the next cell by
        if (p.face() >= 0 && mesh.isInternalFace(p.face()))
        {
            entryFace = p.face();
        }
    }

    if (!located)
    {
        locateAt(planes, x, c);
    }

    return td.keepParticle;
}


template<class ParcelType>
template<class TrackCloudType>
bool Foam::DustyParcel<ParcelType>::hitPatch
(
    TrackCloudType& cloud,
    trackingData& td
)
{
    const polyPatch& pp = this->mesh().boundaryMesh()[this->patch()];

    // Plain patches (inlet, outlet, far field) take the parcel out
    if (pp.type() == polyPatch::typeName)
    {
        cloud.recordEscape
        (
            static_cast<typename TrackCloudType::parcelType&>(*this),
            this->patch()
        );
        td.keepParticle = false;
        return true;
    }

    return false;
}


template<class ParcelType>
template<class TrackCloudType>
void Foam::DustyParcel<ParcelType>::hitProcessorPatch
(
    TrackCloudType&,
    trackingData& td
)
{
    td.switchProcessor = true;
}


template<class ParcelType>
template<class TrackCloudType>
void Foam::DustyParcel<ParcelType>::hitWallPatch
(
    TrackCloudType& cloud,
    trackingData& td
)
{
    vector nw, Uwall;
    this->patchData(nw, Uwall);
    nw.normalise();

    // nw points out of the fluid, into the wall
    td.keepParticle =
        cloud.wallImpact
        (
            static_cast<typename TrackCloudType::parcelType&>(*this),
            this->patch(),
            nw
        );
}


template<class ParcelType>
void Foam::DustyParcel<ParcelType>::transformProperties(const tensor& T)
{
    ParcelType::transformProperties(T);
    U_ = transform(T, U_);

    if (det(T) > 0)
    {
        omega_ = transform(T, omega_);
        orientation_ = quaternion(T)*orientation_;
    }
    else
    {
        // A reflection (symmetry plane): omega is an axial vector, and the
        // mirrored body equals the body turned, its shapes being symmetric
        // about their principal planes: R' = T R diag(1, 1, -1)
        omega_ = -transform(T, omega_);
        const tensor R = orientation_.R();
        orientation_ = quaternion(T & R & tensor(1, 0, 0, 0, 1, 0, 0, 0, -1));
    }
    orientation_.normalize();
}


template<class ParcelType>
void Foam::DustyParcel<ParcelType>::transformProperties
(
    const vector& separation
)
{
    ParcelType::transformProperties(separation);
}


// * * * * * * * * * * * * * * * *  IOStream operators * * * * * * * * * * * //

#include "DustyParcelIO.C"

// ************************************************************************* //
