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
    Foam::thetaBins

Description
    The sampling of the wall the cloud functions share: which wall patches
    (entry patches; default all wall patches, a name not in the mesh is
    refused), and the bins of the polar angle theta in the plane normal to
    the body's axis, between the stagnation direction and the point as
    seen from the centre, folded to [0, 180] deg (both halves of a
    symmetric body together; Fig. 10 of Tsirkunov, Romanyuk & Panfilov).

Usage
    \verbatim
    patches             (cylinder);     // default: all wall patches
    centre              (0 0 0);        // of the body [m]
    stagnationDirection (-1 0 0);       // centre -> stagnation point
    axis                (0 0 1);        // of the cylinder
    binWidth            5;              // [deg], (0, 180]
    \endverbatim

SourceFiles
    thetaBins.C

\*---------------------------------------------------------------------------*/

#ifndef thetaBins_H
#define thetaBins_H

#include "polyMesh.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class thetaBins Declaration
\*---------------------------------------------------------------------------*/

class thetaBins
{
    // Private Data

        labelList patches_;

        //- Map patch index -> index in patches_ (-1: not sampled)
        labelList patchSlot_;

        vector centre_;
        vector stagnationDirection_;
        vector axis_;
        scalar binWidth_;
        label nBins_;


public:

    // Constructors

        thetaBins(const polyMesh& mesh, const dictionary& dict);


    // Static Member Functions

        //- The patches of entry patches of dict (names or patterns; a name
        //  not in the mesh is refused), default all wall patches
        static labelList selectPatches
        (
            const polyBoundaryMesh& bm,
            const dictionary& dict
        );


    // Member Functions

        //- The sampled patches
        const labelList& patches() const { return patches_; }

        //- Index of patch patchi in patches(), -1 if not sampled
        label slot(const label patchi) const { return patchSlot_[patchi]; }

        const vector& centre() const { return centre_; }
        const vector& axis() const { return axis_; }
        scalar binWidth() const { return binWidth_; }
        label nBins() const { return nBins_; }

        //- Polar angle of a point [deg], in [0, 180]
        scalar theta(const point& x) const;

        //- Bin of a point
        label bin(const point& x) const
        {
            return min(label(theta(x)/binWidth_), nBins_ - 1);
        }

        //- Bounds of a bin [deg]
        scalar thetaMin(const label bin) const { return bin*binWidth_; }
        scalar thetaMax(const label bin) const
        {
            return min((bin + 1)*binWidth_, 180.0);
        }

        //- Wall area of each bin of a sampled patch over all ranks [m^2]:
        //  each face's area spread evenly over its theta extent
        scalarList binAreas(const polyPatch& pp) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
