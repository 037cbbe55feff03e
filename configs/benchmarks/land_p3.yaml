# Land et al. 2015 (Proc. R. Soc. A 471:20150641), Problem 3: active contraction of a ventricle.
# Problem 2's truncated ellipsoid and fixed base; transversely isotropic Guccione (C = 2 kPa,
# bf = 8, bt = 2, bfs = 4), incompressible; fibers from the analytic rule, helix angle
# alpha = 90 - 180 t deg through the wall (+90 at the endocardium, -90 at the epicardium);
# active 2nd Piola-Kirchhoff stress Ta f0 (x) f0 with Ta = 60 kPa and 15 kPa on the
# endocardium, both ramped over the load steps. Converged (Simula-FEniCS): endo apex
# z = -12.347, epi apex z = -15.452 mm, cavity 1795.9 mm^3. The fiber field is singular on the
# long axis, so the mesh is refined at the apex (VERIFICATION.md).
name: land_p3
mesh:
  geo: ../../meshes/land_ellipsoid.geo
  parameters: {h: 2.0, h_apex: 0.5, r_apex: 2}   # refined to 0.5 mm within 2 mm of the apex
  order: 2
materials:
  - region: tissue
    tissue:
      - {type: guccione_isochoric, C: 2.0, bf: 8.0, bt: 2.0, bfs: 4.0}
      - {type: active_fiber_stress, T: 60.0, ramp: 1.0}
fibers: {rule: ellipsoid, alpha_endo: 90, alpha_epi: -90}
solid:
  formulation: mixed
boundary_conditions:
  - {surface: base, type: dirichlet}
  - {surface: endo, type: pressure, value: 15.0, scale: linear}
time: {t_end: 1.0, dt: 0.1}
solver:
  # Newton with the LU kept as GMRES's preconditioner of the new Jacobians (a fresh one after a
  # solve of more than 6 Krylov iterations): same result to 1e-6 mm, 40.6 s instead of 53.8 s with
  # modified Newton (jacobian_reuse 0.1: 45 LU) and 60.8 s with an LU per iteration; 9 LU
  # (tools/bench/newton_reuse.py --kept-lu, results/newton_strategies.md, 2026-12-23).
  newton: {rtol: 1.0e-9, atol: 1.0e-10, max_iterations: 20}
  # The kept factorisation by LDL^T (results/factorization.md, 2026-12-24), preconditioning GMRES
  # on the Jacobian's action by a difference of residuals: 10 Jacobians instead of 61, the same
  # result, 19.07 s instead of 21.18 s (tools/bench/newton_reuse.py --matrix-free,
  # results/matrix_free_newton.md, 2026-12-24).
  linear: {type: direct, refactor_after: 6, rtol: 1.0e-3, factorization: ldlt, operator: matrix_free}
output:
  directory: out/land_p3
  every: 10
probes:
  - {name: apex_endo, type: position, point: [0, 0, -17]}
  - {name: apex_epi, type: position, point: [0, 0, -20]}
  - {name: cavity, type: cavity_volume, surface: endo}
