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

    if (inRange())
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
