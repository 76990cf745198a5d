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
    Foam::CloudFunctionList

Description
    The cloud functions of a cloud, from the optional sub-dictionary
    cloudFunctions of its properties, in the order given there; each call
    is passed on to every function. The state of the functions with running
    sums is one sub-dictionary per function name.

SourceFiles
    CloudFunctionList.C

\*---------------------------------------------------------------------------*/

#ifndef CloudFunctionList_H
#define CloudFunctionList_H

#include "PtrList.H"
#include "CloudFunction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class CloudFunctionList Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class CloudFunctionList
:
    public PtrList<CloudFunction<CloudType>>
{
public:

    // Constructors

        //- Construct from the cloud's properties (entry cloudFunctions)
        CloudFunctionList(const dictionary& properties, CloudType& owner);


    // Member Functions

        //- Names of the functions whose entries change no result
        wordList outputOnlyNames() const;

        //- Names of the functions with running sums
        wordList stateNames() const;

        void postEvolve();

        void wallImpact
        (
            const typename CloudType::parcelType& p,
            const label patchi,
            const vector& nw,
            const wallImpactResult& r
        );

        void write();

        //- The sums of every function with state, one sub-dictionary each
        //  (collective)
        dictionary state(const bool total) const;

        //- Continue from state(); a function with state absent from dict
        //  starts from zero (only allowed when the caller accepts new
        //  inputs, see DustyCloud)
        void readState(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "CloudFunctionList.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
