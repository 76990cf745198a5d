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
    dustyParcelFoam

Group
    grpLagrangianSolvers

Description
    Transient solver of a cloud of solid particles on a frozen (steady) gas
    field, one-way coupled (Tsirkunov, Romanyuk & Panfilov, ICAS): spin,
    Henderson drag, Magnus lift, gas torque, multi-contact rebound of
    non-spherical particles, particle-particle collisions; wall statistics
    by polar angle and particle-phase fields.

    The gas fields (U, T, p, optionally rho) are read once from the time
    directory frozenGas.gasTime of the case (default: the start time), with
    the gas thermo built the standard way (psiThermo of
    constant/thermophysicalProperties: viscosity, speed of sound, gamma;
    createGas.H), and handed to the cloud; the cloud library reads no
    thermophysical dictionary. At a restart from a later time only the
    parcels and the cloud's state are read from there. The run ends at endTime, or, with stopWhenFinished,
    once the injection is done and no parcel is left; the last step is
    written whatever the write interval.

    Data safety: every written time directory gets the marker file
    <time>/uniform/writeComplete after all its files.  On start, a time
    directory after the first (initial) one without the marker, i.e. cut
    off by a kill during a write, is renamed <time>.incomplete and ignored,
    so startFrom latestTime restarts from the last complete time (in
    parallel: the last time complete on every rank).  The cloud's random
    streams, counters and wall statistics are written with the parcels
    (<time>/uniform/lagrangian/<cloud>/<cloud>State), so a run killed by
    SIGTERM or SIGKILL and restarted ends exactly like an uninterrupted
    one; the start time's value is taken at full precision from
    <time>/uniform/time (not from the rounded directory name).  The gas case the fields came from is never opened: the solver
    reads only this case.

Usage
    \b dustyParcelFoam [OPTIONS]

    Options:
      - \par -cloud \<name\>
        Cloud name (default: cloud): reads constant/<name>Properties
      - \par -checkInputs
        Read the inputs as a fresh run from the first time would (mesh,
        frozen gas, cloud, every model, the injection's candidates) and
        stop without writing: the Allrun checks an edited scenario so
        before it removes an earlier result
      - \par -newParameters
        Continue from a written time although the inputs it was made with
        (the expanded cloud properties, deltaT, the frozen gas) differ from
        the case's now; without it such a restart stops and names every
        changed entry

    controlDict entries besides the usual ones:
    \verbatim
    stopWhenFinished    true;   // end when the cloud has gone
    infoInterval        10;     // steps between progress lines
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "psiThermo.H"
#include "thermodynamicConstants.H"
#include "dustyCloud.H"
#include "dustyFoamVersion.H"
#include "checkedRead.H"
#include "clockTime.H"
#include "OFstream.H"
#include "IFstream.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Solid particles (spin, drag, lift, torque, non-spherical rebound,"
        " collisions) on a frozen gas field"
    );
    argList::addOption("cloud", "name", "Cloud name (default: cloud)");
    argList::addBoolOption
    (
        "checkInputs",
        "Read the case's inputs as a fresh run from its first time would"
        " (mesh, gas, cloud and every model, the injection's candidates),"
        " then stop, writing nothing"
    );
    argList::addBoolOption
    (
        "newParameters",
        "Continue a written time although the case's inputs (cloud"
        " properties, deltaT, gas) differ from those it was made with"
    );

    #include "setRootCase.H"

    const bool checkInputs = args.found("checkInputs");
    if (!checkInputs)
    {
        #include "setAsideIncompleteTimes.H"
    }
    #include "createTime.H"
    if (checkInputs)
    {
        // As a fresh run: from the first time directory
        const instantList times(runTime.times());
        forAll(times, i)
        {
            if (times[i].name() != runTime.constant())
            {
                runTime.setTime(times[i], 0);
                break;
            }
        }
    }
    else
    {
        #include "setExactStartTime.H"
    }
    #include "createMesh.H"

    checkInRange
    (
        runTime.controlDict(), "deltaT", runTime.deltaTValue(),
        allowedScalars::positive()
    );
    checkInRange
    (
        runTime.controlDict(), "endTime", runTime.endTime().value(),
        allowedScalars::nonNegative()
    );

    const word cloudName(args.getOrDefault<word>("cloud", "cloud"));

    const bool stopWhenFinished
    (
        runTime.controlDict().getOrDefault<bool>("stopWhenFinished", true)
    );
    const label infoInterval
    (
        max(runTime.controlDict().getOrDefault<label>("infoInterval", 1), 1)
    );

    #include "createGas.H"

    Info<< "Constructing cloud " << cloudName << nl << endl;
    dustyCloud cloud(cloudName, gas, args.found("newParameters"));
    Info<< "dustyFoam version " << dustyFoamVersion().c_str() << nl << endl;

    if (checkInputs)
    {
        cloud.injection().check();
        Info<< "\nInputs checked (-checkInputs): nothing written\nEnd\n" << endl;
        return 0;
    }

    const clockTime runClock;
    label step = 0;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        ++runTime;
        const clockTime stepClock;

        cloud.evolve();

        const bool finished = stopWhenFinished && cloud.finished();

        // The last step is always written, whatever the write interval
        const bool last =
            runTime.value() + 0.5*runTime.deltaTValue()
          > runTime.endTime().value();

        if (finished || last)
        {
            runTime.writeAndEnd();
        }
        else
        {
            runTime.write();
        }
        #include "writeCompletionMarker.H"

        if (++step % infoInterval == 0 || finished || runTime.writeTime())
        {
            Info<< "Time = " << runTime.timeName() << "  ";
            cloud.info(stepClock.elapsedTime());
        }

        if (finished)
        {
            Info<< "\nThe cloud has gone: stopping at t = "
                << runTime.timeName() << endl;
            break;
        }
    }

    if (step == 0)
    {
        WarningInFunction
            << "no time step run: the start time " << runTime.timeName()
            << " is at endTime " << runTime.endTime().value()
            << " (startFrom latestTime on a finished run?)" << endl;
    }
    Info<< "\nTime steps run: " << step << nl;

    Info<< "\nExecutionTime = " << runTime.elapsedCpuTime() << " s"
        << "  ClockTime = " << runClock.elapsedTime() << " s"
        << nl << "End\n" << endl;

    return 0;
}


// ************************************************************************* //
