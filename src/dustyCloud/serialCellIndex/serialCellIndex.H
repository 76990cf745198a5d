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

Function
    Foam::serialCellIndex

Description
    The index of each cell of a mesh in the undecomposed mesh, the key of
    the random streams drawn per cell (DSMC collisions, per-cell injection),
    so that no two cells of a decomposed case share a stream and a cell
    draws the stream it draws in the serial run:

    - serial: the cell's own index;
    - decomposed by decomposePar: the cellProcAddressing it wrote beside
      each processor's mesh (constant/polyMesh);
    - otherwise (on any rank): the cell's index in the ranks' concatenated
      cells (globalIndex), unique over the ranks but not that of the
      serial run (said once in the log).

    Keyed by the local index instead, cells with the same index on
    different ranks would draw the same numbers: correlated collisions
    across the ranks.

SourceFiles
    serialCellIndex.C

\*---------------------------------------------------------------------------*/

#ifndef serialCellIndex_H
#define serialCellIndex_H

#include "labelList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class polyMesh;

//- The undecomposed index of each cell of mesh (see above)
labelList serialCellIndex(const polyMesh& mesh);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
