// The unit square [0,1]^2 (plane z = 0) with a disk of radius r about (0.5, 0.5) as a body of its
// own: "inner" (the disk, cell size h_in) and "outer" (the square around it, h_out), meshed
// independently, so the nodes on the circle do not match (and neither do its two polygonal
// approximations): the curved interface of the mesh-tying convergence study
// (tools/mms/mortar_mms.py). conforming = 1 makes one mesh of both (shared nodes on the circle,
// of size h_in). Triangles, or quadrilaterals by recombination (quad = 1).
// Physical names: surfaces "inner", "outer"; curves "disk" (the disk's circle) and "hole" (the
// square's, unless conforming), "x0", "x1", "y0", "y1" (the edges x = 0, x = 1, y = 0, y = 1).
DefineConstant[
  r = {0.3, Name "Parameters/radius (mm)"},
  h_in = {0.1, Name "Parameters/cell size of the disk (mm)"},
  h_out = {0.17, Name "Parameters/cell size of the square (mm)"},
  quad = {0, Choices{0, 1}, Name "Parameters/quadrilaterals (1) or triangles (0)"},
  conforming = {0, Choices{0, 1}, Name "Parameters/one conforming mesh (1)"}
];
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 1, 1};
Disk(2) = {0.5, 0.5, 0, r};
If (conforming)
  BooleanFragments{Surface{1}; Delete;}{Surface{2}; Delete;}
Else  // the square with a hole, then the disk anew: no curve in common
  BooleanDifference{Surface{1}; Delete;}{Surface{2}; Delete;}
  Disk(3) = {0.5, 0.5, 0, r};
EndIf
e = 1e-6;
inner = Surface In BoundingBox{0.5 - r - e, 0.5 - r - e, -e, 0.5 + r + e, 0.5 + r + e, e};
all[] = Surface{:};
outer = (all[0] == inner) ? all[1] : all[0];
MeshSize{PointsOf{Surface{outer};}} = h_out;
MeshSize{PointsOf{Surface{inner};}} = h_in;
If (quad)
  Recombine Surface{inner, outer};
EndIf
disk[] = Abs(Boundary{Surface{inner};});
Transfinite Curve{disk[]} = Ceil(2 * Pi * r / h_in) + 1;  // the circle: its own size on each side
Physical Surface("inner", 1) = {inner};
Physical Surface("outer", 2) = {outer};
Physical Curve("x0", 3) = Curve In BoundingBox{-e, -e, -e, e, 1 + e, e};
Physical Curve("x1", 4) = Curve In BoundingBox{1 - e, -e, -e, 1 + e, 1 + e, e};
Physical Curve("y0", 5) = Curve In BoundingBox{-e, -e, -e, 1 + e, e, e};
Physical Curve("y1", 6) = Curve In BoundingBox{-e, 1 - e, -e, 1 + e, 1 + e, e};
If (!conforming)
  Physical Curve("disk", 7) = {disk[]};
  hole[] = Curve In BoundingBox{0.5 - r - e, 0.5 - r - e, -e, 0.5 + r + e, 0.5 + r + e, e};
  hole[] -= {disk[]};
  Transfinite Curve{hole[]} = Ceil(2 * Pi * r / h_out) + 1;
  Physical Curve("hole", 8) = {hole[]};
EndIf
