#include "svg_plots.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "puma560/output/number_format.hpp"

namespace puma::singularity_map {

namespace {

constexpr double kDeg = 180 / std::numbers::pi;

// Maps data coordinates to the pixel frame of a plot area (y up).
struct Frame {
  double x0, x1, y0, y1;  // data range
  double left, top, width, height;
  double px(double x) const { return left + (x - x0) / (x1 - x0) * width; }
  double py(double y) const { return top + (y1 - y) / (y1 - y0) * height; }
  std::string point(double x, double y) const { return fixed(px(x), 2) + "," + fixed(py(y), 2); }
};

std::string polyline(const Frame& f, const std::vector<Eigen::Vector2d>& pts, double scale,
                     bool closed) {
  std::string d;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    d += i == 0 ? 'M' : 'L';
    d += f.point(pts[i].x() * scale, pts[i].y() * scale);
  }
  if (closed) d += "Z";
  return d;
}

std::string axes(const Frame& f, double step, const std::string& xlabel,
                 const std::string& ylabel) {
  std::string s;
  s += "<rect x=\"" + fixed(f.left, 2) + "\" y=\"" + fixed(f.top, 2) + "\" width=\"" +
       fixed(f.width, 2) + "\" height=\"" + fixed(f.height, 2) +
       "\" fill=\"none\" stroke=\"black\"/>\n";
  const double x_first = std::ceil(f.x0 / step) * step;  // ticks at whole multiples of step
  for (int i_x = 0; x_first + i_x * step <= f.x1 + 1e-9; ++i_x) {
    const double x = x_first + i_x * step;
    s += "<line x1=\"" + fixed(f.px(x), 2) + "\" y1=\"" + fixed(f.top + f.height, 2) + "\" x2=\"" +
         fixed(f.px(x), 2) + "\" y2=\"" + fixed(f.top + f.height + 5, 2) +
         "\" stroke=\"black\"/>\n";
    s += "<text x=\"" + fixed(f.px(x), 2) + "\" y=\"" + fixed(f.top + f.height + 18, 2) +
         "\" text-anchor=\"middle\">" + significant(std::round(x * 1000) / 1000, 6) + "</text>\n";
  }
  const double y_first = std::ceil(f.y0 / step) * step;  // ticks at whole multiples of step
  for (int i_y = 0; y_first + i_y * step <= f.y1 + 1e-9; ++i_y) {
    const double y = y_first + i_y * step;
    s += "<line x1=\"" + fixed(f.left - 5, 2) + "\" y1=\"" + fixed(f.py(y), 2) + "\" x2=\"" +
         fixed(f.left, 2) + "\" y2=\"" + fixed(f.py(y), 2) + "\" stroke=\"black\"/>\n";
    s += "<text x=\"" + fixed(f.left - 8, 2) + "\" y=\"" + fixed(f.py(y) + 4, 2) +
         "\" text-anchor=\"end\">" + significant(std::round(y * 1000) / 1000, 6) + "</text>\n";
  }
  s += "<text x=\"" + fixed(f.left + f.width / 2, 2) + "\" y=\"" + fixed(f.top + f.height + 40, 2) +
       "\" text-anchor=\"middle\">" + xlabel + "</text>\n";
  s += "<text transform=\"translate(" + fixed(f.left - 50, 2) + "," +
       fixed(f.top + f.height / 2, 2) + ") rotate(-90)\" text-anchor=\"middle\">" + ylabel +
       "</text>\n";
  return s;
}

const char* label_colour(const ArmLabel& l) {
  if (l.shoulder == Shoulder::left) return l.elbow == Elbow::up ? "#cfe3f7" : "#d8f0d2";
  return l.elbow == Elbow::up ? "#f9dcc4" : "#eadcf5";
}

}  // namespace

