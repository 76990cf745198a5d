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

    Read once, from the time directory \c gasTime of the particle case
    (default: the case's start time, where the Allrun puts the gas
    solution; later restart times hold only the parcels): \c U, \c T, \c p and
    \c rho (or rho = p/(R T) when \c rho is absent). From
    constant/thermophysicalProperties of the gas case (sutherland or
    constantPrSutherland transport, hConst thermo, perfectGas) it derives
    once per cell everything the parcels need: the viscosity mu (Sutherland), the sound speed
    a = sqrt(gamma R T) and the gas rotation Omega = 1/2 curl U (eq. 6).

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

        //- Ratio of specific heats and gas constant [J/kg/K]
        scalar gamma_;
        scalar R_;

        //- Sutherland coefficients (OpenFOAM form: mu = As sqrt(T)/(1+Ts/T))
        scalar As_;
        scalar Ts_;

        interpolationType interpolation_;

        //- The fields (kept for interpolation and for post-processing)
        volVectorField U_;
        volScalarField T_;
        volScalarField p_;
        volScalarField rho_;
        volScalarField mu_;
        volScalarField a_;
        volVectorField Omega_;

        //- Per-cell packed states
        List<state> cellStates_;

        //- Interpolators (cellPoint only)
        autoPtr<interpolationCellPoint<vector>> UInterp_;
        autoPtr<interpolationCellPoint<vector>> OmegaInterp_;
        autoPtr<interpolationCellPoint<scalar>> rhoInterp_;
        autoPtr<interpolationCellPoint<scalar>> TInterp_;


    // Private Member Functions

        //- Read a field of the gas time; FatalIOError naming it if missing
        template<class FieldType>
        tmp<FieldType> readGasField
        (
            const word& name,
            const dictionary& dict
        ) const;

        void readThermo(const dictionary& cloudDict);


public:

    // Constructors

        //- Construct from the mesh and the frozenGas sub-dictionary
        frozenGas(const fvMesh& mesh, const dictionary& dict);


    // Member Functions

        const fvMesh& mesh() const { return mesh_; }
        const word& gasTime() const { return gasTime_; }
        scalar gamma() const { return gamma_; }
        scalar R() const { return R_; }
        interpolationType interpolation() const { return interpolation_; }

        //- Sutherland viscosity at temperature T
        inline scalar mu(const scalar T) const
        {
            return As_*sqrt(T)/(1 + Ts_/T);
        }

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
