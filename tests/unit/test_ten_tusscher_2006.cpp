// Single-cell checks of the ten Tusscher–Panfilov 2006 model (models/activation/ten_tusscher_2006.cpp),
// paced at 1 Hz with a 52 uA/uF, 1 ms stimulus (the CellML reference protocol) and integrated by
// CellIntegrator's forward Euler at dt = 1 us.
//
// Why 1 us: at rest tau_m = alpha_m beta_m is about 0.9 us, so forward Euler is unstable above
// dt ~ 1.8 us (Chaste's TestIonicModels notes the same for TT06: "with Forward Euler, this must be as
// small as 0.001" ms). Tissue runs need Rush–Larsen for the gates.
//
// Reference traces: Myokit's TT06 (myokit/models c/tentusscher-2006.mmt, from the CellML version on
// the Physiome repository) run by CVODE in the Myokit paper's examples (Clerx et al., Prog Biophys
// Mol Biol 120:100, 2016; repository myokit/pbmb-2016, example-2-transmural-differences.ipynb):
// 50 beats at 1 Hz from the CellML epicardial state, then one logged beat with the stimulus at
// t = 10 ms, saved as ttp-2006-{Epicardial,Endocardial,Mid-myocardial}.csv (commit 39e65f79). Their
// time, V and Ca_i columns are tests/data/ten_tusscher_2006/myokit_{epi,endo,mid}.csv (445-564 rows
// at CVODE's own output times over 0-500 ms); the initial states below are their first rows.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "builtin_registries.hpp"
#include "ode/cell_integrators.hpp"

using namespace poroheart;
using poroheart::testing::builtin;

namespace {

constexpr double kDtMs = 0.001;
constexpr double kStimAmplitude = 52.0;  // uA/uF, > 0 depolarises

struct Beat {
  double v_rest = 0.0;   // at the stimulus onset (mV)
  double v_peak = -1e9;  // (mV)
  double apd90 = 0.0;    // stimulus onset to 90 % repolarisation (ms)
  double notch = 0.0;    // peak minus the minimum in the 50 ms after the peak (mV)
  double dome = 0.0;     // rise of V after that minimum, within 150 ms (mV): the spike-and-dome
  double ca_peak = 0.0;  // (uM)
  std::vector<double> v_at;   // V at the probe times (mV)
  std::vector<double> ca_at;  // Ca_i at the probe times (uM)
};

// Integrates from y at t = 0 to t_end_ms with stimuli [k 1000 + stim_ms, + 1 ms); measures the beat
// that starts at the last stimulus before t_end_ms and V at the probe times (linear in each step).
Beat run(const ActivationModel& m, std::vector<double>& y, double stim_ms, double t_end_ms,
         const std::vector<double>& probes = {}) {
  CellIntegrator integrator(m, {CellMethod::ForwardEuler});
  const long steps = std::lround(t_end_ms / kDtMs);
  const double last_stim = stim_ms + 1000.0 * std::floor((t_end_ms - stim_ms - 1e-6) / 1000.0);
  Beat b;
  std::vector<double> t_beat, v_beat;
  std::size_t ip = 0;
  for (long i = 0; i < steps; ++i) {
    const double t0 = i * kDtMs, t1 = t0 + kDtMs;
    const double phase = std::fmod(t0 - stim_ms + 1000.0, 1000.0);
    ActivationInputs in;
    in.I_stim = (t0 >= stim_ms - 1e-9 && phase < 1.0 - 1e-9) ? kStimAmplitude : 0.0;
    if (std::abs(t0 - last_stim) < 0.5 * kDtMs) b.v_rest = y[0];
    const double v0 = y[0], ca0 = m.outputs(y, in).Ca_i;
    integrator.step(1e-3 * t0, 1e-3 * kDtMs, in, y);
    const double ca1 = m.outputs(y, in).Ca_i;
    while (ip < probes.size() && probes[ip] <= t1 + 1e-12) {
      const double s = (probes[ip] - t0) / kDtMs;
      b.v_at.push_back(v0 + (y[0] - v0) * s);
      b.ca_at.push_back(ca0 + (ca1 - ca0) * s);
      ++ip;
    }
    if (t1 > last_stim) {
      t_beat.push_back(t1);
      v_beat.push_back(y[0]);
      b.ca_peak = std::max(b.ca_peak, m.outputs(y, in).Ca_i);
    }
  }
  std::size_t ipk = 0;
  for (std::size_t i = 0; i < v_beat.size(); ++i)
    if (v_beat[i] > v_beat[ipk]) ipk = i;
  b.v_peak = v_beat[ipk];
  const double v90 = b.v_peak - 0.9 * (b.v_peak - b.v_rest);
  for (std::size_t i = ipk + 1; i < v_beat.size(); ++i)
    if (v_beat[i] < v90) {
      const double s = (v_beat[i - 1] - v90) / (v_beat[i - 1] - v_beat[i]);
      b.apd90 = t_beat[i - 1] + s * kDtMs - last_stim;
      break;
    }
  const std::size_t n50 = static_cast<std::size_t>(50.0 / kDtMs), n150 = static_cast<std::size_t>(150.0 / kDtMs);
  std::size_t inotch = ipk;
  for (std::size_t i = ipk; i < std::min(v_beat.size(), ipk + n50); ++i)
    if (v_beat[i] < v_beat[inotch]) inotch = i;
  double v_after = v_beat[inotch];
  for (std::size_t i = inotch; i < std::min(v_beat.size(), inotch + n150); ++i) v_after = std::max(v_after, v_beat[i]);
  b.notch = b.v_peak - v_beat[inotch];
  b.dome = v_after - v_beat[inotch];
  return b;
}

// A logged Myokit beat: t (ms), V (mV), Ca_i (converted from mM to uM).
struct Trace {
  std::vector<double> t, v, ca;
};

Trace read_myokit_trace(const std::string& variant) {
  const std::string path = std::string(PORO_SOURCE_DIR) + "/tests/data/ten_tusscher_2006/myokit_" + variant + ".csv";
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  Trace tr;
  std::string line;
  std::getline(in, line);  // header: t_ms,V_mV,Ca_i_mM
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string t, v, ca;
    std::getline(row, t, ',');
    std::getline(row, v, ',');
    std::getline(row, ca, ',');
    tr.t.push_back(std::stod(t));
    tr.v.push_back(std::stod(v));
    tr.ca.push_back(1000.0 * std::stod(ca));
  }
  return tr;
}

