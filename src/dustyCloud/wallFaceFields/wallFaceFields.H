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
    Foam::wallFaceFields

Description
    Running sums per wall face, kept as the boundary values of volScalarFields
    <name>_<sum> of the time directories (zero inside), so that ParaView and
    pyvista show them on the body and decomposePar/reconstructPar carry them:
    a restart on any number of ranks continues them. Read from the start
    time if present; written at every write time, with the derived fields
    (means, rates) the cloud function computes from them.

SourceFiles
    wallFaceFields.C

\*---------------------------------------------------------------------------*/

#ifndef wallFaceFields_H
#define wallFaceFields_H

#include "volFields.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class wallFaceFields Declaration
\*---------------------------------------------------------------------------*/

class wallFaceFields
{
    // Private Data

        const fvMesh& mesh_;

        const word name_;

        const wordList sumNames_;

        PtrList<volScalarField> sums_;


public:

    // Constructors

        //- Sums <name>_<sumNames[i]>, read from the current time if present
        wallFaceFields
        (
            const fvMesh& mesh,
            const word& name,
            const wordList& sumNames
        );


    // Member Functions

        //- Add value to sum i of face facei (local) of patch patchi
        void add
        (
            const label i,
            const label patchi,
            const label facei,
            const scalar value
        )
        {
            sums_[i].boundaryFieldRef()[patchi][facei] += value;
        }

        //- Sum i on patch patchi
        const scalarField& sum(const label i, const label patchi) const
        {
            return sums_[i].boundaryField()[patchi];
        }

        //- A new zero field <name>_<field> of the current time with
        //  dimensions dims (to fill on the patches and write)
        tmp<volScalarField> newField
        (
            const word& field,
            const dimensionSet& dims
        ) const;

        //- Write the sums in the current time
        void write() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
