#include "puma560/sim/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include "puma560/internal/require.hpp"
#include "puma560/output/number_format.hpp"

namespace puma {
namespace {

struct ContactChattering : std::runtime_error {
  using std::runtime_error::runtime_error;
};

namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;
using Dopri5 = odeint::runge_kutta_dopri5<State>;
using ControlledDopri5 = odeint::controlled_runge_kutta<Dopri5>;

bool all_finite(const State& x) {
  return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
}

// Everything the right-hand side computes at one (t, x), for the rates, the events and the log.
struct Evaluation {
  JointVector q, qd, tau;
  ContactGeometry geo;
  ControllerInput in;
  PlantRates plant;
};

// An evaluation and the contact function there.
struct Point {
  Evaluation e;
  double g = 0;
  bool valid = false;
};

class Run {
 public:
  Run(const SimulationModel& sm, const Controller& ctl, const InitialState& x0,
      const SimulationOptions& o)
      : sm_(sm),
        ctl_(ctl),
        o_(o),
        q_held_(x0.q_rad),
        n_(static_cast<int>(sm.free_joints.size())),
        m_(ctl.state_size()) {}

  int size() const { return 2 * n_ + 2 + m_; }
  int env_index() const { return 2 * n_; }
  int ctl_index() const { return 2 * n_ + 2; }

  State pack(const JointVector& q, const JointVector& qd, double xe, double xde,
             const std::vector<double>& xc) const {
    State x(static_cast<std::size_t>(size()));
    for (int r = 0; r < n_; ++r) {
      x[r] = q(sm_.free_joints[r]);
      x[n_ + r] = qd(sm_.free_joints[r]);
    }
    x[env_index()] = xe;
    x[env_index() + 1] = xde;
    std::copy(xc.begin(), xc.end(), x.begin() + ctl_index());
    return x;
  }

  void unpack(const State& x, JointVector& q, JointVector& qd) const {
    q = q_held_;
    qd.setZero();
    for (int r = 0; r < n_; ++r) {
      q(sm_.free_joints[r]) = x[r];
      qd(sm_.free_joints[r]) = x[n_ + r];
    }
  }

  std::vector<double> controller_state(const State& x) const {
    return {x.begin() + ctl_index(), x.end()};
  }

  // What the controller sees at (t, x).
  ControllerInput sense(const State& x, double t, const JointVector& q, const JointVector& qd,
                        const ContactGeometry& geo) const {
    ControllerInput in;
    in.t_s = std::min(t, time_cap_);
    in.q_rad = q;
    in.qd_rad_s = qd;
    in.in_contact = in_contact_;
    in.outward_normal_0 = geo.pen.outward_normal_0;
    set_reading(in, measured_force_N(sm_, std::min(t, time_cap_), geo, in_contact_));
    in.penetration_m = geo.pen.delta_m;
    in.penetration_rate_m_s = geo.pen.delta_dot_m_s;
    in.state = std::span<const double>(x.data() + ctl_index(), static_cast<std::size_t>(m_));
    return in;
  }

  static void set_reading(ControllerInput& in, double force_N) {
    in.measured_force_N = force_N;
    in.measured_wrench_0E.setZero();
    in.measured_wrench_0E.head<3>() = -force_N * in.outward_normal_0;
  }

  bool sensor_in_the_loop() const {
    return in_contact_ && sm_.environment && sensor_reads_acceleration(*sm_.environment);
  }

  // The plant under the torque `e.tau`, and the sensor's reading at that acceleration.
  void plant_and_reading(Evaluation& e, const State& x, double t) const {
    const double te = std::min(t, time_cap_);
    e.plant = plant_rates(sm_, te, e.q, e.qd, e.geo, x[env_index()], x[env_index() + 1],
                          in_contact_, e.tau);
    if (sensor_in_the_loop())
      set_reading(e.in, sensed_force_N(sm_, te, e.geo, in_contact_, e.plant.contact_force_N));
  }

