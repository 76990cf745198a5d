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

#include "DustyCloud.H"
#include "InjectionModel.H"
#include "WallInteractionModel.H"
#include "CollisionModel.H"
#include "meshTools.H"
#include "emptyPolyPatch.H"
#include "csvFile.H"
#include "OStringStream.H"
#include "SortableList.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class ParcelType>
void Foam::DustyCloud<ParcelType>::calcCellLengths()
{
    const Vector<label>& solD = mesh_.solutionD();
    const boundBox& bb = mesh_.bounds();

    // Depth of the unsolved directions (2D: the one-cell thickness)
    scalar depth = 1;
    label nD = 0;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solD[d] == 1)
        {
            ++nD;
        }
        else
        {
            depth *= bb.span()[d];
        }
    }

    cellLength_.setSize(mesh_.nCells());
    forAll(cellLength_, celli)
    {
        cellLength_[celli] = pow(mesh_.V()[celli]/depth, 1.0/nD);
    }
}


template<class ParcelType>
Foam::dictionary Foam::DustyCloud<ParcelType>::counters(const bool total) const
{
    labelList escaped(nEscaped_);
    label injected = nInjected_, deposited = nDeposited_, lost = nLost_;
    label wallHits = nWallHits_;
    scalar mass = injectedMass_, energy = injectedEnergy_;
    if (total)
    {
        Pstream::listCombineGather(escaped, plusEqOp<label>());
        Pstream::listCombineScatter(escaped);
        reduce(injected, sumOp<label>());
        reduce(deposited, sumOp<label>());
        reduce(lost, sumOp<label>());
        reduce(wallHits, sumOp<label>());
        reduce(mass, sumOp<scalar>());
        reduce(energy, sumOp<scalar>());
    }

    dictionary c;
    c.add("injected", injected);
    c.add("deposited", deposited);
    c.add("lost", lost);
    c.add("wallHits", wallHits);
    c.add("escaped", escaped);
    c.add("injectedMass", mass);
    c.add("injectedEnergy", energy);
    return c;
}


template<class ParcelType>
void Foam::DustyCloud<ParcelType>::setCounters(const dictionary& c)
{
    nInjected_ = c.get<label>("injected");
    nDeposited_ = c.get<label>("deposited");
    nLost_ = c.get<label>("lost");
    nWallHits_ = c.get<label>("wallHits");
    injectedMass_ = c.get<scalar>("injectedMass");
    injectedEnergy_ = c.get<scalar>("injectedEnergy");
    const labelList e(c.get<labelList>("escaped"));
    if (e.size() != nEscaped_.size())
    {
        FatalIOErrorInFunction(c)
            << "escaped: counts of " << e.size() << " patches, the mesh has "
            << nEscaped_.size() << " (not the mesh the state was written on)"
            << exit(FatalIOError);
    }
    nEscaped_ = e;
}


template<class ParcelType>
void Foam::DustyCloud<ParcelType>::readState(const bool newParameters)
{
    const Time& runTime = mesh_.time();

    // A restart: the start time was written by the solver (marked complete)
    // or holds a state. A fresh start has neither.
    const bool marked = isFile(runTime.timePath()/"uniform"/"writeComplete");
    const bool restart =
        returnReduce(marked || state_.found("counters"), orOp<bool>());
    if (!restart)
    {
        return;
    }

    const bool complete =
        state_.found("counters")
     && state_.found("wallStatistics")
     && state_.found("scenario");
    if (!returnReduce(complete, andOp<bool>()))
    {
        FatalErrorInFunction
            << "Time " << runTime.timeName() << " is a written time of this"
            << " case, but its cloud state " << state_.objectPath()
            << (state_.size() ? " lacks its counters, wall statistics or"
                " scenario record" : " is missing")
            << " (on at least one rank): the run cannot continue from it"
            << " exactly. Restart from an earlier time, or remove "
            << runTime.timeName() << " and later times." << exit(FatalError);
    }

    const List<string> diffs
    (
        scenario_.differences(state_.subDict("scenario"))
    );
    if (diffs.size())
    {
        if (!newParameters)
        {
            FatalIOErrorInFunction(properties_)
                << "Time " << runTime.timeName() << " was made with other"
                << " inputs than the case's now; changed entries"
                << " (written -> now):" << nl;
            for (const string& d : diffs)
            {
                FatalIOError << "    " << d.c_str() << nl;
            }
            FatalIOError
                << "Start afresh (Allclean; or remove the later times and"
                << " start from the first), or continue with the new inputs"
                << " explicitly: dustyParcelFoam -newParameters"
                << exit(FatalIOError);
        }
        OStringStream list;
        for (const string& d : diffs)
        {
            list<< nl << "    " << d.c_str();
        }
        WarningInFunction
            << "Continuing time " << runTime.timeName() << " with new inputs"
            << " (-newParameters); changed entries (written -> now):"
            << list.str().c_str() << endl;
    }

    // Every rank continues its own counters when it reads the state it
    // wrote itself (same ranks, same decomposition); otherwise (a
    // reconstructed or re-decomposed case) the totals go to the master
    bool own =
        Pstream::parRun()
     && state_.found("thisRank")
     && state_.get<label>("nProcs") == Pstream::nProcs()
     && state_.get<label>("rank") == Pstream::myProcNo()
     && state_.subDict("thisRank").get<label>("nCells") == mesh_.nCells();
    reduce(own, andOp<bool>());

    if (own)
    {
        const dictionary& r = state_.subDict("thisRank");
        setCounters(r.subDict("counters"));
        wallStatistics_.readState(r.subDict("wallStatistics"));
    }
    else if (Pstream::master())
    {
        setCounters(state_.subDict("counters"));
        wallStatistics_.readState(state_.subDict("wallStatistics"));
    }
}


