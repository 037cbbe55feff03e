# Land et al. 2015 (Proc. R. Soc. A 471:20150641), Problem 2: inflation of a ventricle.
# Truncated ellipsoid (endo r_s = 7, r_l = 17; epi r_s = 10, r_l = 20; base z = 5 mm), base
# fixed, isotropic Guccione (C = 10 kPa, bf = bt = bfs = 1), incompressible, 10 kPa on the
# endocardium. Reported: apex positions; converged endo z = -26.612, epi z = -28.279 mm.
name: land_p2
mesh:
  geo: ../../meshes/land_ellipsoid.geo
  parameters: {h: 1.4}      # element size (mm); curved quadratic boundary
  order: 2
materials:
  - region: tissue
    tissue:
      - {type: guccione_isochoric, C: 10.0, bf: 1.0, bt: 1.0, bfs: 1.0}
solid:
  formulation: mixed
boundary_conditions:
  - {surface: base, type: dirichlet}
  - {surface: endo, type: pressure, value: 10.0, scale: linear}
time: {t_end: 1.0, dt: 0.1}
solver:
  newton: {rtol: 1.0e-9, atol: 1.0e-10, max_iterations: 20}
  # Newton-Krylov: GMRES (rtol 1e-2) on the Jacobian's action by a difference of residuals,
  # preconditioned by a kept LDL^T (the Jacobian is symmetric: the pressure's surface has its rim
  # held), assembled and factorised anew after a solve of more than 3 Krylov iterations: 9
  # factorisations instead of the 20 of modified Newton (jacobian_reuse 0.3, 24.09 s), the same
  # result, 17.28 s (tools/bench/newton_reuse.py --matrix-free, results/matrix_free_newton.md,
  # 2026-12-24; modified Newton against Newton proper: results/newton_reuse.md; LDL^T against LU:
  # results/factorization.md).
  linear: {type: direct, refactor_after: 3, rtol: 1.0e-2, factorization: ldlt, operator: matrix_free}
output:
  directory: out/land_p2
  every: 10
probes:
  - {name: apex_endo, type: position, point: [0, 0, -17]}
  - {name: apex_epi, type: position, point: [0, 0, -20]}
  - {name: cavity, type: cavity_volume, surface: endo}
