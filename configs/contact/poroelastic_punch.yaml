# A stiff flat punch pressed onto a poroelastic layer (issue 20): the porous block of
# meshes/contact_blocks.geo (30 x 10, the seed's skeleton law E = 2000 kPa, nu = 0.3; Darcy
# K / mu_f = 1 mm^2/(kPa s)) under a punch 100 times stiffer (edge 10), indented by 0.2 mm in
# one step of 1 us and held. The layer is fixed and impervious at its bottom, drained at its
# sides and, through the contact's drained_when_open, on its top beside the punch; under the
# punch no fluid passes. The constituents are incompressible (kappa = 1e7 kPa), so at t = 0+ the
# layer responds as an incompressible solid (configs/contact/punch_incompressible.yaml) and as it
# drains (about 0.05 s) the force relaxes to that of the skeleton alone
# (configs/contact/punch_drained.yaml; tests/verification/contact_punch.py).
name: poroelastic_punch
mesh:
  geo: ../../meshes/contact_blocks.geo
  parameters: {W: 30, H: 10, S: 10, nx: 60, ny: 20, ns: 12}
materials:
  - region: porous
    tissue: [{type: neo_hooke_beta, E: 2000, nu: 0.3}]
  - region: solid
    tissue: [{type: neo_hooke_beta, E: 2.0e5, nu: 0.3}]
perfusion:
  - regions: [porous]
    porosity: {type: neo_hooke, kappa: 1.0e7, eta: 0.01, phi0: 0.2}
    permeability: {type: isotropic, k0: 0.01}
    fluid: {viscosity: 0.01, density: 1.0}
interfaces:
  - {name: punch, kind: contact, slave: porous_top, master: solid_bottom, fluid: drained_when_open}
boundary_conditions:
  - {surface: porous_bottom, type: dirichlet, components: [x, y]}
  - {surface: porous_sides, type: fluid_pressure, value: 0.0}
  - {surface: solid_top, type: dirichlet, components: [x, y], value: [0, "-0.2*(t < 1e-6 ? t/1e-6 : 1)"]}
time: {t_end: 2.0, dt: 0.2, dt_initial: 1.0e-6, theta: 1.0}
solver:
  newton: {rtol: 1.0e-9, atol: 1.0e-9, max_iterations: 30}
output: {vtu: false}
probes:
  - {name: force, type: contact_force}
  - {name: p_mid, type: pressure, point: [15, 5]}
