// Planar blunted wedge: a circular nose of radius R with flat flanks at the
// half-angle theta, ending in a flat base L downstream of the nose centre;
// free stream along +x. The body mesh (python -m dustyfoam body-mesh) reads
// the closed loop of these curves; it moves the body so that the nose centre
// is at the origin, so where it lies here does not matter.
// R must be caseParameters' D/2 (the nose diameter of the gas summary).

R = 0.01;               // nose radius [m]
theta = 15*Pi/180;      // flank half-angle [rad]
L = 30*R;               // base from the nose centre [m]

yEnd = R*Cos(theta) + (L + R*Sin(theta))*Tan(theta);

Point(1) = {0, 0, 0};                           // nose centre
Point(2) = {-R, 0, 0};                          // stagnation point
Point(3) = {-R*Sin(theta), R*Cos(theta), 0};    // nose-flank tangent points
Point(4) = {-R*Sin(theta), -R*Cos(theta), 0};
Point(5) = {L, yEnd, 0};                        // base corners
Point(6) = {L, -yEnd, 0};

Circle(1) = {3, 1, 2};
Circle(2) = {2, 1, 4};
Line(3) = {4, 6};
Line(4) = {6, 5};
Line(5) = {5, 3};
Curve Loop(1) = {1, 2, 3, 4, 5};
