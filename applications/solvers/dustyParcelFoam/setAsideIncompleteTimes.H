// Set aside the time directories an interrupted run left incomplete.
//
// Every time directory the solver writes gets the marker
// <time>/uniform/writeComplete after all its files (writeCompletionMarker.H).
// A time after the first one (the initial time, e.g. the imported gas in 0)
// without the marker was cut off mid-write (or is not ours): it is renamed
// <time>.incomplete (kept for inspection, ignored as a time), so that
// startFrom latestTime restarts from the last complete time.  In parallel
// all ranks set aside every time after the latest one complete on all.
{
    const fileName casePath(args.path());
    const instantList times(TimePaths::findTimes(casePath));

    const word markerName("writeComplete");

    // The latest complete time of this rank (the first time always counts)
    scalar lastComplete = -VGREAT;
    forAll(times, i)
    {
        if
        (
            i == 0
         || isFile(casePath/times[i].name()/"uniform"/markerName)
        )
        {
            lastComplete = times[i].value();
        }
    }
    reduce(lastComplete, minOp<scalar>());

    forAll(times, i)
    {
        if (i > 0 && times[i].value() > lastComplete)
        {
            const fileName dir(casePath/times[i].name());
            const bool complete = isFile(dir/"uniform"/markerName);
            if (mvBak(dir, "incomplete"))
            {
                Warning
                    << "Time " << times[i].name() << " of " << casePath.c_str()
                    << (complete ? ": after the last time complete on all"
                        " ranks" : ": no uniform/writeComplete (an"
                        " interrupted write)")
                    << ", moved to " << times[i].name() << ".incomplete*"
                    << " and ignored" << endl;
            }
            else
            {
                FatalErrorInFunction
                    << "Cannot set aside the incomplete time directory "
                    << dir << exit(FatalError);
            }
        }
    }
}
