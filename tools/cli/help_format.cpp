#include "help_format.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

namespace puma::cli {

namespace {

bool is_help(const CLI::Option* o) { return o->check_lname("help"); }
bool is_flag(const CLI::Option* o) { return o->get_expected_max() == 0; }

// "--q Q", "--json", "FILE", "-h, --help": the option as the option list shows it.
std::string label(const CLI::Option* o) {
  if (is_help(o)) return "-h, --help";
  if (is_flag(o) || o->get_positional()) return o->get_name();
  return o->get_name() + " " + o->get_type_name();
}

std::string usage_line(const CLI::App* app) {
  std::string s = "usage: puma " + app->get_name();
  const std::vector<const CLI::Option*> options = app->get_options();
  for (const CLI::Option* o : options)
    if (o->get_positional()) s += " " + o->get_name();
  for (const CLI::Option* o : options) {
    if (o->get_positional() || is_help(o)) continue;
    s += " " + (o->get_required() ? label(o) : "[" + label(o) + "]");
  }
  return s;
}

// The option list: each label padded to one column, the help's lines beside it.
std::string option_rows(const CLI::App* app) {
  const std::vector<const CLI::Option*> options = app->get_options();
  std::size_t width = 0;
  for (const CLI::Option* o : options) width = std::max(width, label(o).size());
  std::ostringstream out;
  for (const CLI::Option* o : options) {
    std::istringstream lines(o->get_description() + (o->get_required() ? "\n(required)" : ""));
    std::string line;
    for (bool first = true; std::getline(lines, line); first = false) {
      const std::string l = first ? label(o) : std::string();
      out << "  " << l << std::string(width + 2 - l.size(), ' ') << line << "\n";
    }
  }
  return out.str();
}

std::string command_list(const CLI::App* app) {
  std::string s;
  for (const CLI::App* c :
       app->get_subcommands([](const CLI::App* sub) { return !sub->get_group().empty(); })) {
    std::string name = c->get_name();
    name.resize(std::max<std::size_t>(name.size() + 1, 10), ' ');
    s += "  " + name + c->get_description() + "\n";
  }
  return s;
}

}  // namespace

std::string HelpFormatter::make_help(const CLI::App* app, std::string /*name*/,
                                     CLI::AppFormatMode /*mode*/) const {
  const bool root = app->get_parent() == nullptr;
  std::string s =
      root ? "usage: puma <command> [options]\n       puma --help | --version" : usage_line(app);
  s += "\n\n" + description_ + "\n\n";
  if (root) s += "commands:\n" + command_list(app) + "\n";
  s += "options:\n" + option_rows(app);
  if (const std::string notes = app->get_footer(); !notes.empty()) s += "\n" + notes + "\n";
  return s;
}

}  // namespace puma::cli