// The reference's APD90 from its logged rows: V at the stimulus onset as rest, the largest logged
// V as peak, the 90 % crossing interpolated between rows.
double trace_apd90(const Trace& tr, double stim_ms) {
  std::size_t i0 = 0, ipk = 0;
  while (tr.t[i0] < stim_ms) ++i0;
  for (std::size_t i = 0; i < tr.v.size(); ++i)
    if (tr.v[i] > tr.v[ipk]) ipk = i;
  const double v90 = tr.v[ipk] - 0.9 * (tr.v[ipk] - tr.v[i0]);
  for (std::size_t i = ipk + 1; i < tr.v.size(); ++i)
    if (tr.v[i] < v90) {
      const double s = (tr.v[i - 1] - v90) / (tr.v[i - 1] - tr.v[i]);
      return tr.t[i - 1] + s * (tr.t[i] - tr.t[i - 1]) - stim_ms;
    }
  return NAN;
}

double rms(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / a.size());
}

std::vector<double> initial_state(const ActivationModel& m) {
  std::vector<double> y;
  for (const auto& s : m.states()) y.push_back(s.initial);
  return y;
}

}  // namespace

// The contract: V is state 0 (mV); outputs give V and Ca_i in uM; an ionic model has no tension;
// I_stim > 0 depolarises with dV/dt = -I_ion + I_stim (mV/ms), i.e. +1000 I_stim per second.
TEST(TenTusscher2006, InterfaceUnitsAndStimulusSign) {
  for (const char* name : {"ten_tusscher_2006_epi", "ten_tusscher_2006_endo", "ten_tusscher_2006_mid"}) {
    SCOPED_TRACE(name);
    const auto m = builtin().activation.create_default(name);
    const auto states = m->states();
    ASSERT_EQ(states.size(), 19u);
    EXPECT_EQ(m->membrane_potential(), 0);
    EXPECT_EQ(states[0].name, "V");
    EXPECT_EQ(states[0].unit, "mV");
    const std::vector<double> y = initial_state(*m);
    EXPECT_EQ(m->tension(0.0, y), 0.0);
    const ActivationInputs out = m->outputs(y, {});
    EXPECT_EQ(out.Vm, y[0]);
    EXPECT_NEAR(out.Ca_i, 1000.0 * y[1], 1e-12);
    std::vector<double> f0(19), f1(19);
    m->rhs(0.0, y, {}, f0);
    m->rhs(0.0, y, {0.0, 0.0, kStimAmplitude}, f1);
    EXPECT_NEAR(f1[0] - f0[0], 1000.0 * kStimAmplitude, 1e-9 * std::abs(f1[0]));
  }
}

