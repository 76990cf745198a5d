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
    Foam::wallImpactResult

Description
    The record of one parcel's impact on a wall, per real particle: what the
    wall-interaction model did (DustyWallInteractionModel::impact) and what the
    cloud functions sample (wall statistics, erosion, face maps).

    The kinetic energies include rotation, E = m|U|^2/2 + omega.J.omega/2
    (the Delta E_p of Tsirkunov, Romanyuk & Panfilov, sect. 7); a removed
    (deposited) parcel has Uout = omegaOut = 0 and Eout = 0; the impulse is
    m (Uout - Uin), the momentum the particle gives the wall with the
    opposite sign.

\*---------------------------------------------------------------------------*/

#ifndef wallImpactResult_H
#define wallImpactResult_H

#include "vector.H"
#include "label.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Struct wallImpactResult Declaration
\*---------------------------------------------------------------------------*/

struct wallImpactResult
{
    //- False: the parcel is removed (deposited)
    bool keep = true;

    //- Contacts (impulses) of the rebound
    label nContacts = 0;

    //- Mass of one particle [kg]
    scalar mass = 0;

    //- Velocity and angular velocity before and after [m/s, 1/s]
    vector Uin = Zero;
    vector Uout = Zero;
    vector omegaIn = Zero;
    vector omegaOut = Zero;

    //- Kinetic energy before and after, translation and rotation [J]
    scalar Ein = 0;
    scalar Eout = 0;

    //- m (Uout - Uin) [N s]
    vector impulse = Zero;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
