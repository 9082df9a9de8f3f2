// The check-dh report as JSON (check_dh.json, format puma560-check-dh/1) and Markdown
// (check_dh.md): shared by `puma check-dh --out` and the main job's check_dh step.
#pragma once

#include <string>

#include "json_output.hpp"
#include "puma560/model_check/check_dh.hpp"

namespace puma::cli {

Json check_dh_json(const DhCheckReport& r);
std::string check_dh_markdown(const DhCheckReport& r);

}  // namespace puma::cli
