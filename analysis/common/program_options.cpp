#include "program_options.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "cli11_rules.hpp"
#include "puma560/io/data_file.hpp"
#include "puma560/output/atomic_file.hpp"
#include "puma560/output/number_format.hpp"
#include "puma560/output/printable.hpp"
#include "puma560/output/standard_streams.hpp"

namespace puma::analysis {

std::string data_file_note() {
  return "Every data file read (the model file, scenario files, manifests, golden CSVs) must be\n"
         "a regular file of at most " +
         io::size_text(io::kMaxDataFileBytes) +
         ", each key known and given once; else exit 2 naming the file.\n";
}

namespace {

using cli11_rules::all_options;
using cli11_rules::is_flag;

constexpr std::size_t kHelpWidth = 100;    // columns of the --help text
constexpr std::size_t kOptionColumn = 28;  // where the options' descriptions start

// `text` word-wrapped in `width` columns; its own line breaks are kept, and a line's indent
// is kept on the lines it wraps into (" - a list item").
std::string wrap(const std::string& text, std::size_t width) {
  std::string out;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(begin, end - begin);
    const std::size_t indent_size = std::min(line.find_first_not_of(' '), line.size());
    const std::string indent(indent_size, ' ');
    std::istringstream words(line.substr(indent_size));
    std::string word, current = indent;
    while (words >> word) {
      if (current.size() > indent_size && current.size() + 1 + word.size() > width) {
        out += current + '\n';
        current = indent;
      }
      current += (current.size() > indent_size ? " " : "") + word;
    }
    out += current + (end < text.size() ? "\n" : "");
    begin = end + 1;
  }
  return out;
}

// CLI11's formatter with the options' descriptions word-wrapped beside the option column,
// the default after the description and the placeholder alone after the name ("--out DIR").
class HelpFormatter : public CLI::Formatter {
 public:
  HelpFormatter() {
    column_width(kOptionColumn);
    label("Usage", "usage");
  }
  // The usage line first, as in every Unix tool, then what the program does.
  std::string make_help(const CLI::App* app, std::string name,
                        CLI::AppFormatMode mode) const override {
    if (mode == CLI::AppFormatMode::Sub) return make_expanded(app);
    return make_usage(app, name) + "\n" + make_description(app) + make_positionals(app) +
           make_groups(app, mode) + make_subcommands(app, mode) + "\n" + make_footer(app);
  }
  std::string make_description(const CLI::App* app) const override {
    return wrap(CLI::Formatter::make_description(app), kHelpWidth);
  }
  std::string make_subcommand(const CLI::App* sub) const override {
    std::stringstream out;
    CLI::detail::format_help(out, sub->get_name(),
                             wrap(sub->get_description(), kHelpWidth - kOptionColumn),
                             kOptionColumn);
    return out.str();
  }
  std::string make_option_opts(const CLI::Option* opt) const override {
    std::string s;
    if (!is_flag(*opt) && !opt->get_type_name().empty()) s += " " + opt->get_type_name();
    if (opt->get_required()) s += " (required)";
    return s;
  }
  std::string make_option_desc(const CLI::Option* opt) const override {
    std::string d = opt->get_description();
    if (!opt->get_default_str().empty()) d += " (default " + opt->get_default_str() + ")";
    for (const CLI::Option* other : opt->get_excludes())
      d += " (not with " + other->get_name() + ")";
    return wrap(d, kHelpWidth - kOptionColumn);
  }
};

// The fewest significant digits that read back as x, in fixed notation from 1e-4 to 1e17
// (0.1, 0.0001, 1000) and in scientific notation below (1e-07).
std::string shortest(double x) {
  int digits = 1;
  for (; digits < 17; ++digits)
    if (std::strtod(puma::significant(x, digits).c_str(), nullptr) == x) break;
  const int exponent = x == 0 ? 0 : static_cast<int>(std::floor(std::log10(std::abs(x))));
  if (exponent >= digits && exponent < 17) digits = exponent + 1;  // 1000, not 1e+03
  return puma::significant(x, digits);
}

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

std::string got(const std::string& v) { return ", got '" + puma::printable(v) + "'"; }

// "in [0, 5] m" or "greater than 0": `range` after a noun.
std::string stated(const NumberRange& range) {
  const std::string r = range_text(range);
  return (r.front() == '[' || r.front() == '(' ? "in " : "") + r;
}

// The last of two values silently winning is two meanings for one run: CLI11's default for
// options and flags (TakeLast) becomes a refusal; a flag takes no value.
void hold_to_conventions(CLI::App& app) {
  std::vector<CLI::App*> apps = {&app};
  for (std::size_t i = 0; i < apps.size(); ++i)
    for (CLI::App* sub : apps[i]->get_subcommands([](CLI::App*) { return true; }))
      apps.push_back(sub);
  for (CLI::App* a : apps)
    for (CLI::Option* opt : a->get_options()) {
      if (opt == a->get_help_ptr()) continue;
      if (opt->get_multi_option_policy() == CLI::MultiOptionPolicy::TakeLast)
        opt->multi_option_policy(CLI::MultiOptionPolicy::Throw);
      if (is_flag(*opt)) opt->disable_flag_override();
    }
}

// "option --out needs a value DIR, got an empty one" for the first option given "".
void refuse_empty_values(const CLI::App& app) {
  for (const CLI::Option* opt : all_options(app)) {
    if (is_flag(*opt)) continue;
    for (const std::string& r : opt->results())
      if (r.empty())
        throw InputError("option " + opt->get_name() + " needs a value " + opt->get_type_name() +
                         ", got an empty one");
  }
}

// The options of `app` (and its subcommands: two modes may each have an --out) whose name
// `message` starts with, followed by `separator`.
std::vector<const CLI::Option*> options_named_in(const CLI::App& app, const std::string& message,
                                                 const std::string& separator) {
  std::vector<const CLI::Option*> named;
  for (const CLI::Option* opt : all_options(app))
    if (message.rfind(opt->get_name() + separator, 0) == 0) named.push_back(opt);
  return named;
}

// "option --out needs a value DIR", "option --variant needs 2 values DIR LABEL".
std::string needs_value(const CLI::Option& opt) {
  const int n = opt.get_items_expected_min();
  return "option " + opt.get_name() + " needs " +
         (n > 1 ? std::to_string(n) + " values " : std::string("a value ")) + opt.get_type_name();
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

void set_help(CLI::App& app, const std::string& footer) {
  app.formatter(std::make_shared<HelpFormatter>());
  std::string d = app.get_description();
  if (!d.empty() && d.back() == '\n') d.pop_back();  // CLI11 ends the description with one
  app.description(d);
  std::string f = footer + data_file_note();
  if (!f.empty() && f.back() == '\n') f.pop_back();  // CLI11 ends the footer with a newline
  app.footer(f);
  app.set_help_flag("-h,--help", "prints this help and exits (status 0)");
}

std::string exit_status_note(const ExitStatuses& statuses) {
  // 89 columns: the width the programs' hand-wrapped help paragraphs kept.
  constexpr std::size_t kNoteWidth = 89;
  const std::string ran = statuses.ran.empty() ? "" : " " + statuses.ran;
  const std::string failed = statuses.check_failed.empty() ? "" : ", 1 " + statuses.check_failed;
  return wrap("Exit status: 0 when it ran" + ran + failed + ", 2 on bad usage or " +
                  statuses.bad_input + ", 3 on an internal error.",
              kNoteWidth) +
         "\n";
}

std::string footer_text(const HelpFooter& footer) {
  return (footer.prints.empty() ? "" : footer.prints + "\n") +
         exit_status_note(footer.exit_statuses);
}

ProgramApp::ProgramApp(const std::string& name, const std::string& description,
                       const HelpFooter& footer)
    : CLI::App(description, name) {
  set_help(*this, footer_text(footer));
}

// CLI11 2.1's messages (CLI/Error.hpp) name the option first: "--out: At Most 1 required but
// received 2", "--out: 1 required DIR missing", "--seed: expects ...", "--out is required",
// "quiet was given a disallowed flag override", "--a excludes --b".
InputError usage_error(const CLI::App& app, const CLI::ParseError& e) {
  const std::string what = e.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    const std::vector<std::string> extra = app.remaining(true);
    return InputError("unknown argument '" + puma::printable(extra.empty() ? what : extra.front()) +
                      "' (see --help)");
  }
  if (dynamic_cast<const CLI::ValidationError*>(&e)) {
    for (const CLI::Option* opt : options_named_in(app, what, ": ")) {
      const std::string message = what.substr(opt->get_name().size() + 2);
      return InputError(opt->get_name() + (message.rfind(':', 0) == 0 ? "" : " ") + message);
    }
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e)) {
    const std::string flag_override = " was given a disallowed flag override";
    if (ends_with(what, flag_override))
      return InputError("option --" + what.substr(0, what.size() - flag_override.size()) +
                        " takes no value");
    const std::vector<const CLI::Option*> named = options_named_in(app, what, ": ");
    for (const CLI::Option* opt : named)
      if (opt->get_multi_option_policy() == CLI::MultiOptionPolicy::Throw &&
          static_cast<int>(opt->count()) > std::max(1, opt->get_items_expected_max()))
        return InputError("option " + opt->get_name() + " given more than once");
    if (!named.empty()) return InputError(needs_value(*named.front()));
  }
  if (dynamic_cast<const CLI::RequiredError*>(&e)) {
    for (const CLI::Option* opt : all_options(app))
      if (what == opt->get_name() + " is required")
        return InputError("missing required option " + opt->get_name() + " " +
                          opt->get_type_name());
    if (what == "A subcommand is required") {
      std::string modes;
      for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
        modes += (modes.empty() ? "" : ", ") + sub->get_name();
      return InputError("expected one of " + modes + " (see --help)");
    }
  }
  if (dynamic_cast<const CLI::ExcludesError*>(&e)) {
    const std::string excludes = " excludes ";
    const std::size_t at = what.find(excludes);
    if (at != std::string::npos)
      return InputError(what.substr(0, at) + " and " + what.substr(at + excludes.size()) +
                        " exclude each other");
  }
  return InputError(puma::printable(what) + " (see --help)");
}

