#include "output.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "program_options.hpp"
#include "puma560/output/atomic_file.hpp"
#include "puma560/output/printable.hpp"

namespace puma::analysis {

std::string escape_characters(const std::string& s,
                              std::initializer_list<std::pair<char, std::string_view>> escapes) {
  std::string out;
  for (const char ch : s) {
    const auto* e =
        std::find_if(escapes.begin(), escapes.end(), [ch](const auto& x) { return x.first == ch; });
    if (e == escapes.end())
      out += ch;
    else
      out += e->second;
  }
  return out;
}

std::string markdown_table_cell(const std::string& s) {
  return escape_characters(s, {{'|', "\\|"}, {'\n', " "}});
}

namespace fs = std::filesystem;

void create_output_folder(const fs::path& out) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out))
    throw InputError("cannot create the output folder '" + puma::printable(out.string()) + "'" +
                     (ec ? ": " + ec.message() : ""));
}

void check_output_writable(const fs::path& out, const std::string& probe_name) {
  const fs::path probe = out / probe_name;
  {
    std::ofstream f(probe, std::ios::binary);
    f << "x";
    f.close();
    if (!f)
      throw InputError("the output folder '" + puma::printable(out.string()) + "' is not writable");
  }
  std::error_code ec;
  fs::remove(probe, ec);
}

void write_file(const fs::path& path, const std::string& text) {
  puma::write_file_atomically(path, text);
}

}  // namespace puma::analysis
