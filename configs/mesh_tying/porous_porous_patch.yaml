# The mesh-tying patch test for two porous media (seed §5.1.3.1): the patch test's cubes (5^3 Hex8
# on 8^3 Hex8, non-matching on z = 10) both porous, their pore pressure tied (continuous, the
# normal flux conserved). The fluid pressure is 1 on every outer fluid boundary of both, so the
# steady state has p = 1 in both, total stress sigma_zz = -4 and sigma_s,zz = -3 everywhere and
# u piecewise linear (tests/verification/mesh_tying_patch.py checks them).
name: porous_porous_patch
mesh:
  geo: ../../meshes/stacked_boxes.geo
  parameters: {L: 10, nl: 8, nu: 5, hex: 1}
materials:
  - region: lower
    tissue: [{type: neo_hooke_beta, E: 2500, nu: 0.3}]
  - region: upper
    tissue: [{type: neo_hooke_beta, E: 2500, nu: 0.3}]
perfusion:
  - regions: [lower, upper]
    porosity: {type: neo_hooke, kappa: 500, eta: 0, phi0: 0.5}
    permeability: {type: isotropic, k0: 0.01}
    fluid: {viscosity: 0.1}
interfaces:
  - {name: glue, kind: tie, slave: lower_top, master: upper_bottom, pore_pressure: continuous}
boundary_conditions:
  - {surface: lower_bottom, type: dirichlet, components: [x, y, z]}
  - {surface: lower_x, type: dirichlet, components: [x]}
  - {surface: upper_x, type: dirichlet, components: [x]}
  - {surface: lower_y, type: dirichlet, components: [y]}
  - {surface: upper_y, type: dirichlet, components: [y]}
  - {surface: upper_top, type: traction, value: [0, 0, -4.0]}
  - {surface: lower_bottom, type: fluid_pressure, value: 1.0}
  - {surface: lower_x, type: fluid_pressure, value: 1.0}
  - {surface: lower_y, type: fluid_pressure, value: 1.0}
  - {surface: upper_x, type: fluid_pressure, value: 1.0}
  - {surface: upper_y, type: fluid_pressure, value: 1.0}
  - {surface: upper_top, type: fluid_pressure, value: 1.0}
time: {t_end: 4.0e6, dt: 1.0e6, theta: 1.0}
solver:
  newton: {rtol: 1.0e-13, atol: 1.0e-12}
output: {every: 4, fields: [displacement, pressure, cauchy_stress, region, interface_traction]}
probes:
  - {name: top_z, type: displacement, point: [5, 5, 20]}
  - {name: p_centre, type: pressure, point: [5, 5, 5]}
  - {name: p_upper, type: pressure, point: [5, 5, 15]}