void parse(CLI::App& app, int argc, char** argv) {
  hold_to_conventions(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    throw HelpShown{};
  } catch (const CLI::ParseError& e) {
    refuse_empty_values(app);
    throw usage_error(app, e);
  }
  refuse_empty_values(app);
  if (const std::optional<std::string> refusal =
          cli11_rules::flag_value_refusal(app, std::vector<std::string>(argv + 1, argv + argc)))
    throw InputError(*refusal);
  // CLI11 keeps a "--" (its end of the options) among the extras but does not count it as one.
  if (const std::vector<std::string> extra = app.remaining(true); !extra.empty())
    throw InputError("unknown argument '" + puma::printable(extra.front()) + "' (see --help)");
}

CLI::Validator integer_in(long long lo, long long hi) {
  return {[lo, hi](std::string& v) -> std::string {
            long long n = 0;
            if (whole_integer(v, n) && n >= lo && n <= hi) return "";
            return "expects an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                   "]" + got(v);
          },
          ""};
}

CLI::Validator non_negative_integer() {
  return {[](std::string& v) -> std::string {
            std::size_t used = 0;
            try {
              if (!v.empty() && v[0] != '-') (void)std::stoull(v, &used);
            } catch (const std::exception&) {
              used = 0;
            }
            if (!v.empty() && used == v.size()) return "";
            return "expects a non-negative integer" + got(v);
          },
          ""};
}

