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

\*---------------------------------------------------------------------------*/

#include "ParticleSummary.H"
#include "jsonObject.H"
#include "dustyFoamVersion.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::ParticleSummary<CloudType>::write()
{
    const CloudType& cloud = this->owner_;
    const dictionary c(cloud.counters(true));
    const label inFlight = cloud.nParcelsTotal();
    const label impacts = cloud.nImpactsTotal();
    if (!Pstream::master())
    {
        return;
    }

    const Time& runTime = cloud.mesh().time();
    const polyBoundaryMesh& pbm = cloud.mesh().boundaryMesh();
    const labelList escaped(c.get<labelList>("escaped"));

    wordList patchNames(escaped.size());
    forAll(escaped, patchi)
    {
        patchNames[patchi] = pbm[patchi].name();
    }

    jsonObject json;
    json.add("cloud", string(cloud.cloudName()));
    json.add("time", runTime.value());
    json.add("injected", c.get<label>("injected"));
    json.add("in_flight", inFlight);
    json.add("escaped", sum(escaped));
    json.add("deposited", c.get<label>("deposited"));
    json.add("lost", c.get<label>("lost"));
    json.add("impacts", impacts);
    json.add("injected_mass_kg", c.get<scalar>("injectedMass"));
    json.add("injected_energy_J", c.get<scalar>("injectedEnergy"));
    json.add("escaped_per_patch", patchNames, escaped);
    json.add("ranks", Pstream::nProcs());
    json.add("version", dustyFoamVersion());

    const fileName dir(this->localPath());
    json.write(dir/runTime.timeName() + ".json");
    json.write(dir + ".json");
}


// ************************************************************************* //
