#include "arrangement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <CGAL/Arr_naive_point_location.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

namespace puma::singularity_map {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Traits = CGAL::Arr_segment_traits_2<Kernel>;
using Point = Traits::Point_2;
using Segment = Traits::Curve_2;
using Arr = CGAL::Arrangement_2<Traits>;
using FT = Kernel::FT;

Point to_point(const Eigen::Vector2d& x) { return Point(x.x(), x.y()); }
Eigen::Vector2d to_vector(const Point& x) {
  return {CGAL::to_double(x.x()), CGAL::to_double(x.y())};
}

// The boundary of a connected component of a face, with its exact (twice signed) area.
template <typename Circulator>
std::vector<Eigen::Vector2d> boundary(Circulator first, FT& twice_area) {
  std::vector<Eigen::Vector2d> pts;
  twice_area = 0;
  Circulator c = first;
  do {
    const Point& a = c->source()->point();
    const Point& b = c->target()->point();
    twice_area += a.x() * b.y() - b.x() * a.y();
    pts.push_back(to_vector(a));
  } while (++c != first);
  return pts;
}

// Distance from x to the nearest edge of a closed polygon.
double distance_to_boundary(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& x) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d ab = poly[i] - poly[j];
    const double t = std::clamp((x - poly[j]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (poly[j] + t * ab - x).norm());
  }
  return best;
}

// Candidates for a point deep inside the face: the midpoints of its horizontal chords at a
// few heights, deepest (farthest from the boundary) first.
std::vector<Eigen::Vector2d> candidate_interior_points(const ArrangementFace& f) {
  double y_min = f.outer[0].y(), y_max = y_min;
  for (const auto& v : f.outer) {
    y_min = std::min(y_min, v.y());
    y_max = std::max(y_max, v.y());
  }
  struct Candidate {
    double depth;
    Eigen::Vector2d x;
  };
  std::vector<Candidate> cands;
  constexpr int kLevels = 31;
  for (int l = 1; l <= kLevels; ++l) {
    const double y = y_min + (y_max - y_min) * l / (kLevels + 1);
    std::vector<double> xs;
    auto cut = [&](const std::vector<Eigen::Vector2d>& poly) {
      for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const Eigen::Vector2d& a = poly[i];
        const Eigen::Vector2d& b = poly[j];
        if ((a.y() > y) != (b.y() > y))
          xs.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
      }
    };
    cut(f.outer);
    for (const auto& h : f.holes) cut(h);
    std::sort(xs.begin(), xs.end());
    for (std::size_t i = 0; i + 1 < xs.size(); i += 2) {
      const Eigen::Vector2d x(0.5 * (xs[i] + xs[i + 1]), y);
      double depth = distance_to_boundary(f.outer, x);
      for (const auto& h : f.holes) depth = std::min(depth, distance_to_boundary(h, x));
      cands.push_back({depth, x});
    }
  }
  std::stable_sort(cands.begin(), cands.end(),
                   [](const Candidate& a, const Candidate& b) { return a.depth > b.depth; });
  std::vector<Eigen::Vector2d> out;
  out.reserve(cands.size());
  for (const Candidate& c : cands) out.push_back(c.x);
  return out;
}

}  // namespace

Arrangement build_arrangement(const JointBox& box, const std::vector<CurvePiece>& pieces) {
  std::vector<Segment> segments;
  const Point c00(box.theta2_min, box.theta3_min), c10(box.theta2_max, box.theta3_min);
  const Point c11(box.theta2_max, box.theta3_max), c01(box.theta2_min, box.theta3_max);
  segments.emplace_back(c00, c10);
  segments.emplace_back(c10, c11);
  segments.emplace_back(c11, c01);
  segments.emplace_back(c01, c00);
  for (const CurvePiece& piece : pieces)
    for (std::size_t i = 0; i + 1 < piece.points.size(); ++i) {
      if (!box.contains(piece.points[i]) || !box.contains(piece.points[i + 1]))
        throw std::runtime_error(std::string("a ") + to_string(piece.kind) +
                                 " curve piece leaves the joint box");
      if (piece.points[i] == piece.points[i + 1]) continue;
      segments.emplace_back(to_point(piece.points[i]), to_point(piece.points[i + 1]));
    }

  Arr arr;
  CGAL::insert(arr, segments.begin(), segments.end());

  Arrangement out;
  out.vertices = arr.number_of_vertices();
  out.edges = arr.number_of_edges();
  out.input_segments = segments.size();

  std::vector<Arr::Face_const_handle> handles;
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    if (f->is_unbounded()) continue;
    ArrangementFace face;
    FT twice_area = 0, part = 0;
    face.outer = boundary(f->outer_ccb(), twice_area);
    // Centroid of the outer boundary (the faces here have no holes; holes would only move
    // it, which matters for sorting alone).
    double cx = 0, cy = 0, a2 = 0;
    for (std::size_t i = 0, n = face.outer.size(); i < n; ++i) {
      const Eigen::Vector2d& p = face.outer[i];
      const Eigen::Vector2d& q = face.outer[(i + 1) % n];
      const double w = p.x() * q.y() - q.x() * p.y();
      a2 += w;
      cx += (p.x() + q.x()) * w;
      cy += (p.y() + q.y()) * w;
    }
    face.centroid = {cx / (3 * a2), cy / (3 * a2)};
    for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) {
      face.holes.push_back(boundary(*h, part));
      twice_area += part;  // inner boundaries run clockwise: negative
    }
    face.area_rad2 = CGAL::to_double(twice_area / 2);
    out.faces.push_back(std::move(face));
    handles.emplace_back(f);
  }

  // Interior points, confirmed by exact point location.
  CGAL::Arr_naive_point_location<Arr> locator(arr);
  for (std::size_t i = 0; i < out.faces.size(); ++i) {
    bool found = false;
    for (const Eigen::Vector2d& x : candidate_interior_points(out.faces[i])) {
      const auto obj = locator.locate(to_point(x));
      const Arr::Face_const_handle* fh = boost::get<Arr::Face_const_handle>(&obj);
      if (fh && *fh == handles[i]) {
        out.faces[i].interior_point = x;
        found = true;
        break;
      }
    }
    if (!found)
      throw std::runtime_error("arrangement face " + std::to_string(i) + " has no interior point");
  }

  std::vector<std::size_t> order(out.faces.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Eigen::Vector2d& ca = out.faces[a].centroid;
    const Eigen::Vector2d& cb = out.faces[b].centroid;
    return ca.x() != cb.x() ? ca.x() < cb.x() : ca.y() < cb.y();
  });
  std::vector<ArrangementFace> sorted;
  sorted.reserve(order.size());
  for (std::size_t i : order) sorted.push_back(std::move(out.faces[i]));
  out.faces = std::move(sorted);
  return out;
}

}  // namespace puma::singularity_map
