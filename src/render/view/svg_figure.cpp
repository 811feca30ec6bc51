#include "render/view/svg_figure.h"

#include "render/view/color_map.h"
#include "render/view/figure_canvas.h"
#include "render/view/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace vdt::render {

namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

// Text in SVG: the five characters XML reserves escaped.
std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
    case '&':
      out += "&amp;";
      break;
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '"':
      out += "&quot;";
      break;
    case '\'':
      out += "&apos;";
      break;
    default:
      out += c;
    }
  }
  return out;
}

std::string header(int w, int h) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
         std::to_string(w) + "\" height=\"" + std::to_string(h) + "\" viewBox=\"0 0 " + std::to_string(w) +
         " " + std::to_string(h) +
         "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"13\">\n" +
         "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
}

std::string text(double x, double y, const std::string& s, const char* anchor = "start", int size = 13,
                 double rotate = 0.0) {
  std::string t = "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" text-anchor=\"" + anchor +
                  "\" font-size=\"" + std::to_string(size) + "\"";
  if (rotate != 0.0)
    t += " transform=\"rotate(" + num(rotate) + " " + num(x) + " " + num(y) + ")\"";
  return t + ">" + escaped(s) + "</text>\n";
}

std::string rgb(const std::array<std::uint8_t, 3>& c) {
  char b[16];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", c[0], c[1], c[2]);
  return b;
}

// SVG elements for the plots' layout (figure_plots.h).
class SvgCanvas : public FigureCanvas {
public:
  explicit SvgCanvas(std::string& out) : s_(out) {}
  void line(glm::dvec2 a, glm::dvec2 b, const char* colour, double width) override {
    s_ += "<line x1=\"" + num(a.x) + "\" y1=\"" + num(a.y) + "\" x2=\"" + num(b.x) + "\" y2=\"" + num(b.y) +
          "\" stroke=\"" + colour + "\"" + strokeWidth(width) + "/>\n";
  }
  void polyline(const std::vector<glm::dvec2>& points, const char* colour, double width) override {
    s_ +=
        "<polyline fill=\"none\" stroke=\"" + std::string(colour) + "\"" + strokeWidth(width) + " points=\"";
    for (const glm::dvec2& q : points)
      s_ += num(q.x) + "," + num(q.y) + " ";
    s_ += "\"/>\n";
  }
  void outline(double x, double y, double w, double h, const char* colour) override {
    s_ += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"" + num(h) +
          "\" fill=\"none\" stroke=\"" + colour + "\"/>\n";
  }
  void text(glm::dvec2 at, const std::string& t, TextAnchor anchor, int size, bool vertical) override {
    const char* a = anchor == TextAnchor::Start ? "start" : anchor == TextAnchor::Middle ? "middle" : "end";
    s_ += render::text(at.x, at.y, t, a, size, vertical ? -90.0 : 0.0);
  }

private:
  static std::string strokeWidth(double w) { return w == 1.0 ? "" : " stroke-width=\"" + num(w) + "\""; }
  std::string& s_;
};

} // namespace

std::string svgMesh(const SvgMesh& m) {
  const int w = 800, h = 600;
  std::string s = header(w, h);
  s += text(20, 28, m.title, "start", 16);
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  for (const auto& p : m.positions) {
    xlo = std::min(xlo, p.x);
    xhi = std::max(xhi, p.x);
    ylo = std::min(ylo, p.y);
    yhi = std::max(yhi, p.y);
  }
  // The mesh in the left 640x540, aspect kept, y up.
  const double areaW = 620.0, areaH = 530.0, left = 20.0, top = 50.0;
  const double scale = std::min(areaW / std::max(xhi - xlo, 1e-300), areaH / std::max(yhi - ylo, 1e-300));
  const double ox = left + 0.5 * (areaW - scale * (xhi - xlo)),
               oy = top + 0.5 * (areaH + scale * (yhi - ylo));
  auto X = [&](const glm::dvec2& p) { return ox + scale * (p.x - xlo); };
  auto Y = [&](const glm::dvec2& p) { return oy - scale * (p.y - ylo); };
  const ColorMap map = ColorMap::viridis();
  s += "<g stroke=\"#222\" stroke-width=\"0.4\" stroke-linejoin=\"round\">\n";
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const float v = t < m.values.size() ? m.values[t] : 0.0f;
    const float u = m.hi > m.lo ? (v - m.lo) / (m.hi - m.lo) : 0.0f;
    s += "<polygon points=\"";
    for (std::uint32_t i : m.triangles[t]) {
      const glm::dvec2& p = m.positions[i];
      s += num(X(p)) + "," + num(Y(p)) + " ";
    }
    s += "\" fill=\"" + rgb(map.color8(u)) + "\"/>\n";
  }
  s += "</g>\n";
  // The colour bar: the map as a gradient of 17 stops (sRGB interpolation
  // between them is within a level of the map), ticks at nice values.
  const double bx = 690, by0 = 90, by1 = 530, bw = 22;
  s += "<defs><linearGradient id=\"bar\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">";
  for (int k = 0; k <= 16; ++k) {
    const float t = float(k) / 16.0f;
    s += "<stop offset=\"" + num(t) + "\" stop-color=\"" + rgb(map.color8(t)) + "\"/>";
  }
  s += "</linearGradient></defs>\n";
  s += "<rect x=\"" + num(bx) + "\" y=\"" + num(by0) + "\" width=\"" + num(bw) + "\" height=\"" +
       num(by1 - by0) + "\" fill=\"url(#bar)\"/>\n";
  s += "<rect x=\"" + num(bx) + "\" y=\"" + num(by0) + "\" width=\"" + num(bw) + "\" height=\"" +
       num(by1 - by0) + "\" fill=\"none\" stroke=\"#333\"/>\n";
  const Ticks t = niceTicks(m.lo, m.hi, 5);
  for (double v : t.values) {
    const double y = by1 - (v - m.lo) / (m.hi - m.lo) * (by1 - by0);
    s += "<line x1=\"" + num(bx + bw) + "\" y1=\"" + num(y) + "\" x2=\"" + num(bx + bw + 5) + "\" y2=\"" +
         num(y) + "\" stroke=\"#333\"/>\n";
    s += text(bx + bw + 8, y + 4, formatTick(v, t.decimals));
  }
  s += text(bx + bw / 2, by0 - 14, m.barLabel, "middle");
  return s + "</svg>\n";
}

std::string svgLinePlot(const SvgPlot& p) {
  std::string s = header(kFigureWidth, kFigureHeight);
  SvgCanvas canvas(s);
  drawLinePlot(canvas, p);
  return s + "</svg>\n";
}

std::string svgHistogram(const SvgHistogram& h) {
  std::string s = header(kFigureWidth, kFigureHeight);
  SvgCanvas canvas(s);
  drawHistogram(canvas, h);
  return s + "</svg>\n";
}

} // namespace vdt::render
