#include "alpha_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include <CGAL/Alpha_shape_2.h>
#include <CGAL/Alpha_shape_face_base_2.h>
#include <CGAL/Alpha_shape_vertex_base_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Fixed_alpha_shape_3.h>
#include <CGAL/Fixed_alpha_shape_cell_base_3.h>
#include <CGAL/Fixed_alpha_shape_vertex_base_3.h>

namespace puma::workspace {

namespace {

// Exact predicates (the Delaunay and alpha tests are decided exactly), double constructions.
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

using Vb2 = CGAL::Alpha_shape_vertex_base_2<K>;
using Fb2 = CGAL::Alpha_shape_face_base_2<K>;
using Tds2 = CGAL::Triangulation_data_structure_2<Vb2, Fb2>;
using Delaunay2 = CGAL::Delaunay_triangulation_2<K, Tds2>;
using Alpha2 = CGAL::Alpha_shape_2<Delaunay2>;

using Vb3 = CGAL::Fixed_alpha_shape_vertex_base_3<K>;
using Cb3 = CGAL::Fixed_alpha_shape_cell_base_3<K>;
using Tds3 = CGAL::Triangulation_data_structure_3<Vb3, Cb3>;
using Delaunay3 = CGAL::Delaunay_triangulation_3<K, Tds3>;
using Alpha3 = CGAL::Fixed_alpha_shape_3<Delaunay3>;

void require_alpha(double alpha_m) {
  if (!(alpha_m > 0) || !std::isfinite(alpha_m))
    throw std::invalid_argument("alpha must be a positive finite radius, got " +
                                std::to_string(alpha_m));
}

Eigen::Vector2d to_eigen(const K::Point_2& p) { return {p.x(), p.y()}; }
Eigen::Vector3d to_eigen(const K::Point_3& p) { return {p.x(), p.y(), p.z()}; }

double triangle_area(const K::Point_2& a, const K::Point_2& b, const K::Point_2& c) {
  return 0.5 * std::abs((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
}

double tetrahedron_volume(const Delaunay3::Cell_handle& c) {
  const Eigen::Vector3d a = to_eigen(c->vertex(0)->point());
  return std::abs((to_eigen(c->vertex(1)->point()) - a)
                      .dot((to_eigen(c->vertex(2)->point()) - a)
                               .cross(to_eigen(c->vertex(3)->point()) - a))) /
         6;
}

using Triangle = std::array<Eigen::Vector3d, 3>;

bool lexicographic_less(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
}

// The facet of `inside` opposite its vertex i, oriented with its normal away from that vertex
// (outward for the solid `inside` belongs to), starting at its lexicographically smallest
// vertex (a rotation, so the orientation is kept).
Triangle outward_facet(const Delaunay3::Cell_handle& inside, int i) {
  Triangle t;
  for (int k = 0, n = 0; k < 4; ++k)
    if (k != i) t[n++] = to_eigen(inside->vertex(k)->point());
  if ((t[1] - t[0]).cross(t[2] - t[0]).dot(t[0] - to_eigen(inside->vertex(i)->point())) < 0)
    std::swap(t[1], t[2]);
  const int first = lexicographic_less(t[1], t[0]) ? (lexicographic_less(t[2], t[1]) ? 2 : 1)
                                                   : (lexicographic_less(t[2], t[0]) ? 2 : 0);
  std::rotate(t.begin(), t.begin() + first, t.end());
  return t;
}

// CGAL visits facets in an order that depends on heap addresses (it keeps the facet of the
// cell with the smaller address), which differ between runs with different thread counts.
// Sorting the triangles by their coordinates makes the mesh and the sum of areas canonical.
TriangleMesh canonical_mesh(std::vector<Triangle> triangles, double* area) {
  std::sort(triangles.begin(), triangles.end(), [](const Triangle& a, const Triangle& b) {
    for (int k = 0; k < 3; ++k) {
      if (lexicographic_less(a[k], b[k])) return true;
      if (lexicographic_less(b[k], a[k])) return false;
    }
    return false;
  });
  TriangleMesh m;
  std::map<std::array<double, 3>, int> index;
  *area = 0;
  for (const Triangle& t : triangles) {
    std::array<int, 3> ids{};
    for (int k = 0; k < 3; ++k) {
      const auto [it, inserted] =
          index.try_emplace({t[k].x(), t[k].y(), t[k].z()}, static_cast<int>(m.vertices.size()));
      if (inserted) m.vertices.push_back(t[k]);
      ids[k] = it->second;
    }
    m.triangles.push_back(ids);
    *area += 0.5 * (t[1] - t[0]).cross(t[2] - t[0]).norm();
  }
  return m;
}

}  // namespace

AlphaShape2 alpha_shape_2(const std::vector<Eigen::Vector2d>& points, double alpha_m) {
  require_alpha(alpha_m);
  if (points.size() < 3) throw std::invalid_argument("an alpha shape needs at least 3 points");
  std::vector<K::Point_2> pts;
  pts.reserve(points.size());
  for (const Eigen::Vector2d& p : points) pts.emplace_back(p.x(), p.y());
  const Alpha2 shape(pts.begin(), pts.end(), alpha_m * alpha_m, Alpha2::REGULARIZED);

  AlphaShape2 r;
  r.alpha_m = alpha_m;
  r.points = points.size();
  for (auto f = shape.finite_faces_begin(); f != shape.finite_faces_end(); ++f) {
    const double a =
        triangle_area(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
    r.hull_area_m2 += a;
    if (shape.classify(f) == Alpha2::INTERIOR) {
      r.area_m2 += a;
      ++r.interior_triangles;
    }
  }
  for (auto e = shape.alpha_shape_edges_begin(); e != shape.alpha_shape_edges_end(); ++e) {
    if (shape.classify(*e) != Alpha2::REGULAR) continue;
    Alpha2::Face_handle f = e->first;
    int i = e->second;
    if (shape.is_infinite(f) || shape.classify(f) != Alpha2::INTERIOR) {
      const Alpha2::Face_handle g = f->neighbor(i);
      i = g->index(f);
      f = g;
    }
    // In a counter-clockwise face the edge ccw(i) -> cw(i) has the face on its left.
    r.boundary.push_back({to_eigen(f->vertex(Alpha2::ccw(i))->point()),
                          to_eigen(f->vertex(Alpha2::cw(i))->point())});
  }
  // Canonical order (the edge iterator's order may depend on heap addresses).
  std::sort(r.boundary.begin(), r.boundary.end(), [](const auto& a, const auto& b) {
    const std::array<double, 4> ka = {a[0].x(), a[0].y(), a[1].x(), a[1].y()};
    const std::array<double, 4> kb = {b[0].x(), b[0].y(), b[1].x(), b[1].y()};
    return ka < kb;
  });
  return r;
}

AlphaShape3 alpha_shape_3(const std::vector<Eigen::Vector3d>& points, double alpha_m,
                          bool with_meshes) {
  require_alpha(alpha_m);
  if (points.size() < 4) throw std::invalid_argument("a 3-D alpha shape needs at least 4 points");
  std::vector<K::Point_3> pts;
  pts.reserve(points.size());
  for (const Eigen::Vector3d& p : points) pts.emplace_back(p.x(), p.y(), p.z());
  Delaunay3 dt(pts.begin(), pts.end());
  if (dt.dimension() < 3)
    throw std::invalid_argument("the points are coplanar: no 3-D alpha shape");
  const Alpha3 shape(dt, alpha_m * alpha_m);  // takes the triangulation over (swap)

  AlphaShape3 r;
  r.alpha_m = alpha_m;
  r.points = points.size();
  for (auto c = shape.finite_cells_begin(); c != shape.finite_cells_end(); ++c) {
    const double v = tetrahedron_volume(c);
    r.hull_volume_m3 += v;
    if (shape.classify(Alpha3::Cell_handle(c)) == Alpha3::INTERIOR) {
      r.volume_m3 += v;
      ++r.interior_cells;
    }
  }
  std::vector<Triangle> boundary, hull;
  for (auto f = shape.finite_facets_begin(); f != shape.finite_facets_end(); ++f) {
    const Alpha3::Facet mirror = shape.mirror_facet(*f);
    if (shape.classify(*f) == Alpha3::REGULAR) {
      // One side interior, the other exterior: orient away from the interior cell.
      const Alpha3::Facet in = shape.classify(f->first) == Alpha3::INTERIOR ? *f : mirror;
      boundary.push_back(outward_facet(in.first, in.second));
    }
    if (with_meshes && (shape.is_infinite(f->first) || shape.is_infinite(mirror.first))) {
      const Alpha3::Facet in = shape.is_infinite(f->first) ? mirror : *f;
      hull.push_back(outward_facet(in.first, in.second));
    }
  }
  TriangleMesh b = canonical_mesh(std::move(boundary), &r.boundary_area_m2);
  if (with_meshes) {
    double hull_area = 0;
    r.boundary = std::move(b);
    r.hull = canonical_mesh(std::move(hull), &hull_area);
  }
  return r;
}

}  // namespace puma::workspace
