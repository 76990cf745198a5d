/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dustyFoam: dusty-gas flow on OpenFOAM v1912
   \\    /   O peration     |
    \\  /    A nd           | Copyright (C) 2026 dustyFoam authors
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of dustyFoam, built on OpenFOAM.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    OpenFOAM is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with OpenFOAM.  If not, see <http://www.gnu.org/licenses/>.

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
