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
    Foam::NoCollision

Description
    No particle-particle collisions (the dilute limit; the paper's
    alpha_p = 1e-4 case).

Usage
    \verbatim
    collisionModel none;
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef NoCollision_H
#define NoCollision_H

#include "CollisionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class NoCollision
:
    public CollisionModel<CloudType>
{
public:

    TypeName("none");

    NoCollision(const dictionary& dict, CloudType& cloud)
    :
        CollisionModel<CloudType>(dict, cloud, typeName)
    {}

    virtual ~NoCollision() = default;

    virtual void collide() {}
};

} // End namespace Foam

#endif

// ************************************************************************* //