  // (1.85) with a moving environment mass: the reading f_m depends on the acceleration, the
  // acceleration on the torque and the torque on the reading. The controller's torque is
  // affine in the reading (the hybrid laws are: J^T F_e and the bracket of (3.28)), so two
  // evaluations give the fixed point F = f_m(Gamma(F)) exactly; a third checks it.
  void close_sensor_loop(Evaluation& e, const State& x, double t) const {
    auto residual = [&](double F) {
      set_reading(e.in, F);
      e.tau = ctl_.torque(e.in);
      plant_and_reading(e, x, t);
      return e.in.measured_force_N - F;
    };
    const double F0 = e.in.measured_force_N;
    const double h0 = residual(F0);
    const double h1 = residual(F0 + 1.0);
    const double slope = h1 - h0;  // d(f_m - F)/dF
    if (!(std::abs(slope) > 1e-12))
      throw std::domain_error("the (1.85) force-sensor loop is singular (d f_m / dF = 1)");
    const double F = F0 - h0 / slope;
    const double h = residual(F);
    if (!(std::abs(h) <= 1e-9 * std::max(1.0, std::abs(F))))
      throw std::domain_error(
          "the (1.85) force-sensor loop has no fixed point: the controller's torque is not "
          "affine in the measured force");
  }

  Evaluation evaluate(const State& x, double t) const {
    Evaluation e;
    unpack(x, e.q, e.qd);
    e.geo = contact_geometry(sm_, e.q, e.qd);
    e.in = sense(x, t, e.q, e.qd, e.geo);
    if (!sampled() && sensor_in_the_loop()) {
      close_sensor_loop(e, x, t);
      return e;
    }
    e.tau = sampled() ? held_tau_ : ctl_.torque(e.in);
    plant_and_reading(e, x, t);
    return e;
  }

  // The state rate at x from its evaluation e.
  void rates_from(const State& x, const Evaluation& e, State& dx) const {
    dx.resize(x.size());  // sized once: no allocation in steady state
    for (int r = 0; r < n_; ++r) {
      dx[r] = x[n_ + r];
      dx[n_ + r] = e.plant.qdd_rad_s2(sm_.free_joints[r]);
    }
    dx[env_index()] = e.plant.env_xd_m_s;
    dx[env_index() + 1] = e.plant.env_xdd_m_s2;
    std::span<double> rate(dx.data() + ctl_index(), static_cast<std::size_t>(m_));
    if (sampled()) {
      std::copy(held_rate_.begin(), held_rate_.end(), rate.begin());
    } else {
      std::fill(rate.begin(), rate.end(), 0.0);
      ctl_.state_rate(e.in, rate);
    }
  }

  // The state rate at (t, x); returns false (and NaN rates, reported as divergence after the
  // step) for a non-finite state. `e` receives the evaluation behind the rates.
  bool rates_and_evaluation(const State& x, State& dx, double t, Evaluation& e) const {
    if (!all_finite(x)) {
      dx.resize(x.size());
      std::fill(dx.begin(), dx.end(), NAN);
      return false;
    }
    e = evaluate(x, t);
    rates_from(x, e, dx);
    return true;
  }

  void rates(const State& x, State& dx, double t) const {
    Evaluation e;
    rates_and_evaluation(x, dx, t, e);
  }

  // Out of contact the gap delta - x (onset when it becomes > 0); in contact the force f
  // (release when it becomes < 0).
  double event_value(const State& x, double t) const {
    if (!all_finite(x)) return NAN;
    return event_value(evaluate(x, t));
  }
  double event_value(const Evaluation& e) const {
    // Out of contact the onset needs the tool a hair (contact_hysteresis_m) inside the
    // environment's place: a release located at f = 0 leaves gap = 0 with zero relative
    // velocity and acceleration, and without the hysteresis rounding noise would re-trigger
    // the onset at once, for ever (Zeno chattering at the event tolerance).
    if (in_contact_ && sm_.environment->contact == ContactLaw::bilateral)
      return 1.0;  // never releases
    return in_contact_ ? e.plant.contact_force_N : e.plant.gap_m - o_.contact_hysteresis_m;
  }
  bool crossed(double g0, double g1) const {
    return in_contact_ ? (g0 >= 0 && g1 < 0) : (g0 <= 0 && g1 > 0);
  }

