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
    Foam::frozenGas

Description
    The steady carrier-gas field on which the particle cloud moves, one-way
    coupled (the particles do not act on the gas; Tsirkunov, Romanyuk &
    Panfilov, ICAS, sect. 6).

    Built by the solver from the fields of the time directory \c gasTime of
    the particle case (default: the case's start time, where the Allrun puts
    the gas solution; later restart times hold only the parcels), as every
    OpenFOAM Lagrangian solver hands its gas to the cloud: U, T, p, rho, the
    viscosity mu and the sound speed a from the gas thermo the solver
    constructs the standard way (psiThermo of constant/
    thermophysicalProperties), and its ratio of specific heats gamma. The
    library itself reads no thermophysical dictionary. It derives the gas
    rotation Omega = 1/2 curl U (eq. 6) and packs, per cell, everything a
    parcel step needs.

    Values at a parcel are taken from its cell (\c cell) or interpolated
    (\c cellPoint); the per-cell values are packed in one array so a parcel
    step reads one contiguous record.

Usage
    In constant/cloudProperties:
    \verbatim
    frozenGas
    {
        gasTime         0;          // time directory of the gas fields
        interpolation   cell;       // cell | cellPoint
    }
    \endverbatim

SourceFiles
    frozenGas.C

\*---------------------------------------------------------------------------*/

#ifndef frozenGas_H
#define frozenGas_H

#include "volFields.H"
#include "interpolationCellPoint.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class frozenGas Declaration
\*---------------------------------------------------------------------------*/

class frozenGas
{
public:

    //- Gas state at a point, everything a parcel step needs
    struct state
    {
        vector U;
        vector Omega;
        scalar rho;
        scalar mu;
        scalar a;
        scalar T;
    };

    //- Interpolation of the gas to the parcel position
    enum class interpolationType { cell, cellPoint };

    static const Enum<interpolationType> interpolationTypeNames;


private:

    // Private Data

        const fvMesh& mesh_;

        //- Time directory the fields were read from
        word gasTime_;

        //- Ratio of specific heats
        scalar gamma_;

        interpolationType interpolation_;

        //- The solver's fields
        const volVectorField& U_;
        const volScalarField& T_;
        const volScalarField& p_;
        const volScalarField& rho_;
        const volScalarField& mu_;
        const volScalarField& a_;

        //- Gas rotation 1/2 curl U
        volVectorField Omega_;

        //- Per-cell packed states
        List<state> cellStates_;

        //- Interpolators (cellPoint only)
        autoPtr<interpolationCellPoint<vector>> UInterp_;
        autoPtr<interpolationCellPoint<vector>> OmegaInterp_;
        autoPtr<interpolationCellPoint<scalar>> rhoInterp_;
        autoPtr<interpolationCellPoint<scalar>> TInterp_;
        autoPtr<interpolationCellPoint<scalar>> muInterp_;
        autoPtr<interpolationCellPoint<scalar>> aInterp_;


public:

    // Constructors

        //- Construct from the frozenGas sub-dictionary of the cloud's
        //  properties (interpolation) and the solver's fields of the gas
        //  time; the fields must outlive it
        frozenGas
        (
            const dictionary& dict,
            const volVectorField& U,
            const volScalarField& T,
            const volScalarField& p,
            const volScalarField& rho,
            const volScalarField& mu,
            const volScalarField& a,
            const scalar gamma
        );

        //- The time directory of the gas: the gasTime entry of dict, by
        //  default the start time
        static word gasTimeName(const Time& runTime, const dictionary& dict);


    // Member Functions

        const fvMesh& mesh() const { return mesh_; }
        const word& gasTime() const { return gasTime_; }
        scalar gamma() const { return gamma_; }
        interpolationType interpolation() const { return interpolation_; }

        const volVectorField& U() const { return U_; }
        const volScalarField& T() const { return T_; }
        const volScalarField& p() const { return p_; }
        const volScalarField& rho() const { return rho_; }
        const volScalarField& muField() const { return mu_; }
        const volVectorField& Omega() const { return Omega_; }

        //- The packed state of a cell
        const state& cellState(const label celli) const
        {
            return cellStates_[celli];
        }

        //- The state at a parcel (cell value or cellPoint interpolation)
        state stateAt
        (
            const barycentric& coordinates,
            const tetIndices& tetIs,
            const label celli
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
