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

#include "jsonObject.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "OStringStream.H"
#include <limits>

// * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * * * //

namespace
{

Foam::string quoted(const Foam::string& s)
{
    return "\"" + s + "\"";
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::jsonObject::add(const word& key, const scalar value)
{
    OStringStream os;
    os.precision(std::numeric_limits<scalar>::max_digits10);
    os  << value;
    members_.append(quoted(key) + ": " + os.str());
}


void Foam::jsonObject::add(const word& key, const label value)
{
    OStringStream os;
    os  << value;
    members_.append(quoted(key) + ": " + os.str());
}


void Foam::jsonObject::add(const word& key, const string& value)
{
    members_.append(quoted(key) + ": " + quoted(value));
}


void Foam::jsonObject::add(const word& key, const bool value)
{
    members_.append(quoted(key) + ": " + (value ? "true" : "false"));
}


void Foam::jsonObject::add
(
    const word& key,
    const wordList& names,
    const labelList& values
)
{
    OStringStream os;
    os  << "{";
    forAll(names, i)
    {
        os  << (i ? ", " : "") << quoted(names[i]).c_str() << ": " << values[i];
    }
    os  << "}";
    members_.append(quoted(key) + ": " + os.str());
}


Foam::string Foam::jsonObject::str() const
{
    string s("{\n");
    forAll(members_, i)
    {
        s += "  " + members_[i] + (i + 1 < members_.size() ? ",\n" : "\n");
    }
    return s + "}\n";
}


void Foam::jsonObject::write(const fileName& file) const
{
    mkDir(file.path());
    OFstream os(file);
    os  << str().c_str();
}


// ************************************************************************* //
