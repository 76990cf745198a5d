// Mark a written time directory complete: written last, after every field,
// the cloud's parcels and state and the wall statistics
// (see setAsideIncompleteTimes.H)
if (runTime.writeTime())
{
    const fileName dir(runTime.timePath()/"uniform");
    mkDir(dir);
    OFstream os(dir/"writeComplete");
    os  << "// dustyParcelFoam: time " << runTime.timeName()
        << " written completely" << nl;
    if (!os.good())
    {
        FatalErrorInFunction
            << "Cannot write " << os.name() << exit(FatalError);
    }
}
