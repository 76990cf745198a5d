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

#include "wallFaceFields.H"
#include "calculatedFvPatchFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallFaceFields::wallFaceFields
(
    const fvMesh& mesh,
    const word& name,
    const wordList& sumNames
)
:
    mesh_(mesh),
    name_(name),
    sumNames_(sumNames),
    sums_(sumNames.size())
{
    forAll(sumNames_, i)
    {
        sums_.set
        (
            i,
            new volScalarField
            (
                IOobject
                (
                    name_ + "_" + sumNames_[i],
                    mesh_.time().timeName(),
                    mesh_,
                    IOobject::READ_IF_PRESENT,
                    IOobject::NO_WRITE,
                    false
                ),
                mesh_,
                dimensionedScalar(dimless, Zero),
                calculatedFvPatchScalarField::typeName
            )
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::wallFaceFields::newField
(
    const word& field,
    const dimensionSet& dims
) const
{
    return tmp<volScalarField>::New
    (
        IOobject
        (
            name_ + "_" + field,
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh_,
        dimensionedScalar(dims, Zero),
        calculatedFvPatchScalarField::typeName
    );
}


void Foam::wallFaceFields::write() const
{
    for (const volScalarField& s : sums_)
    {
        const_cast<volScalarField&>(s).instance() = mesh_.time().timeName();
        s.write();
    }
}


// ************************************************************************* //
