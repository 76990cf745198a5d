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
    Foam::RestitutionWall

Description
    Constant restitution coefficients of the normal and the tangential
    velocity of the centre (the classical model, and the stock
    OpenFOAM standardWallInteraction rebound): U_n+ = -e U_n-,
    U_t+ = mu U_t-; the spin is unchanged.

Usage
    \verbatim
    wallInteractionModel restitution;
    restitutionCoeffs
    {
        e       0.5;    // normal, [0, 1]
        mu      0.9;    // tangential, [0, 1]
    }
    \endverbatim

SourceFiles
    RestitutionWall.C

\*---------------------------------------------------------------------------*/

#ifndef RestitutionWall_H
#define RestitutionWall_H

#include "DustyWallInteractionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class RestitutionWall Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class RestitutionWall
:
    public DustyWallInteractionModel<CloudType>
{
    // Private Data

        //- Normal and tangential restitution coefficients
        scalar e_;
        scalar mu_;

public:

    //- Runtime type information
    TypeName("restitution");

    //- Construct from the cloud's properties and the cloud
    RestitutionWall(const dictionary& dict, CloudType& cloud);

    //- Destructor
    virtual ~RestitutionWall() = default;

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
    #include "RestitutionWall.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