  // One step of the base method from (t, x) over h (no error control) into `out`; `k1` the
  // rate at (t, x) when known (the evaluation at the previous step's end), else null.
  void single_step(const State& x, double t, double h, const State* k1, State& out) {
    auto sys = [this](const State& s, State& d, double tt) { rates(s, d, tt); };
    out.resize(x.size());
    if (o_.integrator == Integrator::rk4) {
      if (k1 == nullptr) {
        sys(x, k1_, t);
        k1 = &k1_;
      }
      const State& a = *k1;
      tmp_.resize(x.size());
      for (std::size_t i = 0; i < x.size(); ++i) tmp_[i] = x[i] + 0.5 * h * a[i];
      sys(tmp_, k2_, t + 0.5 * h);
      for (std::size_t i = 0; i < x.size(); ++i) tmp_[i] = x[i] + 0.5 * h * k2_[i];
      sys(tmp_, k3_, t + 0.5 * h);
      for (std::size_t i = 0; i < x.size(); ++i) tmp_[i] = x[i] + h * k3_[i];
      sys(tmp_, k4_, t + h);
      for (std::size_t i = 0; i < x.size(); ++i)
        out[i] = x[i] + h / 6.0 * (a[i] + 2 * k2_[i] + 2 * k3_[i] + k4_[i]);
    } else {
      Dopri5 stepper;
      State dxdt, dxdt_out(x.size());
      sys(x, dxdt, t);
      stepper.do_step(sys, x, dxdt, t, out, dxdt_out, h);
    }
  }
  State single_step(const State& x, double t, double h) {
    State out;
    single_step(x, t, h, nullptr, out);
    return out;
  }

  bool sampled() const { return o_.controller_timing == ControllerTiming::sampled; }

  // Zero-order hold: the torque and the controller-state rate at a sample instant.
  void sample(const State& x, double t) {
    if (!sampled()) return;
    Evaluation e;
    unpack(x, e.q, e.qd);
    e.geo = contact_geometry(sm_, e.q, e.qd);
    e.in = sense(x, t, e.q, e.qd, e.geo);
    if (sensor_in_the_loop()) {
      close_sensor_loop(e, x, t);
    } else {
      e.tau = ctl_.torque(e.in);
    }
    held_tau_ = e.tau;
    held_rate_.assign(static_cast<std::size_t>(m_), 0.0);
    ctl_.state_rate(e.in, held_rate_);
  }

  // The trace row at (t, x) from its evaluation e.
  TraceSample log_sample(const State& x, double t, const Evaluation& e) const {
    TraceSample s;
    s.t_s = t;
    s.q_rad = e.q;
    s.qd_rad_s = e.qd;
    s.tau_N_m = e.tau;
    s.p_0E_m = e.geo.p_0E_m;
    s.in_contact = in_contact_;
    s.contact_force_N = in_contact_ ? e.plant.contact_force_N : 0.0;
    s.measured_force_N = e.in.measured_force_N;
    s.penetration_m = e.geo.pen.delta_m;
    s.environment_displacement_m = in_contact_ ? e.geo.pen.delta_m : x[env_index()];
    s.controller_state = controller_state(x);
    return s;
  }

