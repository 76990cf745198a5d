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
    Foam::NonSphericalReboundWall

Description
    The paper's 3D rebound of non-spherical particles (sect. 2-3): the local
    wall is taken as flat at the impact point, with the face's normal; the
    rebound kernel of librigidParticle (NonSphericalRebound) applies the
    contact model of eqs. 1-5 at the lowest point of the body, lets the body
    move and turn freely and applies it again while another point reaches
    the wall approaching it, until it separates. The parcel's orientation
    and spin are carried through; the number of contacts is recorded.
    Non-converged contact iterations and rebounds stopped before separation
    are counted and reported. Coefficients: see NonSphericalRebound.H.

Usage
    \verbatim
    wallInteractionModel nonSphericalRebound;
    nonSphericalReboundCoeffs
    {
        // entries of NonSphericalRebound (librigidParticle), e.g.
        normalRestitution   lashkov;    // lashkov | constant
        A                   0.1;
        n                   0.61;
    }
    \endverbatim

SourceFiles
    NonSphericalReboundWall.C

\*---------------------------------------------------------------------------*/

#ifndef NonSphericalReboundWall_H
#define NonSphericalReboundWall_H

#include "DustyWallInteractionModel.H"
#include "NonSphericalRebound.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class NonSphericalReboundWall Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class NonSphericalReboundWall
:
    public DustyWallInteractionModel<CloudType>
{
    // Private Data

        //- The rebound kernel
        NonSphericalRebound model_;

        //- Rebounds whose contact iteration did not converge
        label nNotConverged_;

        //- Rebounds stopped (maxContacts/maxFlightSteps) before separation
        label nNotSeparated_;

        label nWarnings_;

public:

    //- Runtime type information
    TypeName("nonSphericalRebound");

    //- Construct from the cloud's properties and the cloud
    NonSphericalReboundWall(const dictionary& dict, CloudType& cloud);

    //- Destructor
    virtual ~NonSphericalReboundWall() = default;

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
    #include "NonSphericalReboundWall.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
