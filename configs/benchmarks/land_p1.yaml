# Land et al. 2015 (Proc. R. Soc. A 471:20150641), Problem 1: deformation of a beam.
# Beam [0,10]x[0,1]x[0,1] mm, Guccione law with fibers along x, incompressible
# (Taylor–Hood Q2/Q1 on triquadratic hexahedra), face x = 0 clamped, follower pressure 0.004 kPa
# on the bottom face z = 0.
# Reported: the deformed position of (10, 0.5, 1); consensus z = 4.17 mm (4.15–4.19).
name: land_p1
mesh:
  geo: ../../meshes/land_beam.geo
  # N divisions along x, N/10 along y and z, kept as hexahedra: with order 2, Hex27. Ten of them
  # (611 dofs) give 4.1687, 0.03 % from 4.17, in 0.05 s; Taylor–Hood on Tet10 (hexahedra: 0, six
  # tetrahedra per box) needs N = 60 (64 336 dofs, 8.5 s) for 0.17 % (tools/bench/land.py, rows
  # q2q1 and mixed_q2 of results/land.csv, 2026-12-24 and earlier).
  parameters: {N: 10, hexahedra: 1}
  order: 2
materials:
  - region: tissue
    fibers: {f: [1, 0, 0], s: [0, 1, 0]}
    tissue:
      - {type: guccione_isochoric, C: 2.0, bf: 8.0, bt: 2.0, bfs: 4.0}
solid:
  formulation: mixed
  # 3 x 3 x 3 Gauss points, Hex27's default. (On Tet10 the 4-point rule, degree 2, gives the
  # 14-point rule's tip to 1e-4 mm at 1.5-2.4x less time: tools/bench/results/REPORT.md.)
  quadrature_degree: 5
boundary_conditions:
  - {surface: x0, type: dirichlet}
  - {surface: z0, type: pressure, value: 0.004, scale: linear}
# One load step, and the LU kept as GMRES's preconditioner of the new Jacobians (a fresh one after
# a solve of more than 6 Krylov iterations): on Tet10 N = 60 the same tip to 1e-10 mm, 8.5 s
# instead of 28.4 s (7 Newton iterations and 2 LU instead of 15 and 15; tools/bench/newton_reuse.py
# --kept-lu, results/newton_strategies.md, 2026-12-23: 4 steps with the kept LU 19.0 s, 1 step
# with an LU per iteration 15.9 s).
time: {t_end: 1.0, dt: 1.0}
solver:
  newton: {rtol: 1.0e-9, atol: 1.0e-12, max_iterations: 20}
  # The kept factorisation by LDL^T of the upper triangle: the follower pressure makes the Jacobian
  # unsymmetric, but GMRES works on the whole of it; on Tet10 N = 60 29 Krylov iterations instead
  # of 20, the same tip, 7.6 s instead of 8.7 s and 544 MB instead of 809 MB
  # (tools/bench/factorization.py, results/factorization.md, 2026-12-24).
  # GMRES on the Jacobian's action by a difference of residuals, preconditioned by the kept LDL^T
  # (assembled Jacobians only to be factorised): at N = 40 2 Jacobians instead of 7, the same tip,
  # 1.90 s instead of 2.37 s (tools/bench/newton_reuse.py --matrix-free,
  # results/matrix_free_newton.md, 2026-12-24).
  linear: {type: direct, refactor_after: 6, rtol: 1.0e-3, factorization: ldlt, operator: matrix_free}
output:
  directory: out/land_p1
  every: 8
probes:
  - {name: tip, type: position, point: [10, 0.5, 1]}
  - {name: support, type: reaction_force, surface: x0}
