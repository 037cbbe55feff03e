# The seed's contact of a porous medium and an impervious solid (§5.1.3.3), 2D plane strain: a
# solid Neo-Hooke block (edge 10, rho_s = 0.5, E = 2000 kPa, nu = 0.3) is pressed onto a porous
# block (width 30, height 10, the same skeleton law; porosity law kappa = 50, eta = 0.01; Darcy
# rho_f = 1, mu_f = 0.01, K = 0.01), then slid along it. The porous block is fixed at its bottom;
# its bottom and top are impervious (the contact surface too: the seed's simplification), its
# sides drained (p = 0). 1344 Quad4 (60 x 20 porous, 12 x 12 solid; h 0.5 and 0.83).
# The loading path (the seed gives none; chosen here): the solid's top is pushed down by 0.5 mm
# over 1 s, held 1 s, then moved 8 mm to the right over 4 s at that depth. Quasi-static.
# The seed gives no initial porosity: phi0 = 0.2.
name: seed_porous_solid
mesh:
  geo: ../../meshes/contact_blocks.geo
  parameters: {W: 30, H: 10, S: 10, nx: 60, ny: 20, ns: 12}
materials:
  - region: porous
    tissue: [{type: neo_hooke_beta, E: 2000, nu: 0.3}]
  - region: solid
    density: 0.5
    tissue: [{type: neo_hooke_beta, E: 2000, nu: 0.3}]
perfusion:
  - regions: [porous]
    porosity: {type: neo_hooke, kappa: 50, eta: 0.01, phi0: 0.2}
    permeability: {type: isotropic, k0: 0.01}
    fluid: {viscosity: 0.01, density: 1.0}
interfaces:
  - {name: slide, kind: contact, slave: solid_bottom, master: porous_top}
boundary_conditions:
  - {surface: porous_bottom, type: dirichlet, components: [x, y]}
  - {surface: porous_sides, type: fluid_pressure, value: 0.0}
  - surface: solid_top
    type: dirichlet
    components: [x, y]
    value: ["t < 2 ? 0 : 2*(t - 2)", "-0.5*(t < 1 ? t : 1)"]
time: {t_end: 6.0, dt: 0.05, theta: 1.0}
solver:
  newton: {rtol: 1.0e-9, atol: 1.0e-9, max_iterations: 30}
output: {every: 4, fields: [displacement, pressure, cauchy_stress, darcy_flux, region, contact]}
probes:
  - {name: force, type: contact_force}
  - {name: area, type: contact_area}
  - {name: p_under, type: pressure, point: [15, 8]}
  - {name: p_ahead, type: pressure, point: [25, 8]}
