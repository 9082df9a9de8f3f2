#include "program_options.hpp"

#include <cmath>
#include <cstdlib>
#include <exception>
#include <iostream>

#include "io/data_file.hpp"

namespace puma::analysis {

std::string data_file_note() {
  return "Every data file read (a --model file, scenario files, manifests, golden CSVs) must be\n"
         "a regular file of at most " +
         io::size_text(io::kMaxDataFileBytes) +
         ", each key known and given once; else exit 2 naming the file.\n";
}

void parse_arguments(
    int argc, char** argv, const char* help,
    const std::function<bool(const std::string& option, const OptionValue& value)>& handle) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const OptionValue value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError("option " + a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << help << data_file_note();
      std::exit(0);
    }
    if (!handle(a, value)) throw InputError("unknown argument '" + a + "' (see --help)");
  }
}

namespace {

// std::stoll of the whole of v; false when v is not exactly one integer.
bool whole_integer(const std::string& v, long long& n) {
  std::size_t used = 0;
  try {
    n = std::stoll(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  return !v.empty() && used == v.size();
}

}  // namespace

long long parse_integer_at_least(const std::string& option, const std::string& v, long long min) {
  long long n = 0;
  if (!whole_integer(v, n) || n < min)
    throw InputError(option + " expects an integer of at least " + std::to_string(min) + ", got '" +
                     v + "'");
  return n;
}

std::optional<double> parse_finite_number(const std::string& v) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(v, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (v.empty() || used != v.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

long long parse_integer_in(const std::string& option, const std::string& v, long long lo,
                           long long hi) {
  long long n = 0;
  if (!whole_integer(v, n) || n < lo || n > hi)
    throw InputError(option + " expects an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got '" + v + "'");
  return n;
}

std::uint64_t parse_seed(const std::string& v) {
  std::size_t used = 0;
  unsigned long long n = 0;
  try {
    if (!v.empty() && v[0] != '-') n = std::stoull(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (v.empty() || used != v.size())
    throw InputError("--seed expects a non-negative integer, got '" + v + "'");
  return n;
}

puma::Model load_model(const std::string& file) {
  try {
    return file.empty() ? puma::default_model() : puma::load_model_file(file);
  } catch (const puma::ModelError& e) {
    throw InputError(e.what());
  }
}

int run_main(const char* program, const std::function<int()>& run) {
  try {
    return run();
  } catch (const InputError& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << program << ": internal error: " << e.what() << "\n";
    return kExitInternal;
  } catch (...) {
    std::cerr << program << ": internal error\n";
    return kExitInternal;
  }
}

}  // namespace puma::analysis
