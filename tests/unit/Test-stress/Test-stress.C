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
Application
    Test-stress

Description
    Stress test of the mesh-free kernels under extreme but legal input
    (stress tests under extreme but legal input); exit code 1 on any violated invariant.

    Rebound (Foam::NonSphericalRebound, default coefficients): every shape,
    impact speeds 1 to 3000 m/s, impact angles from grazing (alpha1 = 1e-4
    deg) to normal (90 deg), no spin and 10^6 rad/s in a random direction,
    sizes L_xi = 2a log-uniform in [0.1, 100] um, shape ratios b/a, c/b
    uniform in [0.5, 1], -n random orientations per (shape, speed, angle,
    spin).  Invariants of every rebound, from the returned state (not the
    kernel's own energies):
      - U, omega, q finite, q a unit quaternion;
      - kinetic energy (translation + rotation, J in the world frame from
        q) after <= before (1 + 1e-9);
      - the lowest point is at or above the wall (to 1e-6 of the bounding
        radius) after the reported displacement; separated rebounds move
        away from the wall;
      - every contact converged, every rebound separated (counted and
        printed; a failure).

    Collision (Foam::roughSphereCollision, eq. 15): pairs of radii
    log-uniform in [0.05, 50] um, speeds up to 3000 m/s, spins up to
    10^6 rad/s, coefficients (a_pn, a_pt) = (0.5, 0.9) (the paper's) and
    random in [0, 1] x [-1, 1]; invariants: finite, energy after <= before
    (1 + 1e-12), linear momentum conserved to 1e-12 of the momentum scale,
    angular momentum about the contact point conserved likewise.

    One line per case: "case <shape> V <speed> alpha1 <deg> omega <rad/s>
    N <n> maxEnergyRatio <r> contactsMean <c> contactsMax <k>
    unconverged <u> unseparated <s> violations <v>".

Usage
    \b Test-stress [-n N] [-nCollisions N] [-maxContacts N]

    Exit code: 1 if any case has a violation, an unconverged contact or an
    unseparated rebound (UPstream::exit: Debian's v1912 ~argList() would
    turn main's return value into 0).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Random.H"
#include "mathematicalConstants.H"
#include "particleShape.H"
#include "randomOrientation.H"
#include "NonSphericalRebound.H"
#include "roughSphereCollision.H"

using namespace Foam;
using constant::mathematical::pi;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

bool finite(const vector& v)
{
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}


//- Kinetic energy of a body of mass m, body-frame principal inertia J,
//  orientation q (body to world)
scalar energy
(
    const scalar m,
    const vector& J,
    const vector& U,
    const vector& omega,
    const quaternion& q
)
{
    const vector wb(q.invTransform(omega));
    return
        0.5*m*magSqr(U)
      + 0.5*(J.x()*sqr(wb.x()) + J.y()*sqr(wb.y()) + J.z()*sqr(wb.z()));
}


vector randomUnit(Random& rnd)
{
    const scalar z = 2*rnd.sample01<scalar>() - 1;
    const scalar phi = 2*pi*rnd.sample01<scalar>();
    const scalar s = Foam::sqrt(max(1 - z*z, scalar(0)));
    return vector(s*Foam::cos(phi), s*Foam::sin(phi), z);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::noBanner();
    argList::addOption("n", "N", "Rebounds per case (default 10000)");
    argList::addOption
    (
        "nCollisions", "N", "Collisions per coefficient pair (default 1e6)"
    );
    argList::addOption
    (
        "maxContacts", "N", "NonSphericalRebound maxContacts (default 100)"
    );
    argList args(argc, argv);

    const label n = args.getOrDefault<label>("n", 10000);
    const label nColl = args.getOrDefault<label>("nCollisions", 1000000);

    const scalar rho = 2650;
    dictionary reboundDict;
    if (args.found("maxContacts"))
    {
        reboundDict.add("maxContacts", args.get<label>("maxContacts"));
    }
    const NonSphericalRebound model(reboundDict);
    const vector nw(0, 1, 0);

    const List<scalar> speeds({1, 10, 100, 1000, 3000});
    const List<scalar> angles({1e-4, 0.01, 1, 10, 45, 90});
    const List<scalar> spins({0, 1e6});

    label nFailed = 0;
    Random rnd(7);

    for (label shapei = 0; shapei < particleShape::nShapeTypes; ++shapei)
    {
        const auto type = static_cast<particleShape::shapeType>(shapei);

        for (const scalar speed : speeds)
        {
            for (const scalar alphaDeg : angles)
            {
                const scalar alpha = alphaDeg*pi/180;
                const vector U0
                (
                    speed*Foam::cos(alpha), -speed*Foam::sin(alpha), 0
                );

                for (const scalar spin : spins)
                {
                    scalar maxRatio = 0;
                    label sumContacts = 0, maxContacts = 0;
                    label unconverged = 0, unseparated = 0, violations = 0;

                    for (label triali = 0; triali < n; ++triali)
                    {
                        const scalar a =
                            0.5e-7*Foam::pow(1000.0, rnd.sample01<scalar>());
                        const scalar bByA = 0.5 + 0.5*rnd.sample01<scalar>();
                        const scalar cByB = 0.5 + 0.5*rnd.sample01<scalar>();
                        const particleShape shape
                        (
                            type,
                            a,
                            type == particleShape::shapeType::sphere
                          ? a : a*bByA,
                            type == particleShape::shapeType::sphere
                          ? a : a*bByA*cByB
                        );

                        quaternion q(uniformRandomOrientation(rnd));
                        vector U(U0);
                        vector omega(spin*randomUnit(rnd));

                        const scalar m = shape.mass(rho);
                        const vector J(shape.momentOfInertia(rho));
                        const quaternion q0(q);
                        const scalar E0 = energy(m, J, U, omega, q);

                        // Height of the centre when the lowest point touches
                        const scalar h0 =
                            shape.supportDistance(-q0.invTransform(nw));

                        const reboundResult r =
                            model.rebound(shape, rho, U, omega, q, nw);

                        bool bad = false;
                        if
                        (
                            !finite(U) || !finite(omega)
                         || !std::isfinite(q.w()) || !finite(q.v())
                         || mag(magSqr(q.v()) + sqr(q.w()) - 1) > 1e-9
                        )
                        {
                            bad = true;
                        }
                        else
                        {
                            const scalar E1 = energy(m, J, U, omega, q);
                            maxRatio = max(maxRatio, E1/E0);
                            if (E1 > E0*(1 + 1e-9))
                            {
                                bad = true;
                            }
                            // Lowest point after the rebound (stopped or
                            // not): never inside the wall
                            const scalar h1 =
                                h0 + (r.displacement & nw)
                              - shape.supportDistance(-q.invTransform(nw));
                            if
                            (
                                h1 < -1e-6*shape.boundingRadius()
                             || (r.separated && (U & nw) <= 0)
                            )
                            {
                                bad = true;
                            }
                        }
                        if (bad)
                        {
                            if (violations < 3)
                            {
                                Info<< "violation: " << shape.typeName()
                                    << " a " << a << " halfAxes "
                                    << shape.halfAxes() << " q0 " << q0
                                    << " U0 " << U0 << " -> U " << U
                                    << " omega " << omega << " contacts "
                                    << r.nContacts << nl;
                            }
                            ++violations;
                        }
                        if (!r.converged) ++unconverged;
                        if (!r.separated) ++unseparated;
                        sumContacts += r.nContacts;
                        maxContacts = max(maxContacts, r.nContacts);
                    }

                    Info<< "case " << particleShape::shapeTypeNames[type]
                        << " V " << speed << " alpha1 " << alphaDeg
                        << " omega " << spin << " N " << n
                        << " maxEnergyRatio " << maxRatio
                        << " contactsMean " << scalar(sumContacts)/n
                        << " contactsMax " << maxContacts
                        << " unconverged " << unconverged
                        << " unseparated " << unseparated
                        << " violations " << violations << nl;

                    if (violations || unconverged || unseparated)
                    {
                        ++nFailed;
                    }
                }
            }
        }
    }

    // Collisions of rough spheres
    const List<Pair<scalar>> coeffs({{0.5, 0.9}, {-1, -1}});
    for (const Pair<scalar>& c : coeffs)
    {
        scalar maxRatio = 0, maxDp = 0, maxDL = 0;
        label violations = 0;
        for (label k = 0; k < nColl; ++k)
        {
            const scalar apn = c.first() < 0 ? rnd.sample01<scalar>() : c.first();
            const scalar apt =
                c.second() < -0.5 ? 2*rnd.sample01<scalar>() - 1 : c.second();
            const roughSphereCollision coll(apn, apt);

            const scalar ri = 0.5e-7*Foam::pow(1000.0, rnd.sample01<scalar>());
            const scalar rj = 0.5e-7*Foam::pow(1000.0, rnd.sample01<scalar>());
            const scalar mi = rho*4.0/3.0*pi*pow3(ri);
            const scalar mj = rho*4.0/3.0*pi*pow3(rj);
            const scalar Ii = 0.4*mi*sqr(ri), Ij = 0.4*mj*sqr(rj);
            vector vi(3000*rnd.sample01<scalar>()*randomUnit(rnd));
            vector vj(3000*rnd.sample01<scalar>()*randomUnit(rnd));
            vector wi(1e6*rnd.sample01<scalar>()*randomUnit(rnd));
            vector wj(1e6*rnd.sample01<scalar>()*randomUnit(rnd));
            const vector g(vj - vi);
            if (magSqr(g) == 0) continue;
            const vector nij
            (
                roughSphereCollision::sampleContactNormal
                (
                    g, rnd.sample01<scalar>(), rnd.sample01<scalar>()
                )
            );
            // Contact point at the origin: centres at -ri n and rj n
            const vector xi(-ri*nij), xj(rj*nij);
            auto E = [&]()
            {
                return 0.5*(mi*magSqr(vi) + mj*magSqr(vj)
                  + Ii*magSqr(wi) + Ij*magSqr(wj));
            };
            auto P = [&]() { return vector(mi*vi + mj*vj); };
            auto L = [&]()
            {
                return vector
                (
                    mi*(xi ^ vi) + Ii*wi + mj*(xj ^ vj) + Ij*wj
                );
            };
            const scalar E0 = E();
            const vector P0(P()), L0(L());
            const scalar pScale = mi*mag(vi) + mj*mag(vj) + VSMALL;
            const scalar LScale =
                mi*ri*mag(vi) + mj*rj*mag(vj) + Ii*mag(wi) + Ij*mag(wj)
              + VSMALL;

            coll.collide(mi, ri, Ii, vi, wi, mj, rj, Ij, vj, wj, nij);

            const scalar E1 = E();
            const scalar dp = mag(P() - P0)/pScale;
            const scalar dL = mag(L() - L0)/LScale;
            if
            (
                !finite(vi) || !finite(vj) || !finite(wi) || !finite(wj)
             || E1 > E0*(1 + 1e-12) || dp > 1e-12 || dL > 1e-12
            )
            {
                ++violations;
            }
            maxRatio = max(maxRatio, E1/E0);
            maxDp = max(maxDp, dp);
            maxDL = max(maxDL, dL);
        }
        Info<< "collisions apn " << (c.first() < 0 ? word("random") : name(c.first()))
            << " apt " << (c.second() < -0.5 ? word("random") : name(c.second()))
            << " N " << nColl << " maxEnergyRatio " << maxRatio
            << " maxMomentumError " << maxDp
            << " maxAngularMomentumError " << maxDL
            << " violations " << violations << nl;
        if (violations)
        {
            ++nFailed;
        }
    }

    Info<< (nFailed ? "FAILED " : "OK ") << nFailed << " cases failed" << nl;

    // Debian's v1912 ~argList() ends the process with status 0: exit here
    UPstream::exit(nFailed ? 1 : 0);
    return 0;
}


// ************************************************************************* //
