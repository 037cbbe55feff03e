// A box [0, L]^2 x [z0, z0 + L], structured n^3, hexahedra (hex = 1) or tetrahedra (hex = 0): one
// body of a scene of several (mesh: a list of blocks, each with a prefix for its names; e.g. the
// mesh-tying patch test from two files, configs/mesh_tying/patch_test_3d_two_meshes.yaml).
// Physical names: volume "body"; surfaces "bottom" (z = z0), "top" (z = z0 + L), "x" (x = 0, L),
// "y" (y = 0, L).
DefineConstant[
  L = {10, Name "Parameters/edge (mm)"},
  z0 = {0, Name "Parameters/height of the bottom (mm)"},
  n = {4, Name "Parameters/divisions per edge"},
  hex = {1, Choices{0, 1}, Name "Parameters/hexahedra (1) or tetrahedra (0)"}
];
SetFactory("OpenCASCADE");
Box(1) = {0, 0, z0, L, L, L};
Transfinite Curve{:} = n + 1;
Transfinite Surface{:};
If (hex)
  Recombine Surface{:};
EndIf
Transfinite Volume{1};
e = 1e-6 * L;
Physical Volume("body", 1) = {1};
Physical Surface("bottom", 2) = Surface In BoundingBox{-e, -e, z0 - e, L + e, L + e, z0 + e};
Physical Surface("top", 3) = Surface In BoundingBox{-e, -e, z0 + L - e, L + e, L + e, z0 + L + e};
Physical Surface("x", 4) = {Surface In BoundingBox{-e, -e, z0 - e, e, L + e, z0 + L + e},
                            Surface In BoundingBox{L - e, -e, z0 - e, L + e, L + e, z0 + L + e}};
Physical Surface("y", 5) = {Surface In BoundingBox{-e, -e, z0 - e, L + e, e, z0 + L + e},
                            Surface In BoundingBox{-e, L - e, z0 - e, L + e, L + e, z0 + L + e}};
