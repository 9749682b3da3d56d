#include <fmt/format.h>

#include <cmath>

#include "staralgo/mapping/map_analyzer.h"

namespace staralgo::mapping {

namespace {
// Distinct colours by the golden angle in hue.
std::string colour(int i) {
  const double hue = std::fmod(i * 137.508, 360.0);
  const double s = 0.55 + 0.3 * ((i * 7) % 3) / 2.0, l = 0.55 + 0.1 * ((i * 5) % 2);
  const double c = (1 - std::fabs(2 * l - 1)) * s, hp = hue / 60.0, x = c * (1 - std::fabs(std::fmod(hp, 2.0) - 1));
  double r = 0, g = 0, b = 0;
  if (hp < 1) r = c, g = x;
  else if (hp < 2) r = x, g = c;
  else if (hp < 3) g = c, b = x;
  else if (hp < 4) g = x, b = c;
  else if (hp < 5) r = x, b = c;
  else r = c, b = x;
  const double m = l - c / 2;
  return fmt::format("#{:02x}{:02x}{:02x}", static_cast<int>((r + m) * 255), static_cast<int>((g + m) * 255),
                     static_cast<int>((b + m) * 255));
}
}  // namespace

std::string render_svg(const WalkGrid& grid, const MapAnalysis& a) {
  const int w = a.width, h = a.height;
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" shape-rendering=\"crispEdges\">\n"
      "<title>{}: {} regions, {} chokepoints</title>\n<rect width=\"{}\" height=\"{}\" fill=\"#1a1a1a\"/>\n",
      w * 2, h * 2, w, h, grid.name, a.graph.size(), a.graph.chokepoints().size(), w, h);
  // Regions: one rectangle per horizontal run of equal labels.
  for (int y = 0; y < h; ++y) {
    int x = 0;
    while (x < w) {
      const int r = a.cell_region[static_cast<std::size_t>(y) * w + x];
      int e = x + 1;
      while (e < w && a.cell_region[static_cast<std::size_t>(y) * w + e] == r) ++e;
      if (r >= 0) out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"1\" fill=\"{}\"/>\n", x, y, e - x, colour(r));
      else if (grid.walkable[static_cast<std::size_t>(y) * w + x])
        out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"1\" fill=\"#555\"/>\n", x, y, e - x);
      x = e;
    }
  }
  const float s = 1.0f / kWalkCellPx;
  for (const auto& c : a.graph.chokepoints()) {
    out += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"white\" stroke-width=\"2\"/>\n",
                       c.end1.x * s, c.end1.y * s, c.end2.x * s, c.end2.y * s);
    out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"none\" stroke=\"white\" stroke-width=\"1\"/>\n",
                       c.center.x * s, c.center.y * s, std::max(1.5f, c.width_px * s / 2));
    out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"6\" fill=\"white\">{}px</text>\n", c.center.x * s + 3,
                       c.center.y * s - 3, static_cast<int>(c.width_px));
  }
  for (const auto& r : a.graph.regions()) {
    for (const auto& b : r.bases) {
      if (b.is_start)
        out += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"16\" height=\"12\" fill=\"none\" stroke=\"yellow\" stroke-width=\"2\"/>\n",
                           b.position.x * s - 8, b.position.y * s - 6);
      else
        out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"5\" fill=\"none\" stroke=\"cyan\" stroke-width=\"2\"/>\n",
                           b.position.x * s, b.position.y * s);
    }
    out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"10\" font-weight=\"bold\" fill=\"black\" stroke=\"white\" "
                       "stroke-width=\"0.4\">{}</text>\n",
                       r.center.x * s - 3, r.center.y * s + 3, r.id);
  }
  out += "</svg>\n";
  return out;
}

}  // namespace staralgo::mapping
