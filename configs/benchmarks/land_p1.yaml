# Land et al. 2015 (Proc. R. Soc. A 471:20150641), Problem 1: deformation of a beam.
# Beam [0,10]x[0,1]x[0,1] mm, Guccione law with fibers along x, incompressible
# (Taylor–Hood P2/P1), face x = 0 clamped, follower pressure 0.004 kPa on the bottom face z = 0.
# Reported: the deformed position of (10, 0.5, 1); consensus z = 4.17 mm (4.15–4.19).
name: land_p1
mesh:
  geo: ../../meshes/land_beam.geo
  parameters: {N: 60}       # divisions along x; N/10 along y and z; 6 tets per box (N: 80 for 0.12 %)
  order: 2                  # Tet10
materials:
  - region: tissue
    fibers: {f: [1, 0, 0], s: [0, 1, 0]}
    tissue:
      - {type: guccione_isochoric, C: 2.0, bf: 8.0, bt: 2.0, bfs: 4.0}
solid:
  formulation: mixed
  # The 4-point rule: on this straight-sided mesh it gives the 14-point rule's tip to 1e-4 mm at
  # 1.5-2.4x less time (tools/bench/results/REPORT.md); the curved P2/P3 meshes need the 14 points.
  quadrature_degree: 2
boundary_conditions:
  - {surface: x0, type: dirichlet}
  - {surface: z0, type: pressure, value: 0.004, scale: linear}
time: {t_end: 1.0, dt: 0.25}
solver:
  newton: {rtol: 1.0e-9, atol: 1.0e-12, max_iterations: 20}
  linear: {type: direct}
output:
  directory: out/land_p1
  every: 8
probes:
  - {name: tip, type: position, point: [10, 0.5, 1]}
  - {name: support, type: reaction_force, surface: x0}
