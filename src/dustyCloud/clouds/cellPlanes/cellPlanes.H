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

Class
    Foam::cellPlanes

Description
    The face planes of the mesh's convex cells, for following a parcel by
    its position alone: the straight track x -> x + s leaves cell c through
    the face f of the smallest
    \f[
        \lambda_f = \frac{d_f - \hat{n}_f \cdot x}{\hat{n}_f \cdot s},
        \qquad \hat{n}_f \cdot s > 0,
    \f]
    if it is below 1 (exit), with the unit normal n_f out of the cell and
    d_f = n_f . C_f. A cell qualifies when its faces are planar and every
    point of the cell lies on the inner side of each face's plane (both
    within 1e-9 of the cell's length): then the cell is the intersection of
    its faces' half-spaces and equals the union of the tetrahedra OpenFOAM's
    barycentric tracking decomposes it into, so the track leaves it where
    the barycentric walk would. Faces on empty patches (a 2D mesh's front
    and back) are left out: a parcel's tracking displacement has no
    component across them.

    pyramidFace gives the face whose pyramid with the cell centre (the
    union of that face's tets) holds a point: the exit of the ray from the
    centre through the point. DustyParcel::locateAt uses it to set the
    barycentric coordinates of a position directly.

    Memory: per cell one offset, per cell face a unit normal, a distance
    and a face label (about 230 bytes per hexahedron of a 3D mesh, 150 of a
    2D mesh).

SourceFiles
    cellPlanes.H

\*---------------------------------------------------------------------------*/

#ifndef cellPlanes_H
#define cellPlanes_H

#include "polyMesh.H"
#include "emptyPolyPatch.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class cellPlanes Declaration
\*---------------------------------------------------------------------------*/

class cellPlanes
{
    // Private Data

        //- Planes of cell c: [start_[c], start_[c + 1]); none for a cell
        //  that does not qualify
        labelList start_;

        //- Unit normals out of the cell
        List<vector> normal_;

        //- n_f . C_f
        scalarList dist_;

        //- Mesh face of each plane
        labelList face_;


public:

    // Constructors

        //- Construct empty
        cellPlanes()
        {}

        //- Construct from the mesh and a length per cell (the tolerances'
        //  scale)
        cellPlanes(const polyMesh& mesh, const scalarField& cellLength)
        {
            const cellList& cells = mesh.cells();
            const faceList& faces = mesh.faces();
            const pointField& points = mesh.points();
            const vectorField& Sf = mesh.faceAreas();
            const vectorField& Cf = mesh.faceCentres();
            const labelList& own = mesh.faceOwner();
            const polyBoundaryMesh& patches = mesh.boundaryMesh();

            start_.setSize(cells.size() + 1);
            DynamicList<vector> normal(6*cells.size());
            DynamicList<scalar> dist(6*cells.size());
            DynamicList<label> face(6*cells.size());

            forAll(cells, celli)
            {
                const cell& c = cells[celli];
                const scalar tol = 1e-9*cellLength[celli];

                const label first = normal.size();
                const labelList cellPts(c.labels(faces));
                bool convex = true;

                forAll(c, i)
                {
                    const label facei = c[i];
                    const label patchi = patches.whichPatch(facei);
                    if (patchi >= 0 && isA<emptyPolyPatch>(patches[patchi]))
                    {
                        continue;
                    }

                    const scalar magSf = mag(Sf[facei]);
                    if (magSf < VSMALL)
                    {
                        convex = false;
                        break;
                    }
                    const vector n =
                        (own[facei] == celli ? 1 : -1)*Sf[facei]/magSf;
                    const scalar d = n & Cf[facei];

                    for (const label pointi : faces[facei])
                    {
                        if (mag((n & points[pointi]) - d) > tol)
                        {
                            convex = false;
                        }
                    }
                    for (const label pointi : cellPts)
                    {
                        if ((n & points[pointi]) - d > tol)
                        {
                            convex = false;
                        }
                    }
                    if (!convex)
                    {
                        break;
                    }

                    normal.append(n);
                    dist.append(d);
                    face.append(facei);
                }

                if (!convex)
                {
                    normal.setSize(first);
                    dist.setSize(first);
                    face.setSize(first);
                }
                start_[celli] = first;
            }
            start_[cells.size()] = normal.size();

            normal_.transfer(normal);
            dist_.transfer(dist);
            face_.transfer(face);
        }


    // Member Functions

        //- Whether cell c qualifies
        bool convex(const label celli) const
        {
            return start_[celli + 1] > start_[celli];
        }

        //- Where the straight track x -> x + s first leaves the qualifying
        //  cell c: the fraction lambda in [0, 1) of the track, and the face
        //  (facei); facei = -1 (and lambda = 1) if x + s is inside. With
        //  the planes met, n_f . s > 0:
        //  \f[ \lambda = \min_f \frac{d_f - n_f \cdot x}{n_f \cdot s} \f]
        scalar exit
        (
            const label celli,
            const vector& x,
            const vector& s,
            label& facei
        ) const
        {
            scalar lambda = 1;
            facei = -1;
            const label end = start_[celli + 1];
            for (label i = start_[celli]; i < end; ++i)
            {
                const scalar ns = normal_[i] & s;
                if (ns > 0)
                {
                    const scalar gap = dist_[i] - (normal_[i] & x);
                    if (gap < lambda*ns)
                    {
                        lambda = gap/ns;
                        facei = face_[i];
                    }
                }
            }
            return max(lambda, scalar(0));
        }

        //- The face of the qualifying cell c whose pyramid with the apex
        //  cc (the cell's centre) holds x: where the ray from cc through x
        //  leaves the cell. The first face if x = cc
        label pyramidFace
        (
            const label celli,
            const vector& x,
            const vector& cc
        ) const
        {
            const vector r(x - cc);
            scalar best = VGREAT;
            label facei = face_[start_[celli]];
            const label end = start_[celli + 1];
            for (label i = start_[celli]; i < end; ++i)
            {
                const scalar nr = normal_[i] & r;
                if (nr > 0)
                {
                    const scalar f = (dist_[i] - (normal_[i] & cc))/nr;
                    if (f < best)
                    {
                        best = f;
                        facei = face_[i];
                    }
                }
            }
            return facei;
        }

        //- Number of qualifying cells
        label nConvex() const
        {
            label n = 0;
            for (label celli = 0; celli + 1 < start_.size(); ++celli)
            {
                n += convex(celli);
            }
            return n;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
