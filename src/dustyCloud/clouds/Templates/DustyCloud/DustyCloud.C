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
#include "checkedRead.H"
#include "DustyInjectionModel.H"
#include "DustyWallInteractionModel.H"
#include "DustyCollisionModel.H"
#include "meshTools.H"
#include "emptyPolyPatch.H"
#include "OStringStream.H"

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

    if (!trackByPosition_)
    {
        return;
    }
    cellPlanes_ = cellPlanes(mesh_, cellLength_);
    Info<< "    convex cells (parcels followed by position inside): "
        << returnReduce(cellPlanes_.nConvex(), sumOp<label>()) << " of "
        << returnReduce(mesh_.nCells(), sumOp<label>()) << endl;
}


template<class ParcelType>
Foam::dictionary Foam::DustyCloud<ParcelType>::counters(const bool total) const
{
    labelList escaped(nEscaped_);
    label injected = nInjected_, deposited = nDeposited_, lost = nLost_;
    label wallHits = nWallHits_, impacts = nImpacts_;
    scalar mass = injectedMass_, energy = injectedEnergy_;
    if (total)
    {
        Pstream::listCombineGather(escaped, plusEqOp<label>());
        Pstream::listCombineScatter(escaped);
        reduce(injected, sumOp<label>());
        reduce(deposited, sumOp<label>());
        reduce(lost, sumOp<label>());
        reduce(wallHits, sumOp<label>());
        reduce(impacts, sumOp<label>());
        reduce(mass, sumOp<scalar>());
        reduce(energy, sumOp<scalar>());
    }

    dictionary c;
    c.add("injected", injected);
    c.add("deposited", deposited);
    c.add("lost", lost);
    c.add("wallHits", wallHits);
    c.add("impacts", impacts);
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
    nImpacts_ = c.get<label>("impacts");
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
void Foam::DustyCloud<ParcelType>::checkObsoleteEntries() const
{
    // The entries of the old layout would be ignored: refuse them
    const wordList moved({"wallStatistics", "phaseFields", "parcelHistory"});
    const wordList types
    ({
        "wallStatistics", "particlePhaseFields", "parcelHistory"
    });
    forAll(moved, i)
    {
        if (properties_.found(moved[i]))
        {
            FatalIOErrorInFunction(properties_)
                << "entry " << moved[i] << " is now a cloud function: move it"
                << " into cloudFunctions { " << moved[i] << " { type "
                << types[i] << "; ... } }" << exit(FatalIOError);
        }
    }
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
     && state_.found("cloudFunctions")
     && state_.found("scenario");
    if (!returnReduce(complete, andOp<bool>()))
    {
        FatalErrorInFunction
            << "Time " << runTime.timeName() << " is a written time of this"
            << " case, but its cloud state " << state_.objectPath()
            << (state_.size() ? " lacks its counters, cloud functions' sums"
                " or scenario record" : " is missing")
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

    // A function with sums that the written time lacks (added since, with
    // -newParameters) starts from zero
    for (const word& name : functions_.stateNames())
    {
        if (!state_.subDict("cloudFunctions").found(name))
        {
            WarningInFunction
                << "cloud function " << name << " has no sums at time "
                << runTime.timeName() << ": it starts from zero" << endl;
        }
    }

    if (own)
    {
        const dictionary& r = state_.subDict("thisRank");
        setCounters(r.subDict("counters"));
        functions_.readState(r.subDict("cloudFunctions"));
    }
    else if (Pstream::master())
    {
        setCounters(state_.subDict("counters"));
        functions_.readState(state_.subDict("cloudFunctions"));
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
    s.set("cloudFunctions", functions_.state(true));

    // This rank's own share (continued by the same ranks)
    if (Pstream::parRun())
    {
        dictionary r;
        r.add("nCells", mesh_.nCells());
        r.add("counters", counters(false));
        r.add("cloudFunctions", functions_.state(false));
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
    const frozenGas& gas,
    const bool newParameters
)
:
    Cloud<ParcelType>(gas.mesh(), cloudName, false),
    cloudName_(cloudName),
    mesh_(gas.mesh()),
    properties_
    (
        IOobject
        (
            cloudName + "Properties",
            gas.mesh().time().constant(),
            gas.mesh(),
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    state_
    (
        IOobject
        (
            cloudName + "State",
            gas.mesh().time().timeName(),
            "uniform"/cloud::prefix/cloudName,
            gas.mesh(),
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        )
    ),
    gas_(gas),
    functions_(properties_, *this),
    scenario_
    (
        properties_, functions_.outputOnlyNames(), gas.mesh().time(),
        gas_.U(), gas_.p(), gas_.T(), gas_.rho()
    ),
    maxCo_
    (
        readCheckedOrDefault
        (
            properties_, "maxCo", 0.3, allowedScalars(0, 10, true)
        )
    ),
    maxSubSteps_
    (
        readCheckedOrDefault
        (
            properties_, "maxSubSteps", 10000, allowedLabels::above(1, true)
        )
    ),
    trackByPosition_
    (
        // a bool: any other word than the Switch words stops the run
        properties_.getOrDefault<bool>("trackByPosition", true)
    ),
    cellLength_(),
    cellPlanes_(),
    drag_(nullptr),
    lift_(liftModel::New(properties_.subDict("lift"))),
    torque_(torqueModel::New(properties_.subDict("torque"))),
    cellRates_(),
    cutDepth_(0),
    injection_(nullptr),
    wallInteraction_(nullptr),
    collision_(nullptr),
    nInjected_(0),
    nDeposited_(0),
    nLost_(0),
    nWallHits_(0),
    nImpacts_(0),
    nEscaped_(gas.mesh().boundaryMesh().nNonProcessor(), Zero),
    injectedMass_(0),
    injectedEnergy_(0),
    nLostWarnings_(0)
{
    checkObsoleteEntries();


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
    if (gas_.interpolation() == frozenGas::interpolationType::cell)
    {
        cellRates_.setSize(mesh_.nCells());
    }
    readState(newParameters);

    injection_.reset
    (
        DustyInjectionModel<DustyCloud<ParcelType>>::New(properties_, *this).ptr()
    );
    wallInteraction_.reset
    (
        DustyWallInteractionModel<DustyCloud<ParcelType>>::New
        (
            properties_, *this
        ).ptr()
    );
    collision_.reset
    (
        DustyCollisionModel<DustyCloud<ParcelType>>::New(properties_, *this).ptr()
    );

    // Parcels of the start time (restart)
    ParcelType::readFields(*this);

    Info<< "Cloud " << cloudName_ << ": " << nParcelsTotal()
        << " parcels read, drag " << drag_->type()
        << ", lift " << lift_->type() << ", torque " << torque_->type()
        << ", wall " << wallInteraction_->type()
        << ", collisions " << collision_->type() << ", functions "
        << functions_.size() << nl << endl;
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
    ++nWallHits_;

    if ((p.U() & nw) <= 0)
    {
        // Grazing a wall face while moving away (a corner): nothing to do
        return true;
    }

    const wallImpactResult r(wallInteraction_->impact(p, nw));
    ++p.nImpacts();
    ++nImpacts_;

    functions_.wallImpact(p, patchi, nw, r);

    if (!r.keep || (p.U() & nw) >= 0)
    {
        // Removed, or no velocity away from the wall left: the particle
        // stays there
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

    // The collision model may divide the step (DSMCCollision's maxCourant):
    // the parcels move over dt/n and collide n times
    const scalar dt = mesh_.time().deltaTValue();
    const label nSteps = collision_->nCollisionSteps(dt);
    for (label s = 0; s < nSteps; ++s)
    {
        const scalar h = (nSteps == 1) ? dt : dt/nSteps;
        for (parcelType& p : *this)
        {
            p.subSteps() = 0;
        }
        Cloud<ParcelType>::move(*this, td, h);
        collision_->collide(h, s, nSteps);
    }

    functions_.postEvolve();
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
Foam::label Foam::DustyCloud<ParcelType>::nImpactsTotal() const
{
    return returnReduce(nImpacts_, sumOp<label>());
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
        << ", impacts " << nImpactsTotal()
        << ", wall time/step " << stepWallTime << " s" << endl;
}


template<class ParcelType>
void Foam::DustyCloud<ParcelType>::writeFields() const
{
    ParcelType::writeFields(*this);
    collision_->write();
    injection_->write();
    writeState();
    functions_.write();
}


// ************************************************************************* //
