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
    Foam::jsonObject

Description
    A flat JSON object written the way the project's summaries are: one
    "key": value per line in the order added, scalars with max_digits10
    (a reader gets the same double back), words and strings quoted, a
    named list of labels as a nested object. Written to one or several
    files by the master.

SourceFiles
    jsonObject.C

\*---------------------------------------------------------------------------*/

#ifndef jsonObject_H
#define jsonObject_H

#include "DynamicList.H"
#include "fileName.H"
#include "labelList.H"
#include "wordList.H"
#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class jsonObject Declaration
\*---------------------------------------------------------------------------*/

class jsonObject
{
    // Private Data

        //- "key": value, in the order added
        DynamicList<string> members_;


public:

    // Member Functions

        void add(const word& key, const scalar value);
        void add(const word& key, const label value);
        void add(const word& key, const string& value);
        void add(const word& key, const bool value);

        //- {"name0": value0, ...}
        void add
        (
            const word& key,
            const wordList& names,
            const labelList& values
        );

        //- The object's text
        string str() const;

        //- Write it to file (creating the folder); the caller decides
        //  which rank writes
        void write(const fileName& file) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
