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

#include "ParcelHistory.H"
#include "checkedRead.H"
#include "csvFile.H"
#include "SortableList.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::ParcelHistory<CloudType>::ParcelHistory
(
    const dictionary& dict,
    CloudType& owner,
    const word& name
)
:
    CloudFunction<CloudType>(dict, owner, name),
    nParcels_(readChecked(dict, "nParcels", allowedLabels::above(1, true)))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::ParcelHistory<CloudType>::postEvolve()
{
    typedef FixedList<scalar, 11> row;
    const Time& runTime = this->owner_.mesh().time();

    DynamicList<row> rows;
    for (const typename CloudType::parcelType& p : this->owner_)
    {
        if (p.origProc() == 0 && p.origId() < nParcels_)
        {
            const vector x(p.position());
            rows.append
            (
                row
                ({
                    scalar(p.origId()), runTime.value(),
                    x.x(), x.y(), x.z(),
                    p.U().x(), p.U().y(), p.U().z(),
                    p.omega().x(), p.omega().y(), p.omega().z()
                })
            );
        }
    }

    List<List<row>> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = rows;
    Pstream::gatherList(all);

    if (!Pstream::master())
    {
        return;
    }

    autoPtr<OFstream> osPtr
    (
        appendCsv
        (
            runTime, this->modelName() + ".csv",
            "id,t,x,y,z,Ux,Uy,Uz,omegax,omegay,omegaz"
        )
    );
    OFstream& os = osPtr();

    // By parcel (candidate) id: the same rows in the same order on any ranks
    DynamicList<row> allRows;
    for (const auto& procRows : all)
    {
        allRows.append(procRows);
    }
    SortableList<scalar> ids(allRows.size());
    forAll(allRows, i)
    {
        ids[i] = allRows[i][0];
    }
    ids.sort();
    for (const label k : ids.indices())
    {
        const row& r = allRows[k];
        os  << label(r[0]);
        for (label i = 1; i < 11; ++i)
        {
            os  << ',' << r[i];
        }
        os  << nl;
    }
}


// ************************************************************************* //
