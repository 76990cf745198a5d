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

#include "serialCellIndex.H"
#include "polyMesh.H"
#include "labelIOList.H"
#include "globalIndex.H"
#include "ListOps.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::labelList Foam::serialCellIndex(const polyMesh& mesh)
{
    if (!Pstream::parRun())
    {
        return identity(mesh.nCells());
    }

    IOobject io
    (
        "cellProcAddressing",
        mesh.facesInstance(),
        polyMesh::meshSubDir,
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE,
        false
    );

    labelList index;
    if (io.typeHeaderOk<labelIOList>(true))
    {
        labelIOList addr(io);
        if (addr.size() == mesh.nCells())
        {
            index.transfer(addr);
        }
    }

    // Every rank must key the same way (the two numberings overlap)
    if (returnReduce(index.size() == mesh.nCells(), andOp<bool>()))
    {
        return index;
    }

    Info<< "serialCellIndex: no cellProcAddressing of this decomposition;"
        << " random streams per cell keyed by the ranks' cell numbering"
        << " (unique, but not the serial run's)" << endl;

    const globalIndex cells(mesh.nCells());
    index.setSize(mesh.nCells());
    forAll(index, celli)
    {
        index[celli] = cells.toGlobal(celli);
    }
    return index;
}


// ************************************************************************* //