  // Divergence: returns false and fills the summary when a bound is exceeded. `geo`: the
  // contact geometry of x when already computed, else null.
  bool within_bounds(const State& x, double t, SimulationSummary& s,
                     const ContactGeometry* geo = nullptr) const {
    auto stop = [&](const std::string& quantity, double value, double bound) {
      s.status = SimulationStatus::diverged;
      s.end_time_s = t;
      s.quantity = quantity;
      s.value = value;
      s.message = "diverged at t = " + significant(t, 9) + " s: " + quantity + " = " +
                  significant(value, 6) + " (bound " + significant(bound, 6) + ")";
      return false;
    };
    for (std::size_t i = 0; i < x.size(); ++i)
      if (!std::isfinite(x[i]))
        return stop("non-finite state component " + std::to_string(i), x[i], 0);
    for (int r = 0; r < n_; ++r)
      if (std::abs(x[n_ + r]) > o_.max_joint_speed_rad_s)
        return stop("joint speed q_dot[" + std::to_string(sm_.free_joints[r] + 1) + "] (rad/s)",
                    x[n_ + r], o_.max_joint_speed_rad_s);
    if (sm_.environment) {
      double delta = 0;
      if (geo != nullptr) {
        delta = geo->pen.delta_m;
      } else {
        JointVector q, qd;
        unpack(x, q, qd);
        delta = contact_geometry(sm_, q, qd).pen.delta_m;
      }
      if (delta > o_.max_penetration_m)
        return stop("penetration delta (m)", delta, o_.max_penetration_m);
      if (std::abs(x[env_index()]) > o_.max_penetration_m)
        return stop("environment displacement x (m)", x[env_index()], o_.max_penetration_m);
    }
    return true;
  }

  // Contact onset: plastic impact, then the environment moves with the tool. Touch-and-go
  // when the force would pull straight away.
  void switch_mode(State& x, double t, SimulationSummary& s) {
    JointVector q, qd;
    unpack(x, q, qd);
    ContactGeometry geo = contact_geometry(sm_, q, qd);
    ContactEvent ev;
    ev.t_s = t;
    ev.onset = !in_contact_;
    ev.normal_speed_m_s = geo.pen.delta_dot_m_s;
    (in_contact_ ? ev.force_N : ev.gap_m) = event_value(x, t);
    s.contact_events.push_back(ev);
    if (static_cast<long>(s.contact_events.size()) > o_.max_contact_events) {
      throw ContactChattering("contact chattering: more than " +
                              std::to_string(o_.max_contact_events) + " onset/release events");
    }
    if (!in_contact_) {
      qd = impact_rates(sm_, q, qd, x[env_index() + 1]);
      geo = contact_geometry(sm_, q, qd);
      x = pack(q, qd, geo.pen.delta_m, geo.pen.delta_dot_m_s, controller_state(x));
      in_contact_ = true;
      if (event_value(x, t) < 0) in_contact_ = false;  // touch and go: the impact already happened
    } else {
      in_contact_ = false;
      x[env_index()] = geo.pen.delta_m;
      x[env_index() + 1] = geo.pen.delta_dot_m_s;
    }
  }

  // Exceptions while setting up (the controller or the model failing at t = 0) are reported
  // like those during the integration.
  SimulationResult run(const InitialState& x0) {
    try {
      return run_unguarded(x0);
    } catch (const std::exception& e) {
      SimulationResult res;
      res.q_rad = x0.q_rad;
      res.qd_rad_s = x0.qd_rad_s;
      res.summary.status = SimulationStatus::failed;
      res.summary.quantity = "exception";
      res.summary.message = std::string("failed at t = 0 s: ") + e.what();
      return res;
    }
  }

  // The state at t = 0: x0 with the controller's initial state and, when the tool starts
  // inside the environment (beyond the onset hysteresis, as an onset during the run), the
  // environment already displaced with it. A start on the surface within rounding is not a
  // touch.
  State initial_state(const InitialState& x0) {
    State x = pack(x0.q_rad, x0.qd_rad_s, 0, 0, ctl_.initial_state());
    if (sm_.environment) {
      const ContactGeometry geo = contact_geometry(sm_, x0.q_rad, x0.qd_rad_s);
      if (geo.pen.delta_m > o_.contact_hysteresis_m) {
        in_contact_ = true;
        x[env_index()] = geo.pen.delta_m;
        x[env_index() + 1] = geo.pen.delta_dot_m_s;
        if (event_value(x, 0) < 0) in_contact_ = false;
      }
    }
    return x;
  }