std::string aspect_map_svg(const JointBox& box, const SingularCurves& curves,
                           const std::vector<ArrangementFace>& faces,
                           const std::vector<FaceLabel>& labels) {
  const Frame f{box.theta2_min * kDeg,
                box.theta2_max * kDeg,
                box.theta3_min * kDeg,
                box.theta3_max * kDeg,
                80,
                50,
                640,
                640};
  std::string s =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1080\" height=\"760\" "
      "font-family=\"sans-serif\" "
      "font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"400\" y=\"25\" text-anchor=\"middle\" font-size=\"15\">PUMA 560: singular curves "
      "and aspects "
      "in the (theta2, theta3) joint-limit box</text>\n";
  for (std::size_t i = 0; i < faces.size(); ++i) {
    std::string d = polyline(f, faces[i].outer, kDeg, true);
    for (const auto& h : faces[i].holes) d += polyline(f, h, kDeg, true);
    s += "<path d=\"" + d + "\" fill=\"" + label_colour(labels[i].ik) +
         "\" fill-rule=\"evenodd\" stroke=\"#888\" stroke-width=\"0.5\"/>\n";
  }
  for (const CurvePiece& c : curves.pieces)
    s += "<path d=\"" + polyline(f, c.points, kDeg, false) + "\" fill=\"none\" stroke=\"" +
         (c.kind == CurveKind::shoulder ? "#c0392b" : "#1f5fbf") + "\" stroke-width=\"2\"/>\n";
  s += axes(f, 45, "theta2 (deg)", "theta3 (deg)");
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Eigen::Vector2d& x = faces[i].interior_point;
    s += "<text x=\"" + fixed(f.px(x.x() * kDeg), 2) + "\" y=\"" + fixed(f.py(x.y() * kDeg), 2) +
         "\" text-anchor=\"middle\">A" + std::to_string(i + 1) + " " + to_string(labels[i].ik) +
         "</text>\n";
    s += "<text x=\"" + fixed(f.px(x.x() * kDeg), 2) + "\" y=\"" +
         fixed(f.py(x.y() * kDeg) + 14, 2) + "\" text-anchor=\"middle\">" +
         fixed(faces[i].area_rad2, 4) + " rad²</text>\n";
  }
  // Legend.
  const double lx = 740;
  double ly = 80;
  s += "<line x1=\"" + fixed(lx, 0) + "\" y1=\"" + fixed(ly, 0) + "\" x2=\"" + fixed(lx + 30, 0) +
       "\" y2=\"" + fixed(ly, 0) + "\" stroke=\"#c0392b\" stroke-width=\"2\"/><text x=\"" +
       fixed(lx + 36, 0) + "\" y=\"" + fixed(ly + 4, 0) +
       "\">shoulder: d4 s23 + a2 c2 + a3 c23 = 0</text>\n";
  ly += 20;
  s += "<line x1=\"" + fixed(lx, 0) + "\" y1=\"" + fixed(ly, 0) + "\" x2=\"" + fixed(lx + 30, 0) +
       "\" y2=\"" + fixed(ly, 0) + "\" stroke=\"#1f5fbf\" stroke-width=\"2\"/><text x=\"" +
       fixed(lx + 36, 0) + "\" y=\"" + fixed(ly + 4, 0) + "\">elbow: d4 c3 - a3 s3 = 0</text>\n";
  for (const ArmLabel l :
       {ArmLabel{Shoulder::left, Elbow::up}, ArmLabel{Shoulder::left, Elbow::down},
        ArmLabel{Shoulder::right, Elbow::up}, ArmLabel{Shoulder::right, Elbow::down}}) {
    ly += 22;
    s += "<rect x=\"" + fixed(lx, 0) + "\" y=\"" + fixed(ly - 8, 0) +
         "\" width=\"30\" height=\"14\" fill=\"" + label_colour(l) +
         "\" stroke=\"#888\"/><text x=\"" + fixed(lx + 36, 0) + "\" y=\"" + fixed(ly + 4, 0) +
         "\">" + to_string(l) + "</text>\n";
  }
  ly += 30;
  s += "<text x=\"" + fixed(lx, 0) + "\" y=\"" + fixed(ly, 0) +
       "\">wrist: s5 = 0 (theta5 = 0) doubles</text>\n";
  s += "<text x=\"" + fixed(lx, 0) + "\" y=\"" + fixed(ly + 16, 0) +
       "\">each face (no_flip / flip)</text>\n";
  s += "</svg>\n";
  return s;
}

