#include "grid_regions.hpp"

#include <cstdint>
#include <limits>
#include <stdexcept>

namespace puma::singularity_map {

int sign_pattern(const KinematicParameters& p, double theta2, double theta3) noexcept {
  return (shoulder_factor(p, theta2, theta3) > 0 ? 1 : 0) | (elbow_factor(p, theta3) > 0 ? 2 : 0);
}

GridRegions flood_fill_regions(const KinematicParameters& p, const JointBox& box, int n2, int n3,
                               bool periodic) {
  if (n2 < 2 || n3 < 2) throw std::invalid_argument("the grid needs at least 2 x 2 cells");
  const double h2 = (box.theta2_max - box.theta2_min) / n2;
  const double h3 = (box.theta3_max - box.theta3_min) / n3;
  const std::size_t N = static_cast<std::size_t>(n2) * static_cast<std::size_t>(n3);
  auto index = [&](int i, int j) { return static_cast<std::size_t>(j) * n2 + i; };
  // The 4-neighbours of cell (i, j) that exist (wrapped when periodic).
  auto neighbours = [&](int i, int j, std::size_t(&out)[4]) {
    int n = 0;
    const int ni[4] = {i - 1, i + 1, i, i}, nj[4] = {j, j, j - 1, j + 1};
    for (int m = 0; m < 4; ++m) {
      int a = ni[m], b = nj[m];
      if (periodic) {
        a = (a + n2) % n2;
        b = (b + n3) % n3;
      } else if (a < 0 || a >= n2 || b < 0 || b >= n3) {
        continue;
      }
      out[n++] = index(a, b);
    }
    return n;
  };
  auto centre = [&](int i, int j) {
    return Eigen::Vector2d(box.theta2_min + (i + 0.5) * h2, box.theta3_min + (j + 0.5) * h3);
  };

  std::vector<std::uint8_t> pattern(N);  // sign_pattern(): 0..3
  for (int j = 0; j < n3; ++j)
    for (int i = 0; i < n2; ++i) {
      const Eigen::Vector2d c = centre(i, j);
      pattern[index(i, j)] = static_cast<std::uint8_t>(sign_pattern(p, c.x(), c.y()));
    }
  // Corner patterns, (n2 + 1) x (n3 + 1); a cell is crossed when a corner differs.
  std::vector<std::uint8_t> corner(static_cast<std::size_t>(n2 + 1) * (n3 + 1));
  for (int j = 0; j <= n3; ++j)
    for (int i = 0; i <= n2; ++i)
      corner[static_cast<std::size_t>(j) * (n2 + 1) + i] = static_cast<std::uint8_t>(
          sign_pattern(p, box.theta2_min + i * h2, box.theta3_min + j * h3));
  std::vector<char> crossed(N, 0);
  GridRegions out;
  out.n2 = n2;
  out.n3 = n3;
  out.cell_area_rad2 = h2 * h3;
  for (int j = 0; j < n3; ++j)
    for (int i = 0; i < n2; ++i) {
      const int c = pattern[index(i, j)];
      for (int dj = 0; dj <= 1; ++dj)
        for (int di = 0; di <= 1; ++di)
          if (corner[static_cast<std::size_t>(j + dj) * (n2 + 1) + i + di] != c)
            crossed[index(i, j)] = 1;
      out.crossed_cells += crossed[index(i, j)];
    }

  // Flood fill, 4-connected, with an explicit stack.
  std::vector<int> region(N, -1);
  std::vector<std::size_t> stack;
  std::vector<std::vector<std::size_t>> members;
  for (std::size_t start = 0; start < N; ++start) {
    if (region[start] >= 0) continue;
    const int id = static_cast<int>(members.size());
    members.emplace_back();
    region[start] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      members[id].push_back(k);
      std::size_t nb[4];
      const int n_nb = neighbours(static_cast<int>(k % n2), static_cast<int>(k / n2), nb);
      for (int m = 0; m < n_nb; ++m) {
        const std::size_t kk = nb[m];
        if (region[kk] < 0 && pattern[kk] == pattern[start]) {
          region[kk] = id;
          stack.push_back(kk);
        }
      }
    }
  }

  for (std::size_t id = 0; id < members.size(); ++id) {
    GridRegion r;
    r.pattern = pattern[members[id].front()];
    r.cells = members[id].size();
    r.area_rad2 = static_cast<double>(r.cells) * out.cell_area_rad2;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (std::size_t k : members[id])
      mean += centre(static_cast<int>(k % n2), static_cast<int>(k / n2));
    mean /= static_cast<double>(r.cells);
    double best = std::numeric_limits<double>::infinity();
    std::size_t uncertain = 0;
    for (std::size_t k : members[id]) {
      const int i = static_cast<int>(k % n2), j = static_cast<int>(k / n2);
      const Eigen::Vector2d c = centre(i, j);
      // Prefer cells no curve crosses, nearest the centroid.
      const double d = (c - mean).squaredNorm() + (crossed[k] ? 1e9 : 0);
      if (d < best) {
        best = d;
        r.representative = c;
      }
      // Crossed cells in the region or next to it.
      uncertain += crossed[k] ? 1 : 0;
      std::size_t nb[4];
      const int n_nb = neighbours(i, j, nb);
      for (int m = 0; m < n_nb; ++m)
        if (region[nb[m]] != static_cast<int>(id) && crossed[nb[m]]) ++uncertain;
    }
    r.area_tolerance_rad2 = static_cast<double>(uncertain) * out.cell_area_rad2;
    out.regions.push_back(r);
  }
  return out;
}

}  // namespace puma::singularity_map
