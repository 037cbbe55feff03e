# The seed's mesh-tying patch test in 3D (as patch_test_3d.yaml) with each body from its own mesh:
# two blocks of meshes/box.geo (8^3 and 5^3 Hex8), their names prefixed lower_ and upper_, merged
# into one scene that shares no nodes between them. The same exact solution: total stress
# sigma_zz = -4, p = 1, u piecewise linear (tests/verification/mesh_tying_patch.py checks them).
name: patch_test_3d_two_meshes
mesh:
  - {geo: ../../meshes/box.geo, parameters: {L: 10, z0: 0, n: 8, hex: 1}, prefix: lower_}
  - {geo: ../../meshes/box.geo, parameters: {L: 10, z0: 10, n: 5, hex: 1}, prefix: upper_}
materials:
  - region: lower_body
    tissue: [{type: neo_hooke_beta, E: 2500, nu: 0.3}]
  - region: upper_body
    tissue: [{type: neo_hooke_beta, E: 2500, nu: 0.3}]
perfusion:
  - regions: [lower_body]
    porosity: {type: neo_hooke, kappa: 500, eta: 0, phi0: 0.5}
    permeability: {type: isotropic, k0: 0.01}
    fluid: {viscosity: 0.1}
interfaces:
  - {name: glue, kind: tie, slave: lower_top, master: upper_bottom}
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
time: {t_end: 4.0e6, dt: 1.0e6, theta: 1.0}
solver:
  newton: {rtol: 1.0e-13, atol: 1.0e-12}
output: {every: 4, fields: [displacement, pressure, cauchy_stress, region, interface_traction]}
probes:
  - {name: top_z, type: displacement, point: [5, 5, 20]}
  - {name: p_centre, type: pressure, point: [5, 5, 5]}
