// The JSON array of an Eigen vector (any fixed or dynamic size, or an indexed view such as
// v(free_joints)), entry by entry as doubles: the arrays of joint values and bounds in the
// analysis programs' JSON files. Header-only: the programs that write JSON link nlohmann_json
// themselves.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace puma::analysis {

// Json: nlohmann::ordered_json (the default) or nlohmann::json, the type of the file written.
template <class Json = nlohmann::ordered_json, class Derived>
Json json_array(const Eigen::DenseBase<Derived>& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(static_cast<double>(v(i)));
  return a;
}

}  // namespace puma::analysis
