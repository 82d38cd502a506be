// The SVG plot writer of `lion report`: scales, nice ticks, and one <svg> per plot.
#include "lion/eval/report_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace lion::svg {
namespace {

std::string px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f", v);
  return buf;
}

std::string g9(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

std::string strokeAttrs(const Style& s) {
  std::string a = "stroke=\"" + s.color + "\" stroke-width=\"" + px(s.width) + "\"";
  if (!s.dash.empty()) a += " stroke-dasharray=\"" + s.dash + "\"";
  if (s.opacity < 1.0) a += " stroke-opacity=\"" + px(s.opacity) + "\"";
  return a;
}

std::string titleElement(const std::string& tooltip) {
  return tooltip.empty() ? "" : "<title>" + escapeXml(tooltip) + "</title>";
}

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  bool positive_only = false;
  void add(double v) {
    if (!std::isfinite(v) || (positive_only && v <= 0.0)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
};

}  // namespace

double Scale::map(double v) const {
  double a = 0.5;
  if (log) {
    const double l0 = std::log10(d0), l1 = std::log10(d1);
    const double lv = v > 0.0 ? std::log10(v) : l0;
    if (l1 != l0) a = (lv - l0) / (l1 - l0);
  } else if (d1 != d0) {
    a = (v - d0) / (d1 - d0);
  }
  return p0 + a * (p1 - p0);
}

double Scale::unmap(double p) const {
  const double a = p1 != p0 ? (p - p0) / (p1 - p0) : 0.5;
  if (log) return std::pow(10.0, std::log10(d0) + a * (std::log10(d1) - std::log10(d0)));
  return d0 + a * (d1 - d0);
}

NiceRange niceRange(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0.0, hi = 1.0;
  if (hi < lo) std::swap(lo, hi);
  if (hi == lo) {
    const double pad = lo != 0.0 ? 0.1 * std::abs(lo) : 1.0;
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / mag;
  const double step = (r <= 1.0 ? 1.0 : r <= 2.0 ? 2.0 : r <= 5.0 ? 5.0 : 10.0) * mag;
  NiceRange n;
  n.step = step;
  n.lo = std::floor(lo / step + 1e-9) * step;
  n.hi = std::ceil(hi / step - 1e-9) * step;
  return n;
}

std::vector<Tick> linearTicks(double lo, double hi, double step) {
  std::vector<Tick> ticks;
  if (!(step > 0.0) || !(hi >= lo)) return ticks;
  const double k0 = std::ceil(lo / step - 1e-9), k1 = std::floor(hi / step + 1e-9);
  for (double k = k0; k <= k1 && ticks.size() < 200; k += 1.0) {
    double v = k * step;
    if (std::abs(v) < 1e-9 * step) v = 0.0;
    ticks.push_back({v, formatNumber(v)});
  }
  return ticks;
}

std::pair<double, double> logRange(double lo, double hi) {
  if (!(lo > 0.0) || !std::isfinite(lo)) lo = 1.0;
  if (!(hi >= lo) || !std::isfinite(hi)) hi = lo;
  const double l = std::floor(std::log10(lo) + 1e-9);
  double h = std::ceil(std::log10(hi) - 1e-9);
  if (h <= l) h = l + 1.0;
  return {std::pow(10.0, l), std::pow(10.0, h)};
}

std::vector<Tick> logTicks(double lo, double hi) {
  std::vector<Tick> ticks;
  if (!(lo > 0.0) || !(hi >= lo)) return ticks;
  const double l0 = std::log10(lo), l1 = std::log10(hi);
  const bool minor = l1 - l0 <= 2.0 + 1e-9;
  for (double k = std::floor(l0) ; k <= std::ceil(l1) + 0.5; k += 1.0) {
    const double decade = std::pow(10.0, k);
    for (double m : {1.0, 2.0, 5.0}) {
      if (m != 1.0 && !minor) continue;
      const double v = m * decade;
      if (v < lo * (1.0 - 1e-9) || v > hi * (1.0 + 1e-9)) continue;
      ticks.push_back({v, formatNumber(v)});
    }
  }
  return ticks;
}

std::string formatNumber(double v) {
  if (v == 0.0 || !std::isfinite(v)) return v == 0.0 ? "0" : "nan";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

std::string escapeXml(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::vector<std::size_t> decimateMinMax(const std::vector<double>& y, std::size_t max_points) {
  const std::size_t n = y.size();
  std::vector<std::size_t> idx;
  max_points = std::max<std::size_t>(max_points, 4);
  if (n <= max_points) {
    for (std::size_t i = 0; i < n; ++i) idx.push_back(i);
    return idx;
  }
  const std::size_t buckets = max_points / 2 - 1;
  idx.push_back(0);
  // Buckets over the inner points 1 .. n-2.
  const std::size_t inner = n - 2;
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t i0 = 1 + b * inner / buckets, i1 = 1 + (b + 1) * inner / buckets;
    if (i0 >= i1) continue;
    std::size_t lo = i0, hi = i0;
    for (std::size_t i = i0; i < i1; ++i) {
      // A non-finite value is kept (it breaks the curve).
      if (!std::isfinite(y[i])) {
        lo = hi = i;
        break;
      }
      if (y[i] < y[lo]) lo = i;
      if (y[i] > y[hi]) hi = i;
    }
    idx.push_back(std::min(lo, hi));
    if (lo != hi) idx.push_back(std::max(lo, hi));
  }
  idx.push_back(n - 1);
  return idx;
}

std::vector<std::size_t> decimateStride(std::size_t n, std::size_t max_points) {
  std::vector<std::size_t> idx;
  if (n == 0) return idx;
  max_points = std::max<std::size_t>(max_points, 2);
  const std::size_t step = n <= max_points ? 1 : (n - 1 + max_points - 2) / (max_points - 1);
  for (std::size_t i = 0; i < n; i += step) idx.push_back(i);
  if (idx.back() != n - 1) idx.push_back(n - 1);
  return idx;
}

Plot::Plot(std::string id, int width, int height) : id_(std::move(id)), width_(width), height_(height) {}

void Plot::setXRange(double lo, double hi) {
  fixed_x_ = true;
  fx0_ = lo;
  fx1_ = hi;
}

void Plot::setYRange(double lo, double hi) {
  fixed_y_ = true;
  fy0_ = lo;
  fy1_ = hi;
}

void Plot::line(const std::string& name, const std::vector<double>& x, const std::vector<double>& y,
                const Style& style) {
  curves_.push_back({name, x, y, style});
  curves_.back().x.resize(std::min(x.size(), y.size()));
  curves_.back().y.resize(std::min(x.size(), y.size()));
  if (!name.empty()) legend_.emplace_back(name, style);
}

void Plot::vline(double x, const Style& style, const std::string& tooltip) { vlines_.push_back({x, style, tooltip}); }
void Plot::band(double x0, double x1, const Style& style, const std::string& tooltip) {
  bands_.push_back({std::min(x0, x1), std::max(x0, x1), style, tooltip});
}
void Plot::hline(double y, const Style& style, const std::string& label) { hlines_.push_back({y, style, label}); }
void Plot::marker(double x, double y, const Style& style, const std::string& tooltip) {
  markers_.push_back({x, y, style, tooltip});
}
void Plot::points(const std::vector<double>& x, const std::vector<double>& y, const Style& style) {
  scatters_.push_back({x, y, style});
}
void Plot::arrow(double x0, double y0, double x1, double y1, const Style& style, const std::string& tooltip) {
  arrows_.push_back({x0, y0, x1, y1, style, tooltip});
}
void Plot::text(double x, double y, const std::string& text, const std::string& color) {
  labels_.push_back({x, y, text, color});
}
void Plot::legendEntry(const std::string& name, const Style& style) { legend_.emplace_back(name, style); }

Plot::Ranges Plot::ranges() const {
  Extent ex, ey;
  ey.positive_only = log_y_;
  for (const Curve& c : curves_) {
    for (std::size_t i = 0; i < c.x.size(); ++i) {
      if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i])) continue;
      ex.add(c.x[i]);
      ey.add(c.y[i]);
    }
  }
  for (const Marker& m : markers_) ex.add(m.x), ey.add(m.y);
  for (const Scatter& s : scatters_) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) ex.add(s.x[i]), ey.add(s.y[i]);
    }
  }
  for (const Arrow& a : arrows_) ex.add(a.x0), ex.add(a.x1), ey.add(a.y0), ey.add(a.y1);
  for (const Label& l : labels_) ex.add(l.x), ey.add(l.y);
  for (const Ref& r : vlines_) ex.add(r.v);
  for (const Ref& r : hlines_) ey.add(r.v);
  if (ex.empty()) ex.lo = 0.0, ex.hi = 1.0;
  if (ey.empty()) ey.lo = log_y_ ? 1.0 : 0.0, ey.hi = log_y_ ? 10.0 : 1.0;

  Ranges r{};
  if (fixed_x_) {
    r.x0 = fx0_, r.x1 = fx1_, r.xstep = niceRange(fx0_, fx1_).step;
  } else {
    const NiceRange n = niceRange(ex.lo, ex.hi);
    r.x0 = n.lo, r.x1 = n.hi, r.xstep = n.step;
  }
  if (log_y_) {
    const auto [lo, hi] = fixed_y_ ? std::make_pair(fy0_, fy1_) : logRange(ey.lo, ey.hi);
    r.y0 = lo, r.y1 = hi, r.ystep = 0.0;
  } else if (fixed_y_) {
    r.y0 = fy0_, r.y1 = fy1_, r.ystep = niceRange(fy0_, fy1_, 5).step;
  } else {
    const NiceRange n = niceRange(ey.lo, ey.hi, 5);
    r.y0 = n.lo, r.y1 = n.hi, r.ystep = n.step;
  }
  if (equal_aspect_ && !log_y_) {
    const double pw = right() - left(), ph = bottom() - top();
    const double ux = (r.x1 - r.x0) / pw, uy = (r.y1 - r.y0) / ph;
    if (ux > uy) {
      const double c = 0.5 * (r.y0 + r.y1), h = 0.5 * ux * ph;
      r.y0 = c - h, r.y1 = c + h;
    } else {
      const double c = 0.5 * (r.x0 + r.x1), h = 0.5 * uy * pw;
      r.x0 = c - h, r.x1 = c + h;
    }
    r.xstep = niceRange(r.x0, r.x1, 6).step;
    r.ystep = niceRange(r.y0, r.y1, 5).step;
  }
  return r;
}

