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

#include "solutionChange.H"
#include "checkedRead.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(solutionChange, 0);
    addToRunTimeSelectionTable(functionObject, solutionChange, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Type>
bool Foam::functionObjects::solutionChange::relativeChange
(
    const word& fieldName,
    scalar& change
) const
{
    typedef GeometricField<Type, fvPatchField, volMesh> fieldType;

    const fieldType* fieldPtr = mesh_.findObject<fieldType>(fieldName);
    if (!fieldPtr)
    {
        return false;
    }

    change = -1;    // no old time yet (first iteration): nothing to measure
    if (fieldPtr->nOldTimes())
    {
        const Field<Type>& f = fieldPtr->primitiveField();
        const Field<Type>& f0 = fieldPtr->oldTime().primitiveField();
        const scalarField& V = mesh_.V().field();

        const scalar dSqr = gSum(V*magSqr(f - f0));
        const scalar fSqr = gSum(V*magSqr(f));
        change = Foam::sqrt(dSqr/max(fSqr, VSMALL));
    }

    return true;
}


void Foam::functionObjects::solutionChange::trim
(
    DynamicList<Tuple2<label, scalar>>& history,
    const label oldest
)
{
    label first = 0;
    while (first < history.size() && history[first].first() < oldest)
    {
        ++first;
    }
    if (first)
    {
        DynamicList<Tuple2<label, scalar>> kept(history.size() - first);
        for (label i = first; i < history.size(); ++i)
        {
            kept.append(history[i]);
        }
        history.transfer(kept);
    }
}


Foam::scalar Foam::functionObjects::solutionChange::slope
(
    const DynamicList<Tuple2<label, scalar>>& history
)
{
    const label n = history.size();
    if (n < 3)
    {
        return 0;
    }

    scalar xMean = 0, yMean = 0;
    for (const auto& s : history)
    {
        xMean += s.first();
        yMean += s.second();
    }
    xMean /= n;
    yMean /= n;

    scalar sxy = 0, sxx = 0;
    for (const auto& s : history)
    {
        sxy += (s.first() - xMean)*(s.second() - yMean);
        sxx += sqr(s.first() - xMean);
    }

    return sxx > 0 ? sxy/sxx : 0;
}


Foam::scalar Foam::functionObjects::solutionChange::windowMean
(
    const DynamicList<Tuple2<label, scalar>>& history
)
{
    scalar mean = 0;
    for (const auto& s : history)
    {
        mean += s.second();
    }
    return mean/history.size();
}


bool Foam::functionObjects::solutionChange::steadyMonitor
(
    const label monitori,
    const label iteration
) const
{
    const DynamicList<Tuple2<label, scalar>>& h = monitorHistory_[monitori];
    if (h.empty() || firstIteration_ < 0 || iteration - firstIteration_ < window_)
    {
        return false;   // not yet a full window of samples
    }

    const scalar mean = windowMean(h);

    for (const auto& s : h)
    {
        if (mag(s.second() - mean) > monitorTolerances_[monitori])
        {
            return false;
        }
    }

    return true;
}


void Foam::functionObjects::solutionChange::writeFileHeader(Ostream& os)
{
    writeHeader(os, "Relative L2 change per iteration; orders still missing");
    writeCommented(os, "Iteration");
    for (const word& f : fieldNames_)
    {
        writeTabbed(os, f);
    }
    writeTabbed(os, "missingOrders");
    for (const word& m : monitorNames_)
    {
        writeTabbed(os, m);
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::solutionChange::solutionChange
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    orders_(1),
    reference_(-1),
    window_(1),
    progressInterval_(1),
    nStartUp_(0),
    stallIterations_(0),
    stallOrders_(0.1),
    stallMissing_(0),
    stallIteration_(-1),
    firstIteration_(-1),
    lastProgress_(-1),
    stopped_(false)
{
    if (read(dict))
    {
        writeFileHeader(file());
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::solutionChange::read(const dictionary& dict)
{
    if (!fvMeshFunctionObject::read(dict) || !writeFile::read(dict))
    {
        return false;
    }

    fieldNames_ = dict.get<wordList>("fields");
    if (fieldNames_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "solutionChange: entry 'fields' in " << dict.name()
            << " is empty: name at least one field" << nl
            << exit(FatalIOError);
    }
    orders_ = readChecked(dict, "orders", allowedScalars::positive());
    reference_ =
        dict.found("reference")
      ? readChecked(dict, "reference", allowedScalars::positive())
      : scalar(-1);
    Info<< type() << ' ' << name() << ": orders counted from ";
    if (reference_ > 0)
    {
        Info<< "the reference change " << reference_ << nl;
    }
    else
    {
        Info<< "the run's largest change" << nl;
    }
    window_ = label(readChecked(dict, "window", allowedScalars::above(1, true)));
    progressInterval_ =
        dict.found("progressInterval")
      ? label
        (
            readChecked
            (
                dict, "progressInterval", allowedScalars::above(1, true)
            )
        )
      : window_;
    nStartUp_ = label(dict.getOrDefault<scalar>("nStartUp", window_));
    stallIterations_ =
        dict.found("stallIterations")
      ? label
        (
            readChecked
            (
                dict, "stallIterations",
                allowedScalars::above(scalar(window_), true)
            )
        )
      : 0;
    stallOrders_ =
        readCheckedOrDefault
        (
            dict, "stallOrders", 0.1, allowedScalars::positive()
        );
    stallIteration_ = -1;

    monitorNames_.clear();
    monitorObjects_.clear();
    monitorResults_.clear();
    monitorTolerances_.clear();
    if (dict.found("monitors"))
    {
        const dictionary& monitors = dict.subDict("monitors");
        for (const entry& e : monitors)
        {
            if (!e.isDict())
            {
                FatalIOErrorInFunction(monitors)
                    << "solutionChange: monitor '" << e.keyword() << "' in "
                    << monitors.name() << " is not a dictionary"
                    << " {functionObject; result; tolerance;}" << nl
                    << exit(FatalIOError);
            }
            const dictionary& m = e.dict();
            monitorNames_.append(e.keyword());
            monitorObjects_.append(m.get<word>("functionObject"));
            monitorResults_.append(m.get<word>("result"));
            monitorTolerances_.append(readChecked(m, "tolerance", allowedScalars::positive()));
        }
    }

    maxChange_ = getProperty<scalarList>
    (
        "maxChange",
        scalarList(fieldNames_.size(), Zero)
    );
    if (maxChange_.size() != fieldNames_.size())
    {
        maxChange_ = scalarList(fieldNames_.size(), Zero);
    }
    monitorHistory_.setSize(monitorNames_.size());

    return true;
}


Foam::label Foam::functionObjects::solutionChange::monitorSettling
(
    const label monitori,
    const label iteration
) const
{
    if (steadyMonitor(monitori, iteration))
    {
        return 0;
    }

    const DynamicList<Tuple2<label, scalar>>& h = monitorHistory_[monitori];
    label left =
        firstIteration_ < 0 ? window_ : firstIteration_ + window_ - iteration;
    if (h.empty())
    {
        return max(left, label(0));
    }

    const scalar mean = windowMean(h);

    for (const auto& s : h)
    {
        if (mag(s.second() - mean) > monitorTolerances_[monitori])
        {
            left = max(left, s.first() + window_ - iteration);
        }
    }

    return max(left, label(1));
}


void Foam::functionObjects::solutionChange::progressLine
(
    const label iteration,
    const scalarList& change,
    const scalar missing,
    const scalarList& values
) const
{
    OSstream& os = Info;
    const std::streamsize precision = os.precision(4);

    os  << type() << ": iteration " << iteration << ": log10 change";
    forAll(fieldNames_, fieldi)
    {
        os  << ' ' << fieldNames_[fieldi] << ' '
            << Foam::log10(max(change[fieldi], VSMALL));
    }
    os  << "; missing " << max(missing, scalar(0)) << " of " << orders_
        << " orders;";
    os.precision(7);
    forAll(monitorNames_, monitori)
    {
        os  << ' ' << monitorNames_[monitori] << ' ' << values[monitori]
            << (steadyMonitor(monitori, iteration) ? "" : " (changing)");
    }

    // The monitors' and the start-up's share of the iterations left
    label settling = max(nStartUp_ - iteration, label(0));
    forAll(monitorNames_, monitori)
    {
        settling = max(settling, monitorSettling(monitori, iteration));
    }

    const scalar rate = -slope(missingHistory_);
    if (missing <= 0)
    {
        os  << "; change criterion met";
        if (settling > 0)
        {
            os  << "; at least " << settling << " iterations left"
                << " (monitors' window)";
        }
    }
    else if (rate > 0)
    {
        os  << "; about " << max(label(missing/rate), settling)
            << " iterations left";
    }
    else
    {
        os  << "; iterations left unknown (not falling)";
    }
    os  << endl;
    os.precision(precision);
}


void Foam::functionObjects::solutionChange::endRun()
{
    stopped_ = true;
    Time& runTime = const_cast<Time&>(time_);
    runTime.writeAndEnd();
    runTime.run();   // end() of the function objects
}


bool Foam::functionObjects::solutionChange::execute()
{
    if (stopped_)
    {
        return true;    // the final execution triggered by the stop itself
    }

    const label iteration = time_.timeIndex();

    // The change of each field, and how far it has still to fall
    scalarList change(fieldNames_.size(), scalar(-1));
    scalar missing = -GREAT;
    forAll(fieldNames_, fieldi)
    {
        const word& name = fieldNames_[fieldi];
        if
        (
            !relativeChange<scalar>(name, change[fieldi])
         && !relativeChange<vector>(name, change[fieldi])
        )
        {
            FatalErrorInFunction
                << "solutionChange " << this->name() << ": no volScalarField"
                << " or volVectorField '" << name << "' (entry 'fields')"
                << exit(FatalError);
        }
        if (change[fieldi] < 0)
        {
            return true;    // first iteration: no old time level yet
        }
        maxChange_[fieldi] = max(maxChange_[fieldi], change[fieldi]);
        const scalar fallen = Foam::log10
        (
            (reference_ > 0 ? reference_ : maxChange_[fieldi])
           /max(change[fieldi], VSMALL)
        );
        missing = max(missing, orders_ - fallen);
    }
    setProperty("maxChange", maxChange_);
    if (firstIteration_ < 0)
    {
        firstIteration_ = iteration;
    }

    missingHistory_.append(Tuple2<label, scalar>(iteration, missing));
    trim(missingHistory_, iteration - window_ + 1);

    // Monitored results of the other function objects
    scalarList values(monitorNames_.size(), Zero);
    bool monitorsSteady = true;
    forAll(monitorNames_, monitori)
    {
        if
        (
            !getObjectResult
            (
                monitorObjects_[monitori],
                monitorResults_[monitori],
                values[monitori]
            )
        )
        {
            FatalErrorInFunction
                << "solutionChange " << this->name() << ": monitor '"
                << monitorNames_[monitori] << "': function object '"
                << monitorObjects_[monitori] << "' has no result '"
                << monitorResults_[monitori] << "' (is it listed before "
                << this->name() << ", with the same executeInterval?)"
                << exit(FatalError);
        }
        monitorHistory_[monitori].append
        (
            Tuple2<label, scalar>(iteration, values[monitori])
        );
        trim(monitorHistory_[monitori], iteration - window_ + 1);
        monitorsSteady = monitorsSteady && steadyMonitor(monitori, iteration);
    }

    // Row of the output file
    if (Pstream::master())
    {
        Ostream& os = file();
        os  << iteration;
        for (const scalar c : change)
        {
            os  << tab << c;
        }
        os  << tab << missing;
        for (const scalar v : values)
        {
            os  << tab << v;
        }
        os  << endl;
    }

    const bool steady =
        missing <= 0 && monitorsSteady && iteration >= nStartUp_;

    // Progress line
    if (steady || lastProgress_ < 0 || iteration - lastProgress_ >= progressInterval_)
    {
        lastProgress_ = iteration;
        progressLine(iteration, change, missing, values);
    }

    if (steady)
    {
        Info<< type() << ' ' << name() << ": steady state reached at"
            << " iteration " << iteration << ": every field's change fell by "
            << orders_ << " orders and every monitor stayed within its"
            << " tolerance over " << window_ << " iterations" << nl
            << "    Stopping calculation" << nl << endl;

        endRun();
        return true;
    }

    // Progress: the orders missing have fallen by stallOrders since the
    // last progress, or the run stalls
    if (stallIterations_ > 0)
    {
        // (once the change criterion is met the monitors decide: no stall)
        if
        (
            stallIteration_ < 0
         || missing <= stallMissing_ - stallOrders_
         || missing <= 0
        )
        {
            stallMissing_ = missing;
            stallIteration_ = iteration;
        }
        else if
        (
            iteration >= nStartUp_
         && iteration - stallIteration_ >= stallIterations_
        )
        {
            progressLine(iteration, change, missing, values);
            Info<< type() << ' ' << name() << ": NOT steady: stalled at"
                << " iteration " << iteration << ": the orders missing ("
                << max(missing, scalar(0)) << " of " << orders_ << ") have"
                << " not fallen by " << stallOrders_ << " in the last "
                << stallIterations_ << " iterations (entry stallIterations)"
                << nl << "    Stopping calculation" << nl << endl;
            endRun();
        }
    }

    return true;
}


bool Foam::functionObjects::solutionChange::write()
{
    return true;
}


// ************************************************************************* //
