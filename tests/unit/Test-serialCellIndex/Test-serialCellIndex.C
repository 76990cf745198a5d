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

Application
    Test-serialCellIndex

Description
    Writes, one line per cell of the whole case, the cell's serialCellIndex
    (src/dustyCloud/serialCellIndex) and its centre, gathered from every rank:
    tests/test_parallel.py checks them against the undecomposed mesh's
    cell centres (serial run: its own centres).

Usage
    Test-serialCellIndex [-parallel]   (writes serialCellIndex.txt)

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "serialCellIndex.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    List<labelList> index(Pstream::nProcs());
    List<pointField> centres(Pstream::nProcs());
    index[Pstream::myProcNo()] = serialCellIndex(mesh);
    centres[Pstream::myProcNo()] = mesh.C().primitiveField();
    Pstream::gatherList(index);
    Pstream::gatherList(centres);

    if (Pstream::master())
    {
        OFstream os(runTime.globalPath()/"serialCellIndex.txt");
        os.precision(17);
        forAll(index, proci)
        {
            forAll(index[proci], i)
            {
                const point& c = centres[proci][i];
                os  << proci << ' ' << index[proci][i] << ' '
                    << c.x() << ' ' << c.y() << ' ' << c.z() << nl;
            }
        }
    }

    Info<< "End" << endl;
    return 0;
}


// ************************************************************************* //
