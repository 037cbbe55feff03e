# A thick-walled sphere (inner radius 10, outer 15 mm) of incompressible neo-Hookean tissue
# (mu = 10 kPa) filled through a two-element Windkessel from a reservoir at p_ref = 3 kPa:
#   C dp/dt + dV/dt = (p_ref - p) / R,   p(0) = 0, V(0) = V_0,
# monolithic 3D-0D (coupling/circulation_problem.hpp). The octant x, y, z >= 0 with symmetry
# planes; its cavity volume (an eighth of the sphere's) is what the Windkessel sees. The sphere's
# p(V) is known in closed form, so the coupled problem is one ODE in V
# (tests/verification/sphere_windkessel.py solves it to 1e-12 and compares).
name: sphere_windkessel
mesh:
  geo: ../../meshes/thick_sphere.geo
  parameters: {h: 2.0, A: 10, B: 15}
  order: 2
materials:
  - region: wall
    tissue:
      - {type: neo_hooke_isochoric, mu: 10.0}
solid:
  formulation: mixed
boundary_conditions:
  - {surface: x0, type: dirichlet, components: [x]}
  - {surface: y0, type: dirichlet, components: [y]}
  - {surface: z0, type: dirichlet, components: [z]}
circulation:
  model: {type: windkessel2, R: 1.0e-3, C: 100.0, p_ref: 3.0, p0: 0.0}
  cavities:
    cavity: {surface: inner, origin: [0, 0, 0]}
time: {t_end: 1.0, dt: 0.02, theta: 0.5}
solver:
  newton: {rtol: 1.0e-10, atol: 1.0e-10, max_iterations: 20}
  linear: {type: direct}
output:
  directory: out/sphere_windkessel
  every: 10
probes:
  - {name: p_cavity, type: circulation_state, state: p_cavity}
  - {name: V_cavity, type: cavity_volume, surface: inner, origin: [0, 0, 0]}
  - {name: inner_x, type: position, point: [10, 0, 0]}
