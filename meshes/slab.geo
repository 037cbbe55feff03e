// Slab [0,Lx] x [0,Ly] x [0,Lz] mm of structured elements of edge h (the Niederer et al. 2011 N-version
// electrophysiology benchmark: 20 x 7 x 3 mm), made by extruding a point, a line and a square
// with structured layers: hexahedra, or with tetrahedra = 1 each cube split into six tetrahedra.
// Physical names: volume "tissue", surface "boundary" (all six faces).
DefineConstant[
  Lx = {20, Name "Parameters/length (mm)"},
  Ly = {7, Name "Parameters/width (mm)"},
  Lz = {3, Name "Parameters/thickness (mm)"},
  h = {0.5, Name "Parameters/element edge (mm)"},
  tetrahedra = {0, Choices{0, 1}, Name "Parameters/tetrahedra"}
];
Point(1) = {0, 0, 0};
line[] = Extrude {Lx, 0, 0} { Point{1}; Layers{Round(Lx / h)}; };
If (tetrahedra)
  face[] = Extrude {0, Ly, 0} { Line{line[1]}; Layers{Round(Ly / h)}; };
  body[] = Extrude {0, 0, Lz} { Surface{face[1]}; Layers{Round(Lz / h)}; };
Else
  face[] = Extrude {0, Ly, 0} { Line{line[1]}; Layers{Round(Ly / h)}; Recombine; };
  body[] = Extrude {0, 0, Lz} { Surface{face[1]}; Layers{Round(Lz / h)}; Recombine; };
EndIf
Physical Volume("tissue", 1) = {body[1]};
Physical Surface("boundary", 2) = Surface{:};
