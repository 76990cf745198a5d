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
    Test-rigidBodySpin

Description
    Unit test of rigidBodyRotation, the rotation in flight of non-spherical
    parcels (Euler's equations with the gas torque of eq. 6 in the body
    frame, doc/derivations.md sect. 7).

    Without options: self-checks, exit code 1 on any failure:
    - torque-free motion of an asymmetric prism (a, b, c) = (1, 0.8, 0.6):
      kinetic energy and world-frame angular momentum conserved to 1e-10
      relative over 1e4 steps (also through step() with zero torque, and
      with steps divided at maxStepAngle);
    - rotation about the intermediate principal axis is unstable, about the
      largest and the smallest stable (a perturbation of 1e-4);
    - a body with equal moments: exact exponential spin-down, orientation
      second order in the step;
    - a stiff torque (k dt = 100 per axis): the spin is the gas's after a
      step, finite.

    -output file.json: also write trajectories for the comparison with an
    independent scipy integration (tests/test_rigid_body_spin.py): the
    torque-free prism at two steps, and its spin-down at constant k.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "particleShape.H"
#include "rigidBodyRotation.H"

#include <fstream>
#include <iomanip>
#include <sstream>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

static label nFail = 0;

static void check(const bool ok, const std::string& what)
{
    Info<< (ok ? "    pass: " : "    FAIL: ") << what.c_str() << nl;
    if (!ok)
    {
        ++nFail;
    }
}


static std::string str(const scalar x)
{
    std::ostringstream os;
    os << std::setprecision(17) << x;
    return os.str();
}


static std::string str(const vector& v)
{
    return "[" + str(v.x()) + ", " + str(v.y()) + ", " + str(v.z()) + "]";
}


static std::string str(const quaternion& q)
{
    return
        "[" + str(q.w()) + ", " + str(q.v().x()) + ", " + str(q.v().y())
      + ", " + str(q.v().z()) + "]";
}


// Principal moments per unit mass of the asymmetric prism (1, 0.8, 0.6)
static vector asymmetricJ()
{
    return particleShape(particleShape::shapeType::prism, 1, 0.8, 0.6)
        .inertiaPerMass();
}


static scalar energy(const vector& J, const vector& omegaB)
{
    return 0.5*(omegaB & vector(cmptMultiply(J, omegaB)));
}


static vector worldL(const vector& J, const vector& omegaB, const quaternion& q)
{
    return q.transform(cmptMultiply(J, omegaB));
}


struct conservation
{
    scalar energyError = 0;
    scalar momentumError = 0;
};


// Torque-free motion over nSteps of dt; largest relative errors. With
// viaStep the parcel's entry point (world frame, zero torque) is used
static conservation torqueFree
(
    const vector& J,
    const vector& omega0B,
    const quaternion& q0,
    const scalar dt,
    const label nSteps,
    const bool viaStep
)
{
    vector omegaB(omega0B);
    quaternion q(q0);
    vector omegaW(q.transform(omegaB));
    const scalar E0 = energy(J, omegaB);
    const vector L0(worldL(J, omegaB, q));

    conservation c;
    for (label i = 0; i < nSteps; ++i)
    {
        if (viaStep)
        {
            rigidBodyRotation::step(J, Zero, Zero, omegaW, q, dt);
            omegaB = q.invTransform(omegaW);
        }
        else
        {
            rigidBodyRotation::freeStep(J, omegaB, q, dt);
        }
        c.energyError =
            max(c.energyError, mag(energy(J, omegaB) - E0)/E0);
        c.momentumError =
            max(c.momentumError, mag(worldL(J, omegaB, q) - L0)/mag(L0));
    }
    return c;
}


// Largest angle [rad] of the body-frame spin from body axis i over time T,
// starting along it with a perturbation eps on the other two axes
static scalar axisDeviation
(
    const vector& J,
    const direction i,
    const scalar eps,
    const scalar T,
    const scalar dt
)
{
    vector omegaB(eps, eps, eps);
    omegaB[i] = 1;
    quaternion q(quaternion::I);
    scalar maxAngle = 0;
    const label n = label(T/dt + 0.5);
    for (label stepi = 0; stepi < n; ++stepi)
    {
        rigidBodyRotation::freeStep(J, omegaB, q, dt);
        const scalar c = min(mag(omegaB[i])/mag(omegaB), scalar(1));
        maxAngle = max(maxAngle, Foam::acos(c));
    }
    return maxAngle;
}