std::string range_text(const NumberRange& r) {
  const std::string unit = r.unit.empty() ? "" : " " + r.unit;
  if (std::isinf(r.hi)) return (r.lo_open ? "greater than " : "at least ") + shortest(r.lo) + unit;
  return (r.lo_open ? "(" : "[") + shortest(r.lo) + ", " + shortest(r.hi) +
         (r.hi_open ? ")" : "]") + unit;
}

CLI::Validator number_in(const NumberRange& r) {
  return {[r](std::string& v) -> std::string {
            std::size_t used = 0;
            double x = 0;
            try {
              x = std::stod(v, &used);
            } catch (const std::exception&) {
              used = 0;
            }
            const bool above = r.lo_open ? x > r.lo : x >= r.lo;
            const bool below = r.hi_open ? x < r.hi : x <= r.hi;
            if (!v.empty() && used == v.size() && std::isfinite(x) && above && below) return "";
            return "expects " + r.what + " " + stated(r) + got(v);
          },
          ""};
}

double to_number(const std::string& v) { return std::stod(v); }

CLI::Validator one_of(const std::vector<std::string>& words) {
  return {[words](std::string& v) -> std::string {
            for (const std::string& w : words)
              if (v == w) return "";
            std::string list;
            for (std::size_t i = 0; i < words.size(); ++i)
              list += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
            return "expects " + list + got(v);
          },
          ""};
}

std::vector<std::string> split_list(const std::string& v) {
  std::vector<std::string> items;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = v.find(',', begin);
    items.push_back(
        v.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
    if (comma == std::string::npos) return items;
    begin = comma + 1;
  }
}

CLI::Validator list_of(std::size_t max_items, const CLI::Validator& item) {
  return {[max_items, item](std::string& v) -> std::string {
            const std::vector<std::string> items = split_list(v);
            for (std::size_t i = 0; i < items.size(); ++i) {
              if (items[i].empty()) return ": an empty item in '" + puma::printable(v) + "'";
              for (std::size_t j = 0; j < i; ++j)
                if (items[j] == items[i])
                  return ": '" + puma::printable(items[i]) + "' given twice";
            }
            if (items.size() > max_items)
              return ": at most " + std::to_string(max_items) + " items, got " +
                     std::to_string(items.size());
            for (std::string it : items)
              if (std::string message = item(it); !message.empty()) return message;
            return "";
          },
          ""};
}

CLI::Option* add_value_option(CLI::App& app, const ValueOption& spec,
                              const std::function<void(const std::string&)>& store) {
  std::string facts = spec.range;
  if (!spec.default_text.empty())
    facts += (facts.empty() ? "" : ", ") + ("default " + spec.default_text);
  CLI::Option* opt = app.add_option_function<std::string>(
      spec.name, store, spec.help + (facts.empty() ? "" : " (" + facts + ")"));
  opt->type_name(spec.placeholder);
  opt->check(spec.check);
  return opt;
}

