// A tiny SVG writer for the figures the tools make (no plotting library needed).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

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
  void raw(const std::string& s) { body_ << s; }
  void rect(double x, double y, double w, double h, const std::string& fill, const std::string& stroke = "none") {
    body_ << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << w << "\" height=\"" << h << "\" fill=\"" << fill
          << "\" stroke=\"" << stroke << "\"/>\n";
  }
  // A marker: "o" filled circle, "x" cross, "^" triangle.
  void marker(Point2 c, const std::string& kind, double r, const std::string& colour, double opacity = 1.0) {
    char buf[256];
    if (kind == "x") {
      std::snprintf(buf, sizeof buf, "<path d=\"M%.1f %.1fL%.1f %.1fM%.1f %.1fL%.1f %.1f\" stroke=\"%s\" stroke-width=\"1.6\" stroke-opacity=\"%.2f\"/>\n",
                    c.x - r, c.y - r, c.x + r, c.y + r, c.x - r, c.y + r, c.x + r, c.y - r, colour.c_str(), opacity);
    } else if (kind == "^") {
      std::snprintf(buf, sizeof buf, "<path d=\"M%.1f %.1fL%.1f %.1fL%.1f %.1fZ\" fill=\"none\" stroke=\"%s\" stroke-width=\"1.3\" stroke-opacity=\"%.2f\"/>\n",
                    c.x, c.y - r, c.x + r, c.y + r * 0.8, c.x - r, c.y + r * 0.8, colour.c_str(), opacity);
    } else {
      std::snprintf(buf, sizeof buf, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"%s\" fill-opacity=\"%.2f\" stroke=\"none\"/>\n", c.x, c.y, r,
                    colour.c_str(), opacity);
    }
    body_ << buf;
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

// ---------------------------------------------------------------------------------------------
// Minimal charts for docs/results: axes with ticks and labels, lines, markers, error bars,
// legends. Everything in SVG user units (pixels); data -> pixels through Axes::map.
namespace gancnmp::cli {

inline std::string fmt(double v, int digits = 3) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// Tick positions 1-2-5 x 10^k covering [lo, hi] with about n ticks.
inline std::vector<double> nice_ticks(double lo, double hi, int n = 5) {
  const double span = std::max(hi - lo, 1e-12);
  const double raw = span / std::max(n, 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * span; v += step) t.push_back(std::fabs(v) < 1e-12 * span ? 0 : v);
  return t;
}

struct Axes {
  double x0, y0, w, h;             // plot area (pixels), y0 = top
  double xmin, xmax, ymin, ymax;   // data range
  bool logx = false;
  double px(double x) const {
    if (logx) return x0 + w * (std::log10(x) - std::log10(xmin)) / (std::log10(xmax) - std::log10(xmin));
    return x0 + w * (x - xmin) / (xmax - xmin);
  }
  double py(double y) const { return y0 + h - h * (y - ymin) / (ymax - ymin); }
  Point2 map(double x, double y) const { return {px(x), py(y)}; }
};

// Frame, grid, ticks, tick labels, axis labels and a title. xticks empty: automatic.
inline void draw_axes(Svg& svg, const Axes& ax, const std::string& xlabel, const std::string& ylabel,
                      const std::string& title, std::vector<double> xticks = {}, int yticks_n = 5) {
  if (xticks.empty()) {
    if (ax.logx)
      for (double v = std::pow(10.0, std::floor(std::log10(ax.xmin))); v <= ax.xmax * 1.0001; v *= 10)
        for (double m : {1.0, 2.0, 5.0})
          if (m * v >= ax.xmin * 0.9999 && m * v <= ax.xmax * 1.0001) xticks.push_back(m * v);
    if (!ax.logx) xticks = nice_ticks(ax.xmin, ax.xmax, 6);
  }
  for (double y : nice_ticks(ax.ymin, ax.ymax, yticks_n)) {
    svg.line({ax.x0, ax.py(y)}, {ax.x0 + ax.w, ax.py(y)}, "#e4e4e4", 1);
    svg.text({ax.x0 - 5, ax.py(y) + 4}, fmt(y, 6), 11, "end", "#333");
  }
  for (double x : xticks) {
    if (x < ax.xmin - 1e-9 * std::fabs(ax.xmax - ax.xmin) || x > ax.xmax * (1 + 1e-9) + 1e-12) continue;
    svg.line({ax.px(x), ax.y0 + ax.h}, {ax.px(x), ax.y0 + ax.h + 4}, "#333", 1);
    svg.text({ax.px(x), ax.y0 + ax.h + 16}, fmt(x, 6), 11, "middle", "#333");
  }
  svg.polyline({{ax.x0, ax.y0}, {ax.x0, ax.y0 + ax.h}, {ax.x0 + ax.w, ax.y0 + ax.h}}, "#333", 1);
  svg.text({ax.x0 + ax.w / 2, ax.y0 + ax.h + 34}, xlabel, 12, "middle");
  svg.text({ax.x0 - 40, ax.y0 - 8}, ylabel, 11, "start", "#333");  // above the axis: no rotated text
  svg.text({ax.x0 + ax.w / 2, ax.y0 - 26}, title, 13, "middle");
}

struct LegendEntry {
  std::string label, colour;
  std::string dash = "";
  bool marker = false;
};
inline void draw_legend(Svg& svg, Point2 at, const std::vector<LegendEntry>& entries) {
  double y = at.y;
  for (const LegendEntry& e : entries) {
    if (e.marker) svg.circle({at.x + 10, y - 4}, 4, e.colour);
    else svg.polyline({{at.x, y - 4}, {at.x + 20, y - 4}}, e.colour, 2.5, 1.0, e.dash);
    svg.text({at.x + 26, y}, e.label, 11);
    y += 16;
  }
}

// Vertical error bar at data x from y - e to y + e.
inline void error_bar(Svg& svg, const Axes& ax, double x, double y, double e, const std::string& colour, double dx = 0) {
  const double X = ax.px(x) + dx;
  svg.line({X, ax.py(y - e)}, {X, ax.py(y + e)}, colour, 1.3);
  svg.line({X - 4, ax.py(y - e)}, {X + 4, ax.py(y - e)}, colour, 1.3);
  svg.line({X - 4, ax.py(y + e)}, {X + 4, ax.py(y + e)}, colour, 1.3);
}

}  // namespace gancnmp::cli
