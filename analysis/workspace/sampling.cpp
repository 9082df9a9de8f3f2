#include "sampling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "parallel.hpp"

namespace puma::workspace {

SplitMix64 sample_generator(std::uint64_t seed, Stream stream, std::uint64_t index) noexcept {
  // Sample i reads draws 64 i, 64 i + 1, ... of the splitmix64 sequence keyed by
  // (seed, stream): independent of the thread count, at most 64 draws a sample.
  SplitMix64 key{seed ^ (static_cast<std::uint64_t>(stream) * 0xd1b54a32d192ed03ULL)};
  SplitMix64 g{key.next() + index * 64 * kSplitMix64Increment};
  return g;
}

JointBox joint_limit_box(const KinematicParameters& p) {
  return {p.lower_limit_rad, p.upper_limit_rad};
}

JointBox free_arm_box(const KinematicParameters& p) {
  JointBox b = joint_limit_box(p);
  for (int i = 0; i < 3; ++i) {
    b.lower[i] = -std::numbers::pi;
    b.upper[i] = std::numbers::pi;
  }
  return b;
}

JointVector uniform_joint_vector(const JointBox& box, SplitMix64& g) noexcept {
  JointVector q;
  for (int i = 0; i < kDof; ++i) q[i] = box.lower[i] + (box.upper[i] - box.lower[i]) * g.uniform();
  return q;
}

Eigen::Matrix3d uniform_rotation(SplitMix64& g) noexcept {
  // Shoemake (1992): a unit quaternion uniform on S^3 from three uniforms.
  const double u1 = g.uniform(), u2 = g.uniform(), u3 = g.uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const double t2 = 2 * std::numbers::pi * u2, t3 = 2 * std::numbers::pi * u3;
  const Eigen::Quaterniond quat(b * std::cos(t3), a * std::sin(t2), a * std::cos(t2),
                                b * std::sin(t3));
  return quat.normalized().toRotationMatrix();
}

void parallel_for(std::size_t begin, std::size_t end, int threads,
                  const std::function<void(std::size_t)>& body,
                  const std::function<void(std::size_t, std::size_t)>& progress) {
  if (end <= begin) return;
  const std::size_t total = end - begin;
  const std::size_t chunk = std::max<std::size_t>(1, std::min<std::size_t>(4096, total / 64 + 1));
  analysis::parallel_for(
      total, threads, [&](std::size_t i) { body(begin + i); }, chunk, progress);
}

}  // namespace puma::workspace
