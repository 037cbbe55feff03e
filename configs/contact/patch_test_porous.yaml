# The contact patch test on a porous block (issue 20): configs/contact/patch_test.yaml with the
# lower square porous (the seed's mesh-tying patch test's skeleton and fluid), drained at its
# sides (p = 0 there), the contact surface impervious. Large steps reach the drained steady
# state: p = 0, the skeleton carries the load, the contact pressure is q at every slave node
# (tests/verification/contact_patch.py).
name: contact_patch_test_porous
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
  - {name: press, kind: contact, slave: lower_top, master: upper_bottom, fluid: impervious}
boundary_conditions:
  - {surface: lower_bottom, type: dirichlet, components: [y]}
  - {surface: lower_left, type: dirichlet, components: [x]}
  - {surface: upper_left, type: dirichlet, components: [x]}
  - {surface: upper_top, type: pressure, value: 4.0}
  - {surface: lower_x, type: fluid_pressure, value: 0.0}
time: {t_end: 4.0e6, dt: 1.0e6, theta: 1.0}
solver:
  newton: {rtol: 1.0e-12, atol: 1.0e-11}
output: {every: 4, fields: [displacement, pressure, cauchy_stress, region, contact]}
probes:
  - {name: top_y, type: displacement, point: [5, 20]}
  - {name: p_centre, type: pressure, point: [5, 5]}
  - {name: force, type: contact_force}
  - {name: area, type: contact_area}
