# 4C regression case tests/input_files/poro_3D_hex8_stat (one Hex8, statics, stationary fluid):
# the cube [-0.5, 0.5]^3 (here shifted to [0, 1]^3), coupled Neo-Hooke (4C CoupNeoHooke) E = 200,
# nu = 0.3; PoroLawNeoHooke kappa = 2, eta = 1, phi0 = 0.1; mu_f = 1e-4, K = 1e-6.
# Supports: u_z = 0 on z0, u_y = 0 on y0, u_x = 0 on x1. Fluid: p = 0 on x0 (4C: pressure
# Dirichlet on that face) and the fluid traction -5t on x1, which in this displacement-pressure
# formulation is the pressure p = 5t there. Ten steps of 0.01.
# 4C reference at t = 0.1, at the nodes whose u_x is free: its node 1 (-0.5, -0.5, 0.5), here
# (0, 0, 1): -5.014039939517143e-04, and its node 3 (-0.5, 0.5, -0.5), here (0, 1, 0):
# -5.014039939517109e-04 (tolerance 1e-8). 4C's pressures at nodes 5, 6 (0.4999990) are where
# this formulation prescribes p = 0.5, so they are not compared.
name: poro_hex8_4c
mesh:
  geo: ../../meshes/unit_box.geo
  parameters: {n: 1, hex: 1}
  order: 1
materials:
  - region: body
    tissue:
      - {type: neo_hooke_beta, E: 200.0, nu: 0.3}
perfusion:
  porosity: {type: neo_hooke, kappa: 2.0, eta: 1.0, phi0: 0.1}
  permeability: {type: isotropic, k0: 1.0e-6}
  fluid: {viscosity: 1.0e-4, density: 1.0e-3}
  stabilization: none
boundary_conditions:
  - {surface: z0, type: dirichlet, components: [z]}
  - {surface: y0, type: dirichlet, components: [y]}
  - {surface: x1, type: dirichlet, components: [x]}
  - {surface: x0, type: fluid_pressure, value: 0.0}
  - {surface: x1, type: fluid_pressure, value: 5.0, scale: [[0, 0], [1, 1]]}
time: {t_end: 0.1, dt: 0.01, theta: 0.66}
solver:
  newton: {rtol: 1.0e-12, atol: 1.0e-15}
output: {vtu: false}
probes:
  - {name: node1, type: displacement, point: [0, 0, 1]}
  - {name: node3, type: displacement, point: [0, 1, 0]}
