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
    Foam::particlePhaseFields

Description
    The hydrodynamic fields of the particle "gas" (Tsirkunov, Romanyuk &
    Panfilov, sect. 5, after eq. 12), per cell of volume V:
    \f[
        n_p = \frac{\sum w}{V}, \quad
        \alpha_p = \frac{\sum w V_p}{V}, \quad
        w_p = \frac{\sum w m v}{\sum w m}, \quad
        w_{p,n} = \frac{\sum w v}{\sum w}, \quad
        e_p = \frac12\left(\frac{\sum w m |v|^2}{\sum w m} - |w_p|^2\right)
    \f]
    (w: real particles per parcel, V_p, m: volume and mass of one particle;
    e_p per unit mass [J/kg]). Eq. 12 defines the hydrodynamic velocity as
    the number-weighted mean <v_p>/n_p, written as w_pNumber; w_p is the
    mass-weighted mean, about which e_p is taken. For a monosized cloud the
    two are equal; for a polydisperse one w_p follows the large particles.
    Written at write times as volFields n_p, alpha_p, w_p, w_pNumber, e_p of
    the current parcels, and as n_pMean, ..., e_pMean averaged over the
    steps since averagingStart. The running sums are written too
    (phaseSums*) so the averages survive a restart.

Usage
    \verbatim
    phaseFields
    {
        averagingStart  0;     // [s]
    }
    \endverbatim

SourceFiles
    particlePhaseFields.C
    particlePhaseFieldsTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef particlePhaseFields_H
#define particlePhaseFields_H

#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*                     Class particlePhaseFields Declaration
\*---------------------------------------------------------------------------*/

class particlePhaseFields
{
    // Private Data

        const fvMesh& mesh_;

        const word cloudName_;

        scalar averagingStart_;

        //- Running sums since averagingStart: w, wV, wm, wm|v|^2; wm v, w v
        volScalarField sumW_;
        volScalarField sumWV_;
        volScalarField sumWM_;
        volScalarField sumWMUU_;
        volVectorField sumWMU_;
        volVectorField sumWU_;

        //- Number of steps summed
        scalar nSamples_;


    // Private Member Functions

        tmp<volScalarField> newScalar(const word& name, const dimensionSet&) const;
        tmp<volVectorField> newVector(const word& name, const dimensionSet&) const;

        //- Add the cloud's parcels to the sums
        template<class CloudType>
        static void accumulate
        (
            const CloudType& cloud,
            scalarField& w,
            scalarField& wV,
            scalarField& wm,
            scalarField& wmUU,
            vectorField& wmU,
            vectorField& wU
        );

        //- Stop if a restart's running sum was not read
        void checkRestartSum(const regIOobject& sum, const word& typeName) const;

        //- Fields from sums (scaled by 1/nSamples)
        void writeFields
        (
            const word& suffix,
            const scalarField& w,
            const scalarField& wV,
            const scalarField& wm,
            const scalarField& wmUU,
            const vectorField& wmU,
            const vectorField& wU,
            const scalar nSamples
        ) const;


public:

    // Constructors

        particlePhaseFields
        (
            const fvMesh& mesh,
            const word& cloudName,
            const dictionary& dict
        );


    // Member Functions

        //- Add the parcels of this step to the averages
        template<class CloudType>
        void sample(const CloudType& cloud, const scalar time);

        //- Write the instantaneous and the averaged fields
        template<class CloudType>
        void write(const CloudType& cloud) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "particlePhaseFieldsTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