  // Discontinuities of the environment and of the controller's law in time (the reference's
  // switching instants: bang-bang corners, the planned arrival), sorted, each once: the run
  // hits them exactly so that no RK4 step straddles a jump of q_dd_r or of k_e, f^p.
  std::vector<double> breakpoints() const {
    std::vector<double> breaks = ctl_.breakpoints();
    if (sm_.environment) {
      for (const auto& st : sm_.environment->stiffness.steps) breaks.push_back(st.time_s);
      const SquarePulse& p = sm_.environment->disturbance;
      if (p.duration_s > 0 && p.amplitude_N != 0) {
        breaks.push_back(p.start_s);
        breaks.push_back(p.start_s + p.duration_s);
      }
    }
    std::sort(breaks.begin(), breaks.end());
    breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
    return breaks;
  }

  // The step length in (0, h] from (x, t) at which the contact function crosses zero (g0 at
  // the start, g1 after h, crossed(g0, g1)): Illinois regula falsi on the step length, the
  // returned end always on the far side of the event.
  double event_step(const State& x, double t, double h, double g0, double g1) {
    double a = 0, ga = g0, b = h, gb = g1;
    int side = 0;
    for (int it = 0; it < 200 && b - a > o_.event_time_tolerance_s; ++it) {
      double c = (ga != gb) ? a - ga * (b - a) / (gb - ga) : 0.5 * (a + b);
      if (!(c > a && c < b)) c = 0.5 * (a + b);
      const double gc = event_value(single_step(x, t, c), t + c);
      if (crossed(g0, gc)) {
        b = c;
        gb = gc;
        if (side == -1) ga *= 0.5;
        side = -1;
      } else {
        a = c;
        ga = gc;
        if (side == 1) gb *= 0.5;
        side = 1;
      }
    }
    return b;
  }

  // The evaluation at the current (t, x) under the current contact mode and held torque: the
  // next step's first stage, the event function's start value and the log row. Kept from the
  // end of the last step when nothing changed the rates since (a sample, a mode switch, a
  // breakpoint at that end), else computed here.
  const Point& here(const State& x, double t) {
    if (!here_.valid) {
      here_.e = evaluate(x, t);
      here_.g = event_value(here_.e);
      here_.valid = true;
    }
    return here_;
  }

  bool step_limit_reached(SimulationSummary& s, double t) const {
    if (s.accepted_steps + s.rejected_steps < o_.max_steps) return false;
    s.status = SimulationStatus::failed;
    s.end_time_s = t;
    s.quantity = "integration steps";
    s.value = static_cast<double>(s.accepted_steps + s.rejected_steps);
    s.message = "failed at t = " + significant(t, 9) +
                " s: " + "the step limit max_steps = " + std::to_string(o_.max_steps) +
                " was reached";
    return true;
  }

  // The end of the next step: the next log instant, sample instant or breakpoint, whichever
  // comes first (time_cap_ set when it is a breakpoint).
  double next_stop(double t, long log_j, long sample_k, const std::vector<double>& breaks) {
    double tb = std::min(o_.end_time_s, static_cast<double>(log_j) * o_.log_interval_s);
    if (sampled()) tb = std::min(tb, static_cast<double>(sample_k) * o_.sample_period_s);
    time_cap_ = INFINITY;
    for (double b : breaks)
      if (b > t + eps_t_) {
        if (b <= tb) {
          tb = b;
          time_cap_ = std::nextafter(b, -INFINITY);
        }
        break;
      }
    return tb;
  }

