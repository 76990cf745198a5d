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
    Foam::PatchInflowInjection

Description
    The cloud of Fig. 8 (see CloudBlockInjection: the same candidates, the
    same random streams) entering the domain over time, so the mesh need not
    hold the whole cloud upstream of the body: the block starts outside the
    domain and moves with the undisturbed stream velocity; at the start of
    each time step, every candidate whose free-stream position is inside the
    mesh is injected there, with the local gas velocity. A candidate that
    crossed the inlet during the previous step is thus put exactly where it
    would be had it been tracked in the (uniform) stream.

    Candidates that pass the far end of the mesh without being found (they
    missed the domain) are counted as lost and reported. Which candidates are
    in is kept as a run-length list in the cloud's state for restarts.

Usage
    \verbatim
    injectionModel  patchInflow;
    patchInflowCoeffs
    {
        // all entries of cloudBlockCoeffs, with the block upstream of the
        // inlet, and:
        inflowPatch     inlet;          // its mean gas velocity moves the
                                        // block (or streamVelocity (U 0 0))
    }
    \endverbatim

SourceFiles
    PatchInflowInjection.C

\*---------------------------------------------------------------------------*/

#ifndef PatchInflowInjection_H
#define PatchInflowInjection_H

#include "CloudBlockInjection.H"
#include "bitSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*                    Class PatchInflowInjection Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class PatchInflowInjection
:
    public CloudBlockInjection<CloudType>
{
    // Private Data

        //- Velocity of the undisturbed stream moving the block
        vector streamVelocity_;

        //- Candidates in the domain (or lost) already
        bitSet done_;

        //- Candidates still outside, by descending x (first to enter first)
        labelList pending_;

        //- Parcels lost (never found) so far
        label nLost_;

        bool generated_;


    // Private Member Functions

        void readDone();

        //- Where the mesh starts and ends along the stream (all ranks)
        void streamExtent(scalar& sMin, scalar& sMax) const;

        //- Refuse a time step that carries the cloud over the mesh
        void checkStep() const;

        //- Generate the candidates and order those not yet injected
        //  (furthest downstream first)
        void orderPending();

        //- Locate the pending candidates shifted by shift on this rank:
        //  found (those passed the whole mesh as -1 - i) and stillPending;
        //  the index of the first still upstream of the mesh
        label locatePending
        (
            const vector& shift,
            DynamicList<label>& found,
            DynamicList<label>& stillPending
        );

        //- Share what every rank found: mark them done, count (and report)
        //  those that passed the whole mesh as lost, keep the rest pending
        void settlePending
        (
            const vector& shift,
            const labelList& found,
            const labelList& stillPending,
            const label i0
        );


public:

    //- Runtime type information
    TypeName("patchInflow");

    //- Construct from the cloud's properties and the cloud
    PatchInflowInjection(const dictionary& dict, CloudType& cloud);

    //- Destructor
    virtual ~PatchInflowInjection() = default;

    //- Inject the candidates that have entered the domain
    virtual void inject();

    virtual bool finished() const;

    //- Record which candidates are in (run-length) in the cloud's state
    virtual void write() const;

    //- A further realisation from now: generated and ordered afresh
    virtual bool newRealisation();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "PatchInflowInjection.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
