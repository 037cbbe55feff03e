// Land et al. 2015 (Proc. R. Soc. A 471:20150641), benchmark Problem 1: bending beam.
// The beam [0,10] x [0,1] x [0,1] mm, a structured mesh: a transfinite box with N divisions
// along x and N/10 along y and z, each hexahedron of the grid split into 6 tets (or kept as a
// Hex8 with -setnumber hexahedra 1).
//
//   gmsh -3 -nt 1 -setnumber N 40 -order 2 -format msh41 land_beam.geo -o land_beam_N40_o2.msh
//
// Physical groups (names used by the benchmark configs):
//   volume "tissue";  surfaces "x0" (x = 0, clamped), "x1", "y0", "y1", "z0" (z = 0, pressure), "z1".
// Element order: -order 1 (Tet4, default) or -order 2 (Tet10), or -setnumber order 2.

DefineConstant[
  N = {10, Min 10, Step 10, Name "Parameters/N (divisions along x)"},
  order = {1, Choices{1, 2}, Name "Parameters/element order"},
  hexahedra = {0, Choices{0, 1}, Name "Parameters/hexahedra"}
];
L = 10;  W = 1;  H = 1;
NW = Max(1, Round(N / 10));   // divisions along y and z

SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, L, W, H};

eps = 1e-6;
// Curves along x, y and z (selected by their bounding boxes).
cx() = Curve In BoundingBox{-eps, -eps, -eps, L + eps, eps, eps};
cx() += Curve In BoundingBox{-eps, W - eps, -eps, L + eps, W + eps, eps};
cx() += Curve In BoundingBox{-eps, -eps, H - eps, L + eps, eps, H + eps};
cx() += Curve In BoundingBox{-eps, W - eps, H - eps, L + eps, W + eps, H + eps};
cy() = Curve In BoundingBox{-eps, -eps, -eps, eps, W + eps, eps};
cy() += Curve In BoundingBox{L - eps, -eps, -eps, L + eps, W + eps, eps};
cy() += Curve In BoundingBox{-eps, -eps, H - eps, eps, W + eps, H + eps};
cy() += Curve In BoundingBox{L - eps, -eps, H - eps, L + eps, W + eps, H + eps};
cz() = Curve In BoundingBox{-eps, -eps, -eps, eps, eps, H + eps};
cz() += Curve In BoundingBox{L - eps, -eps, -eps, L + eps, eps, H + eps};
cz() += Curve In BoundingBox{-eps, W - eps, -eps, eps, W + eps, H + eps};
cz() += Curve In BoundingBox{L - eps, W - eps, -eps, L + eps, W + eps, H + eps};
Transfinite Curve{cx()} = N + 1;
Transfinite Curve{cy()} = NW + 1;
Transfinite Curve{cz()} = NW + 1;
Transfinite Surface{:};
Transfinite Volume{1};
If (hexahedra)
  Recombine Surface{:};
  Recombine Volume{1};
EndIf

Physical Volume("tissue", 1) = {1};
Physical Surface("x0", 2) = Surface In BoundingBox{-eps, -eps, -eps, eps, W + eps, H + eps};
Physical Surface("x1", 3) = Surface In BoundingBox{L - eps, -eps, -eps, L + eps, W + eps, H + eps};
Physical Surface("y0", 4) = Surface In BoundingBox{-eps, -eps, -eps, L + eps, eps, H + eps};
Physical Surface("y1", 5) = Surface In BoundingBox{-eps, W - eps, -eps, L + eps, W + eps, H + eps};
Physical Surface("z0", 6) = Surface In BoundingBox{-eps, -eps, -eps, L + eps, W + eps, eps};
Physical Surface("z1", 7) = Surface In BoundingBox{-eps, -eps, H - eps, L + eps, W + eps, H + eps};

If (order > 1)
  Mesh.ElementOrder = order;
EndIf