  // One step from (t, x) towards tb into x1_; returns its length h, or a negative value when the
  // adaptive step collapsed (the summary filled).
  double advance(const State& x, double t, double tb, SimulationSummary& s) {
    rates_from(x, here(x, t).e, k1_);
    end_.valid = false;
    if (o_.integrator == Integrator::rk4) {
      const double steps = std::ceil((tb - t) / o_.step_s - 1e-9);
      const double h = (tb - t) / std::max(1.0, steps);
      single_step(x, t, h, &k1_, x1_);
      return h;
    }
    // The last stage of Dormand-Prince is the rate at the step's end (first same as last):
    // its evaluation is kept for the event test and the next step.
    auto sys = [this](const State& st, State& d, double tt) {
      last_valid_ = rates_and_evaluation(st, d, tt, last_.e);
      last_t_ = tt;
    };
    double dt = std::min(dt_adaptive_, tb - t);
    x1_.assign(x.size(), 0.0);  // odeint's out-of-place try_step does not resize
    dxdt1_.resize(x.size());
    for (;;) {
      double tt = t;
      if (controlled_.try_step(sys, x, k1_, tt, x1_, dxdt1_, dt) == odeint::success) {
        const double h = tt - t;
        if (h >= dt_adaptive_ * (1 - 1e-12) || dt < dt_adaptive_) dt_adaptive_ = dt;
        end_.valid = last_valid_;
        end_t_ = last_t_;
        if (end_.valid) end_.e = last_.e;
        return h;
      }
      ++s.rejected_steps;
      dt_adaptive_ = dt;
      if (!(dt > 1e-14)) {
        if (!within_bounds(x1_, t, s)) return -1;
        s.status = SimulationStatus::failed;
        s.end_time_s = t;
        s.quantity = "adaptive step size";
        s.value = dt;
        s.message =
            "failed at t = " + significant(t, 9) + " s: the adaptive step fell below 1e-14 s";
        return -1;
      }
    }
  }

  // The contact function at the step's end (t1, x1_), from the evaluation there (kept in end_).
  double end_event_value(double t1) {
    if (!all_finite(x1_)) {
      end_.valid = false;
      return NAN;
    }
    if (!end_.valid || end_t_ != t1) end_.e = evaluate(x1_, t1);
    end_.g = event_value(end_.e);
    end_.valid = true;
    return end_.g;
  }

  // One accepted step from (t, x) to (t1, x1_) of length h, with the contact event located
  // inside it; returns false when the run stops (the summary filled).
  bool take_step(State& x, double& t, double tb, double h, SimulationSummary& s) {
    double t1 = (tb - (t + h) <= eps_t_) ? tb : t + h;
    const double g0 = here(x, t).g;
    const double g1 = end_event_value(t1);
    if (sm_.environment && std::isfinite(g1) && crossed(g0, g1)) {
      const double b = event_step(x, t, h, g0, g1);
      if (b < h) {
        single_step(x, t, b, nullptr, x1_);
        t1 = (tb - (t + b) <= eps_t_) ? tb : t + b;
      }
      x = x1_;
      t = t1;
      ++s.accepted_steps;
      here_.valid = false;
      if (!within_bounds(x, t, s)) return false;
      switch_mode(x, t, s);
      return true;
    }
    x = x1_;
    t = t1;
    ++s.accepted_steps;
    if (!within_bounds(x, t, s, end_.valid ? &end_.e.geo : nullptr)) return false;
    // The end's evaluation is the next step's start unless a breakpoint changes the rates.
    std::swap(here_, end_);
    here_.valid = here_.valid && time_cap_ == INFINITY;
    // Its controller state was read from x1_: point it at x, which holds the same values.
    here_.e.in.state =
        std::span<const double>(x.data() + ctl_index(), static_cast<std::size_t>(m_));
    return true;
  }

