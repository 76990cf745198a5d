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
Description
    Rows appended to a CSV file under the case's postProcessing/ (master
    only): the header is written when the file is new, so a restarted run
    continues the same file. The first time a run opens an existing file,
    the rows after the run's start time (the column \c t) are dropped: they
    are the tail of a killed run past its last written time, which the
    restarted run writes again.

SourceFiles
    csvFile.C

\*---------------------------------------------------------------------------*/

#ifndef csvFile_H
#define csvFile_H

#include "OFstream.H"
#include "Time.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Keep the header and the rows whose time column t is at most tEnd
void truncateCsv(const fileName& file, const scalar tEnd);

//- Open postProcessing/<name> of the run for appending (12 digits),
//  writing the header line first if the file does not exist yet; the
//  first call of a run drops the rows after its start time
autoPtr<OFstream> appendCsv
(
    const Time& runTime,
    const word& name,
    const string& header
);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
