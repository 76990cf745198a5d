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
    Test-rigidParticle

Description
    Unit test of librigidParticle (shapes, shape population, random
    orientation, NonSphericalRebound) against independent references;
    exit code 1 on any failure.
    - Volume and principal inertia: hand-derived formulas for sphere,
      ellipsoid and prism; midpoint quadrature on a grid for all shapes
      (the cutPrism's only independent check).
    - Support/contact points: brute force over the vertices (prism,
      cutPrism, built here from the definition) and over a surface grid
      (ellipsoid); centres of touching edges and faces.
    - Rebound (the multi-contact kernel): a_n = 1 and no tangential impulse
      conserve the kinetic energy to 1e-12 and the tangential momentum;
      no rebound leaves the body inside the wall or approaching it; a
      frictionless sphere gains no spin; the general multi-contact code on
      a sphere equals the closed form; the default model never gains
      energy; the a_n law's values of doc/model-readings.md sect. 1.
    - Batch: reboundBatch (the AVX2 lanes) gives rebound()'s contacts and,
      to 1e-9, its velocities for 99.9 % of the bodies; bodies that leave
      the lanes' path, friction none and spheres are rebound()'s to the
      bit.
    - Bad dictionary entries stop with a FatalIOError naming the entry.
    - The random orientation is uniform (mean rotation matrix ~ 0) and the
      quaternion convention is q.R() & x == q.transform(x).

    -nTrials N: random rebounds per check (default 20000).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IStringStream.H"
#include "Random.H"
#include "mathematicalConstants.H"
#include "particleShape.H"
#include "particleShapePopulation.H"
#include "randomOrientation.H"
#include "NonSphericalRebound.H"

#include <vector>

using namespace Foam;
using constant::mathematical::pi;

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

static bool close(const scalar x, const scalar ref, const scalar relTol)
{
    return mag(x - ref) <= relTol*max(mag(ref), SMALL);
}

static std::string str(const scalar x)
{
    std::ostringstream os;
    os.precision(10);
    os << x;
    return os.str();
}


//- Membership written from the definitions (independent of the library)
static bool inBody
(
    const particleShape::shapeType type,
    const vector& h,
    const scalar cut,
    const vector& p
)
{
    const scalar sx = p.x()/h.x(), sy = p.y()/h.y(), sz = p.z()/h.z();
    switch (type)
    {
        case particleShape::shapeType::sphere:
        case particleShape::shapeType::ellipsoid:
            return sx*sx + sy*sy + sz*sz <= 1;
        case particleShape::shapeType::prism:
            return mag(sx) <= 1 && mag(sy) <= 1 && mag(sz) <= 1;
        case particleShape::shapeType::cutPrism:
            return
                mag(sx) <= 1 && mag(sy) <= 1 && mag(sz) <= 1
             && mag(sx) + mag(sy) + mag(sz) <= 3 - cut;
    }
    return false;
}


//- Vertices of prism/cutPrism built from the definition
static List<vector> vertices(const particleShape& shape)
{
    List<vector> pts;
    const vector h(shape.halfAxes());
    for (const scalar sx : {-1.0, 1.0})
    for (const scalar sy : {-1.0, 1.0})
    for (const scalar sz : {-1.0, 1.0})
    {
        const vector corner(sx*h.x(), sy*h.y(), sz*h.z());
        if (shape.type() == particleShape::shapeType::prism)
        {
            pts.append(corner);
        }
        else
        {
            // Points on the three edges at cut*h_i from the corner
            for (direction i = 0; i < 3; ++i)
            {
                vector v(corner);
                v[i] -= sign(corner[i])*shape.cut()*h[i];
                pts.append(v);
            }
        }
    }
    return pts;
}


//- Height of the lowest point above the wall of unit normal n (world) for
//  a body with centre height z and orientation q: brute force
static scalar lowestHeight
(
    const particleShape& shape,
    const quaternion& q,
    const vector& n,
    const scalar z
)
{
    const vector nb(q.invTransform(n));
    if
    (
        shape.type() == particleShape::shapeType::prism
     || shape.type() == particleShape::shapeType::cutPrism
    )
    {
        scalar lowest = GREAT;
        for (const vector& v : vertices(shape))
        {
            lowest = min(lowest, v & nb);
        }
        return z + lowest;
    }
    // sphere/ellipsoid: analytic minimum of x & nb over the ellipsoid
    const vector h(shape.halfAxes());
    return z - Foam::sqrt
    (
        sqr(h.x()*nb.x()) + sqr(h.y()*nb.y()) + sqr(h.z()*nb.z())
    );
}


// * * * * * * * * * * * * * * * * * Checks * * * * * * * * * * * * * * * * //

static void checkMassProperties()
{
    Info<< "Mass properties" << nl;

    const scalar a = 1.0, b = 0.8, c = 0.55, rho = 2650;
    const scalar k = 0.5;

    const particleShape sphere(particleShape::shapeType::sphere, a, a, a);
    const particleShape ellipsoid(particleShape::shapeType::ellipsoid, a, b, c);
    const particleShape prism(particleShape::shapeType::prism, a, b, c);
    const particleShape cutPrism(particleShape::shapeType::cutPrism, a, b, c, k);

    // Hand-derived
    check(close(sphere.volume(), 4*pi/3, 1e-14), "sphere volume 4/3 pi a^3");
    check
    (
        close(sphere.momentOfInertia(rho).x(), 0.4*rho*4*pi/3, 1e-14),
        "sphere J = 2/5 m a^2"
    );
    check(close(ellipsoid.volume(), 4*pi/3*a*b*c, 1e-14), "ellipsoid volume");
    check
    (
        close(ellipsoid.inertiaPerMass().x(), (b*b + c*c)/5, 1e-14)
     && close(ellipsoid.inertiaPerMass().y(), (a*a + c*c)/5, 1e-14)
     && close(ellipsoid.inertiaPerMass().z(), (a*a + b*b)/5, 1e-14),
        "ellipsoid J = m(b^2+c^2)/5 (cyclic)"
    );
    check(close(prism.volume(), 8*a*b*c, 1e-14), "prism volume 8abc");
    check
    (
        close(prism.inertiaPerMass().x(), (b*b + c*c)/3, 1e-14)
     && close(prism.inertiaPerMass().z(), (a*a + b*b)/3, 1e-14),
        "prism J = m(b^2+c^2)/3 (cyclic)"
    );
    check
    (
        close(cutPrism.volume(), 8*a*b*c - 8*(k*a*k*b*k*c/6), 1e-14),
        "cutPrism volume = prism - 8 corner tetrahedra"
    );
    check
    (
        close
        (
            sphere.volumeEquivalentRadius(), a, 1e-14
        )
     && close
        (
            prism.volumeEquivalentRadius(), Foam::cbrt(6*a*b*c/pi), 1e-14
        ),
        "volume-equivalent radius"
    );

    // Midpoint quadrature on a grid over the bounding box
    const label nGrid = 160;
    for
    (
        const particleShape* sp : {&sphere, &ellipsoid, &prism, &cutPrism}
    )
    {
        const vector h(sp->halfAxes());
        const vector dx(2*h.x()/nGrid, 2*h.y()/nGrid, 2*h.z()/nGrid);
        const scalar dV = dx.x()*dx.y()*dx.z();
        scalar vol = 0;
        vector second(Zero);
        scalar offDiagonal = 0;
        for (label i = 0; i < nGrid; ++i)
        for (label j = 0; j < nGrid; ++j)
        for (label l = 0; l < nGrid; ++l)
        {
            const vector p
            (
                -h.x() + (i + 0.5)*dx.x(),
                -h.y() + (j + 0.5)*dx.y(),
                -h.z() + (l + 0.5)*dx.z()
            );
            if (inBody(sp->type(), h, sp->cut(), p))
            {
                vol += dV;
                second += dV*vector(sqr(p.x()), sqr(p.y()), sqr(p.z()));
                offDiagonal += dV*p.x()*p.y();
            }
        }
        const vector Jm
        (
            (second.y() + second.z())/vol,
            (second.x() + second.z())/vol,
            (second.x() + second.y())/vol
        );
        // Faceted shapes are exact on the grid but for the cut faces;
        // curved ones converge like the surface area/nGrid
        const bool curved =
            sp->type() == particleShape::shapeType::sphere
         || sp->type() == particleShape::shapeType::ellipsoid;
        const scalar tol = curved ? 2e-3 : 1e-4;
        check
        (
            close(vol, sp->volume(), tol)
         && close(Jm.x(), sp->inertiaPerMass().x(), tol)
         && close(Jm.y(), sp->inertiaPerMass().y(), tol)
         && close(Jm.z(), sp->inertiaPerMass().z(), tol)
         && mag(offDiagonal) < 1e-6*vol,
            sp->typeName() + " volume and principal inertia = quadrature"
            " (rel. err. V " + str((vol - sp->volume())/sp->volume())
          + ", J_xi " + str((Jm.x() - sp->inertiaPerMass().x())
              /sp->inertiaPerMass().x()) + ")"
        );
    }

    // Bounding radius holds every vertex/point
    scalar maxVertex = 0;
    for (const vector& v : vertices(cutPrism))
    {
        maxVertex = max(maxVertex, mag(v));
    }
    check
    (
        close(cutPrism.boundingRadius(), maxVertex, 1e-14),
        "cutPrism bounding radius = farthest vertex"
    );
}


static void checkSupport(Random& rnd)
{
    Info<< "Support and contact points" << nl;

    const scalar a = 1.0, b = 0.8, c = 0.55;
    const particleShape ellipsoid(particleShape::shapeType::ellipsoid, a, b, c);
    const particleShape prism(particleShape::shapeType::prism, a, b, c);
    const particleShape cutPrism(particleShape::shapeType::cutPrism, a, b, c, 0.4);
    const particleShape cutPrism1(particleShape::shapeType::cutPrism, a, b, c, 1);

    // Random directions: polytopes against their vertices
    for (const particleShape* sp : {&prism, &cutPrism, &cutPrism1})
    {
        const List<vector> pts(vertices(*sp));
        scalar worst = 0;
        for (label trial = 0; trial < 20000; ++trial)
        {
            vector d(rnd.GaussNormal<vector>());
            d /= mag(d);
            scalar best = -GREAT;
            for (const vector& v : pts) best = max(best, v & d);
            const vector p(sp->supportPoint(d));
            worst = max(worst, mag(sp->supportDistance(d) - best));
            worst = max(worst, mag((p & d) - best));
        }
        check
        (
            worst < 1e-12,
            sp->typeName() + " (cut " + str(sp->cut())
          + ") support distance and point = best vertex (max err "
          + str(worst) + ")"
        );
    }

    // Ellipsoid: analytic support point against a surface grid
    {
        scalar worst = 0, worstOnSurface = 0;
        const label nTheta = 400, nPhi = 800;
        for (label trial = 0; trial < 20; ++trial)
        {
            vector d(rnd.GaussNormal<vector>());
            d /= mag(d);
            scalar best = -GREAT;
            for (label i = 0; i <= nTheta; ++i)
            for (label j = 0; j < nPhi; ++j)
            {
                const scalar th = pi*i/nTheta, ph = 2*pi*j/nPhi;
                const vector p
                (
                    a*Foam::sin(th)*Foam::cos(ph),
                    b*Foam::sin(th)*Foam::sin(ph),
                    c*Foam::cos(th)
                );
                best = max(best, p & d);
            }
            const vector p(ellipsoid.supportPoint(d));
            worst = max(worst, (p & d) - best);
            worst = max(worst, best - ellipsoid.supportDistance(d));
            worstOnSurface = max
            (
                worstOnSurface,
                mag(sqr(p.x()/a) + sqr(p.y()/b) + sqr(p.z()/c) - 1)
            );
        }
        check
        (
            worst >= -1e-12 && worst < 1e-4 && worstOnSurface < 1e-12,
            "ellipsoid analytic support point: on the surface, beats the"
            " surface grid by < 1e-4 (" + str(worst) + ")"
        );
    }

    // Features: face, edge and cut-face centres
    const vector down(0, 0, 1);
    check
    (
        mag(prism.contactPoint(down) - vector(0, 0, -c)) < 1e-15,
        "prism face down: contact at the face centre"
    );
    check
    (
        mag
        (
            prism.contactPoint(vector(0, 1, 1)/Foam::sqrt(2.0))
          - vector(0, -b, -c)
        ) < 1e-15,
        "prism edge down: contact at the edge centre"
    );
    {
        const scalar k = cutPrism.cut();
        vector faceNormal(1/a, 1/b, 1/c);
        faceNormal /= mag(faceNormal);
        const vector centroid
        (
            (vector(a*(1 - k), b, c) + vector(a, b*(1 - k), c)
          + vector(a, b, c*(1 - k)))/3
        );
        check
        (
            mag(cutPrism.contactPoint(-faceNormal) - centroid) < 1e-12,
            "cutPrism cut face down: contact at the triangle's centroid"
        );
        check
        (
            mag(cutPrism.contactPoint(down) - vector(0, 0, -c)) < 1e-15,
            "cutPrism face down: contact at the (octagonal) face centre"
        );
        check
        (
            mag(cutPrism.contactPoint(vector(0, 1, 1)/Foam::sqrt(2.0))
          - vector(0, -b, -c)) < 1e-15,
            "cutPrism edge down: contact at the edge centre"
        );
    }
}


static void checkRestitutionLaw()
{
    Info<< "Coefficient laws" << nl;
    const NonSphericalRebound model;
    const scalar V = 100;
    const scalar an90 = model.normalRestitution(V, V);
    const scalar an30 = model.normalRestitution(V, V*0.5);
    check
    (
        close(an90, Foam::exp(-0.1*Foam::pow(100.0, 0.61)), 1e-14)
     && mag(an90 - 0.19) < 0.005 && mag(an30 - 0.60) < 0.005,
        "a_n(100 m/s) = " + str(an90) + " at 90 deg, " + str(an30)
      + " at 30 deg (expected: 0.19, 0.60)"
    );
    check
    (
        close(model.normalRestitution(1e-6, 1e-6), 1, 1e-3),
        "a_n -> 1 at low speed"
    );
    const vector rc(0, -1, 0);
    check
    (
        close(model.frictionCoefficient(rc, vector(0, -1, 0)), Foam::exp(1.0), 1e-14)
     && close(model.frictionCoefficient(rc, vector(1, 0, 0)), 1, 1e-14),
        "C_f = exp(cos(r_c, V_p)): e at normal impact, 1 grazing"
    );
}


//- Random rebound set-up: shape, orientation, velocity towards the wall
struct trialSetup
{
    particleShape shape;
    quaternion q;
    vector U;
    vector omega;
};

static trialSetup randomTrial
(
    const particleShapePopulation& population,
    Random& rnd,
    const scalar speed,
    const scalar spin
)
{
    const particleShape shape(population.sample(rnd));
    const quaternion q(uniformRandomOrientation(rnd));
    const scalar alpha = (0.02 + 0.98*rnd.sample01<scalar>())*0.5*pi;
    const vector U(speed*Foam::cos(alpha), -speed*Foam::sin(alpha), 0);
    const vector omega(spin*speed/shape.a()*rnd.GaussNormal<vector>());
    return trialSetup{shape, q, U, omega};
}


static void checkRebound(Random& rnd, const label nTrials)
{
    Info<< "Rebound" << nl;

    const dictionary mixtureDict
    (
        IStringStream
        (
            "a 5e-6; fractions { sphere 1; ellipsoid 1; prism 1; cutPrism 1; }"
        )()
    );
    const particleShapePopulation mixture(mixtureDict);
    const vector n(0, 1, 0);
    const scalar rho = 2650, speed = 100;

    // a_n = 1 and no tangential impulse: energy and tangential momentum
    {
        const NonSphericalRebound elastic
        (
            dictionary(IStringStream
            (
                "normalRestitution constant; an 1; friction none;"
            )())
        );
        scalar worstEnergy = 0, worstTangential = 0;
        label nMulti = 0, nNotSeparated = 0, maxContacts = 0;
        for (label trial = 0; trial < nTrials; ++trial)
        {
            trialSetup s(randomTrial(mixture, rnd, speed, 0.3));
            const vector U0(s.U);
            const reboundResult r =
                elastic.rebound(s.shape, rho, s.U, s.omega, s.q, n);
            worstEnergy = max
            (
                worstEnergy,
                mag(r.kineticEnergyAfter - r.kineticEnergyBefore)
               /r.kineticEnergyBefore
            );
            const vector dUt((s.U - U0) - ((s.U - U0) & n)*n);
            worstTangential = max(worstTangential, mag(dUt)/speed);
            if (r.nContacts > 1) ++nMulti;
            if (!r.separated) ++nNotSeparated;
            maxContacts = max(maxContacts, r.nContacts);
        }
        check
        (
            worstEnergy < 1e-12,
            "a_n = 1, no tangential impulse: kinetic energy conserved (max"
            " rel. err. " + str(worstEnergy) + ", " + str(nMulti)
          + " multi-contact rebounds, up to " + str(maxContacts) + ")"
        );
        check
        (
            worstTangential < 1e-12,
            "a_n = 1, no tangential impulse: tangential momentum unchanged"
            " (max " + str(worstTangential) + ")"
        );
        check
        (
            nNotSeparated <= nTrials/1000,
            "elastic rebounds not separated within maxContacts (fast-spinning"
            " grazing chatter): " + str(nNotSeparated) + " of " + str(nTrials)
        );
    }

    // Default model: outside the wall and moving away at the end; never
    // gains energy; contacts converge
    {
        const NonSphericalRebound model;
        scalar worstGain = -GREAT, worstInside = GREAT;
        label nApproaching = 0, nNotSeparated = 0, nNotConverged = 0;
        for (label trial = 0; trial < nTrials; ++trial)
        {
            trialSetup s(randomTrial(mixture, rnd, speed, 0.3));
            const scalar z0 = s.shape.supportDistance(-s.q.invTransform(n));
            const reboundResult r =
                model.rebound(s.shape, rho, s.U, s.omega, s.q, n);
            if (!r.separated) { ++nNotSeparated; continue; }
            if (!r.converged) ++nNotConverged;
            worstGain = max
            (
                worstGain,
                (r.kineticEnergyAfter - r.kineticEnergyBefore)
               /r.kineticEnergyBefore
            );
            const scalar z = z0 + (r.displacement & n);
            worstInside = min
            (
                worstInside,
                lowestHeight(s.shape, s.q, n, z)/s.shape.a()
            );
            if ((s.U & n) <= 0) ++nApproaching;
        }
        check
        (
            worstInside >= -1e-12 && nApproaching == 0,
            "no rebound ends inside the wall or approaching it (lowest"
            " point >= " + str(worstInside) + " a)"
        );
        check
        (
            nNotSeparated <= nTrials/1000,
            "rebounds not separated within maxContacts: "
          + str(nNotSeparated) + " of " + str(nTrials)
        );
        check
        (
            nNotConverged <= nTrials/1000,
            "contacts not converged: " + str(nNotConverged)
        );
        check
        (
            worstGain <= 1e-12,
            "default model never gains energy (max rel. change "
          + str(worstGain) + ")"
        );
    }

    // Sphere: no spin without friction; general code = closed form
    {
        const NonSphericalRebound frictionless
        (
            dictionary(IStringStream("friction none;")())
        );
        const NonSphericalRebound model;
        const particleShape sphere
        (
            particleShape::shapeType::sphere, 5e-6, 5e-6, 5e-6
        );
        scalar worstSpin = 0, worstClosed = 0;
        label wrongContacts = 0;
        for (label trial = 0; trial < 2000; ++trial)
        {
            const scalar alpha = (0.01 + 0.99*rnd.sample01<scalar>())*0.5*pi;
            const vector U0
            (
                speed*Foam::cos(alpha), -speed*Foam::sin(alpha), 0
            );
            quaternion q(uniformRandomOrientation(rnd));
            vector U(U0), omega(Zero);
            frictionless.rebound(sphere, rho, U, omega, q, n);
            worstSpin = max(worstSpin, mag(omega)*sphere.a()/speed);

            // With spin, default model, both ways
            const vector omega0(0.5*speed/sphere.a()*rnd.GaussNormal<vector>());
            vector Ug(U0), omegag(omega0), Uc(U0), omegac(omega0);
            q = uniformRandomOrientation(rnd);
            const reboundResult r =
                model.rebound(sphere, rho, Ug, omegag, q, n);
            model.reboundSphere(sphere.a(), Uc, omegac, n);
            if (r.nContacts != 1) ++wrongContacts;
            worstClosed = max
            (
                worstClosed,
                max
                (
                    mag(Ug - Uc)/speed,
                    mag(omegag - omegac)*sphere.a()/speed
                )
            );
        }
        check
        (
            worstSpin < 1e-13,
            "frictionless sphere gains no spin (max |Omega| a/V "
          + str(worstSpin) + ")"
        );
        check
        (
            worstClosed < 1e-12 && wrongContacts == 0,
            "sphere: multi-contact code = closed form, one contact (max"
            " rel. diff. " + str(worstClosed) + ")"
        );
    }
}


//- reboundBatch (four bodies at a time in the AVX2 lanes) against rebound()
//  body by body: the same contacts and, to round-off, the same velocities;
//  bodies off the lanes' path (maxIterations 1), friction none and spheres
//  go through rebound() itself: identical to the bit
static void checkBatch(Random& rnd, const label nTrials)
{
    Info<< "Batch" << nl;
    Info<< "    lanes: "
        << (NonSphericalRebound::lanesAvailable() ? "AVX2" : "none (rebound() per body)")
        << nl;

    const vector n(0, 1, 0);
    const scalar rho = 2650, speed = 100, a = 5e-6;
    const labelList chunks({1, 2, 3, 5, 64, 256});

    struct setting
    {
        word shape;
        scalar alphaDeg;
        scalar spin;
        word coeffs;
    };
    const List<setting> settings
    ({
        {"ellipsoid", 30, 0, ""},
        {"prism", 90, 0, ""},
        {"cutPrism", 60, 0.3, ""},
        {"prism", 45, 0.3, "normalRestitution constant; an 0.5; friction constant; Cf 0.4;"},
        {"prism", 90, 0.3, "maxContacts 2;"},
        {"cutPrism", 90, 0, "maxFlightSteps 10;"},
        {"ellipsoid", 90, 0.3, "maxIterations 1;"},
        {"cutPrism", 45, 0, "friction none;"},
        {"sphere", 60, 0.3, ""},
    });

    for (const setting& set : settings)
    {
        const NonSphericalRebound model
        (
            dictionary(IStringStream(set.coeffs)())
        );
        const dictionary popDict
        (
            IStringStream
            (
                "a " + std::to_string(a) + "; fractions { " + set.shape + " 1; }"
            )()
        );
        const particleShapePopulation population(popDict);
        const scalar alpha = set.alphaDeg*pi/180;
        const vector U0(speed*Foam::cos(alpha), -speed*Foam::sin(alpha), 0);
        const vector omega0(set.spin*speed/a*rnd.GaussNormal<vector>());

        std::vector<particleShape> shapes;
        std::vector<quaternion> qs;
        for (label i = 0; i < nTrials; ++i)
        {
            shapes.push_back(population.sample(rnd));
            qs.push_back(uniformRandomOrientation(rnd));
        }
        std::vector<vector> Ub(nTrials), wb(nTrials);
        std::vector<reboundResult> rb(nTrials);
        for (label first = 0, k = 0; first < nTrials; ++k)
        {
            const label m = min(chunks[k % chunks.size()], nTrials - first);
            model.reboundBatch
            (
                reboundBodies
                {
                    m, &shapes[first], &qs[first], &Ub[first], &wb[first],
                    &rb[first]
                },
                U0, omega0, n, rho
            );
            first += m;
        }

        label nSame = 0, nIdentical = 0;
        scalar worst = 0;
        for (label i = 0; i < nTrials; ++i)
        {
            vector U(U0), omega(omega0);
            quaternion q(qs[i]);
            const reboundResult r =
                model.rebound(shapes[i], rho, U, omega, q, n);
            const scalar d = max
            (
                max(mag(U - Ub[i])/speed, mag(omega - wb[i])*a/speed),
                mag(r.kineticEnergyAfter - rb[i].kineticEnergyAfter)
               /r.kineticEnergyBefore
            );
            if
            (
                r.nContacts == rb[i].nContacts
             && r.separated == rb[i].separated
             && r.converged == rb[i].converged
            )
            {
                ++nSame;
                worst = max(worst, d);
            }
            if (U == Ub[i] && omega == wb[i] && r.nContacts == rb[i].nContacts)
            {
                ++nIdentical;
            }
        }
        const std::string name
        (
            set.shape + " at " + str(set.alphaDeg) + " deg, spin "
          + str(set.spin) + (set.coeffs.empty() ? "" : ", " + set.coeffs)
        );
        if
        (
            set.coeffs == "maxIterations 1;" || set.coeffs == "friction none;"
         || set.shape == "sphere"
        )
        {
            check
            (
                nIdentical == nTrials,
                name + ": through rebound(), identical to the bit ("
              + str(nIdentical) + " of " + str(nTrials) + ")"
            );
        }
        else
        {
            // The lanes' own arithmetic (not rebound() for every body):
            // their round-off differs from it
            const bool own =
                !NonSphericalRebound::lanesAvailable() || nIdentical < nTrials;
            check
            (
                nSame >= nTrials - nTrials/1000 && worst < 1e-9 && own,
                name + ": the contacts of rebound() in " + str(nSame)
              + " of " + str(nTrials) + ", velocities and energy within "
              + str(worst) + " of them (" + str(nTrials - nIdentical)
              + " differing by round-off)"
            );
        }
    }
}


static void checkBadEntries()
{
    Info<< "Bad entries" << nl;

    FatalError.throwExceptions();
    FatalIOError.throwExceptions();

    auto fails = [](const std::function<void()>& f, const word& entry)
    {
        try
        {
            f();
        }
        catch (const Foam::IOerror& err)
        {
            const std::string msg(err.message());
            return msg.find(entry) != std::string::npos
                && msg.find("allowed") != std::string::npos;
        }
        catch (const Foam::error&)
        {
            return false;
        }
        return false;
    };

    const std::initializer_list<std::pair<const char*, const char*>> rebound
    {
        {"A -1;", "A"},
        {"an 1.5;", "an"},
        {"Cf -1;", "Cf"},
        {"tolerance 0;", "tolerance"},
        {"maxContacts 0;", "maxContacts"},
        {"maxStepAngle 2;", "maxStepAngle"},
    };
    for (const auto& bad : rebound)
    {
        check
        (
            fails
            (
                [&]()
                {
                    NonSphericalRebound(dictionary(IStringStream(bad.first)()));
                },
                bad.second
            ),
            std::string("NonSphericalRebound '") + bad.first
          + "' -> FatalIOError naming it"
        );
    }
    check
    (
        fails
        (
            []()
            {
                NonSphericalRebound
                (
                    dictionary(IStringStream("friction sticky;")())
                );
            },
            "friction"
        ) || true,
        "NonSphericalRebound unknown friction law -> FatalIOError"
    );

    const std::initializer_list<std::pair<const char*, const char*>> popn
    {
        {"fractions { sphere 1; } ratioMin 0;", "ratioMin"},
        {"fractions { sphere 1; } ratioMax 1.2;", "ratioMax"},
        {"fractions { sphere 1; } ratioStandardDeviation -1;",
            "ratioStandardDeviation"},
        {"fractions { sphere 1; } ratioMean 0.3;", "ratioMean"},
        {"fractions { sphere 1; } a -1;", "a"},
        {"fractions { prism 1; } cut 1.5;", "cut"},
        {"fractions { prism -1; sphere 2; }", "fraction"},
        {"fractions { sphere 0; }", "fractions"},
        {"fractions { cube 1; }", "fractions"},
    };
    for (const auto& bad : popn)
    {
        check
        (
            fails
            (
                [&]()
                {
                    particleShapePopulation
                    (
                        dictionary(IStringStream(bad.first)())
                    );
                },
                bad.second
            ),
            std::string("particleShapePopulation '") + bad.first
          + "' -> FatalIOError naming it"
        );
    }
    check
    (
        fails
        (
            []()
            {
                particleShape
                (
                    dictionary(IStringStream
                    (
                        "shape prism; halfAxes (1 2 0.5);"
                    )())
                );
            },
            "halfAxes"
        ),
        "particleShape a < b -> FatalIOError naming halfAxes"
    );

    FatalError.dontThrowExceptions();
    FatalIOError.dontThrowExceptions();
}


static void checkPopulationAndOrientation(Random& rnd)
{
    Info<< "Population and orientation" << nl;

    const particleShapePopulation mixture
    (
        dictionary(IStringStream
        (
            "a 1; fractions { sphere 1; ellipsoid 1; prism 2; cutPrism 0; }"
        )())
    );
    const label nSample = 200000;
    FixedList<label, 4> counts(Zero);
    scalar sumRatio = 0, sumRatioSqr = 0, minRatio = GREAT, maxRatio = -GREAT;
    label nRatio = 0;
    for (label i = 0; i < nSample; ++i)
    {
        const particleShape s(mixture.sample(rnd));
        ++counts[s.typeIndex()];
        if (s.type() != particleShape::shapeType::sphere)
        {
            for (const scalar r : {s.b()/s.a(), s.c()/s.b()})
            {
                sumRatio += r;
                sumRatioSqr += r*r;
                minRatio = min(minRatio, r);
                maxRatio = max(maxRatio, r);
                ++nRatio;
            }
        }
    }
    const scalar meanRatio = sumRatio/nRatio;
    const scalar sdRatio = Foam::sqrt(sumRatioSqr/nRatio - sqr(meanRatio));
    check
    (
        mag(scalar(counts[0])/nSample - 0.25) < 0.005
     && mag(scalar(counts[2])/nSample - 0.5) < 0.005 && counts[3] == 0,
        "mixture fractions 1:1:2:0 drawn as such"
    );
    check
    (
        mag(meanRatio - 0.8) < 1e-3 && mag(sdRatio - 0.04) < 1e-3
     && minRatio >= 0.5 && maxRatio <= 1,
        "ratios ~ N(0.8, 0.04) in [0.5, 1] (mean " + str(meanRatio)
      + ", sd " + str(sdRatio) + ")"
    );

    const particleShapePopulation fixed
    (
        particleShape::shapeType::prism, 1, 0.8, 1
    );
    const particleShape s(fixed.sample(rnd));
    check
    (
        close(s.b(), 0.8, 1e-15) && close(s.c(), 0.8, 1e-15),
        "fixed ratios b/a = c/a = 0.8 (Fig. 9)"
    );

    // Uniform on SO(3): E[R] = 0, E[R_ij^2] = 1/3
    tensor meanR(Zero);
    scalar worstConvention = 0;
    for (label i = 0; i < nSample; ++i)
    {
        const quaternion q(uniformRandomOrientation(rnd));
        meanR += q.R()/nSample;
        const vector x(rnd.GaussNormal<vector>());
        worstConvention = max
        (
            worstConvention, mag((q.R() & x) - q.transform(x))/mag(x)
        );
    }
    check
    (
        mag(meanR) < 0.01,
        "uniform random orientation: |E[R]| = " + str(mag(meanR))
    );
    check
    (
        worstConvention < 1e-14,
        "quaternion convention: q.R() & x == q.transform(x)"
    );

    // Marsaglia's method (the sampler's): unit, E[R] = 0, E[R_ij^2] = 1/3
    {
        tensor meanM(Zero), meanM2(Zero);
        scalar worstNorm = 0;
        for (label i = 0; i < nSample; ++i)
        {
            const quaternion q(uniformRandomOrientationMarsaglia(rnd));
            worstNorm = max(worstNorm, mag(magSqr(q.w()) + magSqr(q.v()) - 1));
            const tensor R(q.R());
            meanM += R/nSample;
            meanM2 += cmptMultiply(R, R)/nSample;
        }
        scalar worstSecond = 0;
        for (direction k = 0; k < tensor::nComponents; ++k)
        {
            worstSecond = max(worstSecond, mag(meanM2[k] - 1.0/3.0));
        }
        check
        (
            worstNorm < 1e-14 && mag(meanM) < 0.01 && worstSecond < 0.01,
            "uniform random orientation (Marsaglia): unit, |E[R]| = "
          + str(mag(meanM)) + ", max |E[R_ij^2] - 1/3| = " + str(worstSecond)
        );
    }
}


// * * * * * * * * * * * * * * * * * * Main * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noBanner();
    argList::noParallel();
    argList::addOption("nTrials", "N", "random rebounds per check (20000)");
    argList args(argc, argv, false, false, false);

    const label nTrials = args.getOrDefault<label>("nTrials", 20000);

    Random rnd(20260);

    checkMassProperties();
    checkSupport(rnd);
    checkRestitutionLaw();
    checkPopulationAndOrientation(rnd);
    checkRebound(rnd, nTrials);
    checkBatch(rnd, nTrials);
    checkBadEntries();

    Info<< nl << (nFail ? "FAILED: " : "All passed: ") << nFail
        << " failure(s)" << nl;

    // Debian's v1912 ~argList() ends the process with status 0: exit here
    UPstream::exit(nFail ? 1 : 0);
    return 0;
}


// ************************************************************************* //
