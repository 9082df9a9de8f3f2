#include "variant_claims.hpp"

#include <algorithm>
#include <stdexcept>

#include "puma560/output/number_format.hpp"

namespace puma::claims {

namespace {

std::vector<Evaluation> judging(const std::vector<Evaluation>& ev, const std::string& name) {
  std::vector<Evaluation> out;
  for (const Evaluation& e : ev)
    if (judges(e, name)) out.push_back(e);
  return out;
}

// V's measured value and note: the evaluation's own when there is one (the usual case: a
// per-run claim, or the one pair V belongs to), else "subject: value" for each.
void describe(VariantVerdict& v) {
  if (v.evaluations.empty()) {
    v.measured = "not measured";
    v.note = "the variant's run does not cover what this claim measures";
    return;
  }
  if (v.evaluations.size() == 1) {
    v.measured = v.evaluations[0].measured;
    v.note = v.evaluations[0].note;
    return;
  }
  for (const Evaluation& e : v.evaluations) {
    v.measured += (v.measured.empty() ? "" : "; ") + e.subject + ": " + e.measured;
    if (!e.note.empty()) v.note += (v.note.empty() ? "" : "; ") + e.subject + ": " + e.note;
  }
}

std::vector<ExpectationCheck> check_expectation(const VariantRun& run,
                                                const std::vector<Claim>& claims) {
  std::vector<ExpectationCheck> out;
  const VariantExpectation& x = run.entry.expect;
  if (!x.status.empty()) {
    ExpectationCheck c;
    c.what = "status";
    for (const std::string& s : x.status) c.expected += (c.expected.empty() ? "" : " or ") + s;
    c.measured = run.facts.status;
    if (run.facts.status != "completed")
      c.measured += " at t = " + significant(run.facts.reached_s, 4) + " s";
    c.met = std::find(x.status.begin(), x.status.end(), run.facts.status) != x.status.end();
    out.push_back(c);
  }
  for (const auto& [id, verdict] : x.claims) {
    ExpectationCheck c;
    c.what = "claim " + id;
    c.expected = to_string(verdict);
    c.measured = "the claim does not judge " + run.entry.variant_of;
    for (const Claim& cl : claims) {
      if (cl.id != id) continue;
      for (const VariantVerdict& v : cl.variants)
        if (v.variant == run.facts.name) {
          c.measured = to_string(v.verdict);
          c.met = v.verdict == verdict;
        }
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace

bool judges(const Evaluation& e, const std::string& name) {
  return std::find(e.runs.begin(), e.runs.end(), name) != e.runs.end();
}

std::vector<ExperimentFacts> substitute(const std::vector<ExperimentFacts>& reference,
                                        const VariantRun& variant) {
  std::vector<ExperimentFacts> out;
  bool found = false;
  for (const ExperimentFacts& f : reference) {
    if (f.name == variant.facts.name)
      throw std::invalid_argument("variant " + variant.entry.file + ": its scenario name '" +
                                  f.name + "' is the name of a reference experiment");
    if (f.name == variant.entry.variant_of) {
      found = true;
      out.push_back(variant.facts);
    } else {
      out.push_back(f);
    }
  }
  if (!found)
    throw std::invalid_argument("variant " + variant.entry.file + ": variant_of '" +
                                variant.entry.variant_of + "' names no reference experiment");
  return out;
}

ClaimsTable evaluate_claims_table(std::vector<ExperimentFacts> reference,
                                  const std::vector<VariantRun>& variants,
                                  const Criteria& criteria) {
  std::sort(reference.begin(), reference.end(),
            [](const ExperimentFacts& a, const ExperimentFacts& b) { return a.name < b.name; });
  ClaimsTable t;
  t.claims = evaluate_claims(reference, criteria);
  for (const VariantRun& run : variants) {
    const std::vector<Claim> with_v = evaluate_claims(substitute(reference, run), criteria);
    for (std::size_t k = 0; k < t.claims.size(); ++k) {
      Claim& ref = t.claims[k];
      VariantVerdict v;
      v.variant = run.facts.name;
      v.variant_of = run.entry.variant_of;
      v.evaluations = judging(with_v[k].evaluations, v.variant);
      const std::vector<Evaluation> of_e = judging(ref.evaluations, v.variant_of);
      if (v.evaluations.empty() && of_e.empty()) continue;  // the claim does not judge E
      v.verdict = combine(v.evaluations);
      v.reference_verdict = combine(of_e);
      v.set_verdict = with_v[k].verdict;
      describe(v);
      ref.variants.push_back(std::move(v));
    }
    VariantResult r;
    r.entry = run.entry;
    r.facts = run.facts;
    r.checks = check_expectation(run, t.claims);
    r.demonstrates_finding =
        !r.checks.empty() && std::all_of(r.checks.begin(), r.checks.end(),
                                         [](const ExpectationCheck& c) { return c.met; });
    t.variants.push_back(std::move(r));
  }
  t.experiments = std::move(reference);
  return t;
}

}  // namespace puma::claims
