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
    Foam::allowedRange

Description
    The one reader of range-checked dictionary entries of the project.
    allowedRange<Type> is an interval (either end open or closed, an end at
    +-inf for none); readChecked and readCheckedOrDefault read a scalar or
    label entry and stop a value outside it with a FatalIOError that names
    the dictionary (its file and line), the entry, the value and the
    allowed range, e.g.

    \verbatim
        entry 'e' = -0.1 in ".../constant/cloudProperties/restitutionCoeffs"
        out of range [0, 1]: allowed 0 <= e <= 1
    \endverbatim

    checkInRange checks a value already read or derived from entries;
    allowedScalars and allowedLabels name the two kinds. A word entry with
    a few allowed values (readCheckedOrDefault with a wordList) stops
    another value the same way, naming the allowed words.

SourceFiles
    checkedRead.C

\*---------------------------------------------------------------------------*/

#ifndef checkedRead_H
#define checkedRead_H

#include "dictionary.H"
#include "scalar.H"
#include "label.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class allowedRange Declaration
\*---------------------------------------------------------------------------*/

template<class Type>
class allowedRange
{
    // Private Data

        Type lower_;
        Type upper_;
        bool lowerOpen_;
        bool upperOpen_;


public:

    typedef Type value_type;

    //- The largest magnitude that stands for infinity
    static const Type infinity;


    // Constructors

        //- The interval between lower and upper; an end is excluded if open
        allowedRange
        (
            const Type lower,
            const Type upper,
            const bool lowerOpen = false,
            const bool upperOpen = false
        );


    // Named intervals

        //- (0, inf)
        static allowedRange positive();

        //- [0, inf)
        static allowedRange nonNegative();

        //- [0, 1]
        static allowedRange unit();

        //- (lower, inf), or [lower, inf) if closed
        static allowedRange above(const Type lower, const bool closed = false);

        //- [lower, upper]
        static allowedRange closed(const Type lower, const Type upper);

        //- (lower, upper)
        static allowedRange open(const Type lower, const Type upper);


    // Member Functions

        bool contains(const Type v) const;

        //- "(0, 1]", with inf for an absent end
        string text() const;

        //- The condition on entry key, e.g. "0 < e <= 1", "d > 0"
        string condition(const word& key) const;
};


typedef allowedRange<scalar> allowedScalars;
typedef allowedRange<label> allowedLabels;

template<> const scalar allowedRange<scalar>::infinity;
template<> const label allowedRange<label>::infinity;


//- Stop with the FatalIOError of the project unless allowed contains v
template<class Type>
void checkInRange
(
    const dictionary& dict,
    const word& key,
    const typename allowedRange<Type>::value_type v,
    const allowedRange<Type>& allowed
);

//- Read the (mandatory) entry key of dict and check it
template<class Type>
Type readChecked
(
    const dictionary& dict,
    const word& key,
    const allowedRange<Type>& allowed
);

//- Read the entry key of dict (deflt if absent) and check it
template<class Type>
Type readCheckedOrDefault
(
    const dictionary& dict,
    const word& key,
    const typename allowedRange<Type>::value_type deflt,
    const allowedRange<Type>& allowed
);

//- Read the word entry key of dict (deflt if absent), one of allowed
word readCheckedOrDefault
(
    const dictionary& dict,
    const word& key,
    const word& deflt,
    const wordList& allowed
);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
