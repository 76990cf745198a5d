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

\*---------------------------------------------------------------------------*/

#ifndef csvFile_H
#define csvFile_H

#include "OFstream.H"
#include "OSspecific.H"
#include "Time.H"
#include "autoPtr.H"
#include "HashSet.H"
#include <fstream>
#include "DynamicList.H"
#include "stringOps.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Keep the header and the rows whose time column t is at most tEnd
inline void truncateCsv(const fileName& file, const scalar tEnd)
{
    DynamicList<string> lines;
    {
        std::ifstream is(file);
        std::string line;
        while (std::getline(is, line))
        {
            lines.append(line);
        }
    }
    if (lines.empty())
    {
        return;
    }

    label tCol = -1;
    {
        const auto cols = stringOps::split<string>(lines[0], ',');
        forAll(cols, i)
        {
            if (cols[i].str() == "t")
            {
                tCol = i;
            }
        }
    }
    if (tCol < 0)
    {
        return;
    }

    const scalar tol = 1e-9*max(mag(tEnd), VSMALL);
    OFstream os(file);
    os  << lines[0].c_str() << nl;
    for (label i = 1; i < lines.size(); ++i)
    {
        const auto cols = stringOps::split<string>(lines[i], ',');
        if (cols.size() > tCol && readScalar(cols[tCol].str()) <= tEnd + tol)
        {
            os  << lines[i].c_str() << nl;
        }
    }
}


//- Open postProcessing/<name> of the run for appending (12 digits),
//  writing the header line first if the file does not exist yet; the
//  first call of a run drops the rows after its start time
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

    static wordHashSet opened;
    if (!opened.found(file))
    {
        opened.insert(file);
        if (!fresh)
        {
            truncateCsv(file, runTime.startTime().value());
        }
    }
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
