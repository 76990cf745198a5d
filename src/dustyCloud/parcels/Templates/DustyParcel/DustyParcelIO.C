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

#include "DustyParcel.H"
#include "IOstreams.H"
#include "IOField.H"
#include "Cloud.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

template<class ParcelType>
Foam::string Foam::DustyParcel<ParcelType>::propertyList_ =
    Foam::DustyParcel<ParcelType>::propertyList();


template<class ParcelType>
const std::size_t Foam::DustyParcel<ParcelType>::sizeofFields
(
    sizeof(DustyParcel<ParcelType>) - sizeof(ParcelType)
);


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class ParcelType>
Foam::DustyParcel<ParcelType>::DustyParcel
(
    const polyMesh& mesh,
    Istream& is,
    bool readFields,
    bool newFormat
)
:
    ParcelType(mesh, is, readFields, newFormat),
    U_(Zero),
    omega_(Zero),
    orientation_(quaternion::I),
    halfAxes_(Zero),
    rho_(0),
    rEq_(0),
    nParticle_(0),
    shape_(0),
    nContacts_(0),
    nImpacts_(0),
    subSteps_(0)
{
    if (readFields)
    {
        if (is.format() == IOstream::ASCII)
        {
            is  >> U_ >> omega_ >> orientation_ >> halfAxes_ >> rho_
                >> rEq_ >> nParticle_ >> shape_ >> nContacts_ >> nImpacts_
                >> subSteps_;
        }
        else
        {
            is.read(reinterpret_cast<char*>(&U_), sizeofFields);
        }
    }

    is.check(FUNCTION_NAME);
}


template<class ParcelType>
void Foam::DustyParcel<ParcelType>::readFields
(
    Cloud<DustyParcel<ParcelType>>& c
)
{
    const bool valid = c.size();

    ParcelType::readFields(c);

    IOField<vector> U(c.fieldIOobject("U", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, U);
    IOField<vector> omega(c.fieldIOobject("omega", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, omega);
    // The orientation as its scalar and vector parts: field types that
    // decomposePar and reconstructPar carry (a quaternion field they drop)
    IOField<scalar> qw(c.fieldIOobject("orientationW", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, qw);
    IOField<vector> qv(c.fieldIOobject("orientationV", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, qv);
    IOField<vector> halfAxes(c.fieldIOobject("halfAxes", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, halfAxes);
    IOField<scalar> rho(c.fieldIOobject("rho", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, rho);
    IOField<scalar> rEq(c.fieldIOobject("rEq", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, rEq);
    IOField<scalar> nParticle(c.fieldIOobject("nParticle", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, nParticle);
    IOField<label> shape(c.fieldIOobject("shape", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, shape);
    IOField<label> nContacts(c.fieldIOobject("nContacts", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, nContacts);
    IOField<label> nImpacts(c.fieldIOobject("nImpacts", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, nImpacts);

    label i = 0;
    for (DustyParcel<ParcelType>& p : c)
    {
        p.U_ = U[i];
        p.omega_ = omega[i];
        p.orientation_ = quaternion(qw[i], qv[i]);
        p.halfAxes_ = halfAxes[i];
        p.rho_ = rho[i];
        p.rEq_ = rEq[i];
        p.nParticle_ = nParticle[i];
        p.shape_ = shape[i];
        p.nContacts_ = nContacts[i];
        p.nImpacts_ = nImpacts[i];
        ++i;
    }
}


template<class ParcelType>
void Foam::DustyParcel<ParcelType>::writeFields
(
    const Cloud<DustyParcel<ParcelType>>& c
)
{
    ParcelType::writeFields(c);

    const label np = c.size();

    IOField<vector> U(c.fieldIOobject("U", IOobject::NO_READ), np);
    IOField<vector> omega(c.fieldIOobject("omega", IOobject::NO_READ), np);
    IOField<scalar> qw(c.fieldIOobject("orientationW", IOobject::NO_READ), np);
    IOField<vector> qv(c.fieldIOobject("orientationV", IOobject::NO_READ), np);
    IOField<vector> halfAxes(c.fieldIOobject("halfAxes", IOobject::NO_READ), np);
    IOField<scalar> d(c.fieldIOobject("d", IOobject::NO_READ), np);
    IOField<scalar> rho(c.fieldIOobject("rho", IOobject::NO_READ), np);
    IOField<scalar> rEq(c.fieldIOobject("rEq", IOobject::NO_READ), np);
    IOField<scalar> nParticle(c.fieldIOobject("nParticle", IOobject::NO_READ), np);
    IOField<label> shape(c.fieldIOobject("shape", IOobject::NO_READ), np);
    IOField<label> nContacts(c.fieldIOobject("nContacts", IOobject::NO_READ), np);
    IOField<label> nImpacts(c.fieldIOobject("nImpacts", IOobject::NO_READ), np);

    label i = 0;
    for (const DustyParcel<ParcelType>& p : c)
    {
        U[i] = p.U_;
        omega[i] = p.omega_;
        qw[i] = p.orientation_.w();
        qv[i] = p.orientation_.v();
        halfAxes[i] = p.halfAxes_;
        d[i] = 2*p.halfAxes_.x();
        rho[i] = p.rho_;
        rEq[i] = p.rEq_;
        nParticle[i] = p.nParticle_;
        shape[i] = p.shape_;
        nContacts[i] = p.nContacts_;
        nImpacts[i] = p.nImpacts_;
        ++i;
    }

    const bool valid = np > 0;
    U.write(valid);
    omega.write(valid);
    qw.write(valid);
    qv.write(valid);
    halfAxes.write(valid);
    d.write(valid);
    rho.write(valid);
    rEq.write(valid);
    nParticle.write(valid);
    shape.write(valid);
    nContacts.write(valid);
    nImpacts.write(valid);
}


// * * * * * * * * * * * * * * * IOstream Operators  * * * * * * * * * * * * //

template<class ParcelType>
Foam::Ostream& Foam::operator<<
(
    Ostream& os,
    const DustyParcel<ParcelType>& p
)
{
    if (os.format() == IOstream::ASCII)
    {
        os  << static_cast<const ParcelType&>(p)
            << token::SPACE << p.U_
            << token::SPACE << p.omega_
            << token::SPACE << p.orientation_
            << token::SPACE << p.halfAxes_
            << token::SPACE << p.rho_
            << token::SPACE << p.rEq_
            << token::SPACE << p.nParticle_
            << token::SPACE << p.shape_
            << token::SPACE << p.nContacts_
            << token::SPACE << p.nImpacts_
            << token::SPACE << p.subSteps_;
    }
    else
    {
        os  << static_cast<const ParcelType&>(p);
        os.write
        (
            reinterpret_cast<const char*>(&p.U_),
            DustyParcel<ParcelType>::sizeofFields
        );
    }

    os.check(FUNCTION_NAME);
    return os;
}


// ************************************************************************* //
