// The gain_margins results as JSON (format puma560-gain-margins/1), a Markdown report and the
// one-screen summary. No timings or thread counts: byte-identical for any --threads.
#pragma once

#include <string>
#include <vector>

#include "confirmation.hpp"
#include "sweep.hpp"

namespace puma::gain_margins {

struct Report {
  SweepResult sweep;
  std::vector<BoundaryConfirmation> confirmations;
  std::vector<ModelCheck> model_checks;
  // The textbook loops: the DNL position loop's closed-form ZOH limit 2 K_v / K_p against
  // the bisected one (set by main).
  double dnl_zoh_limit_closed_form_s = 0;
};

std::string report_json(const Report& r);
std::string report_markdown(const Report& r);
std::string summary_text(const Report& r);

}  // namespace puma::gain_margins
