// The command line of `puma`: a CLI11 app with one subcommand per command (command.hpp), its
// --help and --version, and the mapping of every error to a message and an exit code.
#include "command_line.hpp"

#include <CLI/CLI.hpp>
#include <array>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "cli11_rules.hpp"
#include "command.hpp"
#include "help_format.hpp"
#include "options.hpp"
#include "puma560/model/model.hpp"
#include "puma560/output/atomic_file.hpp"
#include "puma560/output/printable.hpp"
#include "puma560/scenario/scenario.hpp"

namespace puma::cli {

namespace {

std::vector<Command> commands() {
  return {fk_command(),  ik_command(),     jac_command(),    dyn_command(),
          sim_command(), verify_command(), report_command(), check_dh_command()};
}

std::string version_text() {
  return std::string("puma ") + PUMA_VERSION + " (commit " + PUMA_GIT_COMMIT + ")\n";
}

// One subcommand of the app: its CLI11 app, its options and the body bound to them.
struct Subcommand {
  CLI::App* app = nullptr;
  std::unique_ptr<CommandOptions> options;
  CommandBody body;
};

// The whole command line of `puma`: the root app (--help, --version), one subcommand per
// command, and `help [COMMAND]` (unlisted).
struct CommandLine {
  CLI::App app{"", "puma"};
  std::vector<Subcommand> subcommands;
  CLI::App* help = nullptr;
  std::string help_topic;

  CommandLine();
  const Subcommand* selected() const;
};

// A flag that stops the parse where CLI11 reaches it by throwing `Signal` (CLI::CallForHelp,
// CLI::CallForVersion): -h and --help where an option may stand win over whatever else the
// command line holds (as the value of an option, `--out -h`, -h is that value).
template <class Signal>
void add_signal_flag(CLI::App& app, const std::string& name, const std::string& help) {
  app.add_option(
         name,
         [name](const CLI::results_t& values) -> bool {
           if (values.size() == 1 && values.front() == "true") throw Signal();
           throw CLI::ArgumentMismatch("option " + name.substr(name.find("--")) +
                                       " takes no value");
         },
         help)
      ->expected(0)
      ->trigger_on_parse();
}

void add_help_flag(CLI::App& app, const std::string& help) {
  add_signal_flag<CLI::CallForHelp>(app, "-h,--help", help);
}

// The paragraphs that are not empty, with a blank line between them.
std::string paragraphs(const std::array<std::string_view, 3>& texts) {
  std::string s;
  for (const std::string_view t : texts)
    if (!t.empty()) s.append(s.empty() ? "" : "\n\n").append(t);
  return s;
}

// The help of the root app itself (CLI::App::help() shows the selected subcommand's).
std::string root_help(const CLI::App& app) {
  return app.get_formatter()->make_help(&app, "puma", CLI::AppFormatMode::Normal);
}

CommandLine::CommandLine() {
  app.set_help_flag();
  app.formatter(std::make_shared<HelpFormatter>(
      "Reference tool for the PUMA 560 model (modified DH, Craig; SI units, angles in\n"
      "radians unless --deg)."));
  app.footer(
      "Exit status: 0 when the computation ran (whatever the IK status; verify: every\n"
      "check passed), 1 when a verify check failed, 2 on bad usage or bad input (message\n"
      "on stderr), 3 on an internal error.");
  add_help_flag(app, "print this help (or `puma <command> --help` for a command)");
  add_signal_flag<CLI::CallForVersion>(app, "--version",
                                       "print the version and the git commit it was built from");
  for (Command& c : commands()) {
    CLI::App* sub = app.add_subcommand(std::string(c.name), std::string(c.help.summary));
    sub->formatter(std::make_shared<HelpFormatter>(std::string(c.help.description)));
    sub->footer(paragraphs(c.help.notes));
    auto options = std::make_unique<CommandOptions>(*sub);
    CommandBody body = c.declare(*options);
    add_help_flag(*sub, "print this help and exit");  // listed after the command's options
    subcommands.push_back({sub, std::move(options), std::move(body)});
  }
  help = app.add_subcommand("help", "print the help of a command")->group("");
  help->add_option("COMMAND", help_topic);
  app.require_subcommand(0, 1);  // after one command, a command name is an argument of it
}

const Subcommand* CommandLine::selected() const {
  for (const Subcommand& s : subcommands)
    if (s.app->parsed()) return &s;
  return nullptr;
}

// An argument CLI11 could not place, in our words.
std::string unplaced_argument_message(const std::string& argument, bool root) {
  const std::string shown = "'" + printable(argument) + "'";
  if (argument.rfind("--", 0) == 0)
    return "unknown option '" + printable(argument.substr(0, argument.find('='))) + "'";
  if (root) return (argument.rfind('-', 0) == 0 ? "unknown option " : "unknown command ") + shown;
  // CLI11 ends a list at an argument like an option: "-.5" or "-inf" after its first entry.
  char* end = nullptr;
  std::strtod(argument.c_str(), &end);
  if (argument.rfind('-', 0) == 0 && end != argument.c_str() && *end == '\0')
    return "unexpected argument " + shown +
           " (in a list, a negative number after the first starts with a digit, -0.5, or the "
           "list is one argument: --q \"0 -.5 0 0 0 0\")";
  return "unexpected argument " + shown + " (options start with --)";
}

// The message of a command line CLI11 refused (`error`), or that a command's options refuse
// (given twice, empty): an argument it could not place comes first, as in the order of the
// command line; the command's own UsageError otherwise.
std::string refusal_message(const Subcommand& command, const std::exception& error,
                            const std::vector<std::string>& args) {
  if (const std::vector<std::string> extra = command.app->remaining(); !extra.empty())
    return unplaced_argument_message(extra.front(), false);
  command.options->check_given();
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&error))
    if (std::string m = command.options->missing_value_message(args.back()); !m.empty()) return m;
  if (dynamic_cast<const CLI::RequiredError*>(&error))
    if (std::string m = command.options->missing_required_message(); !m.empty()) return m;
  return error.what();
}

