#include "audit_report.hpp"

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "markdown_table.hpp"
#include "output.hpp"
#include "puma560/output/number_format.hpp"

namespace puma::equation_audit {
namespace {

struct Range {
  const char* name;
  const char* prefix;
  int first, last;
};
constexpr Range kRanges[] = {
    {"(1.2)-(1.76)", "1.", 2, 76}, {"(3.1)-(3.65)", "3.", 1, 65}, {"(D.1)-(D.19)", "D.", 1, 19}};

std::string number_text(double v) { return std::isfinite(v) ? scientific(v, 3) : "inf"; }

std::string tests_text(const AuditEntry& e) {
  if (e.tests.empty()) return "—";
  std::string s;
  for (const auto& t : e.tests) s += (s.empty() ? "" : ", ") + ("`" + t + "`");
  return s;
}

// A Markdown table cell; an empty one shows a dash.
std::string cell(const std::string& s) {
  const std::string out = puma::analysis::markdown_table_cell(s);
  return out.empty() ? "—" : out;
}

bool failing(Classification c) {
  return c == Classification::typo || c == Classification::substantive ||
         c == Classification::unresolved;
}

std::map<Classification, int> counts(const AuditResult& r) {
  std::map<Classification, int> n;
  for (const auto& x : r.results) ++n[x.classification];
  return n;
}

constexpr Classification kOrder[] = {
    Classification::holds,         Classification::holds_up_to_notation, Classification::typo,
    Classification::substantive,   Classification::unresolved,           Classification::definition,
    Classification::not_auditable, Classification::text_erratum};

// Findings outside the three audited ranges, kept from the earlier hand-written errata; they
// are checked by the tests named, not re-derived by this program.
constexpr const char* kOutsideTheRanges = R"(
## Outside the audited ranges (checked by tests, not by this program)

Dynamics, §1.3.5 (the issue's ranges stop at (1.76)):

| eq. | as printed | corrected | checked by |
|---|---|---|---|
| (1.79), size of B | `n × (n−1)/2` | `n × n(n−1)/2` (one column per product `q̇_j q̇_k`, j < k: 15 for the PUMA) | `Dynamics.FactorisedFormReproducesCoriolisTorque` |
| (1.79), names | `C(q)` is used for the centrifugal matrix acting on `[q̇²]` | the library calls that matrix `C_centrifugal` and keeps `C(q, q̇)` for the full Coriolis/centrifugal matrix (`C q̇ = B[q̇q̇] + C_cent[q̇²]`) that the passive law needs (`proofs/coriolis_matrix.md`) | `Dynamics.FactorisedFormReproducesCoriolisTorque` |
| (1.80) | `F_e,i e^{−\|q̇_i\|^{B_i}} Sign(q̇_i)`: the exponent of a velocity | `F_s,i exp(−(\|q̇_i\|/q̇_s,i)^{δ_i}) sgn(q̇_i)` with a velocity scale `q̇_s,i`, dimensionless; the Coulomb level differs with the sense of motion in the source data | `Dynamics.FrictionIsLinkSideCoulombViscousAndStribeck` |
| (1.81) | the matrix form omits the Stribeck term of (1.80) | the library implements (1.80) in full; (1.81) is its special case with `F_e = 0` | same |

The planar reduced model (§3.3, Annex D): its closed-form dynamics (not given by the thesis) and the
text of §3.3 ("the torques of joints 1, 4, 6 are zero": joint 1 needs a holding torque) are in
`proofs/errata_planar.md`; the trajectory decisions in `proofs/trajectories.md`; the controllers
in `proofs/hybrid_control.md` (including the classification of the printed (3.51)-(3.53)).

Branch labels of the inverse kinematics (not specified by the thesis): the library labels the
eight solutions by geometry (`lib/puma560/kinematics/inverse_kinematics.hpp`): shoulder `left` ⇔ the + root
of (1.31) ⇔ 1Px > 0; elbow `up` ⇔ `sign(1Px)·sign(d4 c3 − a3 s3) < 0`; wrist `no_flip` ⇔ s5 ≥ 0.
Checked by `InverseKinematics.BranchLabelsMatchTheGeometryOfEachSolution`.
)";

}  // namespace

std::vector<RangeCoverage> coverage(const AuditResult& r) {
  std::map<std::string, int> best;  // number -> 3 numeric, 2 definition, 1 not auditable
  for (const AuditEntry& e : r.entries) {
    const int rank = e.kind == EntryKind::numeric         ? 3
                     : e.kind == EntryKind::definition    ? 2
                     : e.kind == EntryKind::not_auditable ? 1
                                                          : 0;
    for (const auto& n : e.numbers) best[n] = std::max(best[n], rank);
  }
  std::vector<RangeCoverage> out;
  for (const Range& g : kRanges) {
    RangeCoverage c;
    c.name = g.name;
    for (int k = g.first; k <= g.last; ++k) {
      const std::string n = std::string(g.prefix) + std::to_string(k);
      ++c.total;
      const auto it = best.find(n);
      const int rank = it == best.end() ? 0 : it->second;
      if (rank == 3)
        ++c.numeric;
      else if (rank == 2)
        ++c.definition;
      else if (rank == 1)
        ++c.not_auditable;
      else
        c.missing.push_back("(" + n + ")");
    }
    out.push_back(c);
  }
  return out;
}

std::string audit_json(const AuditResult& r) {
  nlohmann::ordered_json j;
  j["format"] = "puma560-equation-audit/1";
  j["settings"] = {{"seed", r.settings.seed}, {"samples", r.settings.samples}};
  nlohmann::ordered_json cnt = nlohmann::ordered_json::object();
  const auto n = counts(r);
  for (Classification c : kOrder) cnt[to_string(c)] = n.count(c) ? n.at(c) : 0;
  j["counts"] = cnt;
  nlohmann::ordered_json cov = nlohmann::ordered_json::array();
  for (const auto& c : coverage(r))
    cov.push_back({{"range", c.name},
                   {"total", c.total},
                   {"numeric", c.numeric},
                   {"definition", c.definition},
                   {"not_auditable", c.not_auditable},
                   {"missing", c.missing}});
  j["coverage"] = cov;
  nlohmann::ordered_json entries = nlohmann::ordered_json::array();
  for (const auto& x : r.results) {
    const AuditEntry& e = *x.entry;
    nlohmann::ordered_json o;
    o["id"] = e.id;
    o["numbers"] = e.numbers;
    o["chapter"] = e.chapter;
    o["computes"] = e.computes;
    o["classification"] = to_string(x.classification);
    if (e.kind == EntryKind::numeric) {
      o["samples"] = x.samples;
      o["rejected_states"] = x.rejected_states;
      o["tolerance"] = e.tolerance;
      o["printed_failures"] = x.printed_failures;
      o["printed_max_deviation"] = std::isfinite(x.printed_max_deviation)
                                       ? nlohmann::ordered_json(x.printed_max_deviation)
                                       : nlohmann::ordered_json("inf");
      if (e.corrected) {
        o["corrected_failures"] = x.corrected_failures;
        o["corrected_max_deviation"] = std::isfinite(x.corrected_max_deviation)
                                           ? nlohmann::ordered_json(x.corrected_max_deviation)
                                           : nlohmann::ordered_json("inf");
      }
    }
    o["printed"] = e.printed_text;
    if (!e.corrected_text.empty()) o["corrected"] = e.corrected_text;
    if (!e.consequence.empty()) o["consequence"] = e.consequence;
    if (!e.notation_note.empty()) o["notation"] = e.notation_note;
    if (!e.reading_note.empty()) o["reading"] = e.reading_note;
    if (!e.reason.empty()) o["reason"] = e.reason;
    o["tests"] = e.tests;
    entries.push_back(o);
  }
  j["entries"] = entries;
  return j.dump(2) + "\n";
}

std::string audit_markdown(const AuditResult& r) {
  std::ostringstream o;
  o << "# Equation audit (seed " << r.settings.seed << ", " << r.settings.samples
    << " states per equation)\n\n";
  analysis::MarkdownTable entries({"eq.", "computes", "class", "samples",
                                   "printed max dev. (fails)", "corrected max dev. (fails)",
                                   "tol."});
  for (const auto& x : r.results) {
    const AuditEntry& e = *x.entry;
    if (e.kind != EntryKind::numeric) {
      entries.add_row({e.id, cell(e.computes), to_string(x.classification), "—", "—", "—", "—"});
      continue;
    }
    entries.add_row(
        {e.id, cell(e.computes), to_string(x.classification), std::to_string(x.samples),
         number_text(x.printed_max_deviation) + " (" + std::to_string(x.printed_failures) + ")",
         e.corrected ? number_text(x.corrected_max_deviation) + " (" +
                           std::to_string(x.corrected_failures) + ")"
                     : "—",
         number_text(e.tolerance)});
  }
  o << entries.str();
  analysis::MarkdownTable ranges(
      {"range", "numbers", "numeric", "definition", "not auditable", "missing"});
  for (const auto& c : coverage(r)) {
    std::string missing;
    for (const auto& m : c.missing) missing += (missing.empty() ? "" : ", ") + m;
    ranges.add_row({c.name, std::to_string(c.total), std::to_string(c.numeric),
                    std::to_string(c.definition), std::to_string(c.not_auditable),
                    missing.empty() ? "none" : missing});
  }
  o << "\n## Coverage\n\n" << ranges.str();
  return o.str();
}

std::string summary_text(const AuditResult& r) {
  std::ostringstream o;
  o << "equation_audit: " << r.entries.size() << " entries, " << r.settings.samples
    << " random states each (seed " << r.settings.seed << ")\n";
  const auto n = counts(r);
  for (Classification c : kOrder)
    o << "  " << to_string(c) << ": " << (n.count(c) ? n.at(c) : 0) << "\n";
  o << "coverage (numbers with an entry: numeric + definition + not auditable / total):\n";
  for (const auto& c : coverage(r)) {
    o << "  " << c.name << ": " << c.numeric + c.definition + c.not_auditable << "/" << c.total
      << " (numeric " << c.numeric << ", definition " << c.definition << ", not auditable "
      << c.not_auditable << ")";
    if (!c.missing.empty()) {
      o << ", missing";
      for (const auto& m : c.missing) o << " " << m;
    }
    o << "\n";
  }
  o << "not holding as printed:";
  for (const auto& x : r.results)
    if (failing(x.classification))
      o << " " << x.entry->id
        << (x.classification == Classification::unresolved ? "(UNRESOLVED)" : "");
  o << "\n";
  return o.str();
}

std::string errata_markdown(const AuditResult& r) {
  std::ostringstream o;
  o << "# Equation audit of the thesis: chapters 1 and 3, Annex D\n\n"
       "<!-- GENERATED FILE: do not edit by hand. Regenerate with\n"
       "       build/bin/equation_audit --errata proofs/errata.md\n"
       "     (analysis/equation_audit; the entries are in entries_chapter1.cpp, "
       "entries_chapter3.cpp,\n"
       "     entries_annex_d.cpp). tests/analysis/equation_audit checks that this file equals the "
       "output. -->\n\n"
       "Every numbered equation of (1.2)-(1.76), (3.1)-(3.65) and (D.1)-(D.19) has an entry in\n"
       "`analysis/equation_audit`: the formula typed in literally as printed, compared at random "
       "states\n"
       "with the verified library (`lib/`, itself checked against KDL and finite differences), "
       "with finite\n"
       "differences or with a closed property; the classification below is computed by the program "
       "from that\n"
       "comparison. A formula that fails is classified as a typographical or substantive error "
       "only if its\n"
       "corrected form, also implemented, passes at every state. Deviations per equation are in\n"
       "`equation_audit.json` / `equation_audit.md` of a run (`build/bin/equation_audit --out "
       "DIR`).\n\n";
  const auto n = counts(r);
  analysis::MarkdownTable classes({"class", "entries"});
  for (Classification c : kOrder)
    classes.add_row({to_string(c), std::to_string(n.count(c) ? n.at(c) : 0)});
  o << classes.str();
  analysis::MarkdownTable ranges({"range", "numbers", "audited numerically",
                                  "definitions / identities", "not auditable", "without entry"});
  for (const auto& c : coverage(r))
    ranges.add_row({c.name, std::to_string(c.total), std::to_string(c.numeric),
                    std::to_string(c.definition), std::to_string(c.not_auditable),
                    std::to_string(c.missing.size())});
  o << "\n" << ranges.str();

  analysis::MarkdownTable errors(
      {"eq.", "class", "as printed", "corrected", "consequence", "checked by"});
  for (const auto& x : r.results) {
    if (!failing(x.classification)) continue;
    const AuditEntry& e = *x.entry;
    std::string printed = e.printed_text;
    if (!e.reading_note.empty()) printed += " (reading: " + e.reading_note + ")";
    errors.add_row({e.id, to_string(x.classification), cell(printed), cell(e.corrected_text),
                    cell(e.consequence), cell(tests_text(e))});
  }
  o << "\n## Equations that do not hold as printed\n\n" << errors.str();
  analysis::MarkdownTable text_errata({"where", "as printed", "corrected"});
  for (const auto& x : r.results)
    if (x.classification == Classification::text_erratum)
      text_errata.add_row(
          {x.entry->id, cell(x.entry->printed_text), cell(x.entry->corrected_text)});
  o << "\n## Errata in the text (found by reading, no numeric content)\n\n" << text_errata.str();

  analysis::MarkdownTable notation({"eq.", "computes", "note", "checked by"});
  for (const auto& x : r.results)
    if (x.classification == Classification::holds_up_to_notation) {
      std::string note = x.entry->notation_note;
      if (!x.entry->reading_note.empty()) note += " (reading: " + x.entry->reading_note + ")";
      notation.add_row(
          {x.entry->id, cell(x.entry->computes), cell(note), cell(tests_text(*x.entry))});
    }
  o << "\n## Holds up to notation\n\n" << notation.str();

  o << "\n## Holds as printed\n\n";
  for (const char* ch : {"1", "3", "D"}) {
    std::string list;
    for (const auto& x : r.results)
      if (x.classification == Classification::holds && x.entry->chapter == ch)
        list += (list.empty() ? "" : ", ") + x.entry->id;
    o << "- " << (std::string(ch) == "D" ? "Annex D" : "Chapter " + std::string(ch)) << ": "
      << (list.empty() ? "none" : list) << "\n";
  }
  o << "\nReading notes on equations that hold:\n\n";
  for (const auto& x : r.results)
    if (x.classification == Classification::holds && !x.entry->reading_note.empty())
      o << "- " << x.entry->id << ": " << x.entry->reading_note << "\n";

  analysis::MarkdownTable definitions({"eq.", "what", "why not compared"});
  for (const auto& x : r.results)
    if (x.classification == Classification::definition)
      definitions.add_row({x.entry->id, cell(x.entry->computes), cell(x.entry->reason)});
  o << "\n## Definitions, notation and identities (no numeric content)\n\n" << definitions.str();

  o << "\n## Not audited\n\n";
  bool any = false;
  for (const auto& x : r.results)
    if (x.classification == Classification::not_auditable) {
      o << "- " << x.entry->id << " (" << x.entry->computes << "): " << x.entry->reason << "\n";
      any = true;
    }
  for (const auto& c : coverage(r))
    for (const auto& m : c.missing) {
      o << "- " << m << ": no entry\n";
      any = true;
    }
  if (!any) o << "None: every number of the three ranges has an entry.\n";
  o << kOutsideTheRanges;
  return o.str();
}

}  // namespace puma::equation_audit