std::string cartesian_section_svg(const std::vector<SingularSurface>& surfaces) {
  double rmax = 0.2, zmin = -0.2, zmax = 0.2;
  for (const SingularSurface& s : surfaces) {
    rmax = std::max(rmax, s.radius_m);
    zmin = std::min(zmin, -s.radius_m);
    zmax = std::max(zmax, s.radius_m);
  }
  rmax = std::ceil(rmax * 10 + 0.5) / 10;
  zmin = std::floor(zmin * 10 - 0.5) / 10;
  zmax = std::ceil(zmax * 10 + 0.5) / 10;
  // The legend right of the plot needs ~490 px for its longest line (the note under it).
  const double h = 600, w = h * rmax / (zmax - zmin);
  const Frame f{0, rmax, zmin, zmax, 80, 50, w, h};
  std::string s =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fixed(w + 600, 0) + "\" height=\"" +
      fixed(h + 110, 0) +
      "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
      "fill=\"white\"/>\n<text x=\"80\" y=\"25\" font-size=\"15\">Wrist-centre images of the arm "
      "singularities, (rho, z) half-plane at theta1 = 0</text>\n";
  const char* colours[] = {"#c0392b", "#1f5fbf", "#7f8c8d"};
  double ly = 80;
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const SingularSurface& sf = surfaces[i];
    const char* c = colours[std::min<std::size_t>(i, 2)];
    // The whole analytic trace, dashed: the line rho = R, or the circle of radius R.
    if (sf.shape == "cylinder") {
      s += "<line x1=\"" + fixed(f.px(sf.radius_m), 2) + "\" y1=\"" + fixed(f.py(zmin), 2) +
           "\" x2=\"" + fixed(f.px(sf.radius_m), 2) + "\" y2=\"" + fixed(f.py(zmax), 2) +
           "\" stroke=\"" + c + "\" stroke-dasharray=\"4 4\"/>\n";
    } else {
      s += "<path d=\"M" + f.point(0, sf.radius_m) + "A" + fixed(f.px(sf.radius_m) - f.px(0), 2) +
           "," + fixed(f.py(0) - f.py(sf.radius_m), 2) + " 0 0 1 " + f.point(0, -sf.radius_m) +
           "\" fill=\"none\" stroke=\"" + c + "\" stroke-dasharray=\"4 4\"/>\n";
    }
    for (const auto& sec : sf.section)
      s += "<path d=\"" + polyline(f, sec, 1, false) + "\" fill=\"none\" stroke=\"" + c +
           "\" stroke-width=\"" + (sf.within_limits ? "2.5" : "1") + "\"/>\n";
    s += "<line x1=\"" + fixed(w + 110, 0) + "\" y1=\"" + fixed(ly, 0) + "\" x2=\"" +
         fixed(w + 140, 0) + "\" y2=\"" + fixed(ly, 0) + "\" stroke=\"" + c +
         "\" stroke-width=\"2\"/><text x=\"" + fixed(w + 146, 0) + "\" y=\"" + fixed(ly + 4, 0) +
         "\">" + sf.name + ", R = " + fixed(sf.radius_m, 4) + " m" +
         (sf.within_limits ? "" : " (outside the limits)") + "</text>\n";
    ly += 20;
  }
  s += "<text x=\"" + fixed(w + 110, 0) + "\" y=\"" + fixed(ly + 10, 0) +
       "\">solid: image of the singular curve at theta1 = 0; dashed: whole surface</text>\n";
  s += axes(f, 0.1, "rho = sqrt(x0^2 + y0^2) (m)", "z0 (m)");
  s += "</svg>\n";
  return s;
}

}  // namespace puma::singularity_map
