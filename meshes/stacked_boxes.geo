// Two boxes [0,L]^2 x [0,L] ("lower") and [0,L]^2 x [L,2L] ("upper") meshed on their own,
// structured nl^3 and nu^3, hexahedra (hex = 1) or tetrahedra (hex = 0): their nodes on the
// interface z = L do not match unless nl = nu (the mesh-tying patch test, seed §5.1.3.1).
// conforming = 1 makes one mesh of both boxes instead (shared nodes on z = L, no interface
// surfaces): the single-mesh reference of a tie on matching meshes.
// Physical names: volumes "lower", "upper"; surfaces "lower_bottom" (z = 0), "lower_top" and
// "upper_bottom" (the two sides of z = L), "upper_top" (z = 2L), "lower_x", "upper_x" (x = 0, L),
// "lower_y", "upper_y" (y = 0, L).
DefineConstant[
  L = {10, Name "Parameters/edge (mm)"},
  nl = {8, Name "Parameters/divisions of the lower box"},
  nu = {5, Name "Parameters/divisions of the upper box"},
  hex = {1, Choices{0, 1}, Name "Parameters/hexahedra (1) or tetrahedra (0)"},
  conforming = {0, Choices{0, 1}, Name "Parameters/one conforming mesh (1)"}
];
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, L, L, L};
Box(2) = {0, 0, L, L, L, L};
If (conforming)
  BooleanFragments{Volume{1}; Delete;}{Volume{2}; Delete;}
EndIf
// Each box structured on its own: its curves, faces and volume transfinite.
For v In {1:2}
  faces[] = Abs(Boundary{Volume{v};});
  curves[] = Unique(Abs(Boundary{Surface{faces[]};}));
  Transfinite Curve{curves[]} = (v == 1 ? nl : nu) + 1;
  Transfinite Surface{faces[]};
  If (hex)
    Recombine Surface{faces[]};
  EndIf
  Transfinite Volume{v};
EndFor
lower[] = Abs(Boundary{Volume{1};});
upper[] = Abs(Boundary{Volume{2};});
e = 1e-6 * L;
Physical Volume("lower", 1) = Volume In BoundingBox{-e, -e, -e, L + e, L + e, L + e};
Physical Volume("upper", 2) = Volume In BoundingBox{-e, -e, L - e, L + e, L + e, 2 * L + e};
Physical Surface("lower_bottom", 3) = Surface In BoundingBox{-e, -e, -e, L + e, L + e, e};
Physical Surface("upper_top", 4) = Surface In BoundingBox{-e, -e, 2 * L - e, L + e, L + e, 2 * L + e};
Physical Surface("lower_x", 5) = {Surface In BoundingBox{-e, -e, -e, e, L + e, L + e},
                                  Surface In BoundingBox{L - e, -e, -e, L + e, L + e, L + e}};
Physical Surface("upper_x", 6) = {Surface In BoundingBox{-e, -e, L - e, e, L + e, 2 * L + e},
                                  Surface In BoundingBox{L - e, -e, L - e, L + e, L + e, 2 * L + e}};
Physical Surface("lower_y", 7) = {Surface In BoundingBox{-e, -e, -e, L + e, e, L + e},
                                  Surface In BoundingBox{-e, L - e, -e, L + e, L + e, L + e}};
Physical Surface("upper_y", 8) = {Surface In BoundingBox{-e, -e, L - e, L + e, e, 2 * L + e},
                                  Surface In BoundingBox{-e, L - e, L - e, L + e, L + e, 2 * L + e}};
If (!conforming)  // an OpenCASCADE box's faces: x = x0, x = x1, y = y0, y = y1, z = z0, z = z1
  Physical Surface("lower_top", 9) = {lower[5]};
  Physical Surface("upper_bottom", 10) = {upper[4]};
EndIf
