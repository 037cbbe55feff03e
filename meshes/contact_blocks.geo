// The seed's contact of a porous medium and a solid (§5.1.3.3), 2D: a porous block [0, W] x [0, H]
// (nx x ny Quad4) and, on its top, a solid block of edge S centred over it, [(W - S)/2, (W + S)/2]
// x [H, H + S] (ns x ns Quad4), meshed on their own (no shared nodes). Physical names: surfaces
// "porous", "solid"; curves "porous_bottom", "porous_top", "porous_sides" (x = 0, W),
// "solid_bottom", "solid_top".
DefineConstant[
  W = {30, Name "Parameters/porous block width (mm)"},
  H = {10, Name "Parameters/porous block height (mm)"},
  S = {10, Name "Parameters/solid block edge (mm)"},
  nx = {60, Name "Parameters/porous divisions in x"},
  ny = {20, Name "Parameters/porous divisions in y"},
  ns = {12, Name "Parameters/solid divisions per edge"}
];
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, W, H};
Rectangle(2) = {(W - S) / 2, H, 0, S, S};
e = 1e-6 * W;
porous_x[] = {Curve In BoundingBox{-e, -e, -e, W + e, e, e}, Curve In BoundingBox{-e, H - e, -e, W + e, H + e, e}};
porous_y[] = {Curve In BoundingBox{-e, -e, -e, e, H + e, e}, Curve In BoundingBox{W - e, -e, -e, W + e, H + e, e}};
Transfinite Curve{porous_x[]} = nx + 1;
Transfinite Curve{porous_y[]} = ny + 1;
Transfinite Curve{Abs(Boundary{Surface{2};})} = ns + 1;
Transfinite Surface{1, 2};
Recombine Surface{1, 2};
Physical Surface("porous", 1) = {1};
Physical Surface("solid", 2) = {2};
Physical Curve("porous_bottom", 3) = Curve In BoundingBox{-e, -e, -e, W + e, e, e};
Physical Curve("porous_top", 4) = Curve In BoundingBox{-e, H - e, -e, W + e, H + e, e};
Physical Curve("porous_sides", 5) = {porous_y[]};
Physical Curve("solid_bottom", 6) = Curve In BoundingBox{(W - S) / 2 - e, H - e, -e, (W + S) / 2 + e, H + e, e};
Physical Curve("solid_top", 7) = Curve In BoundingBox{(W - S) / 2 - e, H + S - e, -e, (W + S) / 2 + e, H + S + e, e};
