#include "svg_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace puma::singularity_map {

namespace {

constexpr double kDeg = 180 / std::numbers::pi;

std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}

// Maps data coordinates to the pixel frame of a plot area (y up).
struct Frame {
  double x0, x1, y0, y1;  // data range
  double left, top, width, height;
  double px(double x) const { return left + (x - x0) / (x1 - x0) * width; }
  double py(double y) const { return top + (y1 - y) / (y1 - y0) * height; }
  std::string point(double x, double y) const {
    return fmt("%.2f", px(x)) + "," + fmt("%.2f", py(y));
  }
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
  s += "<rect x=\"" + fmt("%.2f", f.left) + "\" y=\"" + fmt("%.2f", f.top) + "\" width=\"" +
       fmt("%.2f", f.width) + "\" height=\"" + fmt("%.2f", f.height) +
       "\" fill=\"none\" stroke=\"black\"/>\n";
  const double x_first = std::ceil(f.x0 / step) * step;  // ticks at whole multiples of step
  for (int i_x = 0; x_first + i_x * step <= f.x1 + 1e-9; ++i_x) {
    const double x = x_first + i_x * step;
    s += "<line x1=\"" + fmt("%.2f", f.px(x)) + "\" y1=\"" + fmt("%.2f", f.top + f.height) +
         "\" x2=\"" + fmt("%.2f", f.px(x)) + "\" y2=\"" + fmt("%.2f", f.top + f.height + 5) +
         "\" stroke=\"black\"/>\n";
    s += "<text x=\"" + fmt("%.2f", f.px(x)) + "\" y=\"" + fmt("%.2f", f.top + f.height + 18) +
         "\" text-anchor=\"middle\">" + fmt("%g", std::round(x * 1000) / 1000) + "</text>\n";
  }
  const double y_first = std::ceil(f.y0 / step) * step;  // ticks at whole multiples of step
  for (int i_y = 0; y_first + i_y * step <= f.y1 + 1e-9; ++i_y) {
    const double y = y_first + i_y * step;
    s += "<line x1=\"" + fmt("%.2f", f.left - 5) + "\" y1=\"" + fmt("%.2f", f.py(y)) + "\" x2=\"" +
         fmt("%.2f", f.left) + "\" y2=\"" + fmt("%.2f", f.py(y)) + "\" stroke=\"black\"/>\n";
    s += "<text x=\"" + fmt("%.2f", f.left - 8) + "\" y=\"" + fmt("%.2f", f.py(y) + 4) +
         "\" text-anchor=\"end\">" + fmt("%g", std::round(y * 1000) / 1000) + "</text>\n";
  }
  s += "<text x=\"" + fmt("%.2f", f.left + f.width / 2) + "\" y=\"" +
       fmt("%.2f", f.top + f.height + 40) + "\" text-anchor=\"middle\">" + xlabel + "</text>\n";
  s += "<text transform=\"translate(" + fmt("%.2f", f.left - 50) + "," +
       fmt("%.2f", f.top + f.height / 2) + ") rotate(-90)\" text-anchor=\"middle\">" + ylabel +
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
    s += "<text x=\"" + fmt("%.2f", f.px(x.x() * kDeg)) + "\" y=\"" +
         fmt("%.2f", f.py(x.y() * kDeg)) + "\" text-anchor=\"middle\">A" + std::to_string(i + 1) +
         " " + to_string(labels[i].ik) + "</text>\n";
    s += "<text x=\"" + fmt("%.2f", f.px(x.x() * kDeg)) + "\" y=\"" +
         fmt("%.2f", f.py(x.y() * kDeg) + 14) + "\" text-anchor=\"middle\">" +
         fmt("%.4f", faces[i].area_rad2) + " rad²</text>\n";
  }
  // Legend.
  const double lx = 740;
  double ly = 80;
  s += "<line x1=\"" + fmt("%.0f", lx) + "\" y1=\"" + fmt("%.0f", ly) + "\" x2=\"" +
       fmt("%.0f", lx + 30) + "\" y2=\"" + fmt("%.0f", ly) +
       "\" stroke=\"#c0392b\" stroke-width=\"2\"/><text x=\"" + fmt("%.0f", lx + 36) + "\" y=\"" +
       fmt("%.0f", ly + 4) + "\">shoulder: d4 s23 + a2 c2 + a3 c23 = 0</text>\n";
  ly += 20;
  s += "<line x1=\"" + fmt("%.0f", lx) + "\" y1=\"" + fmt("%.0f", ly) + "\" x2=\"" +
       fmt("%.0f", lx + 30) + "\" y2=\"" + fmt("%.0f", ly) +
       "\" stroke=\"#1f5fbf\" stroke-width=\"2\"/><text x=\"" + fmt("%.0f", lx + 36) + "\" y=\"" +
       fmt("%.0f", ly + 4) + "\">elbow: d4 c3 - a3 s3 = 0</text>\n";
  for (const ArmLabel l :
       {ArmLabel{Shoulder::left, Elbow::up}, ArmLabel{Shoulder::left, Elbow::down},
        ArmLabel{Shoulder::right, Elbow::up}, ArmLabel{Shoulder::right, Elbow::down}}) {
    ly += 22;
    s += "<rect x=\"" + fmt("%.0f", lx) + "\" y=\"" + fmt("%.0f", ly - 8) +
         "\" width=\"30\" height=\"14\" fill=\"" + label_colour(l) +
         "\" stroke=\"#888\"/><text x=\"" + fmt("%.0f", lx + 36) + "\" y=\"" + fmt("%.0f", ly + 4) +
         "\">" + to_string(l) + "</text>\n";
  }
  ly += 30;
  s += "<text x=\"" + fmt("%.0f", lx) + "\" y=\"" + fmt("%.0f", ly) +
       "\">wrist: s5 = 0 (theta5 = 0) doubles</text>\n";
  s += "<text x=\"" + fmt("%.0f", lx) + "\" y=\"" + fmt("%.0f", ly + 16) +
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
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt("%.0f", w + 600) + "\" height=\"" +
      fmt("%.0f", h + 110) +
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
      s += "<line x1=\"" + fmt("%.2f", f.px(sf.radius_m)) + "\" y1=\"" + fmt("%.2f", f.py(zmin)) +
           "\" x2=\"" + fmt("%.2f", f.px(sf.radius_m)) + "\" y2=\"" + fmt("%.2f", f.py(zmax)) +
           "\" stroke=\"" + c + "\" stroke-dasharray=\"4 4\"/>\n";
    } else {
      s += "<path d=\"M" + f.point(0, sf.radius_m) + "A" +
           fmt("%.2f", f.px(sf.radius_m) - f.px(0)) + "," +
           fmt("%.2f", f.py(0) - f.py(sf.radius_m)) + " 0 0 1 " + f.point(0, -sf.radius_m) +
           "\" fill=\"none\" stroke=\"" + c + "\" stroke-dasharray=\"4 4\"/>\n";
    }
    for (const auto& sec : sf.section)
      s += "<path d=\"" + polyline(f, sec, 1, false) + "\" fill=\"none\" stroke=\"" + c +
           "\" stroke-width=\"" + (sf.within_limits ? "2.5" : "1") + "\"/>\n";
    s += "<line x1=\"" + fmt("%.0f", w + 110) + "\" y1=\"" + fmt("%.0f", ly) + "\" x2=\"" +
         fmt("%.0f", w + 140) + "\" y2=\"" + fmt("%.0f", ly) + "\" stroke=\"" + c +
         "\" stroke-width=\"2\"/><text x=\"" + fmt("%.0f", w + 146) + "\" y=\"" +
         fmt("%.0f", ly + 4) + "\">" + sf.name + ", R = " + fmt("%.4f", sf.radius_m) + " m" +
         (sf.within_limits ? "" : " (outside the limits)") + "</text>\n";
    ly += 20;
  }
  s += "<text x=\"" + fmt("%.0f", w + 110) + "\" y=\"" + fmt("%.0f", ly + 10) +
       "\">solid: image of the singular curve at theta1 = 0; dashed: whole surface</text>\n";
  s += axes(f, 0.1, "rho = sqrt(x0^2 + y0^2) (m)", "z0 (m)");
  s += "</svg>\n";
  return s;
}

}  // namespace puma::singularity_map
