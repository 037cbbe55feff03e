// Idealised biventricular heart (mm) for the porous heart scene: no patient mesh is available
// here, so the ventricles are ellipsoidal shells, truncated by the base plane z = z_base:
//   LV: epicardium (27, 27, 47) and endocardium (19, 19, 40), centred at the origin;
//   RV: epicardium (36, 26, 42) and endocardium (31, 21, 37), centred at (14, 0, 3);
//   the RV cavity is its endocardial ellipsoid minus the LV epicardial one, so the septum is the
//   LV wall between the two cavities, i.e. the part of the LV wall inside the RV endocardial
//   ellipsoid.
//
//   gmsh -3 -setnumber h 5 biventricle.geo -o biventricle_h5.msh
//
// Physical groups: volumes "myocardium" (1, all the tissue but the septum) and "septum" (6, the
// LV wall inside the RV endocardial ellipsoid); the two share a conforming interface (one set of
// nodes), which is in no surface group. Surfaces "base" (2, the upper wall, z = z_base),
// "lv_endo" (3), "rv_endo" (4, incl. the septum's RV side), "epi" (5, the outer surface).
// The tissue is built as one volume, the septum is cut out of it by intersecting it with the RV
// endocardial ellipsoid, and BooleanFragments splits the tissue into septum and rest with shared
// faces. Each face of the outer boundary is then classified by the ellipsoid (or the base plane)
// on which all of its vertices lie: OpenCASCADE's bounding boxes of these B-spline faces are not
// tight, but the vertices of each face lie together on one ellipsoid only (each curved face has a
// vertex that no other ellipsoid passes through: a pole, or where a seam curve meets the base plane
// or another ellipsoid), else Error; a face on the LV epicardium is the septum's RV side if it
// bounds the septum, else the free wall (epi).

DefineConstant[
  h = {5.0, Min 0.5, Max 20, Step 0.5, Name "Parameters/mesh size h (mm)"},
  order = {1, Choices{1, 2}, Name "Parameters/element order"}
];
z_base = 10;
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {27, 27, 47}} { Volume{1}; }
Sphere(2) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {19, 19, 40}} { Volume{2}; }
Sphere(3) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {36, 26, 42}} { Volume{3}; }
Translate {14, 0, 3} { Volume{3}; }
Sphere(4) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {31, 21, 37}} { Volume{4}; }
Translate {14, 0, 3} { Volume{4}; }
Sphere(8) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {27, 27, 47}} { Volume{8}; }
BooleanDifference(9) = { Volume{4}; Delete; }{ Volume{8}; Delete; };      // RV cavity
BooleanUnion(5) = { Volume{1}; Delete; }{ Volume{3}; Delete; };
BooleanDifference(6) = { Volume{5}; Delete; }{ Volume{2}; Volume{9}; Delete; };
Box(10) = {-100, -100, z_base, 200, 200, 200};
BooleanDifference(11) = { Volume{6}; Delete; }{ Volume{10}; Delete; };    // all the tissue