// * * * * * * * * * * * * * * * * Self-checks * * * * * * * * * * * * * * * //

static void selfChecks()
{
    const vector J(asymmetricJ());
    const vector omega0B(0.4, 1.0, 0.3);
    const quaternion q0(vector(1, 2, 3)/mag(vector(1, 2, 3)), 0.7);

    Info<< "Torque-free asymmetric prism (1, 0.8, 0.6), J/m = " << J << nl;
    {
        const scalar dt = 0.05/mag(omega0B);
        const conservation c = torqueFree(J, omega0B, q0, dt, 10000, false);
        check
        (
            c.energyError < 1e-10 && c.momentumError < 1e-10,
            "1e4 free steps, |omega| dt = 0.05: energy "
          + str(c.energyError) + ", world angular momentum "
          + str(c.momentumError) + " (relative, < 1e-10)"
        );
        const conservation s = torqueFree(J, omega0B, q0, dt, 10000, true);
        check
        (
            s.energyError < 1e-10 && s.momentumError < 1e-10,
            "1e4 steps through step() without torque: energy "
          + str(s.energyError) + ", angular momentum "
          + str(s.momentumError)
        );
        const conservation l =
            torqueFree(J, omega0B, q0, 2/mag(omega0B), 10000, false);
        check
        (
            l.energyError < 1e-10 && l.momentumError < 1e-10,
            "1e4 free steps, |omega| dt = 2 (divided): energy "
          + str(l.energyError) + ", angular momentum "
          + str(l.momentumError)
        );
    }

    Info<< "Stability of the principal axes (perturbation 1e-4, t = 100/omega)"
        << nl;
    {
        const scalar dev0 = axisDeviation(J, 0, 1e-4, 100, 0.01);
        const scalar dev1 = axisDeviation(J, 1, 1e-4, 100, 0.01);
        const scalar dev2 = axisDeviation(J, 2, 1e-4, 100, 0.01);
        check
        (
            dev0 < 1e-3,
            "smallest moment (xi): stable, largest angle " + str(dev0)
        );
        check
        (
            dev1 > 0.5,
            "intermediate moment (eta): unstable, largest angle " + str(dev1)
        );
        check
        (
            dev2 < 1e-3,
            "largest moment (zeta): stable, largest angle " + str(dev2)
        );
    }

    Info<< "Equal moments: exact spin-down, second-order orientation" << nl;
    {
        const vector Jiso(1, 1, 1);
        const vector kB(50, 50, 50);
        const vector w0(0, 0, 10);
        scalar err[2];
        for (label level = 0; level < 2; ++level)
        {
            const label n = 100*(level + 1);
            const scalar dt = 0.1/n;
            vector omega(w0);
            quaternion q(quaternion::I);
            for (label i = 0; i < n; ++i)
            {
                rigidBodyRotation::step(Jiso, kB, Zero, omega, q, dt);
            }
            const scalar exact = w0.z()*Foam::exp(-kB.z()*0.1);
            check
            (
                mag(omega.z() - exact) < 1e-12*w0.z()
             && mag(omega.x()) + mag(omega.y()) < 1e-14*w0.z(),
                "omega(0.1) = " + str(omega.z()) + " against "
              + str(exact) + " (" + str(n) + " steps)"
            );
            // angle turned: integral of omega = w0 (1 - e^{-k t})/k
            const scalar angle = w0.z()*(1 - Foam::exp(-kB.z()*0.1))/kB.z();
            const scalar turned = 2*Foam::atan2(q.v().z(), q.w());
            err[level] = mag(turned - angle);
        }
        const scalar order = Foam::log(err[0]/err[1])/Foam::log(2.0);
        check
        (
            order > 1.9 && order < 2.1,
            "orientation error " + str(err[0]) + ", " + str(err[1])
          + ": order " + str(order)
        );
    }

    Info<< "Stiff torque" << nl;
    {
        const vector kB(100, 200, 300);
        const vector Omega(1, -2, 3);
        vector omega(1e3, 2e3, -5e2);
        quaternion q(q0);
        rigidBodyRotation::step(J, kB, Omega, omega, q, 1);
        check
        (
            mag(omega - Omega) < 1e-6*mag(Omega),
            "k dt = 100-300: omega = " + str(omega) + ", the gas's "
          + str(Omega)
        );
    }
}


