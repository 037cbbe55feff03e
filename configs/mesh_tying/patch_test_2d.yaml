# The mesh-tying patch test of the seed (§5.1.3.1), in 2D (plane strain): an impervious Neo-Hooke
# square (edge 10, 5 x 5 Quad4) on a porous square (edge 10, the same skeleton law, 8 x 8 Quad4),
# their nodes on the interface y = 10 not matching. The sides are held in their normal direction, the porous
# bottom is fixed, the fluid pressure is 1 on every fluid boundary of the porous cube (the
# interface is impervious), and q = 4 loads the top. Large steps reach the steady state.
# Exact: total stress sigma_yy = -4 in both squares, p = 1, sigma_s,yy - p = -4 in the porous one,
# u piecewise linear (tests/verification/mesh_tying_patch.py checks them).
name: patch_test_2d
mesh:
  geo: ../../meshes/stacked_squares.geo
  parameters: {L: 10, nl: 8, nu: 5, quad: 1}
materials:
  - region: lower
    tissue: [{type: neo_hooke_beta, E: 2500, nu: 0.3}]
  - region: upper
    tissue: [{type: neo_hooke_beta, E: 2500, nu: 0.3}]
perfusion:
  - regions: [lower]
    porosity: {type: neo_hooke, kappa: 500, eta: 0, phi0: 0.5}
    permeability: {type: isotropic, k0: 0.01}
    fluid: {viscosity: 0.1}
interfaces:
  - {name: glue, kind: tie, slave: lower_top, master: upper_bottom}
boundary_conditions:
  - {surface: lower_bottom, type: dirichlet, components: [x, y]}
  - {surface: lower_x, type: dirichlet, components: [x]}
  - {surface: upper_x, type: dirichlet, components: [x]}
  - {surface: upper_top, type: traction, value: [0, -4.0]}
  - {surface: lower_bottom, type: fluid_pressure, value: 1.0}
  - {surface: lower_x, type: fluid_pressure, value: 1.0}
time: {t_end: 4.0e6, dt: 1.0e6, theta: 1.0}
solver:
  newton: {rtol: 1.0e-13, atol: 1.0e-12}
output: {every: 4, fields: [displacement, pressure, cauchy_stress, region, interface_traction]}
probes:
  - {name: top_z, type: displacement, point: [5, 20]}
  - {name: p_centre, type: pressure, point: [5, 5]}
