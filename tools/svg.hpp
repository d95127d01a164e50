// A tiny SVG writer for the figures the tools make (no plotting library needed).
#pragma once

#include <cstdio>
#include <sstream>
#include <string>

#include "geometry.hpp"

namespace gancnmp::cli {

class Svg {
 public:
  Svg(double width, double height) : w_(width), h_(height) {}

  void polyline(const Polyline& pts, const std::string& colour, double width, double opacity = 1.0,
                const std::string& dash = "") {
    body_ << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << width << "\" stroke-opacity=\""
          << opacity << "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"";
    if (!dash.empty()) body_ << " stroke-dasharray=\"" << dash << "\"";
    body_ << " points=\"";
    char buf[64];
    for (const Point2& p : pts) {
      std::snprintf(buf, sizeof buf, "%.1f,%.1f ", p.x, p.y);
      body_ << buf;
    }
    body_ << "\"/>\n";
  }
  void circle(Point2 c, double r, const std::string& colour) {
    body_ << "<circle cx=\"" << c.x << "\" cy=\"" << c.y << "\" r=\"" << r << "\" fill=\"" << colour << "\"/>\n";
  }
  void line(Point2 a, Point2 b, const std::string& colour, double width = 1) {
    body_ << "<line x1=\"" << a.x << "\" y1=\"" << a.y << "\" x2=\"" << b.x << "\" y2=\"" << b.y << "\" stroke=\""
          << colour << "\" stroke-width=\"" << width << "\"/>\n";
  }
  void text(Point2 at, const std::string& s, double size = 12, const std::string& anchor = "start",
            const std::string& colour = "#222") {
    body_ << "<text x=\"" << at.x << "\" y=\"" << at.y << "\" font-family=\"sans-serif\" font-size=\"" << size
          << "\" text-anchor=\"" << anchor << "\" fill=\"" << colour << "\">" << s << "</text>\n";
  }
  std::string str() const {
    std::ostringstream out;
    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w_ << "\" height=\"" << h_ << "\" viewBox=\"0 0 "
        << w_ << ' ' << h_ << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
        << body_.str() << "</svg>\n";
    return out.str();
  }

 private:
  double w_, h_;
  std::ostringstream body_;
};

// Maps a group of polylines into a cell [x0, x0 + size]^2 with a margin, keeping aspect.
struct CellMap {
  double min_x, min_y, scale, x0, y0;
  Point2 operator()(Point2 p) const { return {x0 + (p.x - min_x) * scale, y0 + (p.y - min_y) * scale}; }
  Polyline operator()(const Polyline& l) const {
    Polyline out;
    for (const Point2& p : l) out.push_back((*this)(p));
    return out;
  }
};

inline CellMap fit_cell(const Polyline& all, double x0, double y0, double size, double margin) {
  double min_x = all[0].x, max_x = min_x, min_y = all[0].y, max_y = min_y;
  for (const Point2& p : all) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  const double span = std::max({max_x - min_x, max_y - min_y, 1e-9});
  const double scale = (size - 2 * margin) / span;
  const double ox = x0 + margin + (size - 2 * margin - (max_x - min_x) * scale) / 2;
  const double oy = y0 + margin + (size - 2 * margin - (max_y - min_y) * scale) / 2;
  return {min_x, min_y, scale, ox, oy};
}

}  // namespace gancnmp::cli
