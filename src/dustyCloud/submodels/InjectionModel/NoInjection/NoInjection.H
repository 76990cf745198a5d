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
    Foam::NoInjection

Description
    No injection: the cloud holds only the parcels it read (a restart, or
    parcels written by another tool).

Usage
    \verbatim
    injectionModel none;
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef NoInjection_H
#define NoInjection_H

#include "InjectionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class NoInjection
:
    public InjectionModel<CloudType>
{
public:

    TypeName("none");

    NoInjection(const dictionary& dict, CloudType& cloud)
    :
        InjectionModel<CloudType>(dict, cloud, typeName)
    {}

    virtual ~NoInjection() = default;

    virtual void inject() {}

    virtual bool finished() const { return true; }
};

} // End namespace Foam

#endif

// ************************************************************************* //
