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

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline Foam::scalar Foam::particleShape::supportDistance(const vector& d) const
{
    const scalar a = halfAxes_.x();
    const scalar b = halfAxes_.y();
    const scalar c = halfAxes_.z();

    switch (type_)
    {
        case shapeType::sphere:
        {
            return a;
        }
        case shapeType::ellipsoid:
        {
            return Foam::sqrt
            (
                sqr(a*d.x()) + sqr(b*d.y()) + sqr(c*d.z())
            );
        }
        case shapeType::prism:
        {
            return a*mag(d.x()) + b*mag(d.y()) + c*mag(d.z());
        }
        case shapeType::cutPrism:
        {
            // Best of the three vertices of the corner facing d: the one
            // whose cut edge is shortest along d
            const scalar ex = a*mag(d.x());
            const scalar ey = b*mag(d.y());
            const scalar ez = c*mag(d.z());
            return ex + ey + ez - cut_*Foam::min(ex, Foam::min(ey, ez));
        }
    }

    return 0;
}


// ************************************************************************* //