  SimulationResult run_unguarded(const InitialState& x0) {
    SimulationResult res;
    SimulationSummary& s = res.summary;
    State x = initial_state(x0);
    for (State* v : {&x1_, &k1_, &k2_, &k3_, &k4_, &tmp_, &dxdt1_}) v->resize(x.size());
    const std::vector<double> breaks = breakpoints();
    res.trace.reserve(static_cast<std::size_t>(predicted_trace_samples(o_)));

    double t = 0;
    const double T = o_.end_time_s;
    long sample_k = 1, log_j = 1;
    sample(x, t);
    here_.valid = false;
    res.trace.push_back(log_sample(x, t, here(x, t).e));
    dt_adaptive_ = std::min(o_.step_s, o_.max_step_s);

    try {
      while (t < T - eps_t_) {
        if (step_limit_reached(s, t)) return finish(res, x);
        const double tb = next_stop(t, log_j, sample_k, breaks);
        // The rates may jump at a sample instant or an environment edge: a force that became
        // negative there releases the contact at once.
        if (in_contact_ && here(x, t).g < 0) {
          switch_mode(x, t, s);
          here_.valid = false;
        }
        const double h = advance(x, t, tb, s);
        if (h < 0) return finish(res, x);
        if (!take_step(x, t, tb, h, s)) return finish(res, x);

        time_cap_ = INFINITY;  // samples and logs at an edge see the new value
        if (sampled() && t >= static_cast<double>(sample_k) * o_.sample_period_s - eps_t_) {
          ++sample_k;
          sample(x, t);
          here_.valid = false;
        }
        if (t >= static_cast<double>(log_j) * o_.log_interval_s - eps_t_ || t >= T - eps_t_) {
          while (static_cast<double>(log_j) * o_.log_interval_s <= t + eps_t_) ++log_j;
          res.trace.push_back(log_sample(x, t, here(x, t).e));
          const TraceSample& ls = res.trace.back();
          s.max_contact_force_N = std::max(s.max_contact_force_N, ls.contact_force_N);
          if (ls.in_contact) s.max_penetration_m = std::max(s.max_penetration_m, ls.penetration_m);
        }
      }
      s.end_time_s = t;
    } catch (const ContactChattering& e) {
      s.status = SimulationStatus::failed;
      s.end_time_s = t;
      s.quantity = "contact events";
      s.value = static_cast<double>(s.contact_events.size());
      s.message = "failed at t = " + significant(t, 9) + " s: " + e.what();
    } catch (const std::exception& e) {
      s.status = SimulationStatus::failed;
      s.end_time_s = t;
      s.quantity = "exception";
      s.message = "failed at t = " + significant(t, 9) + " s: " + e.what();
    }
    return finish(res, x);
  }

  // The result with the final state (moved out: the trace is not copied).
  SimulationResult finish(SimulationResult& res, const State& x) const {
    if (all_finite(x)) {
      unpack(x, res.q_rad, res.qd_rad_s);
      res.controller_state = controller_state(x);
    } else if (!res.trace.empty()) {
      res.q_rad = res.trace.back().q_rad;
      res.qd_rad_s = res.trace.back().qd_rad_s;
      res.controller_state = res.trace.back().controller_state;
    }
    return std::move(res);
  }

 private:
  const SimulationModel& sm_;
  const Controller& ctl_;
  const SimulationOptions& o_;
  JointVector q_held_;
  int n_, m_;
  bool in_contact_ = false;
  // A step that ends on a breakpoint (a discontinuity of k_e(t), f^p(t) or of the
  // controller's law) sees the environment and the controller from the left (its last stage
  // is evaluated at the breakpoint itself).
  double time_cap_ = INFINITY;
  JointVector held_tau_ = JointVector::Zero();
  std::vector<double> held_rate_;
  const double eps_t_ = 1e-12 * std::max(1.0, o_.end_time_s);

