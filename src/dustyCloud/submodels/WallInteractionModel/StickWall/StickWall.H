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
    Foam::StickWall

Description
    Particles stick to the wall where they hit it (complete loss of their
    kinetic energy); the parcel is removed and counted as deposited.

Usage
    \verbatim
    wallInteractionModel stick;

    \endverbatim

SourceFiles
    StickWall.C

\*---------------------------------------------------------------------------*/

#ifndef StickWall_H
#define StickWall_H

#include "DustyWallInteractionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class StickWall Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class StickWall
:
    public DustyWallInteractionModel<CloudType>
{

public:

    //- Runtime type information
    TypeName("stick");

    //- Construct from the cloud's properties and the cloud
    StickWall(const dictionary& dict, CloudType& cloud);

    //- Destructor
    virtual ~StickWall() = default;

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
    #include "StickWall.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
