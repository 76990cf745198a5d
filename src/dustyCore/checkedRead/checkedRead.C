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

#include "checkedRead.H"
#include "IOstreams.H"
#include "OStringStream.H"
#include <limits>

// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

template<>
const Foam::scalar Foam::allowedRange<Foam::scalar>::infinity = Foam::VGREAT;

template<>
const Foam::label Foam::allowedRange<Foam::label>::infinity = Foam::labelMax;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Type>
Foam::allowedRange<Type>::allowedRange
(
    const Type lower,
    const Type upper,
    const bool lowerOpen,
    const bool upperOpen
)
:
    lower_(lower),
    upper_(upper),
    lowerOpen_(lowerOpen),
    upperOpen_(upperOpen)
{}


template<class Type>
Foam::allowedRange<Type> Foam::allowedRange<Type>::positive()
{
    return allowedRange(0, infinity, true, true);
}


template<class Type>
Foam::allowedRange<Type> Foam::allowedRange<Type>::nonNegative()
{
    return allowedRange(0, infinity, false, true);
}


template<class Type>
Foam::allowedRange<Type> Foam::allowedRange<Type>::unit()
{
    return allowedRange(0, 1);
}


template<class Type>
Foam::allowedRange<Type> Foam::allowedRange<Type>::above
(
    const Type lower,
    const bool closed
)
{
    return allowedRange(lower, infinity, !closed, true);
}


template<class Type>
Foam::allowedRange<Type> Foam::allowedRange<Type>::closed
(
    const Type lower,
    const Type upper
)
{
    return allowedRange(lower, upper);
}


template<class Type>
Foam::allowedRange<Type> Foam::allowedRange<Type>::open
(
    const Type lower,
    const Type upper
)
{
    return allowedRange(lower, upper, true, true);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
bool Foam::allowedRange<Type>::contains(const Type v) const
{
    // NaN is in no range: every comparison below is false for it
    const bool lowOk = lowerOpen_ ? (v > lower_) : (v >= lower_);
    const bool highOk =
        upper_ >= infinity
      ? (v == v && v < infinity)
      : (upperOpen_ ? (v < upper_) : (v <= upper_));
    return lowOk && highOk;
}


template<class Type>
Foam::string Foam::allowedRange<Type>::text() const
{
    OStringStream os;
    os  << (lowerOpen_ ? "(" : "[");
    if (lower_ <= -infinity) os << "-inf"; else os << lower_;
    os  << ", ";
    if (upper_ >= infinity) os << "inf"; else os << upper_;
    os  << (upperOpen_ ? ")" : "]");
    return os.str();
}


template<class Type>
Foam::string Foam::allowedRange<Type>::condition(const word& key) const
{
    const bool hasLow = lower_ > -infinity;
    const bool hasHigh = upper_ < infinity;
    OStringStream os;
    if (hasLow && hasHigh)
    {
        os  << lower_ << (lowerOpen_ ? " < " : " <= ") << key
            << (upperOpen_ ? " < " : " <= ") << upper_;
    }
    else if (hasLow)
    {
        os  << key << (lowerOpen_ ? " > " : " >= ") << lower_;
    }
    else if (hasHigh)
    {
        os  << key << (upperOpen_ ? " < " : " <= ") << upper_;
    }
    else
    {
        os  << key << " finite";
    }
    return os.str();
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

template<class Type>
void Foam::checkInRange
(
    const dictionary& dict,
    const word& key,
    const typename allowedRange<Type>::value_type v,
    const allowedRange<Type>& allowed
)
{
    if (!allowed.contains(v))
    {
        FatalIOErrorInFunction(dict)
            << "entry '" << key << "' = " << v << " in " << dict.name()
            << " out of range " << allowed.text().c_str()
            << ": allowed " << allowed.condition(key).c_str() << nl
            << exit(FatalIOError);
    }
}


template<class Type>
Type Foam::readChecked
(
    const dictionary& dict,
    const word& key,
    const allowedRange<Type>& allowed
)
{
    const Type v = dict.get<Type>(key);
    checkInRange(dict, key, v, allowed);
    return v;
}


template<class Type>
Type Foam::readCheckedOrDefault
(
    const dictionary& dict,
    const word& key,
    const typename allowedRange<Type>::value_type deflt,
    const allowedRange<Type>& allowed
)
{
    const Type v = dict.getOrDefault<Type>(key, deflt);
    checkInRange(dict, key, v, allowed);
    return v;
}


Foam::word Foam::readCheckedOrDefault
(
    const dictionary& dict,
    const word& key,
    const word& deflt,
    const wordList& allowed
)
{
    const word v = dict.getOrDefault<word>(key, deflt);
    if (!allowed.found(v))
    {
        OStringStream os;
        forAll(allowed, i)
        {
            os  << (i == 0 ? "" : (i + 1 == allowed.size() ? " or " : ", "))
                << allowed[i];
        }
        FatalIOErrorInFunction(dict)
            << "entry '" << key << "' = " << v << " in " << dict.name()
            << " not allowed: " << os.str().c_str() << nl
            << exit(FatalIOError);
    }
    return v;
}


// * * * * * * * * * * * * * Explicit Instantiation  * * * * * * * * * * * * //

namespace Foam
{
    template class allowedRange<scalar>;
    template class allowedRange<label>;

    template void checkInRange
    (
        const dictionary&, const word&, const scalar,
        const allowedRange<scalar>&
    );
    template void checkInRange
    (
        const dictionary&, const word&, const label,
        const allowedRange<label>&
    );
    template scalar readChecked
    (
        const dictionary&, const word&, const allowedRange<scalar>&
    );
    template label readChecked
    (
        const dictionary&, const word&, const allowedRange<label>&
    );
    template scalar readCheckedOrDefault
    (
        const dictionary&, const word&, const scalar,
        const allowedRange<scalar>&
    );
    template label readCheckedOrDefault
    (
        const dictionary&, const word&, const label,
        const allowedRange<label>&
    );
}


// ************************************************************************* //