// * * * * * * * * * * * * * * * * JSON output * * * * * * * * * * * * * * * //

static void writeTrajectory
(
    std::ofstream& os,
    const vector& J,
    const vector& kB,
    const vector& omega0B,
    const quaternion& q0,
    const scalar dt,
    const scalar T,
    const label nOut
)
{
    vector omega(q0.transform(omega0B));
    quaternion q(q0);
    const label n = label(T/dt + 0.5);
    const label every = max(label(1), n/nOut);
    os << "{\"J\": " << str(J) << ", \"kB\": " << str(kB)
       << ", \"dt\": " << str(dt) << ", \"omega0B\": " << str(omega0B)
       << ", \"q0\": " << str(q0) << ", \"rows\": [\n";
    for (label i = 1; i <= n; ++i)
    {
        rigidBodyRotation::step(J, kB, Zero, omega, q, dt);
        if (i % every == 0)
        {
            os << "    {\"t\": " << str(i*dt)
               << ", \"omegaB\": " << str(q.invTransform(omega))
               << ", \"q\": " << str(q) << "}"
               << (i + every <= n ? ",\n" : "\n");
        }
    }
    os << "  ]}";
}


static void writeJson(const fileName& file)
{
    const vector J(asymmetricJ());
    const vector omega0B(0.4, 1.0, 0.3);
    const quaternion q0(vector(1, 2, 3)/mag(vector(1, 2, 3)), 0.7);

    std::ofstream os(file.c_str());
    os << "{\n  \"torqueFree\": [\n";
    const List<scalar> dts({0.02, 0.01, 0.005});
    forAll(dts, i)
    {
        writeTrajectory(os, J, Zero, omega0B, q0, dts[i], 40, 20);
        os << (i + 1 < dts.size() ? ",\n" : "\n");
    }
    os << "  ],\n  \"spinDown\": [\n";
    // k/J_i for one torque coefficient k (per unit mass: 0.05)
    const vector kB(cmptDivide(vector::uniform(0.05), J));
    forAll(dts, i)
    {
        writeTrajectory(os, J, kB, omega0B, q0, dts[i], 20, 20);
        os << (i + 1 < dts.size() ? ",\n" : "\n");
    }
    os << "  ],\n";

    const conservation c = torqueFree(J, omega0B, q0, 0.05/mag(omega0B), 10000, true);
    os << "  \"conservation\": {\"steps\": 10000, \"omegaDt\": 0.05, "
       << "\"energy\": " << str(c.energyError)
       << ", \"angularMomentum\": " << str(c.momentumError) << "},\n";
    os << "  \"axisDeviation\": ["
       << str(axisDeviation(J, 0, 1e-4, 100, 0.01)) << ", "
       << str(axisDeviation(J, 1, 1e-4, 100, 0.01)) << ", "
       << str(axisDeviation(J, 2, 1e-4, 100, 0.01)) << "]\n}\n";
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption("output", "file", "Write trajectories as JSON");

    argList args(argc, argv, false, true);

    selfChecks();

    if (args.found("output"))
    {
        writeJson(args.opt<fileName>("output"));
        Info<< "wrote " << args.opt<fileName>("output") << nl;
    }

    if (nFail)
    {
        Info<< nFail << " check(s) FAILED" << nl;
        // Debian's v1912 ~argList() ends the process with status 0
        UPstream::exit(1);
    }

    Info<< "all checks passed" << nl;
    return 0;
}


// ************************************************************************* //
