// Unit square [0,1]^2 mm in the plane z = 0 (2D plane strain), n divisions per edge,
// quadrilaterals (quad = 1) or triangles. Physical names: surface "body"; curves "x0", "x1",
// "y0", "y1" (the edges x = 0, x = 1, y = 0, y = 1).
DefineConstant[
  n = {2, Name "Parameters/divisions per edge"},
  quad = {1, Choices{0, 1}, Name "Parameters/quadrilaterals (1) or triangles (0)"}
];
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 1, 1};
Transfinite Curve{:} = n + 1;
Transfinite Surface{1};
If (quad)
  Recombine Surface{1};
EndIf
eps = 1e-6;
Physical Surface("body", 1) = {1};
Physical Curve("x0", 2) = Curve In BoundingBox{-eps, -eps, -eps, eps, 1 + eps, eps};
Physical Curve("x1", 3) = Curve In BoundingBox{1 - eps, -eps, -eps, 1 + eps, 1 + eps, eps};
Physical Curve("y0", 4) = Curve In BoundingBox{-eps, -eps, -eps, 1 + eps, eps, eps};
Physical Curve("y1", 5) = Curve In BoundingBox{-eps, 1 - eps, -eps, 1 + eps, 1 + eps, eps};