// gates() gives y_inf and tau (s) of exactly the states marked as gates, consistent with rhs:
// dy/dt = (y_inf - y)/tau; the other entries are left alone.
TEST(TenTusscher2006, GatesAgreeWithRhs) {
  for (const char* name : {"ten_tusscher_2006_epi", "ten_tusscher_2006_endo"}) {
    SCOPED_TRACE(name);
    const auto m = builtin().activation.create_default(name);
    const auto states = m->states();
    for (double V : {-90.0, -60.0, -40.5, -39.5, 0.0, 15.0, 30.0}) {
      std::vector<double> y = initial_state(*m), f(19), y_inf(19, NAN), tau(19, NAN);
      y[0] = V;
      y[3] = 0.01;  // Ca_ss raised, as in systole
      m->rhs(0.0, y, {}, f);
      ASSERT_TRUE(m->gates(0.0, y, {}, y_inf, tau));
      for (std::size_t i = 0; i < states.size(); ++i) {
        if (!states[i].gate) {
          EXPECT_TRUE(std::isnan(y_inf[i]) && std::isnan(tau[i])) << states[i].name;
          continue;
        }
        ASSERT_GT(tau[i], 0.0) << states[i].name;
        EXPECT_NEAR(f[i], (y_inf[i] - y[i]) / tau[i], 1e-12 * (1.0 + std::abs(f[i]))) << states[i].name;
      }
    }
    std::size_t n_gates = 0;
    for (const auto& s : states) n_gates += s.gate;
    EXPECT_EQ(n_gates, 13u);  // m h j Xr1 Xr2 Xs r s d f f2 fCass R_bar
  }
}

// One beat from Myokit's 50-beat 1 Hz state against its CVODE trace over the whole beat (see the
// file comment): V and Ca_i at every logged time from the stimulus (t = 10 ms) to 500 ms, 437-560
// rows per variant, with ours interpolated linearly within its 1 us steps. Forward Euler at 1 us is
// converged here (halving dt moves V by < 0.02 mV), so what is left is the reference's accuracy:
// CVODE at Myokit's default tolerances (rel 1e-4) drifts by ~1e-4 of the 300-400 ms action
// potential, i.e. 0.03-0.1 ms, up to ~0.2 mV where V falls at 2.3 mV/ms and ~0.6 mV on the upstroke
// (300 mV/ms, one CVODE step of a few us). Measured: V RMS 0.078 / 0.140 / 0.120 mV (epi, endo,
// mid), largest 0.48 / 0.59 / 0.59 mV; Ca_i RMS 2.3e-4 / 2.8e-4 / 1.6e-4 of its peak; APD90
// 304.167 / 304.483 / 401.753 ms against the trace's 304.162 / 304.548 / 401.784 ms.
TEST(TenTusscher2006, OneBeatMatchesMyokitReferenceTraces) {
  struct Case {
    const char* name;
    const char* file;
    std::vector<double> y0;
  };
  const std::vector<Case> cases = {
      {"ten_tusscher_2006_epi", "epi",
       {-85.4691382769975, 0.00010288927672117748, 3.4313513530735005, 0.00021239620321026112, 9.25226499916683,
        136.2834360742156, 0.0016304520536081165, 0.7514043831759135, 0.7510035758154476, 0.00020497021159936803,
        0.4736605166150857, 0.003214694803985889, 2.3222895529936808e-08, 0.9999979417601945, 3.2663705047509486e-05,
        0.9757554654345898, 0.9994013789653052, 0.9999710319089822, 0.9887475377497944}},
      {"ten_tusscher_2006_endo", "endo",  // (the row at t = 0.0017 ms)
       {-85.51247509877898, 0.00010079900120312765, 3.3259010350323712, 0.00021053461726917825, 8.98266647217215,
        136.57075850202278, 0.0016151698858566164, 0.7525698247767371, 0.7521745945157868, 0.0002038443791714694,
        0.4741107159140539, 0.0032066682363723923, 2.305575630808175e-08, 0.6351350835357249, 3.247551609050403e-05,
        0.9757968261279154, 0.9994008130558916, 0.9999702909120232, 0.9886869676651269}},
      {"ten_tusscher_2006_mid", "mid",  // (the row at t = 0.0042 ms)
       {-85.3118326900839, 0.00011533860505103788, 4.1185536657798885, 0.00023363904885297587, 9.196479693815048,
        136.22693199016905, 0.0016859372083838273, 0.7471304730846906, 0.7462276042241589, 0.00021416001126167754,
        0.4720264181352944, 0.003354563443626118, 2.3840472817941007e-08, 0.9999978758116989, 3.33560832159468e-05,
        0.9573532187417377, 0.9991386916408768, 0.9999580903029667, 0.9868936550313417}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const Trace ref = read_myokit_trace(c.file);
    std::vector<double> t, v_ref, ca_ref;  // the logged rows from the stimulus on
    for (std::size_t i = 0; i < ref.t.size(); ++i)
      if (ref.t[i] >= 10.0) {
        t.push_back(ref.t[i]);
        v_ref.push_back(ref.v[i]);
        ca_ref.push_back(ref.ca[i]);
      }
    ASSERT_GE(t.size(), 200u);
    const auto m = builtin().activation.create_default(c.name);
    std::vector<double> y = c.y0;
    const Beat b = run(*m, y, 10.0, t.back() + 1e-3, t);
    ASSERT_EQ(b.v_at.size(), t.size());
    double v_max = 0.0, ca_top = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      v_max = std::max(v_max, std::abs(b.v_at[i] - v_ref[i]));
      ca_top = std::max(ca_top, ca_ref[i]);
    }
    EXPECT_LT(rms(b.v_at, v_ref), 0.25);
    EXPECT_LT(v_max, 1.0);
    EXPECT_LT(rms(b.ca_at, ca_ref), 1e-3 * ca_top);
    EXPECT_NEAR(b.apd90, trace_apd90(ref, 10.0), 1.0);
  }
}

