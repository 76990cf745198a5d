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

Description
    The work of the viscous stress on the faces, sigma.U (rhoCentralFoam's
    sigmaDotU: the face-normal stress, mu snGrad(U) plus the interpolated
    tauMC, dotted with the Kurganov-Tadmor face velocity), from muEff and
    tauMC of the including file and the face fields of centralFluxes.H.

\*---------------------------------------------------------------------------*/

const surfaceScalarField sigmaDotU
(
    "sigmaDotU",
    (
        fvc::interpolate(muEff)*mesh.magSf()*fvc::snGrad(U)
      + fvc::dotInterpolate(mesh.Sf(), tauMC)
    )
  & (a_pos*U_pos + a_neg*U_neg)
);

// ************************************************************************* //