// Septum: the tissue inside the RV endocardial ellipsoid (which is the LV wall there, as the rest
// of that ellipsoid is RV cavity); it is cut out of volume 11 itself, so that its faces coincide
// exactly with those of 11, and the fragments share the septum / rest interface.
Sphere(12) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {31, 21, 37}} { Volume{12}; }
Translate {14, 0, 3} { Volume{12}; }
sept() = BooleanIntersection{ Volume{11}; }{ Volume{12}; Delete; };
vols() = BooleanFragments{ Volume{11}; Delete; }{ Volume{sept()}; Delete; };
allvols() = Volume{:};
If (#vols() != 2 || #allvols() != 2)
  Error("biventricle.geo: expected 2 volumes (septum, rest) after fragmenting, got %g (model %g)",
        #vols(), #allvols());
EndIf

// Implicit functions of the surfaces (0 on the surface), evaluated at vertex p() below;
// surface index k: 0 LV epi, 1 LV endo, 2 RV epi, 3 RV endo, 4 base plane.
tol = 1e-5;
Macro SurfaceFunctions
  c() = Point{p(j)};
  fs() = {(c(0)^2 + c(1)^2)/27^2 + c(2)^2/47^2 - 1,
          (c(0)^2 + c(1)^2)/19^2 + c(2)^2/40^2 - 1,
          (c(0) - 14)^2/36^2 + c(1)^2/26^2 + (c(2) - 3)^2/42^2 - 1,
          (c(0) - 14)^2/31^2 + c(1)^2/21^2 + (c(2) - 3)^2/37^2 - 1,
          (c(2) - z_base)/50};
Return

// The septum is the fragment all of whose vertices lie in (or on) the RV endocardial ellipsoid.
septum = -1;  rest = -1;
For k In {0 : 1}
  p() = PointsOf{ Volume{vols(k)}; };
  inside = 1;
  For j In {0 : #p() - 1}
    Call SurfaceFunctions;
    If (fs(3) > tol)
      inside = 0;
    EndIf
  EndFor
  If (inside)
    septum = vols(k);
  Else
    rest = vols(k);
  EndIf
EndFor
If (septum < 0 || rest < 0)
  Error("biventricle.geo: cannot tell the septum from the rest (volumes %g, %g)", vols(0), vols(1));
EndIf
septum_faces() = Abs(Boundary{ Volume{septum}; });

lv_endo() = {};  rv_endo() = {};  epi() = {};  base() = {};
faces() = Abs(CombinedBoundary{ Volume{septum, rest}; });    // outer faces: no interface
For i In {0 : #faces() - 1}
  // on(k) = 1 if all vertices of the face lie on surface k
  on() = {1, 1, 1, 1, 1};
  p() = PointsOf{ Surface{faces(i)}; };
  For j In {0 : #p() - 1}
    Call SurfaceFunctions;
    For k In {0 : 4}
      If (Fabs(fs(k)) > tol)
        on(k) = 0;
      EndIf
    EndFor
  EndFor
  in_septum = 0;
  For j In {0 : #septum_faces() - 1}
    If (septum_faces(j) == faces(i))
      in_septum = 1;
    EndIf
  EndFor
  If (on(4))
    base() += faces(i);
  ElseIf (on(0) + on(1) + on(2) + on(3) != 1)
    Error("biventricle.geo: face %g lies on %g of the ellipsoids (LV epi %g, LV endo %g, RV epi %g, RV endo %g)",
          faces(i), on(0) + on(1) + on(2) + on(3), on(0), on(1), on(2), on(3));
  ElseIf (on(1))
    lv_endo() += faces(i);
  ElseIf (on(3))                         // RV endocardium: the RV free wall of the cavity
    rv_endo() += faces(i);
  ElseIf (on(2))
    epi() += faces(i);
  ElseIf (in_septum)                     // LV epicardium inside the RV cavity: the septum's RV side
    rv_endo() += faces(i);
  Else                                   // LV epicardium, the free wall
    epi() += faces(i);
  EndIf
EndFor
If (#base() < 1 || #lv_endo() < 1 || #rv_endo() < 1 || #epi() < 1)
  Error("biventricle.geo: expected base, lv_endo, rv_endo and epi faces, got %g, %g, %g, %g",
        #base(), #lv_endo(), #rv_endo(), #epi());
EndIf

Physical Volume("myocardium", 1) = {rest};
Physical Volume("septum", 6) = {septum};
Physical Surface("base", 2) = {base()};
Physical Surface("lv_endo", 3) = {lv_endo()};
Physical Surface("rv_endo", 4) = {rv_endo()};
Physical Surface("epi", 5) = {epi()};

Mesh.MeshSizeMin = h;
Mesh.MeshSizeMax = h;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
If (order > 1)
  Mesh.ElementOrder = order;
EndIf
