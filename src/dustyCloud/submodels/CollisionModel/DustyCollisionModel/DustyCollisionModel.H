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
    Foam::DustyCollisionModel

Description
    Base of the particle-particle collision models (sect. 5): called once
    per time step after the parcels moved.

    Models: none, dsmc (Bird's no-time-counter with rough spheres).

    Selected by the entry collisionModel of the cloud's properties; a model's
    coefficients are in the sub-dictionary <model>Coeffs.

SourceFiles
    DustyCollisionModel.C
    CollisionModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef DustyCollisionModel_H
#define DustyCollisionModel_H

#include "DustyCloudSubModel.H"
#include "IOdictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class DustyCollisionModel Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class DustyCollisionModel
:
    public DustyCloudSubModel<CloudType>
{
public:

    //- Runtime type information
    TypeName("DustyCollisionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        DustyCollisionModel,
        dictionary,
        (
            const dictionary& dict,
            CloudType& owner
        ),
        (dict, owner)
    );


    // Constructors

        //- Construct from the cloud's properties, the cloud and the type
        DustyCollisionModel
        (
            const dictionary& dict,
            CloudType& owner,
            const word& type
        );


    //- Selector
    static autoPtr<DustyCollisionModel<CloudType>> New
    (
        const dictionary& dict,
        CloudType& owner
    );


    //- Destructor
    virtual ~DustyCollisionModel() = default;


    // Member Functions

        //- The number of collision steps the time step dt is divided
        //  into (the cloud moves and collides the parcels once per
        //  collision step, each of dt/n); 1 unless the model bounds it
        virtual label nCollisionSteps(const scalar dt)
        {
            return 1;
        }

        //- Collide the parcels after the motion of the collision step
        //  subStep (0 ... nSteps - 1) of length dt
        virtual void collide
        (
            const scalar dt,
            const label subStep,
            const label nSteps
        ) = 0;

        //- Write the model's fields and state at a write time (the state
        //  for a restart goes into the cloud's state dictionary)
        virtual void write() const
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define makeDustyCollisionModel(CloudType)                                                   \
                                                                               \
    defineNamedTemplateTypeNameAndDebug(DustyCollisionModel<CloudType>, 0);                  \
                                                                               \
    defineTemplateRunTimeSelectionTable(DustyCollisionModel<CloudType>, dictionary);


#define makeDustyCollisionModelType(SS, CloudType)                                           \
                                                                               \
    defineNamedTemplateTypeNameAndDebug(SS<CloudType>, 0);                     \
                                                                               \
    DustyCollisionModel<CloudType>::                                                         \
        adddictionaryConstructorToTable<SS<CloudType>>                         \
            add##SS##CloudType##ConstructorToTable_;


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "DustyCollisionModel.C"
    #include "DustyCollisionModelNew.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
