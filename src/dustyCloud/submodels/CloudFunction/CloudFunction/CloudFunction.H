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
    Foam::CloudFunction

Description
    Base of the cloud functions: what a case samples from the cloud and
    writes, in the manner of the CloudFunctionObjects of OpenFOAM's
    intermediate library. The cloud calls every function of its list
    after each time step (postEvolve), at every wall impact with the wall
    model's record of it (wallImpact, see wallImpactResult), and at write
    times (write). A function with running sums keeps them in the cloud's
    state (writeState, readState: the totals over all ranks and each rank's
    own share), so a restart continues them exactly, on any number of
    ranks. A named DustyCloudSubModel (subModelBase): dict() and
    coeffDict() are the function's sub-dictionary, localPath() its output
    folder.

    None is mandatory. Functions: wallStatistics, wallFaceStatistics,
    erosion, particleSummary, parcelHistory, particlePhaseFields,
    targetError.

Usage
    In the cloud's properties, one sub-dictionary per function, its name
    free (the name of its output under postProcessing/), its model the
    entry type:
    \verbatim
    cloudFunctions
    {
        wallStatistics  { type wallStatistics; centre (0 0 0); ... }
        particleSummary { type particleSummary; }
    }
    \endverbatim

SourceFiles
    CloudFunction.C
    CloudFunctionNew.C

\*---------------------------------------------------------------------------*/

#ifndef CloudFunction_H
#define CloudFunction_H

#include "DustyCloudSubModel.H"
#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "wallImpactResult.H"
#include "fileName.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class CloudFunction Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class CloudFunction
:
    public DustyCloudSubModel<CloudType>
{
public:

    //- Runtime type information
    TypeName("cloudFunction");

    declareRunTimeSelectionTable
    (
        autoPtr,
        CloudFunction,
        dictionary,
        (
            const dictionary& dict,
            CloudType& owner,
            const word& name
        ),
        (dict, owner, name)
    );


    // Constructors

        CloudFunction
        (
            const dictionary& dict,
            CloudType& owner,
            const word& name
        );


    //- Selector: the model named by the entry type of dict
    static autoPtr<CloudFunction<CloudType>> New
    (
        const dictionary& dict,
        CloudType& owner,
        const word& name
    );


    //- Destructor
    virtual ~CloudFunction() = default;


    // Member Functions

        //- Its name (its sub-dictionary's keyword in cloudFunctions)
        const word& name() const { return this->modelName_; }

        //- True if its entries change no result of the run (it only
        //  writes): a restart does not compare them
        virtual bool outputOnly() const { return false; }

        //- True if it keeps running sums in the cloud's state
        virtual bool hasState() const { return false; }

        //- After each time step (injection, motion, collisions)
        virtual void postEvolve() {}

        //- A parcel hit wall patch patchi (outward normal nw); r is the
        //  wall model's record, p the parcel after the rebound
        virtual void wallImpact
        (
            const typename CloudType::parcelType& p,
            const label patchi,
            const vector& nw,
            const wallImpactResult& r
        )
        {}

        //- At a write time (collective)
        virtual void write() {}

        //- Its running sums: this rank's or the totals over all ranks
        //  (collective)
        virtual void writeState(dictionary& dict, const bool total) const {}

        //- Continue from the sums of writeState
        virtual void readState(const dictionary& dict) {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define makeCloudFunction(CloudType)                                           \
                                                                               \
    defineNamedTemplateTypeNameAndDebug(CloudFunction<CloudType>, 0);          \
                                                                               \
    defineTemplateRunTimeSelectionTable(CloudFunction<CloudType>, dictionary);


#define makeCloudFunctionType(SS, CloudType)                                   \
                                                                               \
    defineNamedTemplateTypeNameAndDebug(SS<CloudType>, 0);                     \
                                                                               \
    CloudFunction<CloudType>::                                                 \
        adddictionaryConstructorToTable<SS<CloudType>>                         \
            add##SS##CloudType##ConstructorToTable_;


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "CloudFunction.C"
    #include "CloudFunctionNew.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
