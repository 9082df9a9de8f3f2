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

const char* kDescription =
    "Audits the numbered equations (1.2)-(1.76), (3.1)-(3.65) and (D.1)-(D.19) of the thesis:\n"
    "each formula as printed is compared at random states with the verified library, finite\n"
    "differences or a closed property, and classified: holds, holds up to notation,\n"
    "typographical error or substantive error (the corrected form must then pass), definition,\n"
    "not auditable.\n"
    "Writes OUT/equation_audit.json (format puma560-equation-audit/1; byte-identical for any\n"
    "--threads) and OUT/equation_audit.md; --errata FILE also writes the generated errata\n"
    "(proofs/errata.md).\n";

int run(int argc, char** argv) {
  namespace pa = puma::analysis;
  puma::equation_audit::AuditSettings settings;
  settings.threads = 2;
  fs::path out = "reports/equation_audit";
  std::string model_file, errata;
  bool quiet = false;
  pa::ProgramApp app("equation_audit", kDescription,
                     {.exit_statuses = {.ran = "(whatever it found)"}});
  pa::add_samples_option(app, settings.samples, 1, 1'000'000, "random states per equation");
  pa::add_seed_option(app, settings.seed);
  pa::add_threads_option(app, settings.threads, 1024);
  pa::add_model_option(app, model_file);
  pa::add_out_option(app, out);
  pa::add_path_option(app, "--errata", errata, "FILE", "where to write the generated errata");
  pa::add_quiet_option(app, quiet);
  pa::parse(app, argc, argv);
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
