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
    Foam::NoDustyInjection

Description
    No injection: the cloud holds only the parcels it read (a restart, or
    parcels written by another tool).

Usage
    \verbatim
    injectionModel none;
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef NoDustyInjection_H
#define NoDustyInjection_H

#include "DustyInjectionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class NoDustyInjection
:
    public DustyInjectionModel<CloudType>
{
public:

    TypeName("none");

    NoDustyInjection(const dictionary& dict, CloudType& cloud)
    :
        DustyInjectionModel<CloudType>(dict, cloud, typeName)
    {}

    virtual ~NoDustyInjection() = default;

    virtual void inject() {}

    virtual bool finished() const { return true; }
};

} // End namespace Foam

#endif

// ************************************************************************* //
