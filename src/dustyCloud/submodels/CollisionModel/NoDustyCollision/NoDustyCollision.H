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
    Foam::NoDustyCollision

Description
    No particle-particle collisions (the dilute limit; the paper's
    alpha_p = 1e-4 case).

Usage
    \verbatim
    collisionModel none;
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef NoDustyCollision_H
#define NoDustyCollision_H

#include "DustyCollisionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class NoDustyCollision
:
    public DustyCollisionModel<CloudType>
{
public:

    TypeName("none");

    NoDustyCollision(const dictionary& dict, CloudType& cloud)
    :
        DustyCollisionModel<CloudType>(dict, cloud, typeName)
    {}

    virtual ~NoDustyCollision() = default;

    virtual void collide(const scalar, const label, const label)
    {}
};

} // End namespace Foam

#endif

// ************************************************************************* //
