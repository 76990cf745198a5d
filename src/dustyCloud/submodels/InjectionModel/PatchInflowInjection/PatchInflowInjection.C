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

#include "PatchInflowInjection.H"
#include "meshSearch.H"
#include "clockTime.H"
#include "SortableList.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::PatchInflowInjection<CloudType>::PatchInflowInjection
(
    const dictionary& dict,
    CloudType& cloud
)
:
    CloudBlockInjection<CloudType>(dict, cloud, typeName),
    streamVelocity_(Zero),
    done_(),
    pending_(),
    nLost_(0),
    generated_(false)
{
    const dictionary& coeffs = this->coeffDict();
    const fvMesh& mesh = cloud.mesh();

    if (coeffs.found("streamVelocity"))
    {
        streamVelocity_ = coeffs.get<vector>("streamVelocity");
    }
    else
    {
        const word name(coeffs.get<word>("inflowPatch"));
        const label patchi = mesh.boundaryMesh().findPatchID(name);
        if (patchi < 0)
        {
            FatalIOErrorInFunction(coeffs)
                << "inflowPatch " << name << " is not a patch of the mesh;"
                << " patches are " << mesh.boundaryMesh().names()
                << exit(FatalIOError);
        }
        const fvPatchVectorField& Up = cloud.gas().U().boundaryField()[patchi];
        const scalarField& magSf = mesh.boundary()[patchi].magSf();
        streamVelocity_ =
            gSum(Up*magSf)/max(gSum(magSf), VSMALL);
    }

    if (mag(streamVelocity_) < SMALL)
    {
        FatalIOErrorInFunction(coeffs)
            << "the stream velocity " << streamVelocity_
            << " would never bring the cloud in" << exit(FatalIOError);
    }

    checkStep();

    // At a restart the injection state says which candidates are in
    this->injected_ = false;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::PatchInflowInjection<CloudType>::streamExtent
(
    scalar& sMin,
    scalar& sMax
) const
{
    const boundBox bb(this->owner().mesh().points(), true);
    const vector e(normalised(streamVelocity_));
    sMin = GREAT;
    sMax = -GREAT;
    const tmp<pointField> corners(bb.points());
    for (const point& c : corners())
    {
        sMin = min(sMin, c & e);
        sMax = max(sMax, c & e);
    }
}


template<class CloudType>
void Foam::PatchInflowInjection<CloudType>::checkStep() const
{
    const Time& runTime = this->owner().mesh().time();

    scalar sMin, sMax;
    streamExtent(sMin, sMax);

    // A step longer than a fraction of the mesh carries candidates over
    // the mesh (or its holes) between two looks: they would be lost
    const scalar step = mag(streamVelocity_)*runTime.deltaTValue();
    const scalar maxStep = 0.25*(sMax - sMin);
    if (step > maxStep)
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "deltaT " << runTime.deltaTValue() << " s carries the cloud "
            << step << " m per step at " << mag(streamVelocity_)
            << " m/s, more than a quarter of the mesh's extent along the"
            << " stream (" << sMax - sMin << " m): parcels would jump over"
            << " the mesh at injection and be lost. Use deltaT <= "
            << maxStep/mag(streamVelocity_) << " s" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::PatchInflowInjection<CloudType>::readDone()
{
    done_.resize(this->nParcels_);
    done_.reset();
    nLost_ = this->template getBaseProperty<label>("lost", 0);
    {
        const labelList runs
        (
            this->template getBaseProperty<labelList>("doneRuns", labelList())
        );
        for (label r = 0; r + 1 < runs.size(); r += 2)
        {
            for (label i = runs[r]; i < runs[r] + runs[r + 1]; ++i)
            {
                done_.set(i);
            }
        }
    }
}


template<class CloudType>
void Foam::PatchInflowInjection<CloudType>::orderPending()
{
    this->generate();
    readDone();

    // Entering order: furthest downstream first
    const vector e(normalised(streamVelocity_));
    SortableList<scalar> key(this->nParcels_);
    forAll(key, i)
    {
        key[i] = -(this->positions_[i] & e);
    }
    key.sort();
    DynamicList<label> pending(this->nParcels_);
    for (const label i : key.indices())
    {
        if (!done_.test(i))
        {
            pending.append(i);
        }
    }
    pending_.transfer(pending);
    generated_ = true;
}


template<class CloudType>
Foam::label Foam::PatchInflowInjection<CloudType>::locatePending
(
    const vector& shift,
    DynamicList<label>& found,
    DynamicList<label>& stillPending
)
{
    // Global bounds: along the stream direction, where the mesh starts/ends
    const vector e(normalised(streamVelocity_));
    scalar sMin, sMax;
    streamExtent(sMin, sMax);

    label seedCell = -1;
    label i0 = 0;
    for (; i0 < pending_.size(); ++i0)
    {
        const label i = pending_[i0];
        const point x(this->positions_[i] + shift);
        const scalar s = x & e;
        if (s < sMin)
        {
            // This and all the following ones are still upstream
            break;
        }
        if (s > sMax)
        {
            // Passed the whole mesh: decided globally below
            found.append(-1 - i);
            continue;
        }

        const label celli = this->findCell(x, seedCell);
        if (celli >= 0)
        {
            seedCell = celli;
            this->addCandidate(i, x, celli);
            found.append(i);
        }
        else
        {
            stillPending.append(i);
        }
    }
    return i0;
}


template<class CloudType>
void Foam::PatchInflowInjection<CloudType>::settlePending
(
    const vector& shift,
    const labelList& found,
    const labelList& stillPending,
    const label i0
)
{
    // All ranks learn what was found anywhere
    List<labelList> allFound(Pstream::nProcs());
    allFound[Pstream::myProcNo()] = found;
    Pstream::gatherList(allFound);
    Pstream::scatterList(allFound);

    bitSet foundHere(this->nParcels_);
    bitSet passed(this->nParcels_);
    for (const labelList& l : allFound)
    {
        for (const label k : l)
        {
            if (k >= 0)
            {
                foundHere.set(k);
            }
            else
            {
                passed.set(-1 - k);
            }
        }
    }

    DynamicList<label> newPending(pending_.size());
    for (const label i : stillPending)
    {
        if (!foundHere.test(i))
        {
            newPending.append(i);
        }
    }
    for (label k = 0; k < passed.size(); ++k)
    {
        if (passed.test(k) && !foundHere.test(k) && !done_.test(k))
        {
            done_.set(k);
            ++nLost_;
            if (Pstream::master())
            {
                this->owner().recordLostInjection
                (
                    this->positions_[k] + shift,
                    "it passed the whole mesh within one step of deltaT"
                );
            }
        }
    }
    for (label k = 0; k < foundHere.size(); ++k)
    {
        if (foundHere.test(k))
        {
            done_.set(k);
        }
    }
    for (label k = i0; k < pending_.size(); ++k)
    {
        newPending.append(pending_[k]);
    }
    pending_.transfer(newPending);
}


template<class CloudType>
void Foam::PatchInflowInjection<CloudType>::inject()
{
    const Time& runTime = this->owner().mesh().time();

    // Time at the start of this step
    const scalar t0 = runTime.value() - runTime.deltaTValue();
    if (t0 + 0.5*runTime.deltaTValue() < this->SOI_)
    {
        return;
    }

    if (!generated_)
    {
        orderPending();
    }

    if (pending_.empty())
    {
        this->injected_ = true;
        return;
    }

    const clockTime clock;

    const vector shift(streamVelocity_*(t0 - this->SOI_));

    DynamicList<label> found;
    DynamicList<label> stillPending(pending_.size());
    const label i0 = locatePending(shift, found, stillPending);

    // Nothing has reached the mesh yet: the same on every rank (the
    // candidates and the pending list are global), so no exchange
    if (i0 == 0)
    {
        return;
    }

    settlePending(shift, found, stillPending, i0);

    this->locateTime_ += clock.elapsedTime();
    this->injected_ = pending_.empty();
}


template<class CloudType>
bool Foam::PatchInflowInjection<CloudType>::finished() const
{
    return generated_ && pending_.empty();
}


template<class CloudType>
void Foam::PatchInflowInjection<CloudType>::write() const
{
    if (!generated_)
    {
        return;
    }

    DynamicList<label> runs;
    label k = 0;
    while (k < done_.size())
    {
        if (done_.test(k))
        {
            const label start = k;
            while (k < done_.size() && done_.test(k)) ++k;
            runs.append(start);
            runs.append(k - start);
        }
        else
        {
            ++k;
        }
    }

    PatchInflowInjection<CloudType>& self =
        const_cast<PatchInflowInjection<CloudType>&>(*this);
    self.setBaseProperty("doneRuns", labelList(runs));
    self.setBaseProperty("lost", nLost_);
    self.setBaseProperty("nParticle", this->nParticle_);
}


template<class CloudType>
bool Foam::PatchInflowInjection<CloudType>::newRealisation()
{
    CloudBlockInjection<CloudType>::newRealisation();
    generated_ = false;
    pending_.clear();
    done_.reset();
    this->setBaseProperty("doneRuns", labelList());
    return true;
}


// ************************************************************************* //
