// Unit cube [0,1]^3 mm, structured: n divisions per edge, hexahedra (hex = 1) or tetrahedra.
// Used by the homogeneous-deformation (patch) tests. Physical names:
//   volume "body"; surfaces "x0", "x1", "y0", "y1", "z0", "z1" (the faces x = 0, x = 1, ...) and
//   "boundary" (all six: the closed surface of the cube).
DefineConstant[
  n = {2, Name "Parameters/divisions per edge"},
  hex = {1, Choices{0, 1}, Name "Parameters/hexahedra (1) or tetrahedra (0)"},
  order = {1, Choices{1, 2}, Name "Parameters/element order"}
];
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Transfinite Curve{:} = n + 1;
Transfinite Surface{:};
If (hex)
  Recombine Surface{:};
EndIf
Transfinite Volume{1};
eps = 1e-6;
Physical Volume("body", 1) = {1};
Physical Surface("x0", 2) = Surface In BoundingBox{-eps, -eps, -eps, eps, 1 + eps, 1 + eps};
Physical Surface("x1", 3) = Surface In BoundingBox{1 - eps, -eps, -eps, 1 + eps, 1 + eps, 1 + eps};
Physical Surface("y0", 4) = Surface In BoundingBox{-eps, -eps, -eps, 1 + eps, eps, 1 + eps};
Physical Surface("y1", 5) = Surface In BoundingBox{-eps, 1 - eps, -eps, 1 + eps, 1 + eps, 1 + eps};
Physical Surface("z0", 6) = Surface In BoundingBox{-eps, -eps, -eps, 1 + eps, 1 + eps, eps};
Physical Surface("z1", 7) = Surface In BoundingBox{-eps, -eps, 1 - eps, 1 + eps, 1 + eps, 1 + eps};
Physical Surface("boundary", 8) = Surface{:};
If (order > 1)
  Mesh.ElementOrder = order;
EndIf
