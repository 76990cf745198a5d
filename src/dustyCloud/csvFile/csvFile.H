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
    continues the same file.

\*---------------------------------------------------------------------------*/

#ifndef csvFile_H
#define csvFile_H

#include "OFstream.H"
#include "OSspecific.H"
#include "Time.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Open postProcessing/<name> of the run for appending (12 digits),
//  writing the header line first if the file does not exist yet
inline autoPtr<OFstream> appendCsv
(
    const Time& runTime,
    const word& name,
    const string& header
)
{
    const fileName dir(runTime.globalPath()/"postProcessing");
    mkDir(dir);
    const fileName file(dir/name);
    const bool fresh = !isFile(file);
    autoPtr<OFstream> os
    (
        new OFstream
        (
            file, IOstream::ASCII, IOstream::currentVersion,
            IOstream::UNCOMPRESSED, true
        )
    );
    os->precision(12);
    if (fresh)
    {
        os() << header.c_str() << nl;
    }
    return os;
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
