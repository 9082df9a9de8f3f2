#include "claims.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <tuple>

#include "puma560/output/number_format.hpp"

namespace puma::claims {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// A measured value with its unit: 3 significant digits, never "-0".
std::string fmt(double v, const char* unit = "") {
  return significant(without_negative_zero(v), 3) + (*unit ? std::string(" ") + unit : "");
}

// Times and parameter values: enough digits to tell 3 s from 3.0012 s, 2000 from 2e+03.
std::string fmt_t(double v, const char* unit = "") {
  return significant(without_negative_zero(v), 6) + (*unit ? std::string(" ") + unit : "");
}

std::string fmt_ratio(double r) { return "x" + significant(r, 3); }

double force_error(const ExperimentRow& r) {
  return std::abs(r.measured_force_N - r.desired_force_N);
}

double tangential_error(const ExperimentRow& r) {
  return std::max(std::abs(r.e_compliance_m.x()), std::abs(r.e_compliance_m.y()));
}

double rotation_deg(const ExperimentRow& r) { return r.e_base_rot_rad.norm() * kRadToDeg; }

// The environment events of a scenario, in time order: disturbance edges and stiffness steps.
// Only the event's own fields (kind, description, t_s, before, after) are filled: the response
// to it is measured by add_event_responses.
std::vector<EventResponse> environment_events(const Scenario& s) {
  std::vector<EventResponse> out;
  auto add = [&out](double t_s, std::string kind, std::string description, double before,
                    double after) {
    out.push_back({.kind = std::move(kind),
                   .description = std::move(description),
                   .t_s = t_s,
                   .before = before,
                   .after = after});
  };
  const SquarePulse& p = s.environment.disturbance;
  if (p.amplitude_N != 0 && p.duration_s > 0) {
    add(p.start_s, "disturbance on", "f^p 0 -> " + fmt_t(p.amplitude_N, "N"), 0.0, p.amplitude_N);
    add(p.start_s + p.duration_s, "disturbance off", "f^p " + fmt_t(p.amplitude_N, "N") + " -> 0",
        p.amplitude_N, 0.0);
  }
  double k = s.environment.stiffness.initial_N_m;
  for (const StiffnessSchedule::Step& st : s.environment.stiffness.steps) {
    add(st.time_s, "stiffness step", "k_e " + fmt_t(k) + " -> " + fmt_t(st.stiffness_N_m, "N/m"), k,
        st.stiffness_N_m);
    k = st.stiffness_N_m;
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const EventResponse& a, const EventResponse& b) { return a.t_s < b.t_s; });
  return out;
}

}  // namespace

const char* to_string(Verdict v) noexcept {
  switch (v) {
    case Verdict::holds: return "holds";
    case Verdict::does_not_hold: return "does not hold";
    case Verdict::not_evaluable: return "not evaluable (run diverged)";
    case Verdict::not_measured: return "not evaluable (not measured)";
  }
  return "unknown";
}

bool reached(const ExperimentFacts& f, double t_s) noexcept {
  return f.status == "completed" || f.reached_s >= t_s;
}

namespace {

// What was run: the scenario's task, controller, model error, planned times and events.
void describe_scenario(ExperimentFacts& f, const Scenario& scenario,
                       const std::vector<EventResponse>& events) {
  f.name = scenario.name;
  f.task = scenario.task_kind() == TaskKind::planar ? "planar" : "sphere";
  f.controller = scenario.controller.type;
  switch (scenario.model_error.kind) {
    case ModelErrorKind::none: f.model_error_kind = "none"; break;
    case ModelErrorKind::scaled: f.model_error_kind = "scaled"; break;
    case ModelErrorKind::random_box: f.model_error_kind = "random_box"; break;
  }
  f.model_error_percent =
      scenario.model_error.kind == ModelErrorKind::none ? 0.0 : scenario.model_error.percent;
  f.F_desired_N = scenario.controller.gains.F_desired_N;
  f.planned_end_s = scenario.simulation.end_time_s;
  f.contact_mode_start_s = scenario.task_kind() == TaskKind::planar
                               ? std::get<PlanarTaskParameters>(scenario.task).free_duration_s
                               : std::get<SphereTaskParameters>(scenario.task).approach_duration_s;
  for (const EventResponse& e : events) {
    if (e.kind == "stiffness step")
      f.has_stiffness_steps = true;
    else
      f.has_disturbance = true;
  }
}

// How the run ended, and the library's per-phase summary: the free phase's errors, the contact
// onset and the joint-limit margins.
void copy_summary(ExperimentFacts& f, const ExperimentSummary& summary) {
  f.status = to_string(summary.simulation.status);
  f.reached_s = summary.simulation.end_time_s;
  f.message = summary.simulation.message;

  // Free phase: the library's per-phase summary (same definitions) plus the desired speed.
  f.free_present = summary.free_motion.present;
  f.free_max_position_error_m = summary.free_motion.max_position_error_m;
  f.free_rms_position_error_m = summary.free_motion.rms_position_error_m;
  f.free_max_rotation_deg = summary.free_motion.max_orientation_error_deg;
  f.free_rms_rotation_deg = summary.free_motion.rms_orientation_error_deg;
  f.free_max_torque_ratio =
      summary.free_motion.present ? summary.free_motion.peak_torque_ratio.maxCoeff() : 0.0;

  f.onset_time_s = summary.contact_onset_time_s;
  f.onset_normal_speed_m_s = summary.contact_onset_normal_speed_m_s;
  f.contact_releases = summary.contact_releases;
  f.joint_limits_respected = summary.joint_limits_respected;
  f.min_joint_limit_margin_rad = std::numeric_limits<double>::infinity();
  for (const PhaseSummary* p : {&summary.free_motion, &summary.contact}) {
    if (p->present && p->min_joint_limit_margin_rad < f.min_joint_limit_margin_rad) {
      f.min_joint_limit_margin_rad = p->min_joint_limit_margin_rad;
      f.min_joint_limit_margin_joint = p->min_joint_limit_margin_joint;
    }
  }
  if (!std::isfinite(f.min_joint_limit_margin_rad)) f.min_joint_limit_margin_rad = 0;
}

// One pass over the rows: the desired speed of the free phase, the torques against their limits,
// and the force, tangential and rotation errors of the hybrid phase (whole, settled, and away
// from the environment events).
void scan_rows(ExperimentFacts& f, const JointVector& torque_limits_N_m,
               const std::vector<ExperimentRow>& rows, const std::vector<EventResponse>& events,
               const Criteria& criteria) {
  const bool onset = f.onset_time_s >= 0;
  f.settled_from_s =
      onset ? f.onset_time_s + criteria.settle_window_s : std::numeric_limits<double>::infinity();
  auto quiet = [&](double t) {
    for (const EventResponse& e : events)
      if (t >= e.t_s && t < e.t_s + criteria.settle_window_s) return false;
    return true;
  };

  double sum_f2 = 0, sum_f2_settled = 0;
  int contact_samples = 0;
  bool first_contact_row = true;
  f.max_torque_time_s = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const ExperimentRow& r = rows[k];
    const double dt = k + 1 < rows.size() ? rows[k + 1].t_s - r.t_s : 0.0;
    if (r.mode == ControlMode::free_motion && k + 1 < rows.size() &&
        rows[k + 1].mode == ControlMode::free_motion && dt > 0) {
      f.free_peak_desired_speed_m_s =
          std::max(f.free_peak_desired_speed_m_s, (rows[k + 1].pd_m - r.pd_m).norm() / dt);
    }
    // Torques against the limits.
    double ratio = 0;
    int joint = 0;
    for (int j = 0; j < kDof; ++j) {
      const double q = std::abs(r.tau_N_m(j)) / torque_limits_N_m(j);
      if (q > ratio) {
        ratio = q;
        joint = j + 1;
      }
    }
    if (ratio > f.max_torque_ratio) {
      f.max_torque_ratio = ratio;
      f.max_torque_joint = joint;
      f.max_torque_time_s = r.t_s;
    }
    if (ratio > 1.0) {
      f.time_over_torque_limit_s += dt;
      f.last_over_torque_limit_s = r.t_s;
      if (r.t_s >= f.settled_from_s) f.settled_time_over_torque_limit_s += dt;
    }
    if (r.t_s >= f.settled_from_s)
      f.settled_max_torque_ratio = std::max(f.settled_max_torque_ratio, ratio);
    if (r.mode != ControlMode::contact) continue;
    // Hybrid phase.
    f.contact_present = true;
    if (first_contact_row) {
      f.gap_at_contact_mode_start_m = -r.penetration_m;
      first_contact_row = false;
    }
    const double ef = force_error(r), et = tangential_error(r), eo = rotation_deg(r);
    ++contact_samples;
    sum_f2 += ef * ef;
    f.whole_max_force_error_N = std::max(f.whole_max_force_error_N, ef);
    f.whole_max_tangential_error_m = std::max(f.whole_max_tangential_error_m, et);
    f.whole_max_rotation_deg = std::max(f.whole_max_rotation_deg, eo);
    if (r.t_s >= f.settled_from_s) {
      ++f.settled_samples;
      sum_f2_settled += ef * ef;
      f.settled_max_force_error_N = std::max(f.settled_max_force_error_N, ef);
      f.settled_max_tangential_error_m = std::max(f.settled_max_tangential_error_m, et);
      f.settled_max_rotation_deg = std::max(f.settled_max_rotation_deg, eo);
      f.settled_max_abs_orientation_control_deg =
          f.settled_max_abs_orientation_control_deg.cwiseMax(r.e_orientation_rad.cwiseAbs() *
                                                             kRadToDeg);
      if (quiet(r.t_s)) {
        f.quiet_max_tangential_error_m = std::max(f.quiet_max_tangential_error_m, et);
        f.quiet_max_rotation_deg = std::max(f.quiet_max_rotation_deg, eo);
      }
    }
  }
  if (contact_samples > 0) f.whole_rms_force_error_N = std::sqrt(sum_f2 / contact_samples);
  if (f.settled_samples > 0)
    f.settled_rms_force_error_N = std::sqrt(sum_f2_settled / f.settled_samples);
}

