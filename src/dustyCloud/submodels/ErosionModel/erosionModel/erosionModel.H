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
    Foam::erosionModel

Description
    Base of the erosion correlations: the mass of wall material an impact
    removes per unit mass of the impacting particles [kg/kg], from the
    impact speed V, the impact angle alpha between the incident velocity and
    the wall (pi/2: normal) and the particle's (volume-equivalent)
    diameter d. The paper (Tsirkunov, Romanyuk & Panfilov, sect. 7) names
    erosion as the reason the energy losses matter but gives no model; the
    correlations are the ones of stock OpenFOAM (particleErosion, Finnie)
    and Fluent's DPM (Finnie, Oka).

    Each model has documented defaults for quartz particles on aluminium
    and on steel (entry wallMaterial), every coefficient can be given in
    <model>Coeffs instead; the wall density (for the recession in um/h)
    follows the material unless wallDensity is given.

Usage
    \verbatim
    model           finnie;      // finnie | oka
    wallMaterial    aluminium;   // aluminium | steel: the defaults
    wallDensity     2700;        // [kg/m^3], default: the material's
    finnieCoeffs    { flowStress 1.05e9; K 2; psi 2; }  // optional
    \endverbatim

SourceFiles
    erosionModel.C

\*---------------------------------------------------------------------------*/

#ifndef erosionModel_H
#define erosionModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class erosionModel Declaration
\*---------------------------------------------------------------------------*/

class erosionModel
{
protected:

    // Protected Data

        //- aluminium or steel
        const word wallMaterial_;

        //- The model's coefficients (<model>Coeffs, empty if absent)
        const dictionary coeffs_;

        //- Wall density [kg/m^3]
        scalar wallDensity_;


    // Protected Member Functions

        //- Index of the material in a model's tables (0 aluminium, 1 steel)
        label materialIndex() const;

        //- A coefficient: from <model>Coeffs if given, else the material's
        //  default; must be in [lower, upper]
        scalar readCoeff
        (
            const word& name,
            const scalar aluminium,
            const scalar steel,
            const scalar lower,
            const scalar upper
        ) const;


public:

    //- Runtime type information
    TypeName("erosionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        erosionModel,
        dictionary,
        (const dictionary& dict, const word& type),
        (dict, type)
    );


    //- The materials with defaults
    static const wordList materials;


    // Constructors

        erosionModel(const dictionary& dict, const word& type);


    //- Selector: the entry model of dict
    static autoPtr<erosionModel> New(const dictionary& dict);


    //- Destructor
    virtual ~erosionModel() = default;


    // Member Functions

        scalar wallDensity() const { return wallDensity_; }

        //- Wall mass removed per particle mass [kg/kg] at impact speed V
        //  [m/s], impact angle alpha [rad] (pi/2: normal), diameter d [m]
        virtual scalar massRatio
        (
            const scalar V,
            const scalar alpha,
            const scalar d
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