Scale Plot::xScale() const {
  const Ranges r = ranges();
  return Scale{r.x0, r.x1, left(), right(), false};
}

Scale Plot::yScale() const {
  const Ranges r = ranges();
  return Scale{r.y0, r.y1, bottom(), top(), log_y_};
}

std::string Plot::render() const {
  const Ranges r = ranges();
  const Scale sx{r.x0, r.x1, left(), right(), false};
  const Scale sy{r.y0, r.y1, bottom(), top(), log_y_};
  std::ostringstream os;
  os << "<svg class=\"plot\" id=\"" << id_ << "\" viewBox=\"0 0 " << width_ << ' ' << height_ << "\" width=\"" << width_
     << "\" height=\"" << height_ << "\" data-x0=\"" << g9(sx.d0) << "\" data-x1=\"" << g9(sx.d1) << "\" data-px0=\""
     << px(sx.p0) << "\" data-px1=\"" << px(sx.p1) << "\" data-y0=\"" << g9(sy.d0) << "\" data-y1=\"" << g9(sy.d1)
     << "\" data-py0=\"" << px(sy.p0) << "\" data-py1=\"" << px(sy.p1) << "\" data-logy=\"" << (log_y_ ? 1 : 0)
     << "\">\n";
  const std::string L = px(left()), R = px(right()), T = px(top()), B = px(bottom());
  os << "<defs><clipPath id=\"" << id_ << "-clip\"><rect x=\"" << L << "\" y=\"" << T << "\" width=\""
     << px(right() - left()) << "\" height=\"" << px(bottom() - top()) << "\"/></clipPath></defs>\n";
  os << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << px(right() - left()) << "\" height=\""
     << px(bottom() - top()) << "\" fill=\"#fff\" stroke=\"#888\"/>\n";
  if (axes_visible_) {
    os << "<g class=\"grid\" stroke=\"#e4e4e4\" stroke-width=\"1\">";
    const std::vector<Tick> xt = linearTicks(r.x0, r.x1, r.xstep);
    const std::vector<Tick> yt = log_y_ ? logTicks(r.y0, r.y1) : linearTicks(r.y0, r.y1, r.ystep);
    for (const Tick& t : xt) os << "<line x1=\"" << px(sx.map(t.value)) << "\" y1=\"" << T << "\" x2=\"" << px(sx.map(t.value)) << "\" y2=\"" << B << "\"/>";
    for (const Tick& t : yt) os << "<line x1=\"" << L << "\" y1=\"" << px(sy.map(t.value)) << "\" x2=\"" << R << "\" y2=\"" << px(sy.map(t.value)) << "\"/>";
    os << "</g>\n<g class=\"ticks\" font-size=\"11\" fill=\"#333\">";
    for (const Tick& t : xt) {
      os << "<text x=\"" << px(sx.map(t.value)) << "\" y=\"" << px(bottom() + 15.0) << "\" text-anchor=\"middle\">"
         << t.label << "</text>";
    }
    for (const Tick& t : yt) {
      os << "<text x=\"" << px(left() - 5.0) << "\" y=\"" << px(sy.map(t.value) + 4.0) << "\" text-anchor=\"end\">"
         << t.label << "</text>";
    }
    os << "</g>\n";
  }
  if (!title_.empty()) {
    os << "<text x=\"" << L << "\" y=\"16\" font-size=\"14\" font-weight=\"bold\">" << escapeXml(title_) << "</text>\n";
  }
  // Legend: one row above the plot area.
  double lx = left();
  for (const auto& [name, style] : legend_) {
    os << "<line x1=\"" << px(lx) << "\" y1=\"32\" x2=\"" << px(lx + 22.0) << "\" y2=\"32\" " << strokeAttrs(style)
       << "/><text x=\"" << px(lx + 26.0) << "\" y=\"36\" font-size=\"11\">" << escapeXml(name) << "</text>";
    lx += 40.0 + 6.5 * static_cast<double>(name.size());
  }
  if (!legend_.empty()) os << "\n";
  os << "<g clip-path=\"url(#" << id_ << "-clip)\" fill=\"none\">\n";
  for (const Band& b : bands_) {
    const double x0 = sx.map(b.x0), x1 = std::max(sx.map(b.x1), x0 + 1.0);  // at least a pixel wide
    char op[16];
    std::snprintf(op, sizeof(op), "%.3g", b.style.opacity);
    os << "<rect class=\"band\" x=\"" << px(x0) << "\" y=\"" << T << "\" width=\"" << px(x1 - x0) << "\" height=\""
       << px(bottom() - top()) << "\" fill=\"" << b.style.color << "\" fill-opacity=\"" << op << "\" stroke=\"none\">"
       << titleElement(b.tooltip) << "</rect>\n";
  }
  for (const Ref& h : hlines_) {
    os << "<line x1=\"" << L << "\" y1=\"" << px(sy.map(h.v)) << "\" x2=\"" << R << "\" y2=\"" << px(sy.map(h.v))
       << "\" " << strokeAttrs(h.style) << ">" << titleElement(h.label) << "</line>";
    if (!h.label.empty()) {
      os << "<text x=\"" << px(right() - 4.0) << "\" y=\"" << px(sy.map(h.v) - 4.0)
         << "\" text-anchor=\"end\" font-size=\"11\" fill=\"" << h.style.color << "\">" << escapeXml(h.label)
         << "</text>";
    }
    os << "\n";
  }
  for (const Ref& v : vlines_) {
    os << "<line x1=\"" << px(sx.map(v.v)) << "\" y1=\"" << T << "\" x2=\"" << px(sx.map(v.v)) << "\" y2=\"" << B
       << "\" " << strokeAttrs(v.style) << ">" << titleElement(v.label) << "</line>\n";
  }
  for (const Scatter& s : scatters_) {  // under the curves
    std::string d;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) d += 'M' + px(sx.map(s.x[i])) + ' ' + px(sy.map(s.y[i])) + "h0";
    }
    if (!d.empty()) os << "<path d=\"" << d << "\" " << strokeAttrs(s.style) << " stroke-linecap=\"round\"/>\n";
  }
  for (const Curve& c : curves_) {
    std::string d;
    bool pen_down = false;
    std::string last;
    for (std::size_t i = 0; i < c.x.size(); ++i) {
      if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i])) {
        pen_down = false;
        continue;
      }
      const std::string p = px(sx.map(c.x[i])) + ' ' + px(sy.map(c.y[i]));
      if (pen_down && p == last) continue;  // same pixel (at 0.1 px) as the previous point
      d += (pen_down ? 'L' : 'M') + p;
      pen_down = true;
      last = p;
    }
    if (d.empty()) continue;
    os << "<path d=\"" << d << "\" " << strokeAttrs(c.style) << " stroke-linejoin=\"round\">" << titleElement(c.name)
       << "</path>\n";
  }
  for (const Arrow& a : arrows_) {
    const double x0 = sx.map(a.x0), y0 = sy.map(a.y0), x1 = sx.map(a.x1), y1 = sy.map(a.y1);
    os << "<g>" << titleElement(a.tooltip) << "<line x1=\"" << px(x0) << "\" y1=\"" << px(y0) << "\" x2=\"" << px(x1)
       << "\" y2=\"" << px(y1) << "\" " << strokeAttrs(a.style) << "/>";
    const double dx = x1 - x0, dy = y1 - y0, len = std::hypot(dx, dy);
    if (len > 1.0) {
      const double h = std::min(9.0, 0.4 * len), ux = dx / len, uy = dy / len;
      os << "<polygon points=\"" << px(x1) << ',' << px(y1) << ' ' << px(x1 - h * ux - 0.45 * h * uy) << ','
         << px(y1 - h * uy + 0.45 * h * ux) << ' ' << px(x1 - h * ux + 0.45 * h * uy) << ','
         << px(y1 - h * uy - 0.45 * h * ux) << "\" fill=\"" << a.style.color << "\"/>";
    }
    os << "</g>\n";
  }
  for (const Marker& m : markers_) {
    os << "<circle cx=\"" << px(sx.map(m.x)) << "\" cy=\"" << px(sy.map(m.y)) << "\" r=\"" << px(m.style.width)
       << "\" fill=\"" << m.style.color << "\" stroke=\"#000\" stroke-width=\"1\">" << titleElement(m.tooltip)
       << "</circle>\n";
  }
  for (const Label& l : labels_) {
    os << "<text x=\"" << px(sx.map(l.x)) << "\" y=\"" << px(sy.map(l.y)) << "\" font-size=\"11\" fill=\"" << l.color
       << "\">" << escapeXml(l.text) << "</text>\n";
  }
  os << "</g>\n";
  if (!xlabel_.empty()) {
    os << "<text x=\"" << px(0.5 * (left() + right())) << "\" y=\"" << px(height_ - 6.0)
       << "\" text-anchor=\"middle\" font-size=\"12\">" << escapeXml(xlabel_) << "</text>\n";
  }
  if (!ylabel_.empty()) {
    const std::string cy = px(0.5 * (top() + bottom()));
    os << "<text x=\"14\" y=\"" << cy << "\" transform=\"rotate(-90 14 " << cy
       << ")\" text-anchor=\"middle\" font-size=\"12\">" << escapeXml(ylabel_) << "</text>\n";
  }
  os << "</svg>\n";
  return os.str();
}

}  // namespace lion::svg
