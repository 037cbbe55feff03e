// An octant of a thick-walled sphere (mm): the solid between the spheres of radii A (inner) and
// B (outer), x, y, z >= 0. With symmetry conditions on the three cut planes it is the whole
// sphere; the cavity's volume is 8 times the octant's, closed by the planes through the origin.
//
//   gmsh -3 -nt 1 -setnumber h 2.0 -order 2 -format msh41 thick_sphere.geo -o thick_sphere_h2.0_o2.msh
//
// Physical groups: volume "wall"; surfaces "inner", "outer", "x0", "y0", "z0" (the planes x = 0, ...).
// Second-order meshes are curved: the high-order boundary nodes lie on the true spheres.

DefineConstant[
  h = {2.0, Min 0.2, Max 10, Step 0.1, Name "Parameters/mesh size h (mm)"},
  order = {1, Choices{1, 2}, Name "Parameters/element order"},
  A = {10, Min 1, Max 100, Name "Parameters/inner radius (mm)"},
  B = {15, Min 1, Max 100, Name "Parameters/outer radius (mm)"}
];

SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, B};
Sphere(2) = {0, 0, 0, A};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Box(4) = {0, 0, 0, 2 * B, 2 * B, 2 * B};
BooleanIntersection(5) = { Volume{3}; Delete; }{ Volume{4}; Delete; };

// Sort the boundary faces: the cut planes have a flat bounding box in x, y or z; of the two
// spherical faces the inner one stays within radius A.
inner() = {};  outer() = {};  x0() = {};  y0() = {};  z0() = {};
faces() = Boundary{ Volume{5}; };
For i In {0 : #faces() - 1}
  bb() = BoundingBox Surface{faces(i)};
  If (Fabs(bb(3) - bb(0)) < 1e-6 * B)
    x0() += faces(i);
  ElseIf (Fabs(bb(4) - bb(1)) < 1e-6 * B)
    y0() += faces(i);
  ElseIf (Fabs(bb(5) - bb(2)) < 1e-6 * B)
    z0() += faces(i);
  ElseIf (bb(3) < A * 1.001)
    inner() += faces(i);
  Else
    outer() += faces(i);
  EndIf
EndFor
If (#inner() != 1 || #outer() != 1 || #x0() != 1 || #y0() != 1 || #z0() != 1)
  Error("thick_sphere.geo: expected one face of each kind, got %g inner, %g outer, %g x0, %g y0, %g z0",
        #inner(), #outer(), #x0(), #y0(), #z0());
EndIf

Physical Volume("wall", 1) = {5};
Physical Surface("inner", 2) = {inner()};
Physical Surface("outer", 3) = {outer()};
Physical Surface("x0", 4) = {x0()};
Physical Surface("y0", 5) = {y0()};
Physical Surface("z0", 6) = {z0()};

Mesh.MeshSizeMin = h;
Mesh.MeshSizeMax = h;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
If (order > 1)
  Mesh.ElementOrder = order;
EndIf
