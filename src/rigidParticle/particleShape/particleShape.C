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

#include "particleShape.H"
#include "mathematicalConstants.H"
#include "diagTensor.H"

// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::particleShape::shapeType>
Foam::particleShape::shapeTypeNames
({
    { shapeType::sphere, "sphere" },
    { shapeType::ellipsoid, "ellipsoid" },
    { shapeType::prism, "prism" },
    { shapeType::cutPrism, "cutPrism" },
});

const Foam::scalar Foam::particleShape::defaultCut = 0.5;

const Foam::scalar Foam::particleShape::featureTolerance = 1e-9;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::particleShape::check(const dictionary* dictPtr) const
{
    const scalar a = halfAxes_.x();
    const scalar b = halfAxes_.y();
    const scalar c = halfAxes_.z();

    const bool axesBad = !(c > 0 && b >= c && a >= b && a < GREAT);
    const bool cutBad =
        type_ == shapeType::cutPrism && !(cut_ > 0 && cut_ <= 1);

    if (!axesBad && !cutBad)
    {
        return;
    }

    const word entry(axesBad ? "halfAxes" : "cut");
    const word range(axesBad ? "a >= b >= c > 0" : "0 < cut <= 1");

    if (dictPtr)
    {
        FatalIOErrorInFunction(*dictPtr)
            << "Entry '" << entry << "' of the " << typeName()
            << " shape is out of range: halfAxes " << halfAxes_
            << ", cut " << cut_ << "; allowed: " << range
            << exit(FatalIOError);
    }
    else
    {
        FatalErrorInFunction
            << "Shape " << typeName() << ": " << entry
            << " out of range (halfAxes " << halfAxes_ << ", cut " << cut_
            << "); allowed: " << range
            << exit(FatalError);
    }
}


void Foam::particleShape::calcProperties()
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

Foam::particleShape::particleShape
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
    check(nullptr);
    calcProperties();
}


Foam::particleShape::particleShape
(
    const shapeType type,
    const scalar a,
    const scalar b,
    const scalar c,
    const scalar cut
)
:
    particleShape(type, vector(a, b, c), cut)
{}


Foam::particleShape::particleShape
(
    const label typeIndex,
    const vector& halfAxes,
    const scalar cut
)
:
    particleShape
    (
        (typeIndex >= 0 && typeIndex < nShapeTypes)
      ? static_cast<shapeType>(typeIndex)
      : shapeType::sphere,
        halfAxes,
        cut
    )
{
    if (typeIndex < 0 || typeIndex >= nShapeTypes)
    {
        FatalErrorInFunction
            << "Shape type index " << typeIndex << " out of range [0, "
            << nShapeTypes - 1 << "]" << exit(FatalError);
    }
}


Foam::particleShape::particleShape(const dictionary& dict)
:
    type_(shapeTypeNames.get("shape", dict)),
    halfAxes_(dict.get<vector>("halfAxes")),
    cut_(dict.getOrDefault<scalar>("cut", defaultCut)),
    volume_(0),
    inertiaPerMass_(Zero),
    boundingRadius_(0)
{
    if (type_ == shapeType::sphere)
    {
        halfAxes_.y() = halfAxes_.z() = halfAxes_.x();
    }
    check(&dict);
    calcProperties();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tensor Foam::particleShape::inertiaTensor(const scalar rho) const
{
    const vector J(momentOfInertia(rho));
    return tensor(J.x(), 0, 0, 0, J.y(), 0, 0, 0, J.z());
}


Foam::scalar Foam::particleShape::volumeEquivalentRadius() const
{
    return Foam::cbrt(3*volume_/(4*constant::mathematical::pi));
}


bool Foam::particleShape::contains(const vector& p) const
{
    const vector s(cmptDivide(p, halfAxes_));

    switch (type_)
    {
        case shapeType::sphere:
        case shapeType::ellipsoid:
        {
            return magSqr(s) <= 1;
        }
        case shapeType::prism:
        {
            return cmptMax(cmptMag(s)) <= 1;
        }
        case shapeType::cutPrism:
        {
            return
                cmptMax(cmptMag(s)) <= 1
             && cmptSum(cmptMag(s)) <= 3 - cut_;
        }
    }

    return false;
}


void Foam::particleShape::writeEntries(Ostream& os) const
{
    os.writeEntry("shape", typeName());
    os.writeEntry("halfAxes", halfAxes_);
    if (type_ == shapeType::cutPrism)
    {
        os.writeEntry("cut", cut_);
    }
}


// * * * * * * * * * * * * * * * IOstream Operators  * * * * * * * * * * * * //

Foam::Ostream& Foam::operator<<(Ostream& os, const particleShape& shape)
{
    shape.writeEntries(os);
    return os;
}


// ************************************************************************* //
