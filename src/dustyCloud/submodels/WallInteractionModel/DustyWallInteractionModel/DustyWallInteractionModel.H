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
    Foam::DustyWallInteractionModel

Description
    Base of the wall-interaction models: what a parcel does when it
    reaches a wall face (Tsirkunov, Romanyuk & Panfilov, sect. 2-3). A model
    sets the parcel's velocity, angular velocity and orientation, gives the
    number of wall contacts of the rebound, and returns false to remove the
    parcel (deposit). impact() wraps it and returns the record of the impact
    (wallImpactResult: contacts, velocities and kinetic energies of one
    particle before and after, translation and rotation, and the impulse)
    that the cloud hands to its cloud functions.

    Models: none (parcels leave at walls, not counted as impacts' rebound),
    stick, specular, restitution, sphereRebound, nonSphericalRebound.

    Selected by the entry wallInteractionModel of the cloud's properties; a model's
    coefficients are in the sub-dictionary <model>Coeffs.

SourceFiles
    DustyWallInteractionModel.C
    WallInteractionModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef DustyWallInteractionModel_H
#define DustyWallInteractionModel_H

#include "DustyCloudSubModel.H"
#include "IOdictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "wallImpactResult.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class DustyWallInteractionModel Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class DustyWallInteractionModel
:
    public DustyCloudSubModel<CloudType>
{
public:

    //- Runtime type information
    TypeName("DustyWallInteractionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        DustyWallInteractionModel,
        dictionary,
        (
            const dictionary& dict,
            CloudType& owner
        ),
        (dict, owner)
    );


    // Constructors

        //- Construct from the cloud's properties, the cloud and the type
        DustyWallInteractionModel
        (
            const dictionary& dict,
            CloudType& owner,
            const word& type
        );


    //- Selector
    static autoPtr<DustyWallInteractionModel<CloudType>> New
    (
        const dictionary& dict,
        CloudType& owner
    );


    //- Destructor
    virtual ~DustyWallInteractionModel() = default;


    // Member Functions

        //- Apply to a parcel at the wall, nw the wall's outward normal
        //  (pointing out of the fluid); set nContacts to the number of
        //  contacts (impulses) of the rebound. Return false to remove the
        //  parcel.
        virtual bool correct
        (
            typename CloudType::parcelType& p,
            const vector& nw,
            label& nContacts
        ) = 0;

        //- Apply the model to a parcel moving into the wall and return the
        //  record of the impact (the parcel's nContacts is set to it)
        wallImpactResult impact
        (
            typename CloudType::parcelType& p,
            const vector& nw
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define makeDustyWallInteractionModel(CloudType)                                                   \
                                                                               \
    defineNamedTemplateTypeNameAndDebug(DustyWallInteractionModel<CloudType>, 0);                  \
                                                                               \
    defineTemplateRunTimeSelectionTable(DustyWallInteractionModel<CloudType>, dictionary);


#define makeDustyWallInteractionModelType(SS, CloudType)                                           \
                                                                               \
    defineNamedTemplateTypeNameAndDebug(SS<CloudType>, 0);                     \
                                                                               \
    DustyWallInteractionModel<CloudType>::                                                         \
        adddictionaryConstructorToTable<SS<CloudType>>                         \
            add##SS##CloudType##ConstructorToTable_;


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "DustyWallInteractionModel.C"
    #include "DustyWallInteractionModelNew.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
