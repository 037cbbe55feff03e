# The biventricle beating in a closed-loop circulation: the porous heart's geometry, fibers and
# activation law (configs/heart_no_perfusion.yaml; the seed's curve repeated every heartbeat,
# T_HB = 0.8 s) with the two ventricles coupled monolithically to the lumped circulation of
# Regazzoni et al. 2022 (atria, systemic and pulmonary arteries and veins, four valves;
# models/circulation/closed_loop_regazzoni.cpp). The cavity pressures are unknowns of the
# mechanics' Newton (coupling/circulation_problem.hpp). The heart is first filled to end-diastolic
# pressures over 0.1 s (preload; the seed's activation starts at about 0.14 s), then beats three
# times, periodic from the first beat (below); tools/plot_pv.py draws the loops,
# tools/bench/heart_circulation.py runs it and its variants.
# Tissue: softer than the seed's (Mooney-Rivlin c1 = 10 kPa instead of 4000, peak active stress
# sigma0 = 100 kPa instead of 400), incompressible (P1-P1 mixed, no penalty): the seed's tissue
# ejects 0.6 of 41 mL per beat against this circulation (docs/circulation.md).
# h = 4 mm is the quick heart (~7k Tet4); h = 1.6 the seed's resolution.
name: heart_circulation
mesh:
  geo: ../meshes/biventricle.geo
  parameters: {h: 4.0}
  order: 1
materials:
  - region: [myocardium, septum]
    density: 1.0e-6
    activation: {type: seed_active_stress, sigma0: 100.0, u_max: 5.0, u_min: -30.0, period: 0.8}
    tissue:
      - {type: mooney_rivlin_isochoric, c1: 10.0, c2: 0.0}
      - {type: viscous, eta: 0.035}
      - {type: active_fiber_stress}
fibers: {dti: ../meshes/generated/heart_dti_tensor.nii.gz, fa: ../meshes/generated/heart_dti_FA.nii.gz, fa_min: 0.1}
solid:
  formulation: mixed   # incompressible: P1-P1 with the Dohrmann-Bochev projection on Tet4
  dynamics: inertia
boundary_conditions:
  - {surface: epi, type: spring, stiffness: 1.0}
# The 0D states start where this heart's loop is periodic: at the start of the last of 32 beats
# from Regazzoni et al.'s rest state (preload to 1.0 / 0.5 kPa), where the beat-to-beat changes
# had fallen to 0.05 % (end-diastolic volumes) and 0.1 % (stroke volumes)
# (tools/bench/heart_circulation.py, default_start; its states in
# tools/bench/results/heart_circulation_periodic_state.csv). The preload fills the ventricles to
# that beat's pressures; the flows start at zero.
circulation:
  model:
    type: closed_loop_regazzoni
    T_HB: 0.8
    p_lv0: 3.49853
    p_rv0: 3.37808
    V_la0: 200893.0
    V_ra0: 241435.0
    p_ar_sys0: 5.58351
    p_ven_sys0: 3.51515
    p_ar_pul0: 3.75964
    p_ven_pul0: 3.25759
  cavities:
    lv: {surface: lv_endo}    # closed by the flat lid of the base (its rim's plane)
    rv: {surface: rv_endo}
  preload: {duration: 0.1, pressures: {lv: 3.49853, rv: 3.37808}}   # kPa: 26.2 and 25.3 mmHg
time: {t_end: 2.4, dt: 0.001, theta: 1.0}
solver:
  newton: {rtol: 1.0e-6, atol: 1.0e-8, max_iterations: 20, jacobian_reuse: 0.1}
  linear: {type: direct}
output:
  directory: out/heart_circulation
  every: 20
  compression: lz4
  fields: [displacement, fibers, J, active_tension]
probes:
  - {name: p_lv, type: circulation_state, state: p_lv}
  - {name: p_rv, type: circulation_state, state: p_rv}
  - {name: V_lv, type: cavity_volume, surface: lv_endo}
  - {name: V_rv, type: cavity_volume, surface: rv_endo}
  - {name: p_ar_sys, type: circulation_state, state: p_ar_sys}
  - {name: p_ar_pul, type: circulation_state, state: p_ar_pul}
  - {name: V_la, type: circulation_state, state: V_la}
  - {name: V_ra, type: circulation_state, state: V_ra}
  - {name: p_ven_sys, type: circulation_state, state: p_ven_sys}
  - {name: p_ven_pul, type: circulation_state, state: p_ven_pul}
  - {name: blood, type: blood_volume}
  - {name: sigma_a, type: active_tension, region: myocardium}
