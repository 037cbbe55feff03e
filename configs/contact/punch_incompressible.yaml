# The undrained limit of configs/contact/poroelastic_punch.yaml: the same punch and layer, the
# layer incompressible with the skeleton's shear modulus (mu = E / 2(1 + nu) = 769.23 kPa; the
# mixed formulation), indented 0.2 mm.
name: punch_incompressible
mesh:
  geo: ../../meshes/contact_blocks.geo
  parameters: {W: 30, H: 10, S: 10, nx: 60, ny: 20, ns: 12}
materials:
  - region: porous
    tissue: [{type: neo_hooke_isochoric, mu: 769.2307692307692}]
  - region: solid
    tissue: [{type: neo_hooke_isochoric, mu: 76923.07692307692}]
solid: {formulation: mixed}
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
