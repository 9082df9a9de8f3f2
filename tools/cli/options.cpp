#include "options.hpp"

#include <utility>

namespace puma::cli {

namespace {

// Every value CLI11 gathers for an option of ours is its own: an option token ("--json") in
// the place of a value means the value was left out.
bool is_option_token(const std::string& t) { return t.size() >= 2 && t.rfind("--", 0) == 0; }

}  // namespace

CommandOptions::Declared& CommandOptions::declare(const std::string& name,
                                                  const std::string& metavar, ValueReader read,
                                                  bool* flag) {
  Declared& d = declared_.emplace_back();
  d.name = name;
  d.metavar = metavar;
  d.read = std::move(read);
  d.flag = flag;
  return d;
}

// One occurrence of the option `d`, as CLI11 gathered it: its arguments are recorded, and
// its problems noted for check_given(), not thrown, so that --help later on the command line
// still wins. Only --help in the place of a value stops the parse here (it is help).
void CommandOptions::record(Declared& d, const CLI::results_t& values) {
  ++d.times_given;
  if (d.times_given == 2) d.problems.push_back("option " + d.name + " given more than once");
  std::string text;
  for (const std::string& v : values) text += (text.empty() ? "" : " ") + v;
  if (d.flag) {
    if (text != "true") d.problems.push_back("option " + d.name + " takes no value");
    *d.flag = true;
    return;
  }
  d.text = text;
  if (d.positional) return;  // a file name: its reader says what is wrong with it
  if (!values.empty() && values.front() == "--help") throw CLI::CallForHelp();  // `--q --help`
  if (!values.empty() && is_option_token(values.front()))
    d.problems.push_back("option " + d.name + " needs a value " + d.metavar);
  else if (text.empty())
    // No option means anything by an empty value: `--out ""` is not the current folder.
    d.problems.push_back("option " + d.name + " needs a value " + d.metavar + ", got an empty one");
}

// Each occurrence of the option is handed to record() on its own (trigger_on_parse): CLI11
// would merge the values of a repeated option.
CLI::Option* CommandOptions::add(Declared& d, const std::string& cli_name,
                                 const std::string& help) {
  CLI::Option* o = command_.add_option(
      cli_name,
      [&d](const CLI::results_t& values) {
        record(d, values);
        return true;
      },
      help);
  o->trigger_on_parse();
  d.option = o;
  if (!d.metavar.empty()) o->type_name(d.metavar);
  return o;
}

CLI::Option* CommandOptions::value(const std::string& name, const std::string& metavar,
                                   const std::string& help, ValueReader read) {
  Declared& d = declare(name, metavar, std::move(read), nullptr);
  return add(d, name, help)->expected(1);
}

CLI::Option* CommandOptions::list(const std::string& name, const std::string& metavar,
                                  const std::string& help, ValueReader read) {
  Declared& d = declare(name, metavar, std::move(read), nullptr);
  return add(d, name, help)->expected(1, CLI::detail::expected_max_vector_size)->allow_extra_args();
}

CLI::Option* CommandOptions::flag(const std::string& name, const std::string& help, bool& given) {
  Declared& d = declare(name, "", nullptr, &given);
  return add(d, name, help)->expected(0);
}

CLI::Option* CommandOptions::positional(const std::string& metavar, const std::string& help,
                                        ValueReader read) {
  Declared& d = declare(metavar, metavar, std::move(read), nullptr);
  d.positional = true;
  return add(d, metavar, help)->expected(1);
}

void CommandOptions::check_given() const {
  for (const Declared& d : declared_)
    if (!d.problems.empty()) throw UsageError(d.problems.front());
}

void CommandOptions::read() const {
  check_given();
  for (const Declared& d : declared_)
    if (d.times_given > 0 && d.read) d.read(d.text);
}

std::string CommandOptions::missing_required_message() const {
  for (const Declared& d : declared_)
    if (d.option->get_required() && d.times_given == 0)
      return d.positional ? "missing " + d.name
                          : "missing required option " + d.name + " " + d.metavar;
  return {};
}

std::string CommandOptions::missing_value_message(const std::string& last_argument) const {
  const std::string name = last_argument.substr(0, last_argument.find('='));
  for (const Declared& d : declared_)
    if (d.name == name && !d.flag && !d.positional)
      return "option " + d.name + " needs a value " + d.metavar +
             (name.size() < last_argument.size() ? ", got an empty one" : "");  // "--out="
  return {};
}

}  // namespace puma::cli
