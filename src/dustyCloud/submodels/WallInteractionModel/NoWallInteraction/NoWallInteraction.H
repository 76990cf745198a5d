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
    Foam::NoWallInteraction

Description
    No wall interaction: a parcel reaching a wall leaves the domain there
    (like an outflow); it is recorded as an impact with all its energy
    lost, and counted as deposited.

Usage
    \verbatim
    wallInteractionModel none;

    \endverbatim

SourceFiles
    NoWallInteraction.C

\*---------------------------------------------------------------------------*/

#ifndef NoWallInteraction_H
#define NoWallInteraction_H

#include "DustyWallInteractionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class NoWallInteraction Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class NoWallInteraction
:
    public DustyWallInteractionModel<CloudType>
{

public:

    //- Runtime type information
    TypeName("none");

    //- Construct from the cloud's properties and the cloud
    NoWallInteraction(const dictionary& dict, CloudType& cloud);

    //- Destructor
    virtual ~NoWallInteraction() = default;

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
    #include "NoWallInteraction.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
