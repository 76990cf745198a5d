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
Description
    The psiThermo packages on constantPrSutherlandTransport: a calorically
    perfect gas (hConst, perfectGas) in internal and in enthalpy form, as
    rhoCentralFoam (internal energy) and the pressure-based solvers
    (enthalpy) select them:

        hePsiThermo<pureMixture<constantPrSutherland<hConst<perfectGas<specie>>,
            sensibleInternalEnergy>>>
        hePsiThermo<pureMixture<constantPrSutherland<hConst<perfectGas<specie>>,
            sensibleEnthalpy>>>

\*---------------------------------------------------------------------------*/

#include "psiThermo.H"
#include "makeThermo.H"

#include "specie.H"
#include "perfectGas.H"
#include "hConstThermo.H"
#include "sensibleEnthalpy.H"
#include "sensibleInternalEnergy.H"
#include "thermo.H"

#include "constantPrSutherlandTransport.H"

#include "hePsiThermo.H"
#include "pureMixture.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

makeThermos
(
    psiThermo,
    hePsiThermo,
    pureMixture,
    constantPrSutherlandTransport,
    sensibleInternalEnergy,
    hConstThermo,
    perfectGas,
    specie
);

makeThermos
(
    psiThermo,
    hePsiThermo,
    pureMixture,
    constantPrSutherlandTransport,
    sensibleEnthalpy,
    hConstThermo,
    perfectGas,
    specie
);

} // End namespace Foam

// ************************************************************************* //
