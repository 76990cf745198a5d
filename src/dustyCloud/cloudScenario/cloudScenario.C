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

#include "cloudScenario.H"
#include "OStringStream.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::wordList Foam::cloudScenario::outputOnlyEntries
({
    "FoamFile",
    // run control of a case's parameter file included in the properties
    "endTime", "nWrites", "writeInterval", "infoInterval"
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::string Foam::cloudScenario::str(const entry& e)
{
    OStringStream os;
    os.precision(std::numeric_limits<scalar>::max_digits10);
    if (e.isDict())
    {
        os  << e.dict();
    }
    else
    {
        const ITstream& is = e.stream();
        forAll(is, i)
        {
            if (i)
            {
                os  << token::SPACE;
            }
            os  << is[i];
        }
    }
    string s(os.str());
    s.replaceAll("\n", " ");
    return s;
}


void Foam::cloudScenario::compare
(
    const dictionary& stored,
    const dictionary& current,
    const string& path,
    const scalar relTol,
    DynamicList<string>& diffs
)
{
    const string prefix(path.empty() ? string() : string(path + "/"));

    for (const entry& e : current)
    {
        const word& key = e.keyword();
        const entry* old = stored.findEntry(key, keyType::LITERAL);
        if (!old)
        {
            diffs.append(prefix + key + ": (absent) -> " + str(e));
        }
        else if (e.isDict() && old->isDict())
        {
            compare(old->dict(), e.dict(), string(prefix + key), relTol, diffs);
        }
        else if (relTol > 0 && !e.isDict() && !old->isDict())
        {
            const scalar a = old->get<scalar>();
            const scalar b = e.get<scalar>();
            if (mag(a - b) > relTol*max(mag(a), mag(b)))
            {
                diffs.append(prefix + key + ": " + str(*old) + " -> " + str(e));
            }
        }
        else if (str(*old) != str(e))
        {
            diffs.append(prefix + key + ": " + str(*old) + " -> " + str(e));
        }
    }
    for (const entry& e : stored)
    {
        if (!current.found(e.keyword(), keyType::LITERAL))
        {
            diffs.append(prefix + e.keyword() + ": " + str(e) + " -> (absent)");
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cloudScenario::cloudScenario
(
    const dictionary& properties,
    const wordList& outputOnlyFunctions,
    const Time& runTime,
    const volVectorField& U,
    const volScalarField& p,
    const volScalarField& T,
    const volScalarField& rho
)
{
    dictionary props;
    for (const entry& e : properties)
    {
        if (!outputOnlyEntries.found(e.keyword()))
        {
            props.add(e.clone(props).ptr());
        }
    }
    if (props.found("cloudFunctions"))
    {
        dictionary& functions = props.subDict("cloudFunctions");
        for (const word& name : outputOnlyFunctions)
        {
            functions.remove(name);
        }
    }
    dict_.add("cloudProperties", props);
    dict_.add("deltaT", runTime.deltaTValue());

    dictionary gas;
    gas.add("cells", returnReduce(U.mesh().nCells(), sumOp<label>()));
    gas.add("sumMagU", gSum(mag(U.primitiveField())()));
    gas.add("sump", gSum(p.primitiveField()));
    gas.add("sumT", gSum(T.primitiveField()));
    gas.add("sumRho", gSum(rho.primitiveField()));
    dict_.add("gas", gas);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::List<Foam::string> Foam::cloudScenario::differences
(
    const dictionary& stored
) const
{
    DynamicList<string> diffs;

    dictionary current(dict_);
    dictionary old(stored);
    const dictionary gasNow(current.subDict("gas"));
    const dictionary gasOld(old.subOrEmptyDict("gas"));
    current.remove("gas");
    old.remove("gas");

    compare(old, current, string(), 0, diffs);
    compare(gasOld, gasNow, "gas", 1e-9, diffs);

    return List<string>(std::move(diffs));
}


// ************************************************************************* //
