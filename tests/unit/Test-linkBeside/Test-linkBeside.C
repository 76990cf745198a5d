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
    Test-linkBeside

Description
    The dustyFoam cloud beside OpenFOAM's own Lagrangian libraries: one
    translation unit includes the headers of intermediate (KinematicCloud
    and its submodel bases), of DSMC (dsmcCloud) and of dustyCloud, the
    executable links all three libraries, and each library's run-time
    selection tables are printed (their models must all be there: no class
    of one hides a class of another).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "basicKinematicCloud.H"
#include "InjectionModel.H"
#include "PatchInteractionModel.H"
#include "dsmcCloud.H"
#include "WallInteractionModel.H"
#include "dustyCloud.H"
#include "DustyInjectionModel.H"
#include "DustyCollisionModel.H"
#include "DustyWallInteractionModel.H"
#include "CloudFunction.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

template<class Table>
static void print(const char* what, const Table* table)
{
    Info<< what << ": " << flatOutput(table ? table->sortedToc() : wordList())
        << nl;
}


int main(int argc, char *argv[])
{
    argList::noParallel();
    argList args(argc, argv, false, false, false);

    print
    (
        "intermediate InjectionModel",
        InjectionModel<basicKinematicCloud>::dictionaryConstructorTablePtr_
    );
    print
    (
        "intermediate PatchInteractionModel",
        PatchInteractionModel<basicKinematicCloud>::dictionaryConstructorTablePtr_
    );
    print
    (
        "DSMC WallInteractionModel",
        WallInteractionModel<dsmcCloud>::dictionaryConstructorTablePtr_
    );
    print
    (
        "dustyCloud DustyInjectionModel",
        DustyInjectionModel<dustyCloud>::dictionaryConstructorTablePtr_
    );
    print
    (
        "dustyCloud DustyCollisionModel",
        DustyCollisionModel<dustyCloud>::dictionaryConstructorTablePtr_
    );
    print
    (
        "dustyCloud DustyWallInteractionModel",
        DustyWallInteractionModel<dustyCloud>::dictionaryConstructorTablePtr_
    );
    print
    (
        "dustyCloud CloudFunction",
        CloudFunction<dustyCloud>::dictionaryConstructorTablePtr_
    );

    Info<< "End" << nl;
    return 0;
}


// ************************************************************************* //
