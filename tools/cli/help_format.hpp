// The --help of `puma` and of each subcommand, generated from the CLI11 definitions: the usage
// line from the options (required ones plain, the others in brackets), the description, one
// row per option with its metavar and help, then the notes (the app's footer: output format,
// exit codes). `puma --help` lists the commands with their one-line summaries (the
// subcommands' descriptions; a subcommand in no group, like `help`, is not listed).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace puma::cli {

class HelpFormatter : public CLI::Formatter {
 public:
  // `description`: the paragraph(s) under the usage line.
  explicit HelpFormatter(std::string description) : description_(std::move(description)) {}
  std::string make_help(const CLI::App* app, std::string name,
                        CLI::AppFormatMode mode) const override;

 private:
  std::string description_;
};

}  // namespace puma::cli
