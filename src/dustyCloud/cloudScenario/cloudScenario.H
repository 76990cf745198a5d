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
    Foam::cloudScenario

Description
    What a cloud's run state was made with: the expanded cloud properties
    (every model, coefficient and scenario entry, with the values of the
    included parameter files), the time step, and a fingerprint of the
    frozen gas (cells and the sums of U, p, T, rho over the mesh).

    The cloud writes it into its state (uniform/lagrangian/<cloud>/
    <cloud>State, entry \c scenario) with every written time; a restart
    compares the start time's record with the case's current inputs and
    refuses to continue a run whose inputs have changed, naming each entry
    that differs (old and new value), unless the user asks for it
    (dustyParcelFoam -newParameters). The cloud functions that only write
    (CloudFunction::outputOnly: particleSummary, parcelHistory,
    particlePhaseFields) and the run control that a case's parameter file
    may bring into the properties (\c endTime, \c nWrites,
    \c writeInterval, \c infoInterval) are not part of it; functions with
    sums (wallStatistics, erosion, ...) are.

    The gas sums are compared to a relative 1e-9, since their order of
    summation depends on the decomposition; everything else exactly (at
    full precision).

SourceFiles
    cloudScenario.C

\*---------------------------------------------------------------------------*/

#ifndef cloudScenario_H
#define cloudScenario_H

#include "dictionary.H"
#include "DynamicList.H"
#include "Time.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class cloudScenario Declaration
\*---------------------------------------------------------------------------*/

class cloudScenario
{
    // Private Data

        dictionary dict_;


    // Private Member Functions

        //- Compare two dictionaries entry by entry, appending
        //  "path: old -> new" for every difference
        static void compare
        (
            const dictionary& stored,
            const dictionary& current,
            const string& path,
            const scalar relTol,
            DynamicList<string>& diffs
        );

        //- An entry's value at full precision, on one line
        static string str(const entry& e);


public:

    //- Entries that select output only (not part of the scenario)
    static const wordList outputOnlyEntries;


    // Constructors

        //- From the cloud properties, the names of its output-only cloud
        //  functions, the time and the frozen gas fields
        cloudScenario
        (
            const dictionary& properties,
            const wordList& outputOnlyFunctions,
            const Time& runTime,
            const volVectorField& U,
            const volScalarField& p,
            const volScalarField& T,
            const volScalarField& rho
        );


    // Member Functions

        const dictionary& dict() const { return dict_; }

        //- The differences from a stored record ("entry: old -> new");
        //  empty if the inputs are the same
        List<string> differences(const dictionary& stored) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
