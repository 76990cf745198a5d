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

#include "csvFile.H"
#include "OSspecific.H"
#include "HashSet.H"
#include "DynamicList.H"
#include "stringOps.H"
#include <fstream>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::truncateCsv(const fileName& file, const scalar tEnd)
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
        if
        (
            label(cols.size()) > tCol
         && readScalar(cols[tCol].str()) <= tEnd + tol
        )
        {
            os  << lines[i].c_str() << nl;
        }
    }
}


Foam::autoPtr<Foam::OFstream> Foam::appendCsv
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


// ************************************************************************* //
