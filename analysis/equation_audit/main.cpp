// equation_audit: implements every numbered equation of thesis chapters 1 and 3 and Annex D
// that the project uses literally as printed, compares it with the verified implementation at
// random states and classifies it (holds, holds up to notation, typographical or substantive
// error); writes OUT/equation_audit.json (puma560-equation-audit/1), OUT/equation_audit.md and,
// with --errata FILE, the generated proofs/errata.md.
// Exit status: 0 when it ran (whatever it found), 2 on bad usage or bad input, 3 on an
// internal error.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>

#include "audit_report.hpp"
#include "audit_run.hpp"
#include "output.hpp"
#include "program_options.hpp"
#include "puma560/output/number_format.hpp"

namespace fs = std::filesystem;

namespace {

const char* kHelp =
    "usage: equation_audit [--samples N] [--seed S] [--threads T] [--model FILE] [--out DIR]\n"
    "                      [--errata FILE] [--quiet]\n"
    "\n"
    "Audits the numbered equations (1.2)-(1.76), (3.1)-(3.65) and (D.1)-(D.19) of the thesis: "
    "each\n"
    "formula as printed is compared at N random states (default 200) with the verified library, "
    "finite\n"
    "differences or a closed property, and classified: holds, holds up to notation, typographical "
    "error\n"
    "or substantive error (the corrected form must then pass), definition, not auditable.\n"
    "Writes OUT/equation_audit.json (format puma560-equation-audit/1; byte-identical for any "
    "--threads)\n"
    "and OUT/equation_audit.md (default OUT: reports/equation_audit); --errata FILE also writes "
    "the\n"
    "generated errata (proofs/errata.md). --seed S (default 1), --threads T (default 2).\n"
    "Exit status: 0 when it ran (whatever it found), 2 on bad usage or bad input, 3 on an "
    "internal\n"
    "error.\n";

int run(int argc, char** argv) {
  puma::equation_audit::AuditSettings settings;
  settings.threads = 2;
  fs::path out = "reports/equation_audit";
  std::string model_file, errata;
  bool quiet = false;
  puma::analysis::parse_arguments(
      argc, argv, kHelp, [&](const std::string& a, const puma::analysis::OptionValue& value) {
        if (a == "--samples")
          settings.samples =
              static_cast<int>(puma::analysis::parse_integer_in(a, value(), 1, 1000000));
        else if (a == "--seed")
          settings.seed = puma::analysis::parse_seed(value());
        else if (a == "--threads")
          settings.threads =
              static_cast<int>(puma::analysis::parse_integer_in(a, value(), 1, 1024));
        else if (a == "--model")
          model_file = value();
        else if (a == "--out")
          out = value();
        else if (a == "--errata")
          errata = value();
        else if (a == "--quiet")
          quiet = true;
        else
          return false;
        return true;
      });
  const puma::Model model = puma::analysis::load_model(model_file);
  puma::analysis::create_output_folder(out);
  puma::analysis::check_output_writable(out, ".equation_audit_write_test");
  const auto start = std::chrono::steady_clock::now();
  if (!quiet)
    std::cerr << "equation_audit: auditing " << settings.samples << " states per equation...\n";
  const auto context = puma::equation_audit::make_context(model);
  const auto result =
      puma::equation_audit::run_audit(context, puma::equation_audit::all_entries(), settings);
  puma::analysis::write_file(out / "equation_audit.json", puma::equation_audit::audit_json(result));
  puma::analysis::write_file(out / "equation_audit.md",
                             puma::equation_audit::audit_markdown(result));
  if (!errata.empty())
    puma::analysis::write_file(errata, puma::equation_audit::errata_markdown(result));
  if (!quiet) {
    std::cout << puma::equation_audit::summary_text(result);
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "wrote " << (out / "equation_audit.json").string() << ", equation_audit.md"
              << (errata.empty() ? "" : ", " + errata) << " in " << puma::significant(s, 6)
              << " s\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return puma::analysis::run_main("equation_audit", [&] { return run(argc, argv); });
}
