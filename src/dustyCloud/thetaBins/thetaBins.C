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

#include "thetaBins.H"
#include "checkedRead.H"
#include "wallPolyPatch.H"
#include "unitConversion.H"
#include "PstreamReduceOps.H"
#include "ListOps.H"
#include "SubField.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::thetaBins::thetaBins(const polyMesh& mesh, const dictionary& dict)
:
    patches_(),
    patchSlot_(mesh.boundaryMesh().size(), -1),
    centre_(dict.get<vector>("centre")),
    stagnationDirection_(dict.get<vector>("stagnationDirection")),
    axis_(dict.getOrDefault<vector>("axis", vector(0, 0, 1))),
    binWidth_
    (
        readCheckedOrDefault(dict, "binWidth", 5, allowedScalars(0, 180, true))
    ),
    nBins_(0)
{
    if (mag(stagnationDirection_) < SMALL || mag(axis_) < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "stagnationDirection and axis must be non-zero vectors"
            << exit(FatalIOError);
    }
    axis_.normalise();
    stagnationDirection_ -= (stagnationDirection_ & axis_)*axis_;
    if (mag(stagnationDirection_) < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "stagnationDirection is parallel to axis" << exit(FatalIOError);
    }
    stagnationDirection_.normalise();

    patches_ = selectPatches(mesh.boundaryMesh(), dict);

    forAll(patches_, slot)
    {
        patchSlot_[patches_[slot]] = slot;
    }

    nBins_ = label(ceil(180/binWidth_ - SMALL));
}


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::labelList Foam::thetaBins::selectPatches
(
    const polyBoundaryMesh& bm,
    const dictionary& dict
)
{
    if (dict.found("patches"))
    {
        const wordRes names(dict.get<wordRes>("patches"));
        for (const wordRe& n : names)
        {
            if (bm.findPatchID(n) < 0 && !n.isPattern())
            {
                FatalIOErrorInFunction(dict)
                    << "patch " << n << " of entry patches not in the mesh;"
                    << " patches are " << bm.names() << exit(FatalIOError);
            }
        }
        return bm.patchSet(names).sortedToc();
    }

    DynamicList<label> walls;
    forAll(bm, patchi)
    {
        if (isA<wallPolyPatch>(bm[patchi]))
        {
            walls.append(patchi);
        }
    }
    return labelList(std::move(walls));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::thetaBins::theta(const point& x) const
{
    vector r(x - centre_);
    r -= (r & axis_)*axis_;
    const scalar magR = mag(r);
    if (magR < VSMALL)
    {
        return 0;
    }
    const scalar c = max(-1.0, min(1.0, (r & stagnationDirection_)/magR));
    return radToDeg(acos(c));
}


Foam::scalarList Foam::thetaBins::binAreas(const polyPatch& pp) const
{
    // Each face's area spread evenly over its theta extent (of its points
    // and its centre: a face on the stagnation line folds onto [0, ...])
    scalarList areas(nBins_, Zero);
    const pointField& points = pp.points();
    forAll(pp, facei)
    {
        scalar t0 = theta(pp.faceCentres()[facei]), t1 = t0;
        for (const label pointi : pp[facei])
        {
            const scalar t = theta(points[pointi]);
            t0 = min(t0, t);
            t1 = max(t1, t);
        }
        const scalar A = pp.magFaceAreas()[facei];
        const label b0 = min(label(t0/binWidth_), nBins_ - 1);
        const label b1 = min(label(t1/binWidth_), nBins_ - 1);
        if (b0 == b1 || t1 - t0 < SMALL)
        {
            areas[b0] += A;
            continue;
        }
        for (label b = b0; b <= b1; ++b)
        {
            const scalar overlap =
                min(t1, thetaMax(b)) - max(t0, thetaMin(b));
            areas[b] += A*max(overlap, 0)/(t1 - t0);
        }
    }
    Pstream::listCombineGather(areas, plusEqOp<scalar>());
    Pstream::listCombineScatter(areas);
    return areas;
}


// ************************************************************************* //
