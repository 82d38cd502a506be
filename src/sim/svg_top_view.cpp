// World::topViewSvg: the mesh sliced by a horizontal plane at robot height, plus the route.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "lion/sim/world.h"

namespace lion::sim {
namespace {

constexpr float kSliceHeight = 1.0f;   // [m] above the nominal floor z = 0
constexpr double kMaxPixels = 1600.0;  // longest side of the drawing [px]
constexpr double kMargin = 40.0;       // [px]

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", v);
  return buf;
}

// Scale bar length: 1, 2 or 5 x 10^k metres, about a fifth of the width.
double niceLength(double target) {
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= target) return m * p;
  return p;
}

}  // namespace

std::string World::topViewSvg(const std::vector<Eigen::Vector2d>& route_xy) const {
  const TriangleMesh& m = mesh();
  const Eigen::Vector3f lo = boundsMin(), hi = boundsMax();
  const double wx = std::max(1e-3, static_cast<double>(hi.x() - lo.x())), wy = std::max(1e-3, static_cast<double>(hi.y() - lo.y()));
  const double scale = kMaxPixels / std::max(wx, wy);  // [px/m]
  const double width = wx * scale + 2 * kMargin, height = wy * scale + 2 * kMargin + 30.0;
  auto X = [&](double x) { return fmt(kMargin + (x - lo.x()) * scale); };
  auto Y = [&](double y) { return fmt(kMargin + (hi.y() - y) * scale); };

  // Slice every triangle that straddles z = kSliceHeight.
  std::ostringstream walls, props;
  const std::size_t shell = numShellTriangles();
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    const Eigen::Vector3i& t = m.triangles[i];
    Eigen::Vector3f p[3];
    for (int k = 0; k < 3; ++k) p[k] = m.vertices[static_cast<std::size_t>(t[k])];
    Eigen::Vector2f cut[2];
    int n = 0;
    for (int k = 0; k < 3 && n < 2; ++k) {
      const Eigen::Vector3f& a = p[k];
      const Eigen::Vector3f& b = p[(k + 1) % 3];
      if ((a.z() < kSliceHeight) == (b.z() < kSliceHeight)) continue;
      const float s = (kSliceHeight - a.z()) / (b.z() - a.z());
      const Eigen::Vector3f q = a + s * (b - a);
      cut[n++] = q.head<2>();
    }
    if (n != 2) continue;
    std::ostringstream& os = i < shell ? walls : props;
    os << "M" << X(cut[0].x()) << " " << Y(cut[0].y()) << "L" << X(cut[1].x()) << " " << Y(cut[1].y());
  }

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fmt(width) << "\" height=\"" << fmt(height) << "\" viewBox=\"0 0 "
      << fmt(width) << " " << fmt(height) << "\">\n";
  svg << "<rect x=\"0\" y=\"0\" width=\"" << fmt(width) << "\" height=\"" << fmt(height) << "\" fill=\"white\"/>\n";
  svg << "<path d=\"" << walls.str() << "\" stroke=\"black\" stroke-width=\"1.2\" fill=\"none\"/>\n";
  svg << "<path d=\"" << props.str() << "\" stroke=\"#8a5a00\" stroke-width=\"1\" fill=\"none\"/>\n";
  if (!route_xy.empty()) {
    svg << "<polyline id=\"route\" points=\"";
    for (std::size_t i = 0; i < route_xy.size(); ++i) svg << (i ? " " : "") << X(route_xy[i].x()) << "," << Y(route_xy[i].y());
    svg << "\" stroke=\"#d62728\" stroke-width=\"2\" fill=\"none\"/>\n";
    svg << "<circle cx=\"" << X(route_xy.front().x()) << "\" cy=\"" << Y(route_xy.front().y())
        << "\" r=\"5\" fill=\"#2ca02c\"/>\n";
  }
  // Scale bar and caption.
  const double bar_m = niceLength(std::max(wx, wy) / 5.0);
  const double y0 = height - 20.0;
  svg << "<line x1=\"" << fmt(kMargin) << "\" y1=\"" << fmt(y0) << "\" x2=\"" << fmt(kMargin + bar_m * scale) << "\" y2=\"" << fmt(y0)
      << "\" stroke=\"black\" stroke-width=\"4\"/>\n";
  svg << "<text x=\"" << fmt(kMargin + bar_m * scale + 10.0) << "\" y=\"" << fmt(y0 + 5.0)
      << "\" font-family=\"sans-serif\" font-size=\"14\">" << fmt(bar_m) << " m</text>\n";
  svg << "<text x=\"" << fmt(kMargin) << "\" y=\"20\" font-family=\"sans-serif\" font-size=\"14\">top view, slice at z = "
      << fmt(kSliceHeight) << " m; x right, y up; green: start</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace lion::sim
