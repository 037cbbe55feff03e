// Two squares [0,L] x [0,L] ("lower") and [0,L] x [L,2L] ("upper") in the plane z = 0 (2D plane
// strain), meshed on their own, structured nl^2 and nu^2, quadrilaterals (quad = 1) or
// triangles (quad = 0): their nodes on the interface y = L do not match unless nl = nu (the 2D
// mesh-tying patch test, seed §5.1.3.1). conforming = 1 makes one mesh of both (shared nodes on
// y = L, no interface curves). Physical names: surfaces "lower", "upper"; curves
// "lower_bottom" (y = 0), "lower_top" and "upper_bottom" (the two sides of y = L), "upper_top"
// (y = 2L), "lower_x", "upper_x" (x = 0, L), "lower_left", "upper_left" (x = 0 only).
DefineConstant[
  L = {10, Name "Parameters/edge (mm)"},
  nl = {8, Name "Parameters/divisions of the lower square"},
  nu = {5, Name "Parameters/divisions of the upper square"},
  quad = {1, Choices{0, 1}, Name "Parameters/quadrilaterals (1) or triangles (0)"},
  conforming = {0, Choices{0, 1}, Name "Parameters/one conforming mesh (1)"}
];
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, L, L};
Rectangle(2) = {0, L, 0, L, L};
If (conforming)
  BooleanFragments{Surface{1}; Delete;}{Surface{2}; Delete;}
EndIf
e = 1e-6 * L;
lower = Surface In BoundingBox{-e, -e, -e, L + e, L + e, e};
upper = Surface In BoundingBox{-e, L - e, -e, L + e, 2 * L + e, e};
For v In {0:1}
  s = (v == 0) ? lower : upper;
  curves[] = Abs(Boundary{Surface{s};});
  Transfinite Curve{curves[]} = (v == 0 ? nl : nu) + 1;
  Transfinite Surface{s};
  If (quad)
    Recombine Surface{s};
  EndIf
EndFor
lower_curves[] = Abs(Boundary{Surface{lower};});
upper_curves[] = Abs(Boundary{Surface{upper};});
Physical Surface("lower", 1) = {lower};
Physical Surface("upper", 2) = {upper};
Physical Curve("lower_bottom", 3) = Curve In BoundingBox{-e, -e, -e, L + e, e, e};
Physical Curve("upper_top", 4) = Curve In BoundingBox{-e, 2 * L - e, -e, L + e, 2 * L + e, e};
Physical Curve("lower_x", 5) = {Curve In BoundingBox{-e, -e, -e, e, L + e, e},
                                Curve In BoundingBox{L - e, -e, -e, L + e, L + e, e}};
Physical Curve("upper_x", 6) = {Curve In BoundingBox{-e, L - e, -e, e, 2 * L + e, e},
                                Curve In BoundingBox{L - e, L - e, -e, L + e, 2 * L + e, e}};
Physical Curve("lower_left", 9) = Curve In BoundingBox{-e, -e, -e, e, L + e, e};
Physical Curve("upper_left", 10) = Curve In BoundingBox{-e, L - e, -e, e, 2 * L + e, e};
If (!conforming)  // an OpenCASCADE rectangle's curves: bottom, right, top, left
  Physical Curve("lower_top", 7) = {lower_curves[2]};
  Physical Curve("upper_bottom", 8) = {upper_curves[0]};
EndIf
