#include "program_options.hpp"

#include <cmath>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <set>

#include "puma560/io/data_file.hpp"
#include "puma560/output/atomic_file.hpp"
#include "puma560/output/printable.hpp"
#include "puma560/output/standard_streams.hpp"

namespace puma::analysis {

std::string data_file_note() {
  return "Every data file read (the model file, scenario files, manifests, golden CSVs) must be\n"
         "a regular file of at most " +
         io::size_text(io::kMaxDataFileBytes) +
         ", each key known and given once; else exit 2 naming the file.\n";
}

void parse_arguments(
    int argc, char** argv, const char* help,
    const std::function<bool(const std::string& option, const OptionValue& value)>& handle,
    const std::set<std::string>& repeatable) {
  std::set<std::string> seen;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const OptionValue value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError("option " + a + " needs a value");
      std::string v = argv[++i];
      if (v.empty()) throw InputError("option " + a + " needs a value, got an empty one");
      return v;
    };
    if (a == "--help" || a == "-h") {
      std::cout << help << data_file_note();
      throw HelpShown{};
    }
    if (!handle(a, value))
      throw InputError("unknown argument '" + puma::printable(a) + "' (see --help)");
    // The last of two values silently winning is two meanings for one run.
    if (a.rfind("--", 0) == 0 && !repeatable.contains(a) && !seen.insert(a).second)
      throw InputError("option " + a + " given more than once");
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

std::vector<std::string> parse_list(const std::string& option, const std::string& v,
                                    std::size_t max_items) {
  std::vector<std::string> items;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = v.find(',', begin);
    items.push_back(
        v.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].empty())
      throw InputError(option + ": an empty item in '" + puma::printable(v) + "'");
    for (std::size_t j = 0; j < i; ++j)
      if (items[j] == items[i])
        throw InputError(option + ": '" + puma::printable(items[i]) + "' given twice");
  }
  if (items.size() > max_items)
    throw InputError(option + ": at most " + std::to_string(max_items) + " items, got " +
                     std::to_string(items.size()));
  return items;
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
                     std::to_string(hi) + "], got '" + puma::printable(v) + "'");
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
    throw InputError("--seed expects a non-negative integer, got '" + puma::printable(v) + "'");
  return n;
}

puma::Model load_model(const std::string& file) {
  try {
    return file.empty() ? puma::default_model() : puma::load_model_file(file);
  } catch (const puma::ModelError& e) {
    throw InputError(e.what());
  }
}

namespace {

int run_checked(const char* program, const std::function<int()>& run) {
  auto message = [](const std::exception& e) { return puma::printable_message(e.what()); };
  try {
    return run();
  } catch (const HelpShown&) {
    return kExitOk;
  } catch (const InputError& e) {
    std::cerr << program << ": " << message(e) << "\n";
    return kExitUsage;
  } catch (const puma::WriteError& e) {
    std::cerr << program << ": " << message(e) << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << program << ": internal error: " << message(e) << "\n";
    return kExitInternal;
  } catch (...) {
    std::cerr << program << ": internal error\n";
    return kExitInternal;
  }
}

}  // namespace

int run_main(const char* program, const std::function<int()>& run) {
  puma::prepare_checked_output();
  const int code = run_checked(program, run);
  if (const std::optional<std::string> error = puma::standard_output_error()) {
    std::cerr << program << ": cannot write to standard output: " << *error << "\n";
    return kExitUsage;
  }
  return code;
}

}  // namespace puma::analysis
