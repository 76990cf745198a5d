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

#include "roughSphereCollision.H"
#include "checkedRead.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(roughSphereCollision, 0);
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::roughSphereCollision::check() const
{
    const bool apnBad = !(apn_ >= 0 && apn_ <= 1);
    const bool aptBad = !(apt_ >= -1 && apt_ <= 1);
    if (apnBad || aptBad)
    {
        FatalErrorInFunction
            << "Coefficient " << (apnBad ? "apn" : "apt") << " = "
            << (apnBad ? apn_ : apt_) << " is out of range "
            << (apnBad ? "[0, 1]" : "[-1, 1]") << nl << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::roughSphereCollision::roughSphereCollision
(
    const scalar apn,
    const scalar apt
)
:
    apn_(apn),
    apt_(apt)
{
    check();
}


Foam::roughSphereCollision::roughSphereCollision(const dictionary& dict)
:
    apn_(readCheckedOrDefault(dict, "apn", 0.5, allowedScalars::unit())),
    apt_
    (
        readCheckedOrDefault(dict, "apt", 0.9, allowedScalars::closed(-1, 1))
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::roughSphereCollision::sampleContactNormal
(
    const vector& g,
    const scalar u1,
    const scalar u2
)
{
    // Angle theta between n and -g: sin^2(theta) = (b/d)^2 uniform in [0,1)
    const scalar cosTheta = sqrt(1 - u1);
    const scalar sinTheta = sqrt(u1);
    const scalar phi = constant::mathematical::twoPi*u2;

    const scalar magG = mag(g);
    const vector e3(magG > VSMALL ? vector(-g/magG) : vector(0, 0, 1));

    // Any unit vector normal to e3
    const vector a
    (
        mag(e3.x()) < 0.9 ? vector(1, 0, 0) : vector(0, 1, 0)
    );
    vector e1(a - (a & e3)*e3);
    e1 /= mag(e1);
    const vector e2(e3 ^ e1);

    return cosTheta*e3 + sinTheta*(cos(phi)*e1 + sin(phi)*e2);
}


void Foam::roughSphereCollision::write(Ostream& os) const
{
    os.writeEntry("apn", apn_);
    os.writeEntry("apt", apt_);
}


// ************************************************************************* //
