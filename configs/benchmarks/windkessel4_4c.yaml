# 4C regression case tests/input_files/cardiovascular0d_4elementwindkessel_structure_direct_ost
# (4C-multiphysics/4C, commit 41423c5): a Hex8 cube of edge 10 (4C: [-5, 5]^3, here [0, 10]^3),
# St. Venant-Kirchhoff E = 10, nu = 0.3 (lambda = 5.7692..., mu = 3.8461...), density 2e-6,
# its whole boundary the "cavity" of a four-element Windkessel, monolithic 3D-0D. Supports: the
# face x0 fixed, the face x1 free in x only (uniaxial strain); on x1 also the pressure 15 t
# (4C's orthopressure -1 x 15 t pointing outward is a pressure pushing in). The cavity's volume is
# -V_cube (the body's outward normal points out of the cavity, as 4C's -1000). One-step-theta
# theta = 1/2 for both the solid (with inertia) and the 0D model, ten steps of 0.1 s.
# 4C runs three such cubes, each with its own Windkessel; they do not interact, so here each is
# one run: this file is 4C's cube 0 (C = 1.5, R_p = 5, Z_c = L = 0, p_ref = 0, p_0 = 10); the
# ctest windkessel4_4c runs cubes 1 and 2 with --set. 4C's references (dispx at t = 1 of its
# nodes 5, 13 and 21, tolerance 1e-5): -0.23592109321050103, -0.007496621150257044 and
# -0.05512974452828963.
name: windkessel4_4c
mesh:
  geo: ../../meshes/unit_box.geo
  parameters: {n: 1, hex: 1}
  order: 1
  scale: 10.0
materials:
  - region: body
    density: 2.0e-6
    tissue:
      - {type: saint_venant_kirchhoff, mu: 3.8461538461538463, lambda: 5.769230769230769}
solid:
  dynamics: inertia
boundary_conditions:
  - {surface: x0, type: dirichlet, components: [x, y, z]}
  - {surface: x1, type: dirichlet, components: [y, z]}
  - {surface: x1, type: pressure, value: 15.0, scale: [[0, 0], [1, 1]]}
circulation:
  model: {type: windkessel4, C: 1.5, R_p: 5.0, Z_c: 0.0, L: 0.0, p_ref: 0.0, p0: 10.0}
  cavities:
    cavity: {surface: boundary}
time: {t_end: 1.0, dt: 0.1, theta: 0.5}
solver:
  newton: {rtol: 1.0e-12, atol: 1.0e-12, max_iterations: 20}
  linear: {type: direct}
output: {vtu: false}
probes:
  - {name: x1, type: displacement, point: [10, 0, 10]}
  - {name: p_cavity, type: circulation_state, state: p_cavity}
  - {name: V_cavity, type: cavity_volume, surface: boundary}
