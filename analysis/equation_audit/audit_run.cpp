#include "audit_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "parallel.hpp"
#include "puma560/internal/splitmix64.hpp"
#include "puma560/kinematics/kinematic_parameters.hpp"

namespace puma::equation_audit {

std::string to_string(Classification c) {
  switch (c) {
    case Classification::holds: return "holds";
    case Classification::holds_up_to_notation: return "holds up to notation";
    case Classification::typo: return "typographical error";
    case Classification::substantive: return "substantive error";
    case Classification::unresolved: return "unresolved";
    case Classification::definition: return "definition";
    case Classification::not_auditable: return "not auditable";
    case Classification::text_erratum: return "text erratum";
  }
  return "?";
}

AuditContext make_context(const Model& model) {
  AuditContext c;
  c.model = model;
  c.dynamics = dynamic_model(model);
  c.dynamics.options.include_friction = false;  // chapter 3's equations have no friction term
  c.planar = planar_dynamic_parameters(c.dynamics);
  c.planar.options.include_friction = false;
  return c;
}

KinematicParameters AuditContext::kinematics(double tool_length_m) const {
  return kinematic_parameters(model, tool_length_m);
}

PlanarDynamicParameters AuditContext::planar_with_tool(double tool_length_m) const {
  PlanarDynamicParameters p = planar;
  p.kinematics.tool_length_m = tool_length_m;
  return p;
}

AuditState random_state(std::uint64_t seed, std::size_t entry_index, std::uint64_t draw) {
  SplitMix64 g{seed * kSplitMix64Increment ^ (static_cast<std::uint64_t>(entry_index) << 32) ^
               draw};
  g.next();
  auto uniform = [&](double lo, double hi) { return g.uniform(lo, hi); };
  constexpr double pi = 3.14159265358979323846;
  AuditState s;
  for (int i = 0; i < 6; ++i) s.q(i) = uniform(-pi, pi);
  for (int i = 0; i < 6; ++i) s.qd(i) = uniform(-2, 2);
  for (int i = 0; i < 6; ++i) s.qdd(i) = uniform(-3, 3);
  s.l6 = uniform(0.05, 0.25);
  for (int i = 0; i < s.x.size(); ++i) s.x(i) = uniform(-1, 1);
  return s;
}

double deviation(const Eigen::VectorXd& printed, const Eigen::VectorXd& reference) {
  if (printed.size() != reference.size() || !printed.allFinite() || !reference.allFinite())
    return std::numeric_limits<double>::infinity();
  if (printed.size() == 0) return 0;
  const double scale = std::max(1.0, reference.cwiseAbs().maxCoeff());
  return (printed - reference).cwiseAbs().maxCoeff() / scale;
}

EntryResult audit_entry(const AuditContext& context, const AuditEntry& entry,
                        std::size_t entry_index, const AuditSettings& settings) {
  EntryResult r;
  r.entry = &entry;
  switch (entry.kind) {
    case EntryKind::definition: r.classification = Classification::definition; return r;
    case EntryKind::not_auditable: r.classification = Classification::not_auditable; return r;
    case EntryKind::text: r.classification = Classification::text_erratum; return r;
    case EntryKind::numeric: break;
  }
  std::uint64_t draw = 0;
  const std::uint64_t max_draws = 1000ull * static_cast<std::uint64_t>(settings.samples) + 1000;
  while (r.samples < settings.samples) {
    if (draw >= max_draws)
      throw std::runtime_error("entry " + entry.id + ": the generator rejects almost every state");
    AuditState s = random_state(settings.seed, entry_index, draw++);
    if (entry.adjust) entry.adjust(s);
    if (entry.accept && !entry.accept(context, s)) {
      ++r.rejected_states;
      continue;
    }
    ++r.samples;
    const Eigen::VectorXd ref = entry.reference(context, s);
    const double dp = deviation(entry.printed(context, s), ref);
    r.printed_max_deviation = std::max(r.printed_max_deviation, dp);
    if (!(dp <= entry.tolerance)) ++r.printed_failures;
    if (entry.corrected) {
      const double dc = deviation(entry.corrected(context, s), ref);
      r.corrected_max_deviation = std::max(r.corrected_max_deviation, dc);
      if (!(dc <= entry.tolerance)) ++r.corrected_failures;
    }
  }
  if (r.printed_failures == 0)
    r.classification =
        entry.notation_note.empty() ? Classification::holds : Classification::holds_up_to_notation;
  else if (entry.corrected && r.corrected_failures == 0)
    r.classification = entry.failure_class == FailureClass::typo ? Classification::typo
                                                                 : Classification::substantive;
  else
    r.classification = Classification::unresolved;
  return r;
}

AuditResult run_audit(const AuditContext& context, std::vector<AuditEntry> entries,
                      const AuditSettings& settings) {
  if (settings.samples < 1) throw std::invalid_argument("samples must be at least 1");
  if (settings.threads < 1) throw std::invalid_argument("threads must be at least 1");
  AuditResult out;
  out.settings = settings;
  out.entries = std::move(entries);
  out.results.resize(out.entries.size());
  // An entry a thread at a time; the exception of the first failed entry is rethrown.
  analysis::parallel_for(
      out.entries.size(), settings.threads,
      [&](std::size_t i) { out.results[i] = audit_entry(context, out.entries[i], i, settings); },
      1);
  for (std::size_t i = 0; i < out.entries.size(); ++i) out.results[i].entry = &out.entries[i];
  return out;
}

std::vector<AuditEntry> all_entries() {
  std::vector<AuditEntry> all = chapter1_entries();
  for (auto& e : chapter3_entries()) all.push_back(std::move(e));
  for (auto& e : annex_d_entries()) all.push_back(std::move(e));
  return all;
}

}  // namespace puma::equation_audit
