// Continue from the exact time value of the run that wrote the start time.
// Time takes the start time from the directory name, which is rounded to
// timePrecision; the time dictionary <time>/uniform/time keeps the
// accumulated value at full precision.  Without this a restart in the middle
// of an injection places the new parcels a round-off apart from the
// uninterrupted run's, and the wall statistics drift apart.
{
    IOdictionary timeDict
    (
        IOobject
        (
            "time",
            runTime.timeName(),
            "uniform",
            runTime,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        )
    );

    scalar value = 0;
    if
    (
        timeDict.readIfPresent("value", value)
     && Time::timeName(value) == runTime.timeName()
     && value != runTime.value()
    )
    {
        runTime.setTime(value, runTime.timeIndex());
    }
}