  // The integration's working storage, sized once per run: a step allocates nothing.
  State x1_, k1_, k2_, k3_, k4_, tmp_, dxdt1_;
  Point here_, end_, last_;  // at the current (t, x), at the step's end (time end_t_), odeint's
                             // last stage (time last_t_)
  bool last_valid_ = false;
  double last_t_ = 0, end_t_ = 0;
  ControlledDopri5 controlled_{
      ControlledDopri5::error_checker_type(o_.absolute_tolerance, o_.relative_tolerance),
      ControlledDopri5::step_adjuster_type(o_.max_step_s)};
  double dt_adaptive_ = 0;
};

}  // namespace

void validate(const SimulationOptions& o) {
  require_finite_positive(o.end_time_s, "simulation options: end_time_s");
  require_finite_positive(o.step_s, "simulation options: step_s");
  require_finite_positive(o.max_step_s, "simulation options: max_step_s");
  require_finite_positive(o.absolute_tolerance, "simulation options: absolute_tolerance");
  require_finite_positive(o.relative_tolerance, "simulation options: relative_tolerance");
  require_finite_positive(o.sample_period_s, "simulation options: sample_period_s");
  require_finite_positive(o.log_interval_s, "simulation options: log_interval_s");
  require_finite_positive(o.max_joint_speed_rad_s, "simulation options: max_joint_speed_rad_s");
  require_finite_positive(o.max_penetration_m, "simulation options: max_penetration_m");
  require_finite_positive(o.event_time_tolerance_s, "simulation options: event_time_tolerance_s");
  require_finite_non_negative(o.contact_hysteresis_m, "simulation option contact_hysteresis_m");
  require(o.max_contact_events >= 1, "simulation option max_contact_events must be >= 1");
  require(o.max_steps >= 1, "simulation option max_steps must be >= 1");
  require(o.max_trace_samples >= 2, "simulation option max_trace_samples must be >= 2");
  const double steps = predicted_steps(o);
  if (!(steps <= static_cast<double>(o.max_steps)))
    throw std::invalid_argument(
        "simulation options: a run of end_time_s = " + significant(o.end_time_s, 9) +
        " s needs at least " + significant(steps, 3) + " steps" +
        " (step_s, max_step_s, controller_sample_period_s and log_interval_s set the steps), "
        "more than max_steps = " +
        std::to_string(o.max_steps) + "; raise max_steps on purpose for such a run");
  const double samples = predicted_trace_samples(o);
  if (!(samples <= static_cast<double>(o.max_trace_samples)))
    throw std::invalid_argument(
        "simulation options: log_interval_s = " + significant(o.log_interval_s, 9) +
        " s over end_time_s = " + significant(o.end_time_s, 9) + " s keeps " +
        significant(samples, 3) + " trace samples, more than max_trace_samples = " +
        std::to_string(o.max_trace_samples) + "; raise max_trace_samples on purpose");
}

double predicted_steps(const SimulationOptions& o) noexcept {
  const double T = o.end_time_s;
  const double h = o.integrator == Integrator::rk4 ? o.step_s : o.max_step_s;
  double n = std::ceil(T / h) + std::floor(T / o.log_interval_s);
  if (o.controller_timing == ControllerTiming::sampled) n += std::floor(T / o.sample_period_s);
  return n;
}

double predicted_trace_samples(const SimulationOptions& o) noexcept {
  return std::floor(o.end_time_s / o.log_interval_s) + 2;
}

const char* to_string(SimulationStatus s) noexcept {
  switch (s) {
    case SimulationStatus::completed: return "completed";
    case SimulationStatus::diverged: return "diverged";
    case SimulationStatus::failed: return "failed";
  }
  return "unknown";
}

SimulationResult simulate(const SimulationModel& sm, const Controller& controller,
                          const InitialState& x0, const SimulationOptions& options) {
  validate(sm);
  validate(options);
  require_finite(x0.q_rad, "initial q");
  require_finite(x0.qd_rad_s, "initial q_dot");
  for (int j = 0; j < kDof; ++j)
    if (std::find(sm.free_joints.begin(), sm.free_joints.end(), j) == sm.free_joints.end() &&
        x0.qd_rad_s(j) != 0)
      throw std::invalid_argument("simulate: the initial rate of locked joint " +
                                  std::to_string(j + 1) + " must be 0");
  if (controller.state_size() < 0 ||
      controller.initial_state().size() != static_cast<std::size_t>(controller.state_size()))
    throw std::invalid_argument(
        "simulate: the controller's initial state does not have state_size() entries");
  Run run(sm, controller, x0, options);
  return run.run(x0);
}

}  // namespace puma
