# The contact patch test (issue 20), 2D plane strain: an elastic square (edge 10, 5 x 5 Quad4)
# pressed by a uniform pressure q = 4 kPa onto an elastic square of the same Neo-Hooke law
# (8 x 8 Quad4): their nodes on the contact surface y = 10 do not match. The left sides are
# symmetry lines (u_x = 0), the lower bottom slides (u_y = 0), the right sides are free; frictionless
# contact (dual mortar, semi-smooth Newton) is all that holds the upper square. Exact: both
# squares in the same homogeneous state, Cauchy sigma_yy = -q, so the contact pressure is q at
# every slave node and the gap zero (tests/verification/contact_patch.py checks them).
name: contact_patch_test
mesh:
  geo: ../../meshes/stacked_squares.geo
  parameters: {L: 10, nl: 8, nu: 5, quad: 1}
materials:
  - region: lower
    tissue: [{type: neo_hooke_beta, E: 2500, nu: 0.3}]
  - region: upper
    tissue: [{type: neo_hooke_beta, E: 2500, nu: 0.3}]
interfaces:
  - {name: press, kind: contact, slave: lower_top, master: upper_bottom}
boundary_conditions:
  - {surface: lower_bottom, type: dirichlet, components: [y]}
  - {surface: lower_left, type: dirichlet, components: [x]}
  - {surface: upper_left, type: dirichlet, components: [x]}
  - {surface: upper_top, type: pressure, value: 4.0, scale: [[0, 0], [1, 1]]}
time: {t_end: 1.0, dt: 0.25, theta: 1.0}
solver:
  newton: {rtol: 1.0e-12, atol: 1.0e-11}
output: {every: 1, fields: [displacement, cauchy_stress, region, contact]}
probes:
  - {name: top_y, type: displacement, point: [5, 20]}
  - {name: force, type: contact_force}
  - {name: area, type: contact_area}