// Paced from each variant's published (CellML) 1 Hz state: the second beat is already within ~1 ms
// of the later ones (the slow drift is Na_i's). Resting potential: -85.2 to -86.7 mV in the CellML
// states, -85.3 to -85.5 mV after Myokit's 50 beats. The transmural differences of the 2006 paper
// (and its 2004 predecessor): the M cell, with a quarter of the epicardial g_Ks, has the longest
// APD (Myokit's traces: M 90 % repolarised ~100 ms after epi and endo); the epicardial and M cells,
// with the large I_to, have a deep notch and a spike-and-dome, the endocardial cell (g_to / 4,
// slow s recovery) a small notch and hardly a dome. Measured here: APD90 epi 309, endo 300,
// M 392 ms; notch 22.8 / 15.6 / 22.7 mV; dome 9.9 / 2.5 / 10.8 mV.
TEST(TenTusscher2006, ThreeCellTypesAt1Hz) {
  Beat epi, endo, mid;
  for (auto [name, beat] : {std::pair{"ten_tusscher_2006_epi", &epi}, std::pair{"ten_tusscher_2006_endo", &endo},
                            std::pair{"ten_tusscher_2006_mid", &mid}}) {
    SCOPED_TRACE(name);
    const auto m = builtin().activation.create_default(name);
    std::vector<double> y = initial_state(*m);
    *beat = run(*m, y, 0.0, 2000.0);
    EXPECT_GT(beat->v_rest, -87.0);
    EXPECT_LT(beat->v_rest, -85.0);
    EXPECT_GT(beat->v_peak, 30.0);  // overshoot (38 mV in the reference trace)
    EXPECT_LT(beat->v_peak, 45.0);
    EXPECT_GT(beat->ca_peak, 0.5);  // a calcium transient (uM)
    EXPECT_GT(beat->apd90, 250.0);
    EXPECT_LT(beat->apd90, 450.0);
  }
  EXPECT_GT(mid.apd90, epi.apd90 + 60.0);
  EXPECT_GT(mid.apd90, endo.apd90 + 60.0);
  EXPECT_GT(epi.notch, endo.notch + 5.0);
  EXPECT_GT(mid.notch, endo.notch + 5.0);
  EXPECT_GT(epi.dome, 2.0 * endo.dome);
  EXPECT_GT(mid.dome, 2.0 * endo.dome);
}

