#include "cli11_rules.hpp"

namespace puma::cli11_rules {

bool is_flag(const CLI::Option& opt) { return opt.get_items_expected_max() == 0; }

std::vector<const CLI::Option*> all_options(const CLI::App& app) {
  std::vector<const CLI::Option*> all = app.get_options();
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    const std::vector<const CLI::Option*> more = all_options(*sub);
    all.insert(all.end(), more.begin(), more.end());
  }
  return all;
}

std::optional<std::string> flag_value_refusal(const CLI::App& app,
                                              const std::vector<std::string>& args) {
  for (const std::string& a : args) {
    if (a == kEndOfOptions) return std::nullopt;  // the rest are values, whatever they look like
    const std::size_t eq = a.find('=');
    if (a.rfind("--", 0) != 0 || eq == std::string::npos) continue;
    const std::string name = a.substr(0, eq);
    for (const CLI::Option* opt : all_options(app))
      if (is_flag(*opt) && opt->check_name(name)) return "option " + name + " takes no value";
  }
  return std::nullopt;
}

}  // namespace puma::cli11_rules
