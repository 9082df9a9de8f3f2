// Fuzz target: the scenario file loader, parse_scenario (lib/puma560/scenario). A scenario that
// parses must also survive the documented round trip: parse_scenario(scenario_to_json(s)) is s
// (the same document, tests/support/scenario_document.hpp).
// Documented errors: ScenarioError. Anything else escaping, a failed round trip, an accepted
// input with a NUL byte, a crash or a sanitizer report is a bug.
#include <cstdlib>
#include <iostream>

#include "fuzz_input.hpp"
#include "puma560/scenario/scenario.hpp"
#include "support/scenario_document.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > puma::fuzz::kMaxInputBytes) return 0;
  const std::string text = puma::fuzz::as_text(data, size);
  puma::Scenario s;
  try {
    s = puma::parse_scenario(text, "<fuzz>");
  } catch (const puma::ScenarioError&) {
    return 0;
  }
  // A NUL byte is never part of a valid file (the strict parser refuses it rather than ignore
  // the bytes after it).
  if (text.find('\0') != std::string::npos) {
    std::cerr << "a scenario with a NUL byte was accepted\n";
    std::abort();
  }
  const std::string written = puma::scenario_to_json(s);
  // A valid scenario written back must parse (no ScenarioError is allowed here) and equal s.
  const puma::Scenario again = puma::parse_scenario(written, "<fuzz round trip>");
  const std::string difference = puma::testing::scenario_difference(again, s);
  if (!difference.empty()) {
    std::cerr << "scenario round trip changed the scenario (" << difference << "); written:\n"
              << written << "\n";
    std::abort();
  }
  return 0;
}
