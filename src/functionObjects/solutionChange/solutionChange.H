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
    Foam::functionObjects::solutionChange

Group
    grpUtilitiesFunctionObjects

Description
    Steady-state monitor and stop criterion on the solution itself, for
    pseudo-time marching (local time stepping) to a steady state.

    At every execution it computes, for each field f of the list (scalar or
    vector), the relative L2 norm of its change over the last iteration,

    \f[
        \epsilon_f = \sqrt{\frac{\sum_i V_i |f_i - f_i^{o}|^2}
                               {\sum_i V_i |f_i|^2}}
    \f]

    (f^o: the field at the start of the iteration), and how many orders of
    magnitude it has fallen from its reference, log10(epsilon_ref/epsilon_f):
    the entry \c reference if given (the same for every start of a case, cold
    or from a converged coarser solution), otherwise the largest value seen
    in the run (which depends on the start). The run is steady, and is
    ended with a final write, once

    - every field has fallen by at least \c orders, and
    - every monitored quantity (a result of another function object, e.g.
      forceCoeffs' Cd) has stayed within its \c tolerance of its mean over
      the last \c window iterations (every sample of the window, so a limit
      cycle larger than the tolerance never passes).

    With \c stallIterations set, a run that is getting nowhere ends early:
    once the orders still missing have not fallen by \c stallOrders within
    the last \c stallIterations iterations (counted from this run's start,
    after \c nStartUp; not once the change criterion is met, where the
    monitors decide), it writes, logs "NOT steady: stalled" and ends, so
    that a limit cycle is reported in minutes instead of at the iteration
    cap. A converging run gains 0.1 orders within at most 1 000 iterations
    on every level measured (explicit xcoarse the slowest); a stalled one
    (a captured shock's limit cycle) none after its first 30.

    Every \c progressInterval iterations it logs one line with the change
    of each field, the monitored values, and an estimate of the iterations
    left: the larger of the orders still missing divided by the rate at
    which the worst field has been falling over the last \c window
    iterations (least squares), and the iterations until the latest sample
    of a changing monitor that lies off its window mean by more than its
    tolerance has left the window (a lower bound: it assumes no new
    excursion). Each execution appends a row to
    postProcessing/<name>/<startTime>/solutionChange.dat.

    The maxima are kept in the function object properties, so a restarted
    run measures against the same reference.

    Place it after the function objects whose results it monitors (they are
    executed in order); give them the same executeInterval, and give it a
    writeControl equal to its executeControl (the function object wrapper
    executes it again at every write otherwise).

Usage
    \verbatim
    steadyState
    {
        type            solutionChange;
        libs            ("libdustyFunctionObjects.so");
        executeControl  timeStep;
        executeInterval 10;
        writeControl    timeStep;
        writeInterval   10;

        fields          (rho rhoU rhoE);
        orders          4;
        reference       1e-2;      // optional: count the orders from it
        window          500;       // iterations
        progressInterval 500;      // iterations
        nStartUp        200;       // iterations before a stop is allowed
        stallIterations 3000;      // optional: end a run that stalls
        stallOrders     0.1;       // ... gaining less than this over them
        monitors
        {
            drag
            {
                functionObject  forceCoeffs;
                result          Cd;
                tolerance       2e-4;
            }
        }
    }
    \endverbatim

    \table
        Property         | Description                          | Required | Default
        fields           | volScalar/volVector fields to watch  | yes      |
        orders           | orders of magnitude to fall, > 0     | yes      |
        window           | iterations of the monitor window, > 0 | yes     |
        progressInterval | iterations between progress lines    | no       | window
        nStartUp         | iterations before a stop is allowed  | no       | window
        stallIterations  | end a stalled run after this many, >= window | no | off
        stallOrders      | gain that is not a stall, > 0        | no       | 0.1
        monitors         | functionObject, result, tolerance    | no       | none
    \endtable

SourceFiles
    solutionChange.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_solutionChange_H
#define functionObjects_solutionChange_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "DynamicList.H"
#include "Tuple2.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class solutionChange Declaration
\*---------------------------------------------------------------------------*/

class solutionChange
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private Data

        //- Fields watched
        wordList fieldNames_;

        //- Orders of magnitude each field's change must fall
        scalar orders_;

        //- Change the orders are counted from (<= 0: the run's largest)
        scalar reference_;

        //- Iterations of the monitor and rate window
        label window_;

        //- Iterations between progress lines
        label progressInterval_;

        //- Iterations before a stop is allowed
        label nStartUp_;

        //- Iterations without a gain of stallOrders that end the run as
        //  stalled (0: never)
        label stallIterations_;

        //- The gain in orders that is progress
        scalar stallOrders_;

        //- Orders missing when progress was last made, and the iteration
        //  (-1: not yet measured in this run)
        scalar stallMissing_;
        label stallIteration_;

        //- Monitored results: names, function objects, entries, tolerances
        wordList monitorNames_;
        wordList monitorObjects_;
        wordList monitorResults_;
        scalarList monitorTolerances_;

        //- Largest relative change of each field so far
        scalarList maxChange_;

        //- Recent samples (iteration, value) of each monitor
        List<DynamicList<Tuple2<label, scalar>>> monitorHistory_;

        //- Recent samples (iteration, orders still missing, worst field)
        DynamicList<Tuple2<label, scalar>> missingHistory_;

        //- Iteration of the first measurement of this run
        label firstIteration_;

        //- Iteration of the last progress line
        label lastProgress_;

        //- Whether this function object has ended the run
        bool stopped_;


    // Private Member Functions

        //- Write, log and end the run (steady or stalled)
        void endRun();

        //- Relative L2 change of a field of type Type; false if not there
        template<class Type>
        bool relativeChange(const word& fieldName, scalar& change) const;

        //- Drop samples older than the window
        static void trim
        (
            DynamicList<Tuple2<label, scalar>>& history,
            const label oldest
        );

        //- Least-squares slope of the samples [1/iteration]
        static scalar slope(const DynamicList<Tuple2<label, scalar>>& history);

        //- Mean value of the samples (not empty)
        static scalar windowMean(const DynamicList<Tuple2<label, scalar>>& history);

        //- Whether every sample of a monitor lies within its tolerance of
        //  the window mean (and the window is full)
        bool steadyMonitor(const label monitori, const label iteration) const;

        //- Iterations until a monitor can be steady if it makes no new
        //  excursion (0: steady now)
        label monitorSettling(const label monitori, const label iteration) const;

        //- Log one progress line
        void progressLine
        (
            const label iteration,
            const scalarList& change,
            const scalar missing,
            const scalarList& values
        ) const;

        //- Output file header
        void writeFileHeader(Ostream& os);

        //- No copy construct
        solutionChange(const solutionChange&) = delete;

        //- No copy assignment
        void operator=(const solutionChange&) = delete;


public:

    //- Runtime type information
    TypeName("solutionChange");


    // Constructors

        //- Construct from Time and dictionary
        solutionChange
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~solutionChange() = default;


    // Member Functions

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Measure, log, and end the run when steady
        virtual bool execute();

        //- Nothing to write (execute writes its row)
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