CLI::Option* add_number_option(CLI::App& app, const std::string& name, double& value,
                               const NumberRange& range, const std::string& placeholder,
                               const std::string& help) {
  return add_number_option(app, name, value, range, placeholder, help, shortest(value));
}

CLI::Option* add_number_option(CLI::App& app, const std::string& name, double& value,
                               const NumberRange& range, const std::string& placeholder,
                               const std::string& help, const std::string& default_text) {
  return add_value_option(app,
                          {.name = name,
                           .placeholder = placeholder,
                           .help = help,
                           .range = stated(range),
                           .default_text = default_text,
                           .check = number_in(range)},
                          [&value](const std::string& v) { value = to_number(v); });
}

CLI::Option* add_name_list_option(CLI::App& app, const std::string& name,
                                  std::vector<std::string>& items, std::size_t max_items,
                                  const std::string& placeholder, const std::string& help,
                                  const std::string& default_text) {
  return add_value_option(app,
                          {.name = name,
                           .placeholder = placeholder,
                           .help = help,
                           .range = "at most " + std::to_string(max_items) + " names",
                           .default_text = default_text,
                           .check = list_of(max_items)},
                          [&items](const std::string& v) { items = split_list(v); });
}

CLI::Option* add_word_list_option(CLI::App& app, const std::string& name,
                                  std::vector<std::string>& items,
                                  const std::vector<std::string>& words,
                                  const std::string& placeholder, const std::string& help) {
  std::string default_text, choices;
  for (std::size_t i = 0; i < items.size(); ++i) default_text += (i ? "," : "") + items[i];
  for (std::size_t i = 0; i < words.size(); ++i) choices += (i ? ", " : "") + words[i];
  return add_value_option(app,
                          {.name = name,
                           .placeholder = placeholder,
                           .help = help,
                           .range = "each of " + choices + " at most once",
                           .default_text = default_text,
                           .check = list_of(words.size(), one_of(words))},
                          [&items](const std::string& v) { items = split_list(v); });
}

CLI::Option* add_number_list_option(CLI::App& app, const std::string& name,
                                    std::vector<double>& items, std::size_t max_items,
                                    const NumberRange& range, const std::string& placeholder,
                                    const std::string& help) {
  std::string default_text;
  for (std::size_t i = 0; i < items.size(); ++i)
    default_text += (i ? "," : "") + shortest(items[i]);
  return add_value_option(
      app,
      {.name = name,
       .placeholder = placeholder,
       .help = help,
       .range = "at most " + std::to_string(max_items) + ", each " + stated(range),
       .default_text = default_text,
       .check = list_of(max_items, number_in(range))},
      [&items](const std::string& v) {
        items.clear();
        for (const std::string& item : split_list(v)) items.push_back(to_number(item));
      });
}

CLI::Option* add_path_option(CLI::App& app, const std::string& name, std::filesystem::path& value,
                             const std::string& placeholder, const std::string& help) {
  return add_value_option(
      app, {.name = name, .placeholder = placeholder, .help = help, .default_text = value.string()},
      [&value](const std::string& v) { value = v; });
}

CLI::Option* add_path_option(CLI::App& app, const std::string& name, std::string& value,
                             const std::string& placeholder, const std::string& help) {
  return add_value_option(
      app, {.name = name, .placeholder = placeholder, .help = help, .default_text = value},
      [&value](const std::string& v) { value = v; });
}

CLI::Option* add_seed_option(CLI::App& app, std::uint64_t& seed) {
  return add_value_option(app,
                          {.name = "--seed",
                           .placeholder = "S",
                           .help = "the seed of every random draw",
                           .range = "a non-negative 64-bit integer",
                           .default_text = std::to_string(seed),
                           .check = non_negative_integer()},
                          [&seed](const std::string& v) { seed = std::stoull(v); });
}

CLI::Option* add_threads_option(CLI::App& app, int& threads, int max) {
  return add_integer_option(app, "--threads", threads, 1, max, "T",
                            "worker threads; no result depends on them");
}

CLI::Option* add_model_option(CLI::App& app, std::string& file) {
  return add_path_option(app, "--model", file, "FILE",
                         "a model data file in place of the embedded model");
}

CLI::Option* add_quiet_option(CLI::App& app, bool& quiet, const std::string& help) {
  return app.add_flag("--quiet", quiet, help.empty() ? "no summary on stdout, no progress" : help);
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

int run_main_refusing_settings(const char* program, const std::function<int()>& run) {
  return run_main(program, [&run] {
    try {
      return run();
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    } catch (const puma::ModelError& e) {
      throw InputError(e.what());
    }
  });
}

}  // namespace puma::analysis
