#include "report_findings.hpp"

#include <fstream>
#include <sstream>

namespace puma::cli {

namespace fs = std::filesystem;

namespace {

std::string string_at(const Json& j, const char* key) {
  return j.contains(key) && j.at(key).is_string() ? j.at(key).get<std::string>() : "";
}

double number_at(const Json& j, const char* key) {
  return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : 0.0;
}

// The run of an experiment entry of claims.json, when it did not complete.
std::optional<StoppedRun> stopped_run(const Json& experiment, bool variant) {
  if (!experiment.contains("simulation")) return std::nullopt;
  const Json& sim = experiment.at("simulation");
  const std::string status = string_at(sim, "status");
  if (status.empty() || status == "completed") return std::nullopt;
  return StoppedRun{.name = string_at(experiment, "name"),
                    .variant = variant,
                    .status = status,
                    .reached_s = number_at(sim, "reached_s"),
                    .planned_end_s = number_at(sim, "planned_end_s"),
                    .message = string_at(sim, "message")};
}

ClaimFinding claim_finding(const Json& c) {
  const Json& ref = c.at("reference");
  return ClaimFinding{.id = string_at(c, "id"),
                      .text = string_at(c, "text"),
                      .verdict = string_at(ref, "verdict"),
                      .measured = string_at(ref, "measured"),
                      .thesis_value = string_at(c, "thesis_value")};
}

VariantFinding variant_finding(const Json& v) {
  const Json& sim = v.at("experiment").at("simulation");
  return VariantFinding{.name = string_at(v, "name"),
                        .variant_of = string_at(v, "variant_of"),
                        .choice = string_at(v, "choice"),
                        .finding = string_at(v, "finding"),
                        .status = string_at(sim, "status"),
                        .demonstrates_finding = v.value("demonstrates_finding", false)};
}

}  // namespace

Json read_json_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return Json(Json::value_t::discarded);
  std::ostringstream s;
  s << in.rdbuf();
  return Json::parse(s.str(), nullptr, false);
}

std::optional<ClaimsFindings> read_claims_findings(const fs::path& dir) {
  const Json j = read_json_file(dir / "thesis_claims" / "claims.json");
  if (j.is_discarded() || !j.is_object() || !j.contains("claims")) return std::nullopt;
  try {
    ClaimsFindings f;
    for (const Json& c : j.at("claims")) f.claims.push_back(claim_finding(c));
    for (const Json& e : j.value("experiments", Json::array())) {
      ++f.reference_runs;
      if (auto run = stopped_run(e, false)) f.stopped_runs.push_back(*run);
    }
    for (const Json& v : j.value("variants", Json::array())) {
      f.variants.push_back(variant_finding(v));
      if (auto run = stopped_run(v.at("experiment"), true)) {
        const Json status = v.value("expect", Json::object()).value("status", Json::array());
        for (const Json& x : status.is_array() ? status : Json::array({status}))
          if (x.is_string()) run->expected_statuses.push_back(x.get<std::string>());
        f.stopped_runs.push_back(*run);
      }
    }
    return f;
  } catch (const Json::exception&) {
    return std::nullopt;  // a claims.json of another format: no findings panel
  }
}

}  // namespace puma::cli
