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
    Foam::DustyCloudSubModel

Description
    The base of every submodel of the dusty cloud (injection, collision,
    wall interaction, cloud functions), on OpenFOAM's subModelBase as
    intermediate's CloudSubModelBase: the owner cloud, the cloud's
    dictionary (dict()), the model's coefficients (coeffDict()), and the
    model properties a restart continues (getBaseProperty/setBaseProperty,
    getModelProperty/setModelProperty), kept in the cloud's run state
    (uniform/lagrangian/<cloud>/<cloud>State of every written time).

    A model of the cloud dictionary reads <type>Coeffs, which may be
    absent (an empty dictionary then); a cloud function is named by its
    sub-dictionary of cloudFunctions, which holds its coefficients.

SourceFiles
    DustyCloudSubModel.C

\*---------------------------------------------------------------------------*/

#ifndef DustyCloudSubModel_H
#define DustyCloudSubModel_H

#include "subModelBase.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class DustyCloudSubModel Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class DustyCloudSubModel
:
    public subModelBase
{
protected:

    // Protected Data

        //- The cloud
        CloudType& owner_;


    // Protected Member Functions

        //- A copy of dict with an empty <type>Coeffs added if it has none
        static dictionary withCoeffs(const dictionary& dict, const word& type);


public:

    // Constructors

        //- A model of the cloud's dictionary: coefficients <type>Coeffs
        DustyCloudSubModel
        (
            CloudType& owner,
            const dictionary& dict,
            const word& baseName,
            const word& modelType
        );

        //- A named model (a cloud function): dict holds its coefficients
        DustyCloudSubModel
        (
            const word& modelName,
            CloudType& owner,
            const dictionary& dict,
            const word& baseName,
            const word& modelType
        );


    //- Destructor
    virtual ~DustyCloudSubModel() = default;


    // Member Functions

        const CloudType& owner() const { return owner_; }
        CloudType& owner() { return owner_; }

        //- True at the mesh's write times
        virtual bool writeTime() const;

        //- Its output folder, postProcessing/<model name or type> of the
        //  case
        virtual fileName localPath() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "DustyCloudSubModel.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