// The force responses to the environment events that fall in the hybrid phase: the peak error
// in the event's window and the time to recover within the tolerance.
void add_event_responses(ExperimentFacts& f, const std::vector<ExperimentRow>& rows,
                         const std::vector<EventResponse>& events, const Criteria& criteria) {
  const double tolerance = criteria.force_tolerance_fraction * f.F_desired_N;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const EventResponse& e = events[i];
    if (e.t_s < f.contact_mode_start_s || e.t_s >= f.planned_end_s) continue;
    EventResponse er = e;
    er.window_end_s = std::min(e.t_s + criteria.event_window_s, f.planned_end_s);
    for (std::size_t j = i + 1; j < events.size(); ++j)
      if (events[j].t_s > e.t_s) {
        er.window_end_s = std::min(er.window_end_s, events[j].t_s);
        break;
      }
    bool exceeded = false;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const ExperimentRow& r = rows[k];
      if (r.mode != ControlMode::contact) continue;
      const double ef = force_error(r);
      if (r.t_s >= e.t_s - 0.5 && r.t_s < e.t_s)
        er.baseline_max_force_error_N = std::max(er.baseline_max_force_error_N, ef);
      if (r.t_s < e.t_s || r.t_s >= er.window_end_s) continue;
      ++er.samples;
      er.peak_force_error_N = std::max(er.peak_force_error_N, ef);
      if (ef > tolerance) {
        exceeded = true;
        er.recovery_s = (k + 1 < rows.size() ? rows[k + 1].t_s : r.t_s) - e.t_s;
      }
    }
    if (!exceeded) er.recovery_s = 0;
    f.events.push_back(er);
  }
}

}  // namespace

ExperimentFacts extract_facts(const Scenario& scenario, const JointVector& torque_limits_N_m,
                              const ExperimentSummary& summary,
                              const std::vector<ExperimentRow>& rows, const Criteria& criteria) {
  ExperimentFacts f;
  const std::vector<EventResponse> events = environment_events(scenario);
  describe_scenario(f, scenario, events);
  copy_summary(f, summary);
  scan_rows(f, torque_limits_N_m, rows, events, criteria);
  add_event_responses(f, rows, events, criteria);
  return f;
}

OrderReading of_order(double measured, double thesis, double factor) {
  if (measured > thesis * factor)
    return {Verdict::does_not_hold,
            "worse than the thesis' order (more than " + fmt(factor) + " times its value)"};
  if (measured < thesis / factor)
    return {Verdict::holds, "better than the thesis' order (holds as an upper bound): " +
                                fmt_ratio(thesis / measured) + " below its value"};
  return {Verdict::holds, "of the thesis' order (within a factor " + fmt(factor) + ")"};
}

Verdict combine(const std::vector<Evaluation>& evaluations) noexcept {
  if (evaluations.empty()) return Verdict::not_measured;
  bool any_ne = false;
  for (const Evaluation& e : evaluations) {
    if (e.verdict == Verdict::does_not_hold) return Verdict::does_not_hold;
    if (e.verdict != Verdict::holds) any_ne = true;
  }
  return any_ne ? Verdict::not_evaluable : Verdict::holds;
}

