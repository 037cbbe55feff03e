# The seed's two porous media (§5.1.3.2): flow through a porous body (Neo-Hooke, E = 2500,
# nu = 0.3, phi0 = 0.2) that encloses an inclined porous inclusion (St. Venant-Kirchhoff,
# E = 5000, nu = 0.2, phi0 = 0.6), both with the porosity law kappa = 500, eta = 0, Darcy flow
# mu_f = 0.1, K = 0.01, about 2800 Quad4 (the two meshed on their own, non-matching on the
# inclusion's boundary, tied by dual mortar with the pore pressure continuous). The text gives no
# dimensions: a 10 x 20 mm body and a 3 x 8 mm inclusion at 30 deg (meshes/porous_inclusion.geo).
# The top takes in fluid at 2.5 (1 - cos(0.5 pi t)) mm/s for t < 2, 5 after; the sides are
# impermeable and held in their normal direction; the bottom is fixed and drained (p = 0). Quasi-
# static (the seed's solid densities 3 and 2 would only enter with inertia).
# theta = 0.66, dt = 0.05, to t = 5. The probes flux_out_inclusion and flux_into_inclusion are the
# normal Darcy flux through the interface from each side's own velocity (their sum -> 0 with h).
name: two_porous_media
mesh:
  geo: ../../meshes/porous_inclusion.geo
materials:
  - region: outer
    tissue: [{type: neo_hooke_beta, E: 2500, nu: 0.3}]
  - region: inclusion
    # mu = E / (2 (1 + nu)), lambda = E nu / ((1 + nu)(1 - 2 nu)) of E = 5000, nu = 0.2
    tissue: [{type: saint_venant_kirchhoff, mu: 2083.3333333333335, lambda: 1388.888888888889}]
perfusion:
  - regions: [outer]
    porosity: {type: neo_hooke, kappa: 500, eta: 0, phi0: 0.2}
    permeability: {type: isotropic, k0: 0.01}
    fluid: {viscosity: 0.1, density: 1.0}
  - regions: [inclusion]
    porosity: {type: neo_hooke, kappa: 500, eta: 0, phi0: 0.6}
    permeability: {type: isotropic, k0: 0.01}
    fluid: {viscosity: 0.1, density: 1.0}
interfaces:
  - {name: inclusion, kind: tie, slave: inclusion_boundary, master: hole}
boundary_conditions:
  - {surface: bottom, type: dirichlet, components: [x, y]}
  - {surface: bottom, type: fluid_pressure, value: 0.0}
  - {surface: sides, type: dirichlet, components: [x]}
  - {surface: top, type: fluid_inflow, value: 5.0, scale: {cosine_ramp: 2.0}}
time: {t_end: 5.0, dt: 0.05, theta: 0.66}
solver:
  newton: {rtol: 1.0e-10, atol: 1.0e-12}
output: {every: 10, fields: [displacement, pressure, porosity, darcy_flux, region, interface_traction]}
probes:
  - {name: p_top, type: pressure, point: [5, 20]}
  - {name: p_centre, type: pressure, point: [5, 10]}
  - {name: flux_out_inclusion, type: darcy_outflow, surface: inclusion_boundary}
  - {name: flux_into_inclusion, type: darcy_outflow, surface: hole}
  - {name: outflow_bottom, type: darcy_outflow, surface: bottom}
  - {name: fluid_mass, type: fluid_mass}
