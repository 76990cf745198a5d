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
    Foam::SpecularWall

Description
    Elastic specular reflection of the velocity; the spin is unchanged.

Usage
    \verbatim
    wallInteractionModel specular;

    \endverbatim

SourceFiles
    SpecularWall.C

\*---------------------------------------------------------------------------*/

#ifndef SpecularWall_H
#define SpecularWall_H

#include "DustyWallInteractionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class SpecularWall Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class SpecularWall
:
    public DustyWallInteractionModel<CloudType>
{

public:

    //- Runtime type information
    TypeName("specular");

    //- Construct from the cloud's properties and the cloud
    SpecularWall(const dictionary& dict, CloudType& cloud);

    //- Destructor
    virtual ~SpecularWall() = default;

    //- Apply to a parcel at the wall (nw: outward normal)
    virtual bool correct
    (
        typename CloudType::parcelType& p,
        const vector& nw,
        label& nContacts
    );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SpecularWall.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
