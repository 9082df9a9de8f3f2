// One audit entry per printed equation (or per small group that forms one formula) of the
// thesis chapters 1 and 3 and Annex D, as data: the formula implemented literally as printed,
// the reference it is compared with (the verified library, finite differences or a closed
// property), the corrected form when the printed one fails, the random-state generator and
// the tolerance. The classification is computed by audit_run.cpp; only the corrected form,
// the consequence and the notation notes are written by hand.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/kinematics/kinematic_parameters.hpp"
#include "puma560/model/model.hpp"
#include "puma560/planar/planar_dynamics.hpp"

namespace puma::equation_audit {

// What the audit works with: the model (for the kinematic parameters at any tool length), the
// dynamic model and the planar reduced dynamic parameters (friction off: the equations of
// chapter 3 have no friction term).
struct AuditContext {
  Model model;
  DynamicModel dynamics;
  PlanarDynamicParameters planar;
  KinematicParameters kinematics(double tool_length_m) const;
  PlanarDynamicParameters planar_with_tool(double tool_length_m) const;
};
AuditContext make_context(const Model& model);

// One random state. q, qd, qdd: 6-joint configuration [rad], rates [rad/s], accelerations
// [rad/s^2]; l6: tool length [m]; x: further uniform numbers in [-1, 1] that each entry reads
// as its own parameters (gains, angles, a compliance frame...).
struct AuditState {
  JointVector q = JointVector::Zero();
  JointVector qd = JointVector::Zero();
  JointVector qdd = JointVector::Zero();
  double l6 = 0;
  Eigen::Matrix<double, 24, 1> x = Eigen::Matrix<double, 24, 1>::Zero();
};

enum class EntryKind {
  numeric,        // printed formula compared with the reference at random states
  definition,     // a definition, a notation or an identity restated: no numeric content
  not_auditable,  // numeric content the audit cannot check (reason given)
  text,           // an erratum in the text (a cross-reference, a label), found by reading
};

// What a printed formula that fails (and whose corrected form passes) is: a slip of one
// symbol, sign or parenthesis (typo), or an error that changes what the formula computes.
enum class FailureClass { typo, substantive };

using Evaluate = std::function<Eigen::VectorXd(const AuditContext&, const AuditState&)>;

struct AuditEntry {
  std::string id;                    // "(1.31)", "(1.39)-(1.40)", "§1.3.3.1"
  std::vector<std::string> numbers;  // the equation numbers it covers, "1.39", "1.40"
  std::string chapter;               // "1", "3" or "D"
  std::string computes;              // what the formula computes
  EntryKind kind = EntryKind::numeric;
  Evaluate printed;                         // literal as printed
  Evaluate reference;                       // the verified value it must equal
  Evaluate corrected;                       // empty unless a correction is proposed
  std::function<void(AuditState&)> adjust;  // restricts the random state (optional)
  std::function<bool(const AuditContext&, const AuditState&)> accept;  // rejects states (optional)
  double tolerance = 1e-9;     // on max|printed - reference| / max(1, max|reference|)
  std::string printed_text;    // the formula as printed (as read from the extraction)
  std::string corrected_text;  // the corrected form
  std::string consequence;     // what the error changes, and what the library does
  std::string notation_note;   // non-empty: "holds up to notation" when it holds
  std::string reading_note;    // where the extracted text is ambiguous
  std::string reason;          // definition / not auditable / text: why
  FailureClass failure_class = FailureClass::typo;
  std::vector<std::string> tests;  // the tests that check the library's form
};

std::vector<AuditEntry> chapter1_entries();
std::vector<AuditEntry> chapter3_entries();
std::vector<AuditEntry> annex_d_entries();
std::vector<AuditEntry> all_entries();  // in thesis order

// An entry of `chapter` ("1", "3", "D") with its id, the equation numbers it covers and what
// it computes; the entries_*.cpp files fill in the printed and reference forms.
inline AuditEntry make_entry(std::string chapter, std::string id, std::vector<std::string> numbers,
                             std::string computes) {
  AuditEntry e;
  e.id = std::move(id);
  e.numbers = std::move(numbers);
  e.chapter = std::move(chapter);
  e.computes = std::move(computes);
  return e;
}

// A definition (no numeric content), with the reason it has none.
inline AuditEntry make_definition(AuditEntry e, std::string reason) {
  e.kind = EntryKind::definition;
  e.reason = std::move(reason);
  return e;
}

}  // namespace puma::equation_audit
