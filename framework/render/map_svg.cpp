#include "framework/render/map_svg.hpp"

#include <fmt/format.h>

#include <cmath>

#include "framework/render/png.hpp"

namespace hanav::framework::render {

std::vector<std::uint8_t> costmap_png(const Costmap& costmap) {
  const unsigned w = costmap.size_x();
  const unsigned h = costmap.size_y();
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w) * h * 3);
  for (unsigned y = 0; y < h; ++y) {
    for (unsigned x = 0; x < w; ++x) {
      const std::uint8_t c = costmap.at(x, h - 1 - y);  // image row 0 is the top (largest y)
      std::uint8_t r = 255, g = 255, b = 255;
      if (c == cost::kUnknown) {
        r = g = b = 180;
      } else if (c >= cost::kLethal) {
        r = g = b = 0;
      } else if (c > 0) {
        const double f = static_cast<double>(c) / cost::kInscribed;  // shade of blue with cost
        r = static_cast<std::uint8_t>(255 - 175 * f);
        g = static_cast<std::uint8_t>(255 - 130 * f);
        b = 255;
      }
      auto* px = &rgb[(static_cast<std::size_t>(y) * w + x) * 3];
      px[0] = r;
      px[1] = g;
      px[2] = b;
    }
  }
  return encode_png(rgb, w, h, 3);
}

std::string costmap_png_data_uri(const Costmap& costmap) {
  return "data:image/png;base64," + base64(costmap_png(costmap));
}

std::string costmap_svg(const Costmap& costmap, const std::vector<SvgPath>& paths, const std::vector<SvgMarker>& markers,
                        const std::string& title) {
  const unsigned w = costmap.size_x();
  const unsigned h = costmap.size_y();
  const GridGeometry& geo = costmap.geometry();
  const double width_m = w * geo.resolution;
  const double height_m = h * geo.resolution;
  const double scale = 800.0 / std::max(width_m, height_m);  // px per metre
  const auto sx = [&](double x) { return (x - geo.origin_x) * scale; };
  const auto sy = [&](double y) { return (geo.origin_y + height_m - y) * scale; };
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.1f} {:.1f}\">\n"
      "<title>{}</title>\n"
      "<image x=\"0\" y=\"0\" width=\"{:.1f}\" height=\"{:.1f}\" preserveAspectRatio=\"none\" "
      "style=\"image-rendering:pixelated\" href=\"{}\"/>\n",
      width_m * scale, height_m * scale + 24, width_m * scale, height_m * scale + 24, title, width_m * scale,
      height_m * scale, costmap_png_data_uri(costmap));
  for (const SvgPath& p : paths) {
    std::string points;
    for (const Pose2D& pose : p.poses) points += fmt::format("{:.1f},{:.1f} ", sx(pose.x), sy(pose.y));
    svg += fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"3\" points=\"{}\"><title>{}</title></polyline>\n",
                       p.colour, points, p.label);
  }
  for (const SvgMarker& m : markers) {
    const double r = 7.0;
    svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{}\" fill=\"{}\"><title>{}</title></circle>\n", sx(m.pose.x),
                       sy(m.pose.y), r, m.colour, m.label);
    svg += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" stroke-width=\"3\"/>\n",
                       sx(m.pose.x), sy(m.pose.y), sx(m.pose.x) + 2.2 * r * std::cos(m.pose.theta),
                       sy(m.pose.y) - 2.2 * r * std::sin(m.pose.theta), m.colour);
  }
  svg += fmt::format("<text x=\"4\" y=\"{:.1f}\" font-family=\"sans-serif\" font-size=\"{:.1f}\" textLength=\"{:.1f}\" "
                     "lengthAdjust=\"spacingAndGlyphs\">{}</text>\n</svg>\n",
                     height_m * scale + 17, std::min(14.0, width_m * scale / 30.0), std::min(width_m * scale - 8.0, 7.0 * title.size()),
                     title);
  return svg;
}

}  // namespace hanav::framework::render
