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

#include "CloudFunctionList.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::CloudFunctionList<CloudType>::CloudFunctionList
(
    const dictionary& properties,
    CloudType& owner
)
:
    PtrList<CloudFunction<CloudType>>()
{
    const dictionary& dict = properties.subOrEmptyDict("cloudFunctions");
    for (const entry& e : dict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(dict)
                << "cloudFunctions: entry " << e.keyword() << " is not a"
                << " sub-dictionary { type <function>; ... }"
                << exit(FatalIOError);
        }
        this->append
        (
            CloudFunction<CloudType>::New(e.dict(), owner, e.keyword())
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::wordList Foam::CloudFunctionList<CloudType>::outputOnlyNames() const
{
    DynamicList<word> names;
    for (const CloudFunction<CloudType>& f : *this)
    {
        if (f.outputOnly())
        {
            names.append(f.name());
        }
    }
    return wordList(std::move(names));
}


template<class CloudType>
Foam::wordList Foam::CloudFunctionList<CloudType>::stateNames() const
{
    DynamicList<word> names;
    for (const CloudFunction<CloudType>& f : *this)
    {
        if (f.hasState())
        {
            names.append(f.name());
        }
    }
    return wordList(std::move(names));
}


template<class CloudType>
void Foam::CloudFunctionList<CloudType>::postEvolve()
{
    for (CloudFunction<CloudType>& f : *this)
    {
        f.postEvolve();
    }
}


template<class CloudType>
void Foam::CloudFunctionList<CloudType>::wallImpact
(
    const typename CloudType::parcelType& p,
    const label patchi,
    const vector& nw,
    const wallImpactResult& r
)
{
    for (CloudFunction<CloudType>& f : *this)
    {
        f.wallImpact(p, patchi, nw, r);
    }
}


template<class CloudType>
void Foam::CloudFunctionList<CloudType>::write()
{
    for (CloudFunction<CloudType>& f : *this)
    {
        f.write();
    }
}


template<class CloudType>
Foam::dictionary Foam::CloudFunctionList<CloudType>::state
(
    const bool total
) const
{
    dictionary dict;
    for (const CloudFunction<CloudType>& f : *this)
    {
        if (f.hasState())
        {
            dictionary d;
            f.writeState(d, total);
            dict.add(f.name(), d);
        }
    }
    return dict;
}


template<class CloudType>
void Foam::CloudFunctionList<CloudType>::readState(const dictionary& dict)
{
    for (CloudFunction<CloudType>& f : *this)
    {
        if (f.hasState() && dict.found(f.name()))
        {
            f.readState(dict.subDict(f.name()));
        }
    }
}


// ************************************************************************* //
