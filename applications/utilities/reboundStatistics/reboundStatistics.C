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
    reboundStatistics

Group
    grpPostProcessingUtilities

Description
    Monte Carlo statistics of particles rebounding from a flat wall (paper
    sections 2-3, Figs. 4, 5 and 7) by Foam::reboundSampler, which
    describes the impact frame, the random streams and the CSV files
    written to postProcessing/reboundStatistics/ of the case.  -single:
    one rebound of one given particle, printed as one JSON line (U, omega
    and orientation after it, contacts, convergence, separation, energies).

Usage
    \b reboundStatistics [OPTION]

    Options:
      - \par -dict \<file\>
        The dictionary (default system/reboundStatisticsDict)
      - \par -threads \<N\>
        Worker threads (default: the dictionary's nThreads, 0 = all cores)
      - \par -nTrials \<N\>
        Override nTrials
      - \par -seed \<N\>
        Override seed
      - \par -targetError \<E\>
        Double nTrials until the largest relative standard error of the
        mean V and v over every angle and row is at most E (the streams
        continued: the result is that of one run of the final nTrials);
        written to targetError.json. -maxTrials \<N\> caps it (64 nTrials)
      - \par -single
        One rebound: -shape, -halfAxes, -cut, -orientation '(w (x y z))',
        -U, -omega, -normal (world frame, defaults U (0 -100 0), omega 0,
        normal (0 1 0), orientation identity, shape sphere, halfAxes
        (5e-6 5e-6 5e-6)); coefficients from the dictionary's 'rebound'
        if it exists

    Dictionary (a copy is in this folder): Foam::reboundSampler's, and
    \verbatim
    nThreads        0;              // 0: all hardware threads
    indicatrix3D    true;           // write indicatrix3D_<alpha1>.csv
    \endverbatim

\*---------------------------------------------------------------------------*/


#include "argList.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "reboundSampler.H"

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

//- -single: one rebound, printed as one JSON line
static void runSingle(const argList& args, const dictionary& dict)
{
    const particleShape shape
    (
        particleShape::shapeTypeNames.get
        (
            args.getOrDefault<word>("shape", "sphere")
        ),
        args.getOrDefault<vector>("halfAxes", vector(5e-6, 5e-6, 5e-6)),
        args.getOrDefault<scalar>("cut", particleShape::defaultCut)
    );
    quaternion q(args.getOrDefault<quaternion>("orientation", quaternion::I));
    vector U(args.getOrDefault<vector>("U", vector(0, -100, 0)));
    vector omega(args.getOrDefault<vector>("omega", Zero));
    const vector n(args.getOrDefault<vector>("normal", vector(0, 1, 0)));
    const scalar rho = dict.getOrDefault<scalar>("density", 2650);

    const NonSphericalRebound model(dict.subOrEmptyDict("rebound"));
    const reboundResult r = model.rebound(shape, rho, U, omega, q, n);

    std::cout << reboundSampler::json(shape, U, omega, q, r) << std::endl;
}


// * * * * * * * * * * * * * * * * * * Main * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote("Monte Carlo rebound statistics (-single: one rebound)");
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption("dict", "file", "default system/reboundStatisticsDict");
    argList::addOption("threads", "N", "worker threads (0: all cores)");
    argList::addOption("nTrials", "N", "override nTrials");
    argList::addOption("seed", "N", "override seed");
    argList::addOption("targetError", "E", "double nTrials up to E (mean V, v)");
    argList::addOption("maxTrials", "N", "-targetError: cap (64 nTrials)");
    argList::addBoolOption("single", "one rebound, printed as JSON");
    argList::addOption("shape", "name", "-single: shape type");
    argList::addOption("halfAxes", "vector", "-single: (a b c) [m]");
    argList::addOption("cut", "value", "-single: cutPrism cut depth");
    argList::addOption("orientation", "quaternion", "-single: (w (x y z))");
    argList::addOption("U", "vector", "-single: velocity [m/s]");
    argList::addOption("omega", "vector", "-single: angular velocity");
    argList::addOption("normal", "vector", "-single: wall normal");

    // -single prints nothing but its JSON line
    for (int argi = 1; argi < argc; ++argi)
    {
        if (std::string(argv[argi]) == "-single")
        {
            argList::noBanner();
        }
    }

    argList args(argc, argv);

    const fileName dictPath
    (
        args.getOrDefault<fileName>
        (
            "dict", args.path()/"system"/"reboundStatisticsDict"
        )
    );

    dictionary dict;
    if (isFile(dictPath))
    {
        IFstream is(dictPath);
        dict = dictionary(is);
    }
    if (args.found("single"))
    {
        runSingle(args, dict);
        return 0;
    }
    if (!isFile(dictPath))
    {
        FatalErrorInFunction
            << "No dictionary " << dictPath << exit(FatalError);
    }
    for (const word key : {"nTrials", "seed"})
    {
        if (args.found(key))
        {
            dict.set(key, args.get<label>(key));
        }
    }

    reboundSampler sampler(dict);
    const label nThreads =
        args.getOrDefault<label>("threads", dict.getOrDefault("nThreads", 0));

    Info<< "reboundStatistics: " << sampler.nAngles() << " angles x "
        << sampler.nShapes() << " shapes x " << sampler.nTrials()
        << " trials, " << sampler.nBlocks() << " blocks of "
        << sampler.blockSize() << nl;
    sampler.writeEntries(Info);

    const label nUsed =
        args.found("targetError")
      ? sampler.runToError
        (
            nThreads, args.get<scalar>("targetError"),
            args.getOrDefault<label>("maxTrials", 64*sampler.nTrials())
        )
      : sampler.run(nThreads);

    Info<< nl << "Rebounds: " << sampler.nRebounds() << " in "
        << sampler.seconds() << " s = "
        << sampler.nRebounds()/sampler.seconds() << " rebounds/s on "
        << nUsed << " threads" << endl;

    const fileName outDir(args.path()/"postProcessing"/"reboundStatistics");
    sampler.write(outDir, dict.getOrDefault<bool>("indicatrix3D", true));

    Info<< "Written " << outDir << nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