namespace {

std::string stopped_note(const ExperimentFacts& f) {
  return "not reached: " + (f.message.empty()
                                ? "the run " + f.status + " at t = " + fmt_t(f.reached_s, "s")
                                : f.message);
}

double value_of(const Evaluation& e, const std::string& key) {
  for (const auto& [k, v] : e.values)
    if (k == key) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

// Claim-level summary of the evaluations: counts and the worst value of `key` (if given).
std::string summarize(const std::vector<Evaluation>& ev, const std::string& key = "",
                      const char* unit = "", bool larger_is_worse = true) {
  if (ev.empty()) return "no experiment of the set measures it";
  if (ev.size() == 1) return ev[0].measured;
  int holds = 0, fails = 0, ne = 0;
  for (const Evaluation& e : ev) {
    if (e.verdict == Verdict::holds)
      ++holds;
    else if (e.verdict == Verdict::does_not_hold)
      ++fails;
    else
      ++ne;
  }
  std::string s = "holds on " + std::to_string(holds) + " of " + std::to_string(ev.size());
  if (fails) s += ", fails on " + std::to_string(fails);
  if (ne) s += ", not evaluable on " + std::to_string(ne);
  if (!key.empty()) {
    const Evaluation* worst = nullptr;
    for (const Evaluation& e : ev) {
      if (e.verdict == Verdict::not_evaluable || e.verdict == Verdict::not_measured) continue;
      const double v = value_of(e, key);
      if (std::isnan(v)) continue;
      if (!worst || (larger_is_worse ? v > value_of(*worst, key) : v < value_of(*worst, key)))
        worst = &e;
    }
    if (worst) s += "; worst " + fmt(value_of(*worst, key), unit) + " (" + worst->subject + ")";
  }
  return s;
}

// Claim-level explanation: the notes of the failing (or, failing none, the not evaluable)
// evaluations, one per subject; for a claim that holds, the distinct notes (the reading used).
std::string explain(const std::vector<Evaluation>& ev, Verdict v) {
  std::string s;
  auto add = [&s](const std::string& t) {
    if (t.empty()) return;
    if (!s.empty()) s += "; ";
    s += t;
  };
  if (v == Verdict::holds) {
    // The reading used: one note if every evaluation carries the same, else one per subject.
    bool same = true;
    for (const Evaluation& e : ev) same = same && e.note == ev[0].note;
    if (same) return ev[0].note;
    for (const Evaluation& e : ev)
      if (!e.note.empty()) add(e.subject + ": " + e.note);
    return s;
  }
  const Verdict wanted =
      v == Verdict::does_not_hold ? Verdict::does_not_hold : Verdict::not_evaluable;
  for (const Evaluation& e : ev)
    if (e.verdict == wanted) add(ev.size() == 1 ? e.note : e.subject + ": " + e.note);
  if (v == Verdict::does_not_hold) {
    std::vector<std::string> ne;
    for (const Evaluation& e : ev)
      if (e.verdict == Verdict::not_evaluable) ne.push_back(e.subject);
    if (!ne.empty()) {
      std::string list;
      for (const std::string& n : ne) list += (list.empty() ? "" : ", ") + n;
      add("not evaluable on " + list + " (run stopped early)");
    }
  }
  return s;
}

void finish_claim(Claim& c, const std::string& key = "", const char* unit = "",
                  bool larger_is_worse = true) {
  c.verdict = combine(c.evaluations);
  c.measured = summarize(c.evaluations, key, unit, larger_is_worse);
  std::string e = explain(c.evaluations, c.verdict);
  if (c.verdict == Verdict::not_measured)
    e = "no experiment of the set covers what this claim measures";
  if (!c.explanation.empty() && c.verdict == Verdict::does_not_hold)
    e += (e.empty() ? "" : ". ") + c.explanation;
  c.explanation = e;
}

bool is_case1(const ExperimentFacts& f) {
  return f.model_error_kind == "none" && !f.has_disturbance && !f.has_stiffness_steps;
}

// The evaluation of one run: named after it, with the values it measures.
Evaluation run_evaluation(const ExperimentFacts& f,
                          std::vector<std::pair<std::string, double>> values) {
  Evaluation e;
  e.subject = f.name;
  e.runs = {f.name};
  e.values = std::move(values);
  return e;
}

// The note of an evaluation whose values run up to the stop rather than over the interval.
constexpr const char* kValuesUpToThen = "; values up to then";

// `e` is not evaluable: the run stopped before the end of the interval it measures.
void mark_stopped(Evaluation& e, const ExperimentFacts& f, const char* note_suffix = "") {
  e.verdict = Verdict::not_evaluable;
  e.note = stopped_note(f) + note_suffix;
}

// A claim judged on each run alone: `evaluate_run` gives the evaluation of a run, or none for
// a run outside the claim's scope; then the claim-level verdict, with the worst value of `key`.
template <class EvaluateRun>
Claim judged_per_run(Claim cl, const std::vector<ExperimentFacts>& xs, EvaluateRun evaluate_run,
                     const std::string& key = "", const char* unit = "",
                     bool larger_is_worse = true) {
  for (const ExperimentFacts& f : xs)
    if (std::optional<Evaluation> e = evaluate_run(f)) cl.evaluations.push_back(std::move(*e));
  finish_claim(cl, key, unit, larger_is_worse);
  return cl;
}

// Claims 1 and 2: a free-phase number of a given order, on the planar case-1 run of a controller.
Claim free_phase_order_claim(const std::vector<ExperimentFacts>& xs, const Criteria& c,
                             std::string id, const std::string& controller, bool orientation,
                             double thesis_value, std::string source) {
  Claim cl;
  cl.id = std::move(id);
  const std::string who = controller == "dnl_pid" ? "DNL/PID" : "Passive/PID";
  cl.text = "Free motion, " + who + ", case 1 (exact model, no disturbance): " +
            (orientation ? "orientation" : "position") + " errors of order " +
            fmt(thesis_value, orientation ? "degree" : "m");
  cl.source = std::move(source);
  cl.thesis_value = fmt(thesis_value, orientation ? "deg" : "m");
  cl.measurement =
      orientation
          ? "max over the free phase [0, T1) of the rotation angle of R^d R^T (deg), planar run"
          : "max over the free phase [0, T1) of |p^d - p| in frame 0 (m), planar run";
  cl.measurement += " (the thesis gives this number for the planar task only)";
  cl.criterion = "of order: measured within [v/" + fmt(c.order_factor) + ", " +
                 fmt(c.order_factor) + " v]; below v/" + fmt(c.order_factor) +
                 " also holds (read as an upper bound); above " + fmt(c.order_factor) +
                 " v does not hold";
  auto evaluate = [&](const ExperimentFacts& f) -> std::optional<Evaluation> {
    if (f.task != "planar" || f.controller != controller || !is_case1(f)) return std::nullopt;
    const double max = orientation ? f.free_max_rotation_deg : f.free_max_position_error_m;
    const double rms = orientation ? f.free_rms_rotation_deg : f.free_rms_position_error_m;
    const char* unit = orientation ? "deg" : "m";
    Evaluation e = run_evaluation(
        f, {{orientation ? "free_max_rotation_deg" : "free_max_position_error_m", max},
            {orientation ? "free_rms_rotation_deg" : "free_rms_position_error_m", rms}});
    e.measured = "max " + fmt(max, unit) + " (RMS " + fmt(rms, unit) + ")";
    if (!reached(f, std::min(f.contact_mode_start_s, f.planned_end_s)) || !f.free_present) {
      mark_stopped(e, f);
    } else {
      const OrderReading r = of_order(max, thesis_value, c.order_factor);
      e.verdict = r.verdict;
      e.note = r.reading;
    }
    return e;
  };
  return judged_per_run(std::move(cl), xs, evaluate);
}

// Per-run hybrid-phase claims (3a, 3b, 3c): in scope when the run is planned past onset +
// the settle window; evaluable when it completed.
bool contact_in_scope(const ExperimentFacts& f, const Criteria& c) {
  return f.planned_end_s > f.contact_mode_start_s + c.settle_window_s;
}

// Sets the verdict of a per-run hybrid-phase evaluation from `ok`, or not evaluable / not
// reached. Returns false when the evaluation is to be dropped (settled part not covered).
bool hybrid_verdict(Evaluation& e, const ExperimentFacts& f, bool ok,
                    const std::string& fail_note) {
  if (!reached(f, f.planned_end_s)) {
    mark_stopped(e, f, kValuesUpToThen);
    return true;
  }
  if (f.onset_time_s < 0) {
    e.verdict = Verdict::does_not_hold;
    e.note = "the contact was never reached";
    return true;
  }
  if (f.settled_samples == 0) return false;
  e.verdict = ok ? Verdict::holds : Verdict::does_not_hold;
  if (!ok) e.note = fail_note;
  return true;
}

Claim force_tracked_claim(const std::vector<ExperimentFacts>& xs, const Criteria& c) {
  Claim cl;
  cl.id = "3a";
  cl.text = "Hybrid phase: the force is tracked";
  cl.source =
      "§3.3.4.1/2: « La poursuite en force est réalisée »; §3.4.4: results satisfactory; §3.5: "
      "same force performance for both structures";
  cl.thesis_value = "F -> F^d (no number printed)";
  cl.measurement =
      "RMS of |F - F^d| (F = k_e delta, the measured force) over the settled hybrid phase, from "
      "contact onset + " +
      fmt(c.settle_window_s, "s") +
      " to the end; the whole-phase RMS and max (onset transient at F = 0 included) are reported";
  cl.criterion = "settled RMS |F - F^d| <= " + fmt(100 * c.force_tolerance_fraction) +
                 " % of F^d (tight enough to fail on a lost or drifting contact; the disturbance "
                 "pulse and stiffness steps, "
                 "which fall in the settled part, are judged separately by claims 9 and 10)";
  auto evaluate = [&c](const ExperimentFacts& f) -> std::optional<Evaluation> {
    if (!contact_in_scope(f, c)) return std::nullopt;
    const double tol = c.force_tolerance_fraction * f.F_desired_N;
    Evaluation e = run_evaluation(f, {{"settled_rms_force_error_N", f.settled_rms_force_error_N},
                                      {"settled_max_force_error_N", f.settled_max_force_error_N},
                                      {"whole_rms_force_error_N", f.whole_rms_force_error_N},
                                      {"whole_max_force_error_N", f.whole_max_force_error_N},
                                      {"tolerance_N", tol}});
    e.measured = "settled RMS " + fmt(f.settled_rms_force_error_N, "N") + " (max " +
                 fmt(f.settled_max_force_error_N, "N") + "); whole phase RMS " +
                 fmt(f.whole_rms_force_error_N, "N") + " (max " +
                 fmt(f.whole_max_force_error_N, "N") + ")";
    const bool ok = f.settled_rms_force_error_N <= tol;
    if (!hybrid_verdict(
            e, f, ok,
            "settled RMS " + fmt(f.settled_rms_force_error_N, "N") + " > " + fmt(tol, "N")))
      return std::nullopt;
    return e;
  };
  return judged_per_run(std::move(cl), xs, evaluate, "settled_rms_force_error_N", "N");
}

Claim tangential_claim(const std::vector<ExperimentFacts>& xs, const Criteria& c) {
  Claim cl;
  cl.id = "3b";
  cl.text =
      "Hybrid phase: position errors below 1 mm in the position-controlled directions of the "
      "compliance frame";
  cl.source =
      "§3.3.4.1: « inférieures à 1 millimètre pour la position … sauf pour la direction z du "
      "repère de compliance »";
  cl.thesis_value = "< " + fmt(c.tangential_bound_m * 1e3, "mm");
  cl.measurement =
      "max of max(|x_c|, |y_c|) (compliance-frame components of p^d - p; z_c, the force-controlled "
      "normal, excluded) "
      "over the settled hybrid phase (from onset + " +
      fmt(c.settle_window_s, "s") +
      "); the whole-phase max and the settled max outside the settle window after each environment "
      "event are reported. "
      "Applied to the 3-D runs too (the thesis calls them satisfactory without a number)";
  cl.criterion = "settled max < " + fmt(c.tangential_bound_m, "m");
  auto evaluate = [&c](const ExperimentFacts& f) -> std::optional<Evaluation> {
    if (!contact_in_scope(f, c)) return std::nullopt;
    Evaluation e =
        run_evaluation(f, {{"settled_max_tangential_error_m", f.settled_max_tangential_error_m},
                           {"whole_max_tangential_error_m", f.whole_max_tangential_error_m},
                           {"quiet_max_tangential_error_m", f.quiet_max_tangential_error_m}});
    e.measured = "settled " + fmt(f.settled_max_tangential_error_m * 1e3, "mm") + "; whole phase " +
                 fmt(f.whole_max_tangential_error_m * 1e3, "mm");
    const bool ok = f.settled_max_tangential_error_m < c.tangential_bound_m;
    if (!hybrid_verdict(
            e, f, ok,
            "settled max " + fmt(f.settled_max_tangential_error_m * 1e3, "mm") + " >= 1 mm"))
      return std::nullopt;
    if (e.verdict == Verdict::holds && f.whole_max_tangential_error_m >= c.tangential_bound_m)
      e.note = "the whole phase, with the onset transient, reaches " +
               fmt(f.whole_max_tangential_error_m * 1e3, "mm");
    return e;
  };
  return judged_per_run(std::move(cl), xs, evaluate, "settled_max_tangential_error_m", "m");
}

Claim orientation_claim(const std::vector<ExperimentFacts>& xs, const Criteria& c) {
  Claim cl;
  cl.id = "3c";
  cl.text = "Hybrid phase: orientation errors below 0.1 degree";
  cl.source = "§3.3.4.1: « … et à un dixième de degrés pour l'orientation »";
  cl.thesis_value = "< " + fmt(c.orientation_bound_deg, "deg");
  cl.measurement =
      "max of the rotation angle of R^d R^T (deg; the orientation is position-controlled in every "
      "direction) over the "
      "settled hybrid phase (from onset + " +
      fmt(c.settle_window_s, "s") +
      "); the whole-phase max, the settled max outside the settle window after each environment "
      "event and the "
      "control-coordinate errors (planar phi; 3-D Euler alpha, beta, gamma) are reported. Applied "
      "to the 3-D runs too";
  cl.criterion = "settled max < " + fmt(c.orientation_bound_deg, "deg");
  auto evaluate = [&c](const ExperimentFacts& f) -> std::optional<Evaluation> {
    if (!contact_in_scope(f, c)) return std::nullopt;
    Evaluation e = run_evaluation(f, {{"settled_max_rotation_deg", f.settled_max_rotation_deg},
                                      {"whole_max_rotation_deg", f.whole_max_rotation_deg},
                                      {"quiet_max_rotation_deg", f.quiet_max_rotation_deg},
                                      {"settled_max_control_orientation_deg",
                                       f.settled_max_abs_orientation_control_deg.maxCoeff()}});
    e.measured = "settled " + fmt(f.settled_max_rotation_deg, "deg") + "; whole phase " +
                 fmt(f.whole_max_rotation_deg, "deg");
    const bool ok = f.settled_max_rotation_deg < c.orientation_bound_deg;
    std::string fail = "settled max " + fmt(f.settled_max_rotation_deg, "deg") +
                       " >= " + fmt(c.orientation_bound_deg, "deg");
    if (!ok && f.quiet_max_rotation_deg < c.orientation_bound_deg)
      fail += ", only within " + fmt(c.settle_window_s, "s") +
              " after an environment event (elsewhere max " + fmt(f.quiet_max_rotation_deg, "deg") +
              ")";
    if (!hybrid_verdict(e, f, ok, fail)) return std::nullopt;
    if (e.verdict == Verdict::holds && f.whole_max_rotation_deg >= c.orientation_bound_deg)
      e.note = "the whole phase, with the onset transient, reaches " +
               fmt(f.whole_max_rotation_deg, "deg");
    return e;
  };
  return judged_per_run(std::move(cl), xs, evaluate, "settled_max_rotation_deg", "deg");
}

// Claim 4 on one run: the normal speed at the contact onset against the free phase's peak.
std::optional<Evaluation> onset_on(const ExperimentFacts& f, const Criteria& c) {
  if (f.planned_end_s <= f.contact_mode_start_s) return std::nullopt;
  const double v = std::abs(f.onset_normal_speed_m_s), ref = f.free_peak_desired_speed_m_s;
  Evaluation e =
      run_evaluation(f, {{"onset_normal_speed_m_s", v},
                         {"free_peak_desired_speed_m_s", ref},
                         {"ratio", ref > 0 ? v / ref : 0.0},
                         {"onset_time_s", f.onset_time_s},
                         {"gap_at_contact_mode_start_m", f.gap_at_contact_mode_start_m}});
  if (f.onset_time_s < 0) {
    e.measured = "no contact";
    if (reached(f, f.planned_end_s)) {
      e.verdict = Verdict::does_not_hold;
      e.note = "the contact was never reached";
    } else {
      mark_stopped(e, f);
    }
    return e;
  }
  e.measured = fmt(v, "m/s") + " (" + fmt(100 * (ref > 0 ? v / ref : 0.0)) +
               " % of the peak desired speed " + fmt(ref, "m/s") + ")";
  const bool ok = v <= c.onset_speed_fraction * ref;
  e.verdict = ok ? Verdict::holds : Verdict::does_not_hold;
  if (!ok) {
    e.note = fmt(v, "m/s") + " > " + fmt(c.onset_speed_fraction * ref, "m/s") +
             ": the free phase ended with the tool " +
             fmt(f.gap_at_contact_mode_start_m * 1e3, "mm") +
             " from the surface, and the hybrid law's force loop (largest at F = 0) " +
             "drove it across that gap, touching " +
             fmt((f.onset_time_s - f.contact_mode_start_s) * 1e3, "ms") + " after the switch";
  }
  return e;
}

Claim onset_claim(const std::vector<ExperimentFacts>& xs, const Criteria& c) {
  Claim cl;
  cl.id = "4";
  cl.text = "Contact is reached with almost zero normal velocity";
  cl.source =
      "§3.3.4.1/2: « arrive sur la surface … avec une vitesse quasiment nulle selon la direction "
      "normale »";
  cl.thesis_value = "~0 m/s";
  cl.measurement =
      "|normal speed| of the tool (delta_dot) at the first contact onset, compared with the peak "
      "speed of the "
      "desired free-phase trajectory; the gap tool-surface when the hybrid law starts is reported";
  cl.criterion = "onset speed <= " + fmt(100 * c.onset_speed_fraction) +
                 " % of the free phase's peak desired speed";
  return judged_per_run(
      std::move(cl), xs, [&c](const ExperimentFacts& f) { return onset_on(f, c); },
      "onset_normal_speed_m_s", "m/s");
}

// Claim 5 on one run: the largest |tau_j| / limit_j, and when and how long it was over 1.
Evaluation torque_on(const ExperimentFacts& f) {
  Evaluation e = run_evaluation(f, {{"max_torque_ratio", f.max_torque_ratio},
                                    {"max_torque_joint", static_cast<double>(f.max_torque_joint)},
                                    {"max_torque_time_s", f.max_torque_time_s},
                                    {"time_over_limit_s", f.time_over_torque_limit_s},
                                    {"last_over_limit_s", f.last_over_torque_limit_s},
                                    {"free_max_torque_ratio", f.free_max_torque_ratio},
                                    {"settled_max_torque_ratio", f.settled_max_torque_ratio}});
  e.measured = "max ratio " + fmt(f.max_torque_ratio) + " (joint " +
               std::to_string(f.max_torque_joint) + ", t = " + fmt(f.max_torque_time_s, "s") +
               "); free phase " + fmt(f.free_max_torque_ratio) + ", settled " +
               fmt(f.settled_max_torque_ratio);
  if (!reached(f, f.planned_end_s)) {
    mark_stopped(e, f, kValuesUpToThen);
    return e;
  }
  e.verdict = f.max_torque_ratio <= 1.0 ? Verdict::holds : Verdict::does_not_hold;
  if (e.verdict == Verdict::does_not_hold) {
    e.note = "|tau_" + std::to_string(f.max_torque_joint) + "| reaches " + fmt(f.max_torque_ratio) +
             " times its limit at t = " + fmt_t(f.max_torque_time_s, "s") + " (hybrid law from " +
             fmt_t(f.contact_mode_start_s, "s") +
             (f.onset_time_s >= 0 ? ", contact onset at " + fmt_t(f.onset_time_s, "s")
                                  : std::string(", no contact")) +
             "); over a limit for " + fmt(f.time_over_torque_limit_s * 1e3, "ms") +
             " in total (1 ms log samples), " +
             fmt(f.settled_time_over_torque_limit_s * 1e3, "ms") +
             " of it after onset + settle window, last at t = " +
             fmt_t(f.last_over_torque_limit_s, "s") + "; free-phase max " +
             fmt(f.free_max_torque_ratio) + ", settled max " + fmt(f.settled_max_torque_ratio);
  }
  return e;
}

// Claim 5's explanation when every excess peaks at the switch to the hybrid law (empty if not).
std::string torque_peaks_explanation(const std::vector<ExperimentFacts>& xs) {
  bool peaks_at_switch = true, any_fail = false, settled_excess = false;
  for (const ExperimentFacts& f : xs) {
    if (!reached(f, f.planned_end_s) || f.max_torque_ratio <= 1.0) continue;
    any_fail = true;
    peaks_at_switch = peaks_at_switch && f.max_torque_time_s >= f.contact_mode_start_s &&
                      f.onset_time_s >= 0 && f.max_torque_time_s <= f.onset_time_s;
    settled_excess = settled_excess || f.settled_max_torque_ratio > 1.0;
  }
  if (!any_fail || !peaks_at_switch) return "";
  std::string s =
      "Every peak comes at the switch to the hybrid law, before the contact onset: at F = 0 the "
      "force loop commands its largest force; the thesis itself reports « des couples "
      "considérables juste après la mise en contact » (fig. 3.13.13, 3.16.13) while calling the "
      "command admissible";
  if (settled_excess)
    s += "; the runs with a settled max above 1 exceed again later (see their notes)";
  return s;
}

Claim torque_claim(const std::vector<ExperimentFacts>& xs) {
  Claim cl;
  cl.id = "5";
  cl.text = "Joint torques stay within their limits in both phases";
  cl.source =
      "§3.3.4.1/2: « La commande … reste dans la plage admissible pour les deux phases qui sont "
      "loin des valeurs max » "
      "(the same paragraphs add « des couples considérables juste après la mise en contact »)";
  cl.thesis_value = "max |tau_j| / limit_j < 1";
  cl.measurement =
      "max over the run and the joints of |tau_j| / limit_j (limits from the model data file; the "
      "thesis' Table 1.2 is "
      "missing); the time spent over a limit, the free-phase max and the max from onset + settle "
      "window on are reported";
  cl.criterion = "max ratio <= 1";
  cl.explanation = torque_peaks_explanation(xs);
  return judged_per_run(
      std::move(cl), xs, [](const ExperimentFacts& f) { return std::optional(torque_on(f)); },
      "max_torque_ratio");
}

Claim joint_limit_claim(const std::vector<ExperimentFacts>& xs) {
  Claim cl;
  cl.id = "6";
  cl.text = "Joint limits are respected";
  cl.source = "§3.3.4.1: « la trajectoire choisie respecte les butées mécaniques » (fig. 3.13.2)";
  cl.thesis_value = "every q_j inside its limits";
  cl.measurement =
      "minimum over the run and the joints of the distance of q_j to its nearer limit (rad; model "
      "data file limits)";
  cl.criterion = "min margin >= 0";
  auto evaluate = [](const ExperimentFacts& f) -> std::optional<Evaluation> {
    Evaluation e = run_evaluation(
        f, {{"min_joint_limit_margin_rad", f.min_joint_limit_margin_rad},
            {"min_joint_limit_margin_joint", static_cast<double>(f.min_joint_limit_margin_joint)}});
    e.measured = "min margin " + fmt(f.min_joint_limit_margin_rad, "rad") + " (joint " +
                 std::to_string(f.min_joint_limit_margin_joint) + ")";
    if (!reached(f, f.planned_end_s)) {
      mark_stopped(e, f, kValuesUpToThen);
      return e;
    }
    e.verdict = f.joint_limits_respected && f.min_joint_limit_margin_rad >= 0
                    ? Verdict::holds
                    : Verdict::does_not_hold;
    if (e.verdict == Verdict::does_not_hold)
      e.note = "joint " + std::to_string(f.min_joint_limit_margin_joint) + " leaves its range by " +
               fmt(-f.min_joint_limit_margin_rad, "rad");
    return e;
  };
  return judged_per_run(std::move(cl), xs, evaluate, "min_joint_limit_margin_rad", "rad", false);
}

// Precision of `better` against `worse` (the thesis' expected ordering): free-phase max
// |p^d - p| and settled hybrid max(|x_c|, |y_c|); the ordering must hold on both.
Evaluation compare_precision(const ExperimentFacts& better, const ExperimentFacts& worse,
                             const std::string& better_label, const std::string& worse_label,
                             const Criteria& c) {
  Evaluation e;
  e.subject = better.name + " vs " + worse.name;
  e.runs = {better.name, worse.name};
  struct Metric {
    std::string key, label;
    double b, w;
    bool evaluable;
    bool present;
  };
  const bool free_ok =
      reached(better, better.contact_mode_start_s) && reached(worse, worse.contact_mode_start_s);
  const bool contact_present = better.settled_samples > 0 && worse.settled_samples > 0;
  const bool contact_ok =
      reached(better, better.planned_end_s) && reached(worse, worse.planned_end_s);
  const Metric metrics[] = {
      {"free_max_position_error_m", "free-phase max |p^d - p|", better.free_max_position_error_m,
       worse.free_max_position_error_m, free_ok, better.free_present && worse.free_present},
      {"settled_max_tangential_error_m", "settled hybrid max |x_c|,|y_c|",
       better.settled_max_tangential_error_m, worse.settled_max_tangential_error_m, contact_ok,
       contact_present || !contact_ok},
  };
  bool any_contradicts = false, all_evaluable = true;
  std::string contradicts, agrees, marginal, missing, fine;
  for (const Metric& m : metrics) {
    if (!m.present) continue;
    e.values.emplace_back(m.key + " (" + better_label + ")", m.b);
    e.values.emplace_back(m.key + " (" + worse_label + ")", m.w);
    const double ratio = m.b > 0 ? m.w / m.b : std::numeric_limits<double>::infinity();
    e.values.emplace_back(m.key + " ratio", ratio);
    if (!e.measured.empty()) e.measured += "; ";
    e.measured += m.label;
    e.measured += ": " + better_label + " " + fmt(m.b, "m");
    e.measured += ", " + worse_label + " " + fmt(m.w, "m");
    e.measured += " (" + fmt_ratio(ratio) + ")";
    if (!m.evaluable) {
      all_evaluable = false;
      missing += (missing.empty() ? "" : ", ") + m.label;
      continue;
    }
    if (!(m.w > m.b)) {
      any_contradicts = true;
      contradicts += (contradicts.empty() ? "" : "; ") + m.label + ": " + worse_label +
                     " is the more precise (" + fmt(m.w, "m") + " vs " + fmt(m.b, "m") + ")";
    } else {
      agrees += (agrees.empty() ? "" : "; ") + m.label + " (" + fmt_ratio(ratio) + ")";
      if (ratio < c.marginal_ratio) marginal += (marginal.empty() ? "" : ", ") + m.label;
    }
    if (m.b < c.resolution_m && m.w < c.resolution_m) fine += (fine.empty() ? "" : ", ") + m.label;
  }
  // Orientation, reported only.
  e.values.emplace_back("free_max_rotation_deg (" + better_label + ")",
                        better.free_max_rotation_deg);
  e.values.emplace_back("free_max_rotation_deg (" + worse_label + ")", worse.free_max_rotation_deg);
  e.values.emplace_back("settled_max_rotation_deg (" + better_label + ")",
                        better.settled_max_rotation_deg);
  e.values.emplace_back("settled_max_rotation_deg (" + worse_label + ")",
                        worse.settled_max_rotation_deg);
  if (any_contradicts) {
    e.verdict = Verdict::does_not_hold;
    e.note = contradicts + (agrees.empty() ? "" : "; as claimed on " + agrees);
  } else if (!all_evaluable) {
    e.verdict = Verdict::not_evaluable;
    const ExperimentFacts& stopped = reached(better, better.planned_end_s) ? worse : better;
    e.note = missing + ": " + stopped.name + " " + stopped.status +
             " at t = " + fmt(stopped.reached_s, "s") +
             (stopped.message.empty() ? "" : " (" + stopped.message + ")");
  } else {
    e.verdict = Verdict::holds;
  }
  if (!marginal.empty())
    e.note += (e.note.empty() ? "" : "; ") + std::string("marginal (less than ") +
              fmt_ratio(c.marginal_ratio) + "): " + marginal;
  if (!fine.empty())
    e.note += (e.note.empty() ? "" : "; ") + fine + ": both errors below " +
              fmt(c.resolution_m, "m") +
              ", finer than the thesis' figures resolve (it reads 1e-5 m)";
  return e;
}

std::string case_key(const ExperimentFacts& f) {
  return f.model_error_kind + "/" + significant(f.model_error_percent, 9) + "/" +
         (f.has_disturbance ? "1" : "0") + "/" + (f.has_stiffness_steps ? "1" : "0");
}

// Claims 7 and 8 compare runs in pairs: within a group (same `group_key`), every run of the
// first kind against every run of the second kind, groups in key order. `kind` places a run:
// +1 first, -1 second, 0 neither (not compared); the thesis expects the first kind to be the
// more precise when `first_is_better`, else the second.
template <class GroupKey, class Kind>
void compare_pairs(Claim& cl, const std::vector<ExperimentFacts>& xs, GroupKey group_key, Kind kind,
                   const std::string& first_label, const std::string& second_label,
                   bool first_is_better, const Criteria& c) {
  std::map<std::string,
           std::pair<std::vector<const ExperimentFacts*>, std::vector<const ExperimentFacts*>>>
      groups;
  for (const ExperimentFacts& f : xs) {
    const int k = kind(f);
    if (k == 0) continue;
    auto& g = groups[group_key(f)];
    (k > 0 ? g.first : g.second).push_back(&f);
  }
  for (const auto& [key, g] : groups)
    for (const ExperimentFacts* a : g.first)
      for (const ExperimentFacts* b : g.second)
        cl.evaluations.push_back(first_is_better
                                     ? compare_precision(*a, *b, first_label, second_label, c)
                                     : compare_precision(*b, *a, second_label, first_label, c));
  finish_claim(cl);
}

Claim dnl_vs_passive_claim(const std::vector<ExperimentFacts>& xs, const Criteria& c,
                           bool large_error) {
  Claim cl;
  cl.id = large_error ? "7b" : "7a";
  cl.text = large_error
                ? "Passive/PID is more precise than DNL/PID with a model error of 50 % and more"
                : "DNL/PID is more precise than Passive/PID with a negligible model error";
  cl.source = large_error ? "§3.5: « La commande passive devient meilleure en termes de précision "
                            "pour des erreurs paramétriques non "
                            "négligeables (de l'ordre de 50% et plus) »"
                          : "§3.5: « La commande par découplage non linéaire offre une meilleure "
                            "précision dans le cas d'erreurs "
                            "paramétriques négligeables »";
  cl.thesis_value = large_error ? "e(Passive) < e(DNL)" : "e(DNL) < e(Passive)";
  cl.measurement =
      "pairs of runs with the same task, model error and environment events, one per controller; "
      "precision = "
      "free-phase max |p^d - p| and settled hybrid max(|x_c|, |y_c|) (the position loops differ, "
      "the force loop is "
      "the same); orientation errors reported";
  cl.criterion = std::string("the ") + (large_error ? "Passive" : "DNL") +
                 " error is strictly smaller on both measures, for every pair with model error " +
                 (large_error ? ">= " : "< ") + fmt(c.large_model_error_percent) + " %";
  compare_pairs(
      cl, xs, [](const ExperimentFacts& f) { return f.task + "/" + case_key(f); },
      [&](const ExperimentFacts& f) {
        if ((f.model_error_percent >= c.large_model_error_percent) != large_error) return 0;
        return f.controller == "dnl_pid" ? 1 : f.controller == "passive_pid" ? -1 : 0;
      },
      "DNL", "Passive", !large_error, c);
  return cl;
}

Claim planar_vs_sphere_claim(const std::vector<ExperimentFacts>& xs, const Criteria& c) {
  Claim cl;
  cl.id = "8";
  cl.text = "3-D results are less precise than planar results";
  cl.source =
      "§3.4.4: « les erreurs sont relativement grandes par rapport au cas plan »; §3.5: « les "
      "résultats obtenus dans "
      "l'espace sont moins bons que ceux obtenus dans le plan »";
  cl.thesis_value = "e(3-D) > e(planar)";
  cl.measurement =
      "pairs of runs with the same controller, model error and kind of environment events, one per "
      "task; "
      "precision = free-phase max |p^d - p| and settled hybrid max(|x_c|, |y_c|); orientation "
      "errors reported";
  cl.criterion = "the 3-D error is strictly larger on both measures, for every pair";
  compare_pairs(
      cl, xs, [](const ExperimentFacts& f) { return f.controller + "/" + case_key(f); },
      [](const ExperimentFacts& f) { return f.task == "planar" ? 1 : -1; }, "planar", "3-D", true,
      c);
  return cl;
}

// Claims 9 and 10 on one run: the recovery after each of its events of the claim's kind.
std::optional<Evaluation> events_on(const ExperimentFacts& f, const Criteria& c, bool disturbance) {
  std::vector<const EventResponse*> evs;
  for (const EventResponse& r : f.events)
    if ((r.kind == "stiffness step") != disturbance) evs.push_back(&r);
  if (evs.empty()) return std::nullopt;
  Evaluation e = run_evaluation(f, {});
  bool ok = true;
  std::string fail;
  double last_end = 0;
  for (const EventResponse* r : evs) {
    const std::string k = r->kind == "disturbance on"    ? "on"
                          : r->kind == "disturbance off" ? "off"
                                                         : "step@" + fmt(r->t_s, "s");
    e.values.emplace_back(k + " t_s", r->t_s);
    e.values.emplace_back(k + " peak_force_error_N", r->peak_force_error_N);
    e.values.emplace_back(k + " baseline_max_force_error_N", r->baseline_max_force_error_N);
    e.values.emplace_back(k + " recovery_s", r->recovery_s);
    if (!e.measured.empty()) e.measured += "; ";
    e.measured += r->description + " at " + fmt_t(r->t_s, "s") + ": " +
                  (r->samples == 0 ? std::string("not reached")
                                   : "peak " + fmt(r->peak_force_error_N, "N") + " (baseline " +
                                         fmt(r->baseline_max_force_error_N, "N") + "), recovery " +
                                         fmt(r->recovery_s, "s"));
    last_end = std::max(last_end, r->window_end_s);
    if (r->recovery_s > c.recovery_limit_s) {
      ok = false;
      fail += (fail.empty() ? "" : "; ") + r->description + " at " + fmt(r->t_s, "s") +
              ": back within " + fmt(c.force_tolerance_fraction * f.F_desired_N, "N") +
              " only after " + fmt(r->recovery_s, "s");
    }
  }
  if (!disturbance) {
    e.values.emplace_back("contact_releases", static_cast<double>(f.contact_releases));
    if (f.contact_releases > 0) {
      ok = false;
      fail +=
          (fail.empty() ? "" : "; ") + std::to_string(f.contact_releases) + " contact release(s)";
    }
  }
  if (!reached(f, last_end)) {
    mark_stopped(e, f);
    return e;
  }
  e.verdict = ok ? Verdict::holds : Verdict::does_not_hold;
  e.note = fail;
  if (ok && disturbance) {
    // What the pulse adds to the error already there, against its amplitude.
    double added = 0, amplitude = 0;
    for (const EventResponse* r : evs) {
      added = std::max(added, r->peak_force_error_N - r->baseline_max_force_error_N);
      amplitude = std::max({amplitude, std::abs(r->before), std::abs(r->after)});
    }
    if (amplitude > 0)
      e.note = "the pulse adds at most " + fmt(std::max(added, 0.0), "N") + " to |F - F^d| (" +
               fmt(100 * std::max(added, 0.0) / amplitude) + " % of its amplitude)";
  }
  return e;
}

// Claims 9 and 10: the force error after environment events of the given kinds.
Claim event_claim(const std::vector<ExperimentFacts>& xs, const Criteria& c, bool disturbance) {
  Claim cl;
  cl.id = disturbance ? "9" : "10";
  cl.text = disturbance ? "Case 2: the square force disturbance is rapidly attenuated"
                        : "Case 3: the stiffness change 2000 -> 3000 -> 2000 N/m is handled (the "
                          "loop is little sensitive to it)";
  cl.source = disturbance ? "§3.3.4.1/2, 2nd case: « Les perturbations en sortie introduites dans "
                            "la boucle de force sont rapidement atténuées »"
                          : "§3.3.4.1, 3rd case: « la boucle de commande est peu sensible "
                            "vis-à-vis de la variation des paramètres de "
                            "l'environnement, dans ce cas la raideur »";
  cl.thesis_value = disturbance ? "rapid attenuation (no number printed)"
                                : "little sensitivity (no number printed)";
  cl.measurement =
      std::string("after each ") +
      (disturbance ? "edge of the pulse f^p (environment.disturbance)" : "stiffness step") +
      ", over a window up to the next event or " + fmt(c.event_window_s, "s") +
      ": the peak |F - F^d| and the recovery time (the first sample after which |F - F^d| stays "
      "within " +
      fmt(100 * c.force_tolerance_fraction) +
      " % of F^d for the rest of the window; 0 if it never left); the max "
      "over the 0.5 s before the event is the baseline";
  cl.criterion = "recovery <= " + fmt(c.recovery_limit_s, "s") + " after every " +
                 (disturbance ? "edge" : "step") +
                 (disturbance ? "" : ", and the contact is kept (no release)");
  return judged_per_run(std::move(cl), xs,
                        [&](const ExperimentFacts& f) { return events_on(f, c, disturbance); });
}

Claim stability_claim(const std::vector<ExperimentFacts>& xs) {
  Claim cl;
  cl.id = "11";
  cl.text = "Every run is stable (both controllers, every case, planar and 3-D)";
  cl.source =
      "§3.4.4: « Les résultats obtenus avec les deux techniques dans les deux cas de figures "
      "restent satisfaisants en termes de "
      "stabilité »; §3.5: DNL « assure toujours la stabilité »";
  cl.thesis_value = "no divergence";
  cl.measurement =
      "the simulation status: completed, or diverged (non-finite state, joint speed or penetration "
      "past its bound) "
      "or failed (the simulator could not go on), with its time and message";
  cl.criterion = "status completed";
  auto evaluate = [](const ExperimentFacts& f) -> std::optional<Evaluation> {
    Evaluation e =
        run_evaluation(f, {{"reached_s", f.reached_s}, {"planned_end_s", f.planned_end_s}});
    e.measured = f.status + (f.status == "completed" ? "" : " at t = " + fmt(f.reached_s, "s"));
    if (f.status == "completed") {
      e.verdict = Verdict::holds;
    } else if (f.status == "diverged") {
      e.verdict = Verdict::does_not_hold;
      e.note = f.message;
    } else {
      e.verdict = Verdict::not_evaluable;
      e.note = "the simulation failed, which says nothing about stability: " + f.message;
    }
    return e;
  };
  return judged_per_run(std::move(cl), xs, evaluate);
}

}  // namespace

std::vector<Claim> evaluate_claims(std::vector<ExperimentFacts> experiments,
                                   const Criteria& criteria) {
  std::sort(experiments.begin(), experiments.end(),
            [](const ExperimentFacts& a, const ExperimentFacts& b) { return a.name < b.name; });
  std::vector<Claim> out;
  out.push_back(free_phase_order_claim(
      experiments, criteria, "1a", "dnl_pid", false, 1e-5,
      "§3.3.4.1, 1st case: « de l'ordre du centième de millimètre pour la position »"));
  out.push_back(free_phase_order_claim(
      experiments, criteria, "1b", "dnl_pid", true, 1e-4,
      "§3.3.4.1, 1st case: « de l'ordre de 10^-4 degrés pour l'orientation »"));
  out.push_back(free_phase_order_claim(
      experiments, criteria, "2a", "passive_pid", false, 1e-4,
      "§3.3.4.2, 1st case: « de l'ordre du dixième de millimètre pour la position »"));
  out.push_back(free_phase_order_claim(
      experiments, criteria, "2b", "passive_pid", true, 1e-3,
      "§3.3.4.2, 1st case: « de l'ordre de 10^-3 degrés pour l'orientation » (a repeated paragraph "
      "of the same section prints 10^-2)"));
  out.push_back(force_tracked_claim(experiments, criteria));
  out.push_back(tangential_claim(experiments, criteria));
  out.push_back(orientation_claim(experiments, criteria));
  out.push_back(onset_claim(experiments, criteria));
  out.push_back(torque_claim(experiments));
  out.push_back(joint_limit_claim(experiments));
  out.push_back(dnl_vs_passive_claim(experiments, criteria, false));
  out.push_back(dnl_vs_passive_claim(experiments, criteria, true));
  out.push_back(planar_vs_sphere_claim(experiments, criteria));
  out.push_back(event_claim(experiments, criteria, true));
  out.push_back(event_claim(experiments, criteria, false));
  out.push_back(stability_claim(experiments));
  return out;
}

}  // namespace puma::claims