// A refusal of the command line before a command is known: "puma: unknown command 'x'".
int refuse(std::ostream& err, const std::string& message) {
  err << "puma: " << printable_message(message)
      << "\nRun 'puma --help' for the list of commands.\n";
  return kExitUsage;
}

// `puma help [COMMAND]`: the help of COMMAND, or of puma.
int print_help_of(const CommandLine& cl, std::ostream& err) {
  if (cl.help_topic.empty()) {
    std::cout << root_help(cl.app);
    return 0;
  }
  for (const Subcommand& s : cl.subcommands)
    if (s.app->get_name() == cl.help_topic) {
      std::cout << s.app->help();
      return 0;
    }
  err << "puma: unknown command '" << printable(cl.help_topic) << "'\n";
  return kExitUsage;
}

// Parses `args` into `cl`. Returns the exit code when the command line is served by the
// parse (--help, --version, `puma help`, a refusal before a command is known); nullopt when
// cl.selected() is to run. Throws UsageError for the bad usage of a command, with `program`
// set to "puma CMD".
std::optional<int> parse(CommandLine& cl, const std::vector<std::string>& args, std::ostream& err,
                         std::string& program) {
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    cl.app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    const Subcommand* s = cl.selected();
    if (s) program = "puma " + s->app->get_name();
    std::cout << (s ? s->app->help() : root_help(cl.app));
    return 0;
  } catch (const CLI::CallForVersion&) {
    std::cout << version_text();
    return 0;
  } catch (const CLI::ParseError& e) {
    const Subcommand* command = cl.selected();
    if (const std::vector<std::string> extra = cl.help->remaining(); !extra.empty())
      return refuse(err, unplaced_argument_message(extra.front(), true));  // `help fk x`
    if (const std::vector<std::string> extra = cl.app.remaining(); !extra.empty())
      return refuse(err, unplaced_argument_message(extra.front(), true));
    if (!command) return refuse(err, e.what());
    program = "puma " + command->app->get_name();
    throw UsageError(refusal_message(*command, e, args));
  }
  if (cl.help->parsed()) return print_help_of(cl, err);
  if (!cl.selected()) {
    err << root_help(cl.app);
    return kExitUsage;
  }
  program = "puma " + cl.selected()->app->get_name();
  // README: a flag takes no value (--json=true included).
  if (const std::optional<std::string> refusal =
          cli11_rules::flag_value_refusal(*cl.selected()->app, args))
    throw UsageError(*refusal);
  return std::nullopt;
}

}  // namespace

int run_command_line(const std::vector<std::string>& args, std::ostream& err,
                     std::string& program) {
  CommandLine cl;
  program = "puma";
  if (args.empty()) {
    err << root_help(cl.app);
    return kExitUsage;
  }
  // Every message goes through printable_message: a path or an argument inside it cannot
  // send control characters to the terminal.
  auto message = [](const std::exception& e) { return printable_message(e.what()); };
  try {
    if (const std::optional<int> served = parse(cl, args, err, program)) return *served;
    const Subcommand& command = *cl.selected();
    command.options->read();
    return command.body();
  } catch (const UsageError& e) {
    err << program << ": error: " << message(e) << "\nRun '" << program << " --help' for usage.\n";
    return kExitUsage;
  } catch (const ScenarioError& e) {
    err << program << ": invalid scenario: " << message(e) << "\n";
    return kExitUsage;
  } catch (const ModelError& e) {
    err << program << ": invalid model: " << message(e) << "\n";
    return kExitUsage;
  } catch (const WriteError& e) {
    err << program << ": " << message(e) << "\n";
    return kExitUsage;
  } catch (const std::invalid_argument& e) {
    err << program << ": invalid input: " << message(e) << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    err << program << ": internal error: " << message(e) << "\n";
    return kExitInternal;
  }
}

}  // namespace puma::cli