template<class ParcelType>
void Foam::DustyCloud<ParcelType>::writeState() const
{
    localIOdictionary& s = const_cast<localIOdictionary&>(state_);

    // Full precision, whatever writePrecision, from here on: dictionary::add
    // and set format their values with it, and a restart must continue the
    // counters, the random streams and the wall statistics' sums bit for bit
    const unsigned int precision = IOstream::defaultPrecision();
    IOstream::defaultPrecision(std::numeric_limits<scalar>::max_digits10);

    // The totals over all ranks (read by a run on another number of ranks
    // and by the post-processing of a reconstructed case)
    s.set("nProcs", Pstream::nProcs());
    s.set("rank", Pstream::myProcNo());
    s.set("counters", counters(true));
    {
        dictionary ws;
        wallStatistics_.writeState(ws, true);
        s.set("wallStatistics", ws);
    }

    // This rank's own share (continued by the same ranks)
    if (Pstream::parRun())
    {
        dictionary r;
        r.add("nCells", mesh_.nCells());
        r.add("counters", counters(false));
        dictionary ws;
        wallStatistics_.writeState(ws, false);
        r.add("wallStatistics", ws);
        s.set("thisRank", r);
    }

    s.set("scenario", scenario_.dict());

    // ASCII whatever writeFormat: lists inside a dictionary are read back
    // through token streams, which cannot read binary lists
    s.instance() = mesh_.time().timeName();
    s.regIOobject::writeObject
    (
        IOstream::ASCII, IOstream::currentVersion, IOstream::UNCOMPRESSED, true
    );

    IOstream::defaultPrecision(precision);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class ParcelType>
Foam::DustyCloud<ParcelType>::DustyCloud
(
    const word& cloudName,
    const fvMesh& mesh,
    const bool newParameters
)
:
    Cloud<ParcelType>(mesh, cloudName, false),
    cloudName_(cloudName),
    mesh_(mesh),
    properties_
    (
        IOobject
        (
            cloudName + "Properties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    state_
    (
        IOobject
        (
            cloudName + "State",
            mesh.time().timeName(),
            "uniform"/cloud::prefix/cloudName,
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        )
    ),
    gas_(mesh, properties_.subOrEmptyDict("frozenGas")),
    scenario_(properties_, mesh.time(), gas_.U(), gas_.p(), gas_.T(), gas_.rho()),
    maxCo_(properties_.getOrDefault<scalar>("maxCo", 0.3)),
    maxSubSteps_(properties_.getOrDefault<label>("maxSubSteps", 10000)),
    cellLength_(),
    drag_(nullptr),
    lift_(liftModel::New(properties_.subDict("lift"))),
    torque_(torqueModel::New(properties_.subDict("torque"))),
    cutDepth_(0),
    wallStatistics_(mesh, properties_.subDict("wallStatistics")),
    phaseFields_(mesh, cloudName, properties_.subOrEmptyDict("phaseFields")),
    injection_(nullptr),
    wallInteraction_(nullptr),
    collision_(nullptr),
    nInjected_(0),
    nDeposited_(0),
    nLost_(0),
    nWallHits_(0),
    nEscaped_(mesh.boundaryMesh().nNonProcessor(), Zero),
    injectedMass_(0),
    injectedEnergy_(0),
    nLostWarnings_(0),
    nHistoryParcels_
    (
        properties_.subOrEmptyDict("parcelHistory")
       .getOrDefault<label>("nParcels", 0)
    )
{
    if (maxCo_ <= 0 || maxCo_ > 10)
    {
        FatalIOErrorInFunction(properties_)
            << "maxCo " << maxCo_ << " out of range (0, 10]"
            << exit(FatalIOError);
    }
    if (maxSubSteps_ < 1)
    {
        FatalIOErrorInFunction(properties_)
            << "maxSubSteps " << maxSubSteps_ << " must be >= 1"
            << exit(FatalIOError);
    }

    // The drag's gamma is the gas's unless given
    {
        dictionary dragDict(properties_.subDict("drag"));
        if (!dragDict.found("gamma"))
        {
            dragDict.add("gamma", gas_.gamma());
        }
        drag_.reset(dragModel::New(dragDict).ptr());
    }

    calcCellLengths();
    readState(newParameters);

    injection_.reset
    (
        InjectionModel<DustyCloud<ParcelType>>::New(properties_, *this).ptr()
    );
    wallInteraction_.reset
    (
        WallInteractionModel<DustyCloud<ParcelType>>::New
        (
            properties_, *this
        ).ptr()
    );
    collision_.reset
    (
        CollisionModel<DustyCloud<ParcelType>>::New(properties_, *this).ptr()
    );

    // Parcels of the start time (restart)
    ParcelType::readFields(*this);

    Info<< "Cloud " << cloudName_ << ": " << nParcelsTotal()
        << " parcels read, drag " << drag_->type()
        << ", lift " << lift_->type() << ", torque " << torque_->type()
        << ", wall " << wallInteraction_->type()
        << ", collisions " << collision_->type() << nl << endl;
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

template<class ParcelType>
Foam::DustyCloud<ParcelType>::~DustyCloud()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class ParcelType>
bool Foam::DustyCloud<ParcelType>::wallImpact
(
    parcelType& p,
    const label patchi,
    const vector& nw
)
{
    const vector Uin(p.U());
    const scalar m = mass(p);
    const scalar Ein = kineticEnergy(p);
    ++nWallHits_;

    if ((Uin & nw) <= 0)
    {
        // Grazing a wall face while moving away (a corner): nothing to do
        return true;
    }

    p.nContacts() = 0;
    const bool keep = wallInteraction_->correct(p, nw);
    ++p.nImpacts();

    const scalar Eout = keep ? kineticEnergy(p) : 0;

    wallStatistics_.record
    (
        patchi, p.position(), Uin, nw, Ein, Eout, m, p.nContacts(),
        p.nParticle()
    );

    if (!keep)
    {
        ++nDeposited_;
        return false;
    }

    if ((p.U() & nw) >= 0)
    {
        // No velocity away from the wall left: the particle stays there
        ++nDeposited_;
        return false;
    }

    return true;
}


template<class ParcelType>
void Foam::DustyCloud<ParcelType>::recordEscape
(
    const parcelType&,
    const label patchi
)
{
    ++nEscaped_[patchi];
}


template<class ParcelType>
void Foam::DustyCloud<ParcelType>::recordLost
(
    const parcelType& p,
    const char* why
)
{
    ++nLost_;
    if (nLostWarnings_++ < 20)
    {
        WarningInFunction
            << "parcel " << p.origProc() << ":" << p.origId()
            << " at " << p.position() << " in cell " << p.cell()
            << " lost: " << why << endl;
    }
}


template<class ParcelType>
void Foam::DustyCloud<ParcelType>::recordLostInjection
(
    const point& position,
    const char* why
)
{
    ++nLost_;
    if (nLostWarnings_++ < 20)
    {
        WarningInFunction
            << "new parcel at " << position << " is not inside the mesh ("
            << why << ", deltaT " << mesh_.time().deltaTValue()
            << " s): counted as lost" << endl;
    }
}


template<class ParcelType>
void Foam::DustyCloud<ParcelType>::addParcel(parcelType* p)
{
    this->addParticle(p);
    ++nInjected_;
    injectedMass_ += p->nParticle()*mass(*p);
    injectedEnergy_ += p->nParticle()*kineticEnergy(*p);
}


template<class ParcelType>
void Foam::DustyCloud<ParcelType>::evolve()
{
    typename parcelType::trackingData td(*this);

    injection_->inject();

    Cloud<ParcelType>::move(*this, td, mesh_.time().deltaTValue());

    collision_->collide();

    phaseFields_.sample(*this, mesh_.time().value());

    if (nHistoryParcels_ > 0)
    {
        writeHistory();
    }
}


template<class ParcelType>
void Foam::DustyCloud<ParcelType>::writeHistory() const
{
    // id t x y z Ux Uy Uz omegax omegay omegaz
    DynamicList<FixedList<scalar, 11>> rows;
    for (const parcelType& p : *this)
    {
        if (p.origProc() == 0 && p.origId() < nHistoryParcels_)
        {
            const vector x(p.position());
            rows.append
            (
                FixedList<scalar, 11>
                ({
                    scalar(p.origId()), mesh_.time().value(),
                    x.x(), x.y(), x.z(),
                    p.U().x(), p.U().y(), p.U().z(),
                    p.omega().x(), p.omega().y(), p.omega().z()
                })
            );
        }
    }

    List<List<FixedList<scalar, 11>>> all(Pstream::nProcs());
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
            mesh_.time(), "parcelHistory.csv",
            "id,t,x,y,z,Ux,Uy,Uz,omegax,omegay,omegaz"
        )
    );
    OFstream& os = osPtr();

    // By parcel (candidate) id: the same rows in the same order on any ranks
    DynamicList<FixedList<scalar, 11>> allRows;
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
        const FixedList<scalar, 11>& r = allRows[k];
        os  << label(r[0]);
        for (label i = 1; i < 11; ++i)
        {
            os  << ',' << r[i];
        }
        os  << nl;
    }
}


template<class ParcelType>
void Foam::DustyCloud<ParcelType>::writeCounters() const
{
    const dictionary c(counters(true));
    const label inFlight = nParcelsTotal();
    const label impacts = wallStatistics_.nImpactsTotal();
    if (!Pstream::master())
    {
        return;
    }

    const Time& runTime = mesh_.time();
    const fileName dir(runTime.globalPath()/"postProcessing"/cloudName_);
    mkDir(dir);
    OFstream os(dir/runTime.timeName() + ".json");
    os.precision(std::numeric_limits<scalar>::max_digits10);
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    const labelList escaped(c.get<labelList>("escaped"));

    os  << "{" << nl
        << "  \"time\": " << runTime.value() << "," << nl
        << "  \"injected\": " << c.get<label>("injected") << "," << nl
        << "  \"in_flight\": " << inFlight << "," << nl
        << "  \"escaped\": " << sum(escaped) << "," << nl
        << "  \"deposited\": " << c.get<label>("deposited") << "," << nl
        << "  \"lost\": " << c.get<label>("lost") << "," << nl
        << "  \"impacts\": " << impacts << "," << nl
        << "  \"injected_mass_kg\": " << c.get<scalar>("injectedMass") << ","
        << nl
        << "  \"injected_energy_J\": " << c.get<scalar>("injectedEnergy")
        << "," << nl
        << "  \"escaped_per_patch\": {";
    forAll(escaped, patchi)
    {
        os  << (patchi ? ", " : "") << "\"" << pbm[patchi].name().c_str()
            << "\": " << escaped[patchi];
    }
    os  << "}," << nl
        << "  \"ranks\": " << Pstream::nProcs() << nl
        << "}" << nl;
}


template<class ParcelType>
Foam::label Foam::DustyCloud<ParcelType>::nParcelsTotal() const
{
    return returnReduce(this->size(), sumOp<label>());
}


template<class ParcelType>
Foam::label Foam::DustyCloud<ParcelType>::nInjectedTotal() const
{
    return returnReduce(nInjected_, sumOp<label>());
}


template<class ParcelType>
bool Foam::DustyCloud<ParcelType>::finished() const
{
    return
        returnReduce(injection_->finished(), andOp<bool>())
     && nParcelsTotal() == 0;
}


template<class ParcelType>
void Foam::DustyCloud<ParcelType>::info(const scalar stepWallTime) const
{
    const labelList escaped(counters(true).template get<labelList>("escaped"));

    Info<< "Cloud " << cloudName_
        << ": injected " << nInjectedTotal()
        << ", in flight " << nParcelsTotal()
        << ", escaped " << sum(escaped)
        << ", deposited " << returnReduce(nDeposited_, sumOp<label>())
        << ", lost " << returnReduce(nLost_, sumOp<label>())
        << ", impacts " << wallStatistics_.nImpactsTotal()
        << ", wall time/step " << stepWallTime << " s" << endl;
}


template<class ParcelType>
void Foam::DustyCloud<ParcelType>::writeFields() const
{
    ParcelType::writeFields(*this);
    collision_->write();
    injection_->write();
    writeState();
    writeCounters();
    wallStatistics_.write(mesh_.time());
    phaseFields_.write(*this);
}


// ************************************************************************* //
