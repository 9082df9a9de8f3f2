#include "puma560/kinematics/ik_names.hpp"

#include "puma560/kinematics/inverse_kinematics.hpp"

namespace puma {

std::vector<std::string> ik_flag_name_list(std::uint32_t flags) {
  std::vector<std::string> names;
  const auto all = ik_flag_names();
  for (std::size_t bit = 0; bit < all.size(); ++bit)
    if (flags & (1u << bit)) names.emplace_back(all[bit]);
  return names;
}

std::vector<std::string> singularity_name_list(std::uint32_t mask) {
  std::vector<std::string> names;
  if (mask & kSingularShoulder) names.emplace_back("shoulder");
  if (mask & kSingularElbow) names.emplace_back("elbow");
  if (mask & kSingularWrist) names.emplace_back("wrist");
  return names;
}

}  // namespace puma
