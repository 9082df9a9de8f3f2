#include "plots.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "output.hpp"
#include "puma560/output/number_format.hpp"

namespace puma::workspace {

namespace {

std::string escape(const std::string& s) {
  return analysis::escape_characters(s, {{'<', "&lt;"}, {'>', "&gt;"}, {'&', "&amp;"}});
}

// A perceptually ordered colour scale (dark blue -> yellow), t in [0, 1].
std::array<std::uint8_t, 3> colour(double t) {
  static const double stops[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  const int i = std::min(3, static_cast<int>(t));
  const double u = t - i;
  std::array<std::uint8_t, 3> c{};
  for (int k = 0; k < 3; ++k)
    c[k] =
        static_cast<std::uint8_t>(std::lround(stops[i][k] + u * (stops[i + 1][k] - stops[i][k])));
  return c;
}

std::string hex(const std::array<std::uint8_t, 3>& c) {
  return fmt::format("#{:02x}{:02x}{:02x}", c[0], c[1], c[2]);
}

// Data-to-pixel mapping of a square plot area.
struct Frame {
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
  double left = 70, top = 40, width = 480, height = 480;
  double px(double x) const { return left + (x - x_lo) / (x_hi - x_lo) * width; }
  double py(double y) const { return top + (y_hi - y) / (y_hi - y_lo) * height; }
};

void axes(std::ostringstream& o, const Frame& f, const std::string& xlabel,
          const std::string& ylabel) {
  o << "<rect x='" << significant(f.left, 6) << "' y='" << significant(f.top, 6) << "' width='"
    << significant(f.width, 6) << "' height='" << significant(f.height, 6)
    << "' fill='none' stroke='black'/>\n";
  for (int k = 0; k <= 4; ++k) {
    const double x = f.x_lo + k * (f.x_hi - f.x_lo) / 4, y = f.y_lo + k * (f.y_hi - f.y_lo) / 4;
    o << "<text x='" << fixed(f.px(x), 2) << "' y='" << fixed(f.top + f.height + 16, 2)
      << "' text-anchor='middle'>" << significant(x, 4) << "</text>\n";
    o << "<text x='" << fixed(f.left - 6, 2) << "' y='" << fixed(f.py(y) + 4, 2)
      << "' text-anchor='end'>" << significant(y, 4) << "</text>\n";
  }
  o << "<text x='" << fixed(f.left + f.width / 2, 2) << "' y='" << fixed(f.top + f.height + 34, 2)
    << "' text-anchor='middle'>" << escape(xlabel) << "</text>\n";
  o << "<text x='16' y='" << fixed(f.top + f.height / 2, 2)
    << "' text-anchor='middle' transform='rotate(-90 16 " << fixed(f.top + f.height / 2, 2) << ")'>"
    << escape(ylabel) << "</text>\n";
}

std::string header(int w, int h) {
  return "<?xml version='1.0' encoding='UTF-8'?>\n<svg xmlns='http://www.w3.org/2000/svg' width='" +
         std::to_string(w) + "' height='" + std::to_string(h) +
         "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' "
         "fill='white'/>\n";
}

// CRC-32 (PNG chunks) and Adler-32 (zlib stream).
std::uint32_t crc32(const std::uint8_t* data, std::size_t n, std::uint32_t crc = 0) {
  static std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (std::size_t i = 0; i < n; ++i) crc = table[(crc ^ data[i]) & 0xff] ^ (crc >> 8);
  return ~crc;
}

void put32(std::vector<std::uint8_t>& v, std::uint32_t x) {
  for (int s = 24; s >= 0; s -= 8) v.push_back(static_cast<std::uint8_t>(x >> s));
}

void chunk(std::vector<std::uint8_t>& png, const char* type,
           const std::vector<std::uint8_t>& data) {
  put32(png, static_cast<std::uint32_t>(data.size()));
  std::vector<std::uint8_t> body(type, type + 4);
  body.insert(body.end(), data.begin(), data.end());
  png.insert(png.end(), body.begin(), body.end());
  put32(png, crc32(body.data(), body.size()));
}

}  // namespace

std::string section_svg(const Section& s) {
  double extent = 0;
  for (const Eigen::Vector2d& p : s.points)
    extent = std::max({extent, std::abs(p.x()), std::abs(p.y())});
  if (s.annulus) extent = std::max(extent, s.annulus->outer_m);
  extent = extent > 0 ? extent * 1.05 : 1;
  const Frame f{-extent, extent, -extent, extent};
  std::ostringstream o;
  o << header(620, 600);
  o << "<text x='310' y='22' text-anchor='middle' font-size='14'>"
    << escape(s.study.name + ": " + s.plane) << "</text>\n";
  axes(o, f, s.axes[0], s.axes[1]);
  // At most 4000 points, evenly spread over the sample order (every k-th).
  const std::size_t step = std::max<std::size_t>(1, s.points.size() / 4000);
  o << "<g fill='#9ab'>\n";
  for (std::size_t i = 0; i < s.points.size(); i += step)
    o << "<circle cx='" << fixed(f.px(s.points[i].x()), 2) << "' cy='"
      << fixed(f.py(s.points[i].y()), 2) << "' r='0.8'/>\n";
  o << "</g>\n<g stroke='#c00' stroke-width='1.2'>\n";
  for (const auto& e : s.boundary)
    o << "<line x1='" << fixed(f.px(e[0].x()), 2) << "' y1='" << fixed(f.py(e[0].y()), 2)
      << "' x2='" << fixed(f.px(e[1].x()), 2) << "' y2='" << fixed(f.py(e[1].y()), 2) << "'/>\n";
  o << "</g>\n";
  if (s.annulus) {
    for (const double r : {s.annulus->inner_m, s.annulus->outer_m})
      o << "<circle cx='" << fixed(f.px(0), 2) << "' cy='" << fixed(f.py(0), 2) << "' r='"
        << fixed(r / (f.x_hi - f.x_lo) * f.width, 2)
        << "' fill='none' stroke='black' stroke-dasharray='5,4'/>\n";
  }
  o << "<text x='70' y='592'>grey: samples; red: alpha-shape boundary (alpha "
    << significant(s.study.alpha_m, 4) << " m)" << (s.annulus ? "; dashed: analytic annulus" : "")
    << "</text>\n</svg>\n";
  return o.str();
}

std::string map_svg(const Map& m, const std::string& title, const std::string& colour_label,
                    double lo, double hi) {
  const double half = 0.5 * m.cell_m;
  const Frame f{m.x0_m - half, m.x0_m + (m.nx - 0.5) * m.cell_m, m.z0_m - half,
                m.z0_m + (m.nz - 0.5) * m.cell_m};
  std::ostringstream o;
  o << header(680, 600);
  o << "<text x='310' y='22' text-anchor='middle' font-size='14'>" << escape(title) << "</text>\n";
  const double w = f.width / m.nx, h = f.height / m.nz;
  o << "<g shape-rendering='crispEdges'>\n";
  for (int iz = 0; iz < m.nz; ++iz)
    for (int ix = 0; ix < m.nx; ++ix) {
      const double v = m.at(ix, iz);
      if (std::isnan(v)) continue;
      o << "<rect x='" << fixed(f.left + ix * w, 2) << "' y='"
        << fixed(f.top + (m.nz - 1 - iz) * h, 2) << "' width='" << fixed(w + 0.05, 2)
        << "' height='" << fixed(h + 0.05, 2) << "' fill='" << hex(colour((v - lo) / (hi - lo)))
        << "'/>\n";
    }
  o << "</g>\n";
  axes(o, f, "x0 (m), in the vertical plane y0 = d2 + d3", "z0 (m)");
  for (int k = 0; k < 50; ++k)
    o << "<rect x='580' y='" << fixed(f.top + f.height - (k + 1) * f.height / 50, 2)
      << "' width='20' height='" << fixed(f.height / 50 + 0.05, 2) << "' fill='"
      << hex(colour((k + 0.5) / 50)) << "'/>\n";
  o << "<text x='606' y='" << fixed(f.top + f.height, 2) << "'>" << significant(lo, 4)
    << "</text>\n<text x='606' y='" << fixed(f.top + 10, 2) << "'>" << significant(hi, 4)
    << "</text>\n<text x='590' y='" << fixed(f.top - 8, 2) << "' text-anchor='middle'>"
    << escape(colour_label) << "</text>\n</svg>\n";
  return o.str();
}

std::vector<std::uint8_t> map_png(const Map& m, double lo, double hi, int pixels_per_cell) {
  const int k = pixels_per_cell;
  const int W = m.nx * k, H = m.nz * k;
  std::vector<std::uint8_t> raw;  // filter byte 0 then RGB, top row = highest z
  for (int y = 0; y < H; ++y) {
    raw.push_back(0);
    const int iz = m.nz - 1 - y / k;
    for (int x = 0; x < W; ++x) {
      const double v = m.at(x / k, iz);
      const std::array<std::uint8_t, 3> c =
          std::isnan(v) ? std::array<std::uint8_t, 3>{255, 255, 255} : colour((v - lo) / (hi - lo));
      raw.insert(raw.end(), c.begin(), c.end());
    }
  }
  // zlib stream of stored (uncompressed) deflate blocks.
  std::vector<std::uint8_t> z = {0x78, 0x01};
  std::size_t i = 0;
  do {  // raw holds at least one filter byte
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - i);
    z.push_back(i + n == raw.size() ? 1 : 0);  // BFINAL, BTYPE = 00 (stored)
    z.push_back(static_cast<std::uint8_t>(n & 0xff));
    z.push_back(static_cast<std::uint8_t>(n >> 8));
    z.push_back(static_cast<std::uint8_t>(~n & 0xff));
    z.push_back(static_cast<std::uint8_t>((~n >> 8) & 0xff));
    z.insert(z.end(), raw.begin() + static_cast<std::ptrdiff_t>(i),
             raw.begin() + static_cast<std::ptrdiff_t>(i + n));
    i += n;
  } while (i < raw.size());
  std::uint32_t a = 1, b = 0;
  for (const std::uint8_t c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  put32(z, (b << 16) | a);
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> ihdr;
  put32(ihdr, static_cast<std::uint32_t>(W));
  put32(ihdr, static_cast<std::uint32_t>(H));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8-bit RGB, deflate, no filter, no interlace
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", z);
  chunk(png, "IEND", {});
  return png;
}

std::string convergence_svg(const Result& r) {
  std::vector<const Study*> studies;
  for (const Solid& s : r.solids) studies.push_back(&s.study);
  for (const Section& s : r.sections) studies.push_back(&s.study);
  double n_lo = INFINITY, n_hi = 0, c_lo = INFINITY, c_hi = 0;
  for (const Study* s : studies)
    for (std::size_t k = 1; k < s->levels.size(); ++k) {
      const double c = std::abs(s->levels[k].relative_change);
      if (c <= 0) continue;
      n_lo = std::min(n_lo, static_cast<double>(s->levels[k].samples));
      n_hi = std::max(n_hi, static_cast<double>(s->levels[k].samples));
      c_lo = std::min(c_lo, c);
      c_hi = std::max(c_hi, c);
    }
  std::ostringstream o;
  o << header(820, 600);
  o << "<text x='310' y='22' text-anchor='middle' font-size='14'>|relative change| of the "
       "alpha-shape area/volume "
       "from the previous level</text>\n";
  if (!(n_hi > 0)) {
    o << "<text x='310' y='300' text-anchor='middle'>one level only: no change to "
         "plot</text>\n</svg>\n";
    return o.str();
  }
  if (n_hi <= n_lo) n_hi = n_lo * 4;
  if (c_hi <= c_lo) c_hi = c_lo * 10;
  const Frame f{std::log10(n_lo) - 0.1, std::log10(n_hi) + 0.1, std::floor(std::log10(c_lo)),
                std::ceil(std::log10(c_hi))};
  axes(o, f, "log10 samples", "log10 |relative change|");
  static const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                  "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
  int i = 0;
  for (const Study* s : studies) {
    const char* c = colours[i % 8];
    std::string path;
    for (std::size_t k = 1; k < s->levels.size(); ++k) {
      const double ch = std::abs(s->levels[k].relative_change);
      if (ch <= 0) continue;
      const double x = f.px(std::log10(static_cast<double>(s->levels[k].samples))),
                   y = f.py(std::log10(ch));
      path += (path.empty() ? "M" : " L") + fixed(x, 2) + "," + fixed(y, 2);
      o << "<circle cx='" << fixed(x, 2) << "' cy='" << fixed(y, 2) << "' r='3' fill='" << c
        << "'/>\n";
    }
    if (!path.empty()) o << "<path d='" << path << "' fill='none' stroke='" << c << "'/>\n";
    o << "<text x='570' y='" << 60 + 18 * i << "' fill='" << c << "'>" << escape(s->name)
      << "</text>\n";
    ++i;
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace puma::workspace
