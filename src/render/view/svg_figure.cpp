#include "render/view/svg_figure.h"

#include "render/view/color_map.h"
#include "render/view/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace vdt::render {

namespace {

// Distinct colours for the series (Okabe and Ito's colour-blind-safe set).
constexpr const char* kSeriesColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9"};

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

// The plot frame: maps data to the rectangle (x0, y0)-(x1, y1), y up.
struct Frame {
  double x0, y0, x1, y1;
  double xlo, xhi, ylo, yhi;
  bool logY;
  double px(double x) const { return x0 + (x - xlo) / (xhi - xlo) * (x1 - x0); }
  double py(double y) const {
    const double v = logY ? std::log10(y) : y;
    return y1 - (v - ylo) / (yhi - ylo) * (y1 - y0);
  }
};

std::string axes(const Frame& f, const std::string& xLabel, const std::string& yLabel) {
  std::string s = "<rect x=\"" + num(f.x0) + "\" y=\"" + num(f.y0) + "\" width=\"" + num(f.x1 - f.x0) +
                  "\" height=\"" + num(f.y1 - f.y0) + "\" fill=\"none\" stroke=\"#333\"/>\n";
  const Ticks xt = niceTicks(f.xlo, f.xhi, 6);
  for (double v : xt.values) {
    const double x = f.px(v);
    s += "<line x1=\"" + num(x) + "\" y1=\"" + num(f.y1) + "\" x2=\"" + num(x) + "\" y2=\"" + num(f.y1 + 5) +
         "\" stroke=\"#333\"/>\n";
    s += "<line x1=\"" + num(x) + "\" y1=\"" + num(f.y0) + "\" x2=\"" + num(x) + "\" y2=\"" + num(f.y1) +
         "\" stroke=\"#ddd\"/>\n";
    s += text(x, f.y1 + 19, formatTick(v, xt.decimals), "middle");
  }
  const Ticks yt = niceTicks(f.ylo, f.yhi, 5);
  for (double v : yt.values) {
    const double y = f.y1 - (v - f.ylo) / (f.yhi - f.ylo) * (f.y1 - f.y0);
    s += "<line x1=\"" + num(f.x0 - 5) + "\" y1=\"" + num(y) + "\" x2=\"" + num(f.x0) + "\" y2=\"" + num(y) +
         "\" stroke=\"#333\"/>\n";
    s += "<line x1=\"" + num(f.x0) + "\" y1=\"" + num(y) + "\" x2=\"" + num(f.x1) + "\" y2=\"" + num(y) +
         "\" stroke=\"#ddd\"/>\n";
    const std::string label = f.logY ? "1e" + formatTick(v, yt.decimals) : formatTick(v, yt.decimals);
    s += text(f.x0 - 8, y + 4, label, "end");
  }
  s += text(0.5 * (f.x0 + f.x1), f.y1 + 38, xLabel, "middle");
  s += text(f.x0 - 52, 0.5 * (f.y0 + f.y1), yLabel, "middle", 13, -90.0);
  return s;
}

std::string legend(const std::vector<SvgSeries>& series, double x, double y) {
  std::string s;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const double yy = y + 18.0 * double(i);
    const char* c = kSeriesColours[i % std::size(kSeriesColours)];
    s += "<line x1=\"" + num(x) + "\" y1=\"" + num(yy) + "\" x2=\"" + num(x + 22) + "\" y2=\"" + num(yy) +
         "\" stroke=\"" + c + "\" stroke-width=\"2.5\"/>\n";
    s += text(x + 28, yy + 4, series[i].name);
  }
  return s;
}

void widen(double& lo, double& hi) {
  if (!(hi > lo)) {
    const double pad = lo == 0.0 ? 1.0 : 0.05 * std::abs(lo);
    lo -= pad;
    hi += pad;
  }
}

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
  const int w = 720, h = 440;
  std::string s = header(w, h);
  s += text(20, 26, p.title, "start", 15);
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  for (const auto& ser : p.series)
    for (std::size_t i = 0; i < ser.x.size() && i < ser.y.size(); ++i) {
      if (p.logY && !(ser.y[i] > 0.0))
        continue;
      const double y = p.logY ? std::log10(ser.y[i]) : ser.y[i];
      xlo = std::min(xlo, ser.x[i]);
      xhi = std::max(xhi, ser.x[i]);
      ylo = std::min(ylo, y);
      yhi = std::max(yhi, y);
    }
  if (!(xhi >= xlo)) {
    xlo = 0.0, xhi = 1.0, ylo = 0.0, yhi = 1.0;
  }
  widen(xlo, xhi);
  widen(ylo, yhi);
  const double pad = 0.04 * (yhi - ylo);
  const Frame f{90, 50, 560, 370, xlo, xhi, ylo - pad, yhi + pad, p.logY};
  s += axes(f, p.xLabel, p.yLabel);
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const auto& ser = p.series[k];
    s += "<polyline fill=\"none\" stroke=\"" + std::string(kSeriesColours[k % std::size(kSeriesColours)]) +
         "\" stroke-width=\"2\" points=\"";
    for (std::size_t i = 0; i < ser.x.size() && i < ser.y.size(); ++i)
      if (!p.logY || ser.y[i] > 0.0)
        s += num(f.px(ser.x[i])) + "," + num(f.py(ser.y[i])) + " ";
    s += "\"/>\n";
  }
  s += legend(p.series, 575, 70);
  return s + "</svg>\n";
}

std::string svgHistogram(const SvgHistogram& hgram) {
  const int w = 720, h = 440;
  std::string s = header(w, h);
  s += text(20, 26, hgram.title, "start", 15);
  std::size_t bins = 0;
  double most = 0.0;
  for (const auto& ser : hgram.series) {
    bins = std::max(bins, ser.y.size());
    for (double c : ser.y)
      most = std::max(most, c);
  }
  const double xhi = hgram.lo + hgram.bin * double(std::max<std::size_t>(bins, 1));
  const Frame f{90, 50, 560, 370, hgram.lo, xhi, 0.0, most > 0.0 ? most * 1.05 : 1.0, false};
  s += axes(f, hgram.xLabel, "count");
  for (std::size_t k = 0; k < hgram.series.size(); ++k) {
    const auto& ser = hgram.series[k];
    s += "<polyline fill=\"none\" stroke=\"" + std::string(kSeriesColours[k % std::size(kSeriesColours)]) +
         "\" stroke-width=\"1.8\" points=\"" + num(f.px(hgram.lo)) + "," + num(f.py(0.0)) + " ";
    for (std::size_t i = 0; i < ser.y.size(); ++i) {
      const double x0 = hgram.lo + hgram.bin * double(i);
      s += num(f.px(x0)) + "," + num(f.py(ser.y[i])) + " " + num(f.px(x0 + hgram.bin)) + "," +
           num(f.py(ser.y[i])) + " ";
    }
    s += num(f.px(hgram.lo + hgram.bin * double(ser.y.size()))) + "," + num(f.py(0.0)) + "\"/>\n";
  }
  s += legend(hgram.series, 575, 70);
  return s + "</svg>\n";
}

} // namespace vdt::render
