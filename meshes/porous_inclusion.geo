// The seed's two porous media (§5.1.3.2), whose dimensions the text does not give: a rectangle
// [0, W] x [0, H] ("outer") enclosing an inclined rectangular inclusion ("inclusion", a x b, its
// centre at (W/2, H/2), its long side at `angle` degrees from the vertical), in the plane z = 0,
// each meshed on its own in quadrilaterals (cell sizes h_out and h_in): the nodes on the
// inclusion's boundary do not match. Physical names: surfaces "outer", "inclusion"; curves
// "top" (y = H), "bottom" (y = 0), "sides" (x = 0, W), "inclusion_boundary" (the inclusion's) and
// "hole" (the outer body's side of it).
DefineConstant[
  W = {10, Name "Parameters/width (mm)"},
  H = {20, Name "Parameters/height (mm)"},
  a = {3, Name "Parameters/inclusion width (mm)"},
  b = {8, Name "Parameters/inclusion length (mm)"},
  angle = {30, Name "Parameters/inclination from the vertical (deg)"},
  h_out = {0.315, Name "Parameters/cell size of the outer body (mm)"},
  h_in = {0.22, Name "Parameters/cell size of the inclusion (mm)"}
];
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, W, H};
Rectangle(2) = {W / 2 - a / 2, H / 2 - b / 2, 0, a, b};
Rotate{{0, 0, 1}, {W / 2, H / 2, 0}, -angle * Pi / 180}{Surface{2};}
BooleanDifference{Surface{1}; Delete;}{Surface{2}; Delete;}
Rectangle(3) = {W / 2 - a / 2, H / 2 - b / 2, 0, a, b};  // the inclusion anew: no curve in common
Rotate{{0, 0, 1}, {W / 2, H / 2, 0}, -angle * Pi / 180}{Surface{3};}
e = 1e-6 * H;
all[] = Surface{:};
outer = (all[0] == 3) ? all[1] : all[0];
MeshSize{PointsOf{Surface{outer};}} = h_out;
MeshSize{PointsOf{Surface{3};}} = h_in;
Recombine Surface{outer, 3};
inclusion[] = Abs(Boundary{Surface{3};});
outer_curves[] = Abs(Boundary{Surface{outer};});
hole[] = outer_curves[];
hole[] -= Curve In BoundingBox{-e, -e, -e, W + e, e, e};
hole[] -= Curve In BoundingBox{-e, H - e, -e, W + e, H + e, e};
hole[] -= Curve In BoundingBox{-e, -e, -e, e, H + e, e};
hole[] -= Curve In BoundingBox{W - e, -e, -e, W + e, H + e, e};
// The inclusion's boundary at its own size on each side (the corners' sizes would not tell the
// two coincident boundaries apart).
For i In {0:#inclusion[] - 1}
  bb[] = BoundingBox Curve{inclusion[i]};
  Transfinite Curve{inclusion[i]} = Ceil(Sqrt((bb[3] - bb[0])^2 + (bb[4] - bb[1])^2) / h_in) + 1;
EndFor
For i In {0:#hole[] - 1}
  bb[] = BoundingBox Curve{hole[i]};
  Transfinite Curve{hole[i]} = Ceil(Sqrt((bb[3] - bb[0])^2 + (bb[4] - bb[1])^2) / h_out) + 1;
EndFor
Physical Surface("outer", 1) = {outer};
Physical Surface("inclusion", 2) = {3};
Physical Curve("top", 3) = Curve In BoundingBox{-e, H - e, -e, W + e, H + e, e};
Physical Curve("bottom", 4) = Curve In BoundingBox{-e, -e, -e, W + e, e, e};
Physical Curve("sides", 5) = {Curve In BoundingBox{-e, -e, -e, e, H + e, e}, Curve In BoundingBox{W - e, -e, -e, W + e, H + e, e}};
Physical Curve("inclusion_boundary", 6) = {inclusion[]};
Physical Curve("hole", 7) = {hole[]};
