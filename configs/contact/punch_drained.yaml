# The drained limit of configs/contact/poroelastic_punch.yaml: the same punch and layer without
# perfusion, the layer the skeleton alone (Neo-Hooke E = 2000 kPa, nu = 0.3), indented 0.2 mm.
name: punch_drained
mesh:
  geo: ../../meshes/contact_blocks.geo
  parameters: {W: 30, H: 10, S: 10, nx: 60, ny: 20, ns: 12}
materials:
  - region: porous
    tissue: [{type: neo_hooke_beta, E: 2000, nu: 0.3}]
  - region: solid
    tissue: [{type: neo_hooke_beta, E: 2.0e5, nu: 0.3}]
interfaces:
  - {name: punch, kind: contact, slave: porous_top, master: solid_bottom}
boundary_conditions:
  - {surface: porous_bottom, type: dirichlet, components: [x, y]}
  - {surface: solid_top, type: dirichlet, components: [x, y], value: [0, "-0.2*t"]}
time: {t_end: 1.0, dt: 0.25}
solver:
  newton: {rtol: 1.0e-9, atol: 1.0e-9, max_iterations: 30}
output: {vtu: false}
probes:
  - {name: force, type: contact_force}
