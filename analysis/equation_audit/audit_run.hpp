// Runs the audit: every numeric entry at `samples` random states (a per-entry stream of the
// seed, so results do not depend on the thread count), and classifies it from the comparison.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "audit_entry.hpp"

namespace puma::equation_audit {

enum class Classification {
  holds,                 // printed = reference at every sample
  holds_up_to_notation,  // same, with a notation note (a label, a symbol, an implicit reading)
  typo,                  // printed fails, the corrected form passes, the error is a slip
  substantive,           // printed fails, the corrected form passes, the error changes the result
  unresolved,            // printed fails and no corrected form passes: the audit is incomplete
  definition,            // no numeric content
  not_auditable,         // numeric content the audit cannot check
  text_erratum,          // an erratum in the text, found by reading
};
std::string to_string(Classification c);

struct EntryResult {
  const AuditEntry* entry = nullptr;
  Classification classification = Classification::definition;
  int samples = 0;                   // states compared
  int printed_failures = 0;          // states where the printed form exceeds the tolerance
  double printed_max_deviation = 0;  // max over states (+inf when non-finite)
  int corrected_failures = 0;
  double corrected_max_deviation = 0;
  int rejected_states = 0;  // draws refused by the entry's accept()
};

struct AuditSettings {
  std::uint64_t seed = 1;
  int samples = 200;
  int threads = 1;
};

struct AuditResult {
  AuditSettings settings;
  std::vector<AuditEntry> entries;
  std::vector<EntryResult> results;  // same order as entries
};

// Deviation of a printed vector from the reference: max|p - r| / max(1, max|r|); +inf when
// the sizes differ or a value is not finite.
double deviation(const Eigen::VectorXd& printed, const Eigen::VectorXd& reference);

// The random state of sample `index` of entry `entry_index` (before the entry's adjust).
AuditState random_state(std::uint64_t seed, std::size_t entry_index, std::uint64_t draw);

EntryResult audit_entry(const AuditContext& context, const AuditEntry& entry,
                        std::size_t entry_index, const AuditSettings& settings);

// Throws std::invalid_argument when samples < 1 or threads < 1.
AuditResult run_audit(const AuditContext& context, std::vector<AuditEntry> entries,
                      const AuditSettings& settings);

}  // namespace puma::equation_audit
