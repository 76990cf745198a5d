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
    Foam::DustyInjectionModel

Description
    Base of the injection models: they add parcels to the cloud. A model
    keeps whatever it needs for a restart in the cloud's state dictionary
    (uniform/lagrangian/<cloud>/<cloud>State).

    Models: none, cloudBlock (Fig. 8), patchInflow, maxwellianBox.

    Selected by the entry injectionModel of the cloud's properties; a model's
    coefficients are in the sub-dictionary <model>Coeffs.

SourceFiles
    DustyInjectionModel.C
    InjectionModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef DustyInjectionModel_H
#define DustyInjectionModel_H

#include "DustyCloudSubModel.H"
#include "IOdictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class DustyInjectionModel Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class DustyInjectionModel
:
    public DustyCloudSubModel<CloudType>
{
public:

    //- Runtime type information
    TypeName("DustyInjectionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        DustyInjectionModel,
        dictionary,
        (
            const dictionary& dict,
            CloudType& owner
        ),
        (dict, owner)
    );


    // Constructors

        //- Construct from the cloud's properties, the cloud and the type
        DustyInjectionModel
        (
            const dictionary& dict,
            CloudType& owner,
            const word& type
        );


    //- Selector
    static autoPtr<DustyInjectionModel<CloudType>> New
    (
        const dictionary& dict,
        CloudType& owner
    );


    //- Destructor
    virtual ~DustyInjectionModel() = default;


    // Member Functions

        //- Inject the parcels of the current time step
        virtual void inject() = 0;

        //- True when no more parcels will come (on this rank)
        virtual bool finished() const = 0;

        //- Check what the injection will make (e.g. draw the candidates
        //  and check their sizes) without injecting (dustyParcelFoam
        //  -checkInputs)
        virtual void check()
        {}

        //- Start a further independent realisation of the injection from
        //  now: the same scenario with new random streams (the targetError
        //  cloud function asks for them); false if the model cannot
        virtual bool newRealisation()
        {
            return false;
        }

        //- Put the model's restart state into the cloud's state dictionary
        //  (called before the cloud writes it)
        virtual void write() const
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define makeDustyInjectionModel(CloudType)                                                   \
                                                                               \
    defineNamedTemplateTypeNameAndDebug(DustyInjectionModel<CloudType>, 0);                  \
                                                                               \
    defineTemplateRunTimeSelectionTable(DustyInjectionModel<CloudType>, dictionary);


#define makeDustyInjectionModelType(SS, CloudType)                                           \
                                                                               \
    defineNamedTemplateTypeNameAndDebug(SS<CloudType>, 0);                     \
                                                                               \
    DustyInjectionModel<CloudType>::                                                         \
        adddictionaryConstructorToTable<SS<CloudType>>                         \
            add##SS##CloudType##ConstructorToTable_;


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "DustyInjectionModel.C"
    #include "DustyInjectionModelNew.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
