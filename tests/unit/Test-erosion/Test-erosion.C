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
    Test-erosion

Description
    Unit test of the erosion correlations (erosionModel: finnie, oka).

    Usage: Test-erosion 'dictionary text' [-output file.json]
    Constructs the model from the dictionary (entries model, wallMaterial,
    <model>Coeffs; bad input stops with a FatalIOError naming the entry)
    and writes the mass ratio on a grid of impact speeds, angles and
    diameters as JSON (for the comparison with the independent Python
    evaluation, tests/test_erosion.py).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IStringStream.H"
#include "OFstream.H"
#include "erosionModel.H"
#include "scalarList.H"
#include "mathematicalConstants.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addArgument("dict", "the erosion model's dictionary, as text");
    argList::addOption("output", "file", "write the grid of values (JSON)");
    argList args(argc, argv, false, false, false);

    IStringStream is(args[1]);
    const dictionary dict(is);
    autoPtr<erosionModel> model(erosionModel::New(dict));

    OStringStream os;
    os.precision(17);
    os  << "{\"wallDensity\": " << model->wallDensity() << ", \"values\": [";
    const scalarList speeds({50, 104, 300, 600});
    const scalarList angles({1, 5, 10, 18.4, 20, 30, 45, 60, 80, 90});
    const scalarList diameters({1e-6, 10e-6, 326e-6});
    bool first = true;
    for (const scalar V : speeds)
    {
        for (const scalar a : angles)
        {
            for (const scalar d : diameters)
            {
                const scalar alpha = a*constant::mathematical::pi/180;
                os  << (first ? "" : ", ") << "[" << V << ", " << a << ", "
                    << d << ", " << model->massRatio(V, alpha, d) << "]";
                first = false;
            }
        }
    }
    os  << "]}";

    if (args.found("output"))
    {
        OFstream(args.get<fileName>("output"))() << os.str().c_str() << nl;
    }
    Info<< os.str().c_str() << nl << "End" << nl;
    return 0;
}


// ************************************************************************* //
