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
    Foam::InjectionModel

Description
    Base of the injection models: they add parcels to the cloud. A model
    keeps whatever it needs for a restart in the cloud's state dictionary
    (uniform/lagrangian/<cloud>/<cloud>State).

    Models: none, cloudBlock (Fig. 8), patchInflow, maxwellianBox.

    Selected by the entry injectionModel of the cloud's properties; a model's
    coefficients are in the sub-dictionary <model>Coeffs.

SourceFiles
    InjectionModel.C
    InjectionModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef InjectionModel_H
#define InjectionModel_H

#include "IOdictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class InjectionModel Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class InjectionModel
{
protected:

    // Protected Data

        //- The cloud's properties
        const dictionary& dict_;

        //- The cloud
        CloudType& owner_;

        //- The model's coefficients (<model>Coeffs, empty if absent)
        const dictionary coeffDict_;


public:

    //- Runtime type information
    TypeName("InjectionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        InjectionModel,
        dictionary,
        (
            const dictionary& dict,
            CloudType& owner
        ),
        (dict, owner)
    );


    // Constructors

        //- Construct from the cloud's properties, the cloud and the type
        InjectionModel
        (
            const dictionary& dict,
            CloudType& owner,
            const word& type
        );


    //- Selector
    static autoPtr<InjectionModel<CloudType>> New
    (
        const dictionary& dict,
        CloudType& owner
    );


    //- Destructor
    virtual ~InjectionModel() = default;


    // Member Functions

        const CloudType& owner() const { return owner_; }
        CloudType& owner() { return owner_; }
        const dictionary& dict() const { return dict_; }
        const dictionary& coeffDict() const { return coeffDict_; }

        //- Inject the parcels of the current time step
        virtual void inject() = 0;

        //- True when no more parcels will come (on this rank)
        virtual bool finished() const = 0;

        //- Check what the injection will make (e.g. draw the candidates
        //  and check their sizes) without injecting (dustyParcelFoam
        //  -checkInputs)
        virtual void check()
        {}

        //- Put the model's restart state into the cloud's state dictionary
        //  (called before the cloud writes it)
        virtual void write() const
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define makeInjectionModel(CloudType)                                                   \
                                                                               \
    defineNamedTemplateTypeNameAndDebug(InjectionModel<CloudType>, 0);                  \
                                                                               \
    defineTemplateRunTimeSelectionTable(InjectionModel<CloudType>, dictionary);


#define makeInjectionModelType(SS, CloudType)                                           \
                                                                               \
    defineNamedTemplateTypeNameAndDebug(SS<CloudType>, 0);                     \
                                                                               \
    InjectionModel<CloudType>::                                                         \
        adddictionaryConstructorToTable<SS<CloudType>>                         \
            add##SS##CloudType##ConstructorToTable_;


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "InjectionModel.C"
    #include "InjectionModelNew.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
