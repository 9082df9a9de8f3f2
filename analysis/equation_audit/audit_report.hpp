// Renderings of an audit result: equation_audit.json (every entry, status, deviations),
// equation_audit.md, the one-screen summary, and proofs/errata.md (generated; it contains no
// sample-dependent numbers, so it is the same for any --samples that reaches the same
// classifications, and a test compares the committed file with it).
#pragma once

#include <string>
#include <vector>

#include "audit_run.hpp"

namespace puma::equation_audit {

// Coverage of one numbered range: how many of its numbers an entry covers, by kind.
struct RangeCoverage {
  std::string name;  // "(1.2)-(1.76)"
  int total = 0;
  int numeric = 0;                   // covered by a numeric entry
  int definition = 0;                // only by definition entries
  int not_auditable = 0;             // only by not-auditable entries
  std::vector<std::string> missing;  // numbers no entry covers
};
std::vector<RangeCoverage> coverage(const AuditResult& r);

std::string audit_json(const AuditResult& r);
std::string audit_markdown(const AuditResult& r);
std::string summary_text(const AuditResult& r);
std::string errata_markdown(const AuditResult& r);

}  // namespace puma::equation_audit
