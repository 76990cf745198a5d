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

// * * * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * //

inline bool Foam::particleShape::inRange() const
{
    const scalar a = halfAxes_.x();
    const scalar b = halfAxes_.y();
    const scalar c = halfAxes_.z();

    return
        (c > 0 && b >= c && a >= b && a < GREAT)
     && (type_ != shapeType::cutPrism || (cut_ > 0 && cut_ <= 1));
}


inline void Foam::particleShape::calcProperties()
{
    using constant::mathematical::pi;

    if (type_ == shapeType::sphere)
    {
        halfAxes_.y() = halfAxes_.x();
        halfAxes_.z() = halfAxes_.x();
    }

    const scalar a = halfAxes_.x();
    const scalar b = halfAxes_.y();
    const scalar c = halfAxes_.z();

    // Sums of squares of the other two half-axes, per axis
    const vector crossSqr(sqr(b) + sqr(c), sqr(a) + sqr(c), sqr(a) + sqr(b));

    switch (type_)
    {
        case shapeType::sphere:
        case shapeType::ellipsoid:
        {
            volume_ = 4.0/3.0*pi*a*b*c;
            inertiaPerMass_ = crossSqr/5.0;
            boundingRadius_ = a;
            break;
        }
        case shapeType::prism:
        {
            volume_ = 8*a*b*c;
            inertiaPerMass_ = crossSqr/3.0;
            boundingRadius_ = mag(halfAxes_);
            break;
        }
        case shapeType::cutPrism:
        {
            const scalar k = cut_;
            const scalar k3 = k*k*k;

            // Second moment integral of x^2 over the body, divided by a^3 b c
            const scalar secondMomentFactor =
                8.0/3.0 - k3*(20 - 10*k + 2*k*k)/15.0;
            const scalar volumeFactor = 8*(1 - k3/6.0);

            volume_ = volumeFactor*a*b*c;
            inertiaPerMass_ = crossSqr*(secondMomentFactor/volumeFactor);

            // Farthest vertex: the corner with its smallest edge cut
            boundingRadius_ =
                Foam::sqrt(sqr(a) + sqr(b) + sqr((1 - k)*c));
            break;
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

inline Foam::particleShape::particleShape
(
    const shapeType type,
    const vector& halfAxes,
    const scalar cut
)
:
    type_(type),
    halfAxes_(halfAxes),
    cut_(cut),
    volume_(0),
    inertiaPerMass_(Zero),
    boundingRadius_(0)
{
    if (type_ == shapeType::sphere)
    {
        halfAxes_.y() = halfAxes_.z() = halfAxes_.x();
    }
    if (!inRange())
    {
        check(nullptr);
    }
    calcProperties();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<Foam::particleShape::shapeType Type>
inline Foam::scalar Foam::particleShape::supportDistanceOf
(
    const vector& d
) const
{
    const scalar a = halfAxes_.x();
    const scalar b = halfAxes_.y();
    const scalar c = halfAxes_.z();

    if (Type == shapeType::sphere)
    {
        return a;
    }
    if (Type == shapeType::ellipsoid)
    {
        return Foam::sqrt
        (
            sqr(a*d.x()) + sqr(b*d.y()) + sqr(c*d.z())
        );
    }
    if (Type == shapeType::prism)
    {
        return a*mag(d.x()) + b*mag(d.y()) + c*mag(d.z());
    }
    // cutPrism: best of the three vertices of the corner facing d: the one
    // whose cut edge is shortest along d
    const scalar ex = a*mag(d.x());
    const scalar ey = b*mag(d.y());
    const scalar ez = c*mag(d.z());
    return ex + ey + ez - cut_*Foam::min(ex, Foam::min(ey, ez));
}


inline Foam::scalar Foam::particleShape::supportDistance(const vector& d) const
{
    switch (type_)
    {
        case shapeType::sphere:
            return supportDistanceOf<shapeType::sphere>(d);
        case shapeType::ellipsoid:
            return supportDistanceOf<shapeType::ellipsoid>(d);
        case shapeType::prism:
            return supportDistanceOf<shapeType::prism>(d);
        case shapeType::cutPrism:
            return supportDistanceOf<shapeType::cutPrism>(d);
    }

    return 0;
}


template<Foam::particleShape::shapeType Type>
inline Foam::vector Foam::particleShape::supportPointOf(const vector& d) const
{
    const scalar a = halfAxes_.x();

    if (Type == shapeType::sphere)
    {
        return a*d/mag(d);
    }
    if (Type == shapeType::ellipsoid)
    {
        const vector D2d(cmptMultiply(cmptMultiply(halfAxes_, halfAxes_), d));
        const vector Dd(cmptMultiply(halfAxes_, d));
        return D2d/mag(Dd);
    }

    // prism, cutPrism
    const scalar tol = featureTolerance*mag(d);

    // Corner facing d; components along which d vanishes are free (edge or
    // face touching): their centre is at 0
    vector p(Zero);
    bool anyFree = false;
    for (direction i = 0; i < vector::nComponents; ++i)
    {
        if (mag(d[i]) > tol)
        {
            p[i] = sign(d[i])*halfAxes_[i];
        }
        else
        {
            anyFree = true;
        }
    }

    if (Type == shapeType::prism || anyFree)
    {
        // A free component of a cutPrism means the lowest feature runs
        // between two cuts: the full corner components stay
        return p;
    }

    // cutPrism corner: the three vertices of the cut triangle are the
    // corner with one component reduced by (1 - cut); the best reduces the
    // smallest |d_i| h_i.  Ties (an edge or the whole cut face touching)
    // average the tied vertices.
    const vector e(cmptMultiply(cmptMag(d), halfAxes_));
    const scalar eMin = cmptMin(e);
    const scalar tolE = featureTolerance*cmptSum(e);

    label nTied = 0;
    for (direction i = 0; i < vector::nComponents; ++i)
    {
        if (e[i] - eMin <= tolE) ++nTied;
    }
    for (direction i = 0; i < vector::nComponents; ++i)
    {
        if (e[i] - eMin <= tolE)
        {
            p[i] *= (1 - cut_/nTied);
        }
    }
    return p;
}


inline Foam::vector Foam::particleShape::supportPoint(const vector& d) const
{
    switch (type_)
    {
        case shapeType::sphere:
            return supportPointOf<shapeType::sphere>(d);
        case shapeType::ellipsoid:
            return supportPointOf<shapeType::ellipsoid>(d);
        case shapeType::prism:
            return supportPointOf<shapeType::prism>(d);
        case shapeType::cutPrism:
            return supportPointOf<shapeType::cutPrism>(d);
    }

    return Zero;
}


// ************************************************************************* //
