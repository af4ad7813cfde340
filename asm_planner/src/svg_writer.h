/// @file svg_writer.h
/// SVG primitives of svg.cpp (internal header): number formatting, escaping, extents and a
/// writer with the world-to-canvas transform.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "asm_planner/goal.h"
#include "asm_planner/svg.h"

namespace asm_planner
{
namespace svg_detail
{
constexpr double TITLE_HEIGHT = 64.0;  ///< pixels above the drawing for title and legend

/// A point in either world (metres, y up) or canvas (pixels, y down) coordinates.
struct Pt
{
  double x = 0.0;
  double y = 0.0;
};

/// Fixed formatting of every number in the output: 3 decimals, no "-0.000", no nan/inf.
inline std::string num(double v)
{
  if (!std::isfinite(v))
    v = 0.0;
  v = std::max(-1e9, std::min(1e9, v));
  if (std::fabs(v) < 5e-4)
    v = 0.0;
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f", v);
  return buf;
}

/// Text for element content and attribute values; control characters become '?'.
inline std::string xmlEscape(const std::string& text)
{
  std::string out;
  for (char ch : text)
  {
    const char* entity = ch == '&'    ? "&amp;"
                         : ch == '<'  ? "&lt;"
                         : ch == '>'  ? "&gt;"
                         : ch == '"'  ? "&quot;"
                         : ch == '\'' ? "&apos;"
                                      : nullptr;
    if (entity)
      out += entity;
    else
      out += (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n') ? '?' : ch;
  }
  return out;
}

/// True when a rectangle has a positive area.
inline bool hasArea(const Rect& r)
{
  return r.max[0] > r.min[0] && r.max[1] > r.min[1];
}

/// Corners of a rectangle of `length` along `yaw` and `width` across it, centred at (cx, cy).
inline std::array<Pt, 4> boxCorners(double cx, double cy, double length, double width, double yaw)
{
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double hl = 0.5 * length, hw = 0.5 * width;
  std::array<Pt, 4> out;
  const double du[4] = {-hl, hl, hl, -hl};
  const double dv[4] = {-hw, -hw, hw, hw};
  for (int k = 0; k < 4; ++k)
    out[k] = {cx + c * du[k] - s * dv[k], cy + s * du[k] + c * dv[k]};
  return out;
}

/// Bounding box of everything drawn, in world coordinates (non-finite points are ignored).
struct Extent
{
  double x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL;

  bool valid() const { return x0 <= x1 && y0 <= y1; }
  void add(double x, double y)
  {
    if (!std::isfinite(x) || !std::isfinite(y))
      return;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  void add(const Rect& r)
  {
    if (hasArea(r))
    {
      add(r.min[0], r.min[1]);
      add(r.max[0], r.max[1]);
    }
  }
};

/// Builds the document: world-space geometry under a y-flipping transform, text and step
/// circles in canvas pixels (so that they are not mirrored).
class SvgWriter
{
 public:
  /// A canvas showing `extent`, at least `min_width` pixels wide.
  SvgWriter(const SvgOptions& options, const Extent& extent, double min_width)
  {
    scale_ = (std::isfinite(options.scale) && options.scale > 0.0) ? options.scale : 50.0;
    const double margin =
        std::isfinite(options.margin) ? std::max(0.0, std::min(options.margin, 1e4)) : 30.0;
    Extent e = extent;
    if (!e.valid())
      e.add(0.0, 0.0);
    // Keep the drawing at least 1 m across and at most 10 km (nonsense input stays readable).
    const double span_x = std::min(std::max(e.x1 - e.x0, 1.0), 1e4);
    const double span_y = std::min(std::max(e.y1 - e.y0, 1.0), 1e4);
    const double world_w = scale_ * span_x;
    width_ = std::max(min_width, world_w + 2.0 * margin);
    height_ = TITLE_HEIGHT + scale_ * span_y + 2.0 * margin;
    tx_ = 0.5 * (width_ - world_w) - scale_ * e.x0;
    ty_ = TITLE_HEIGHT + margin + scale_ * (e.y0 + span_y);
  }

  std::string& out() { return out_; }
  /// Pixels per metre.
  double scale() const { return scale_; }
  /// Stroke width (or any length) of `px` pixels in world units.
  std::string px(double pixels) const { return num(pixels / scale_); }
  /// Canvas position of a world point.
  Pt canvas(double x, double y) const { return {tx_ + scale_ * x, ty_ - scale_ * y}; }

  void begin()
  {
    out_ += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width_) + "\" height=\"" +
            num(height_) + "\" viewBox=\"0 0 " + num(width_) + " " + num(height_) +
            "\" font-family=\"sans-serif\">\n";
    out_ += "<defs>\n";
    hatch("hatch-world", 1.0 / scale_);
    hatch("hatch-px", 1.0);
    out_ += "</defs>\n";
    out_ += "<rect class=\"background\" x=\"0\" y=\"0\" width=\"" + num(width_) + "\" height=\"" +
            num(height_) + "\" fill=\"#ffffff\"/>\n";
  }
  void end() { out_ += "</svg>\n"; }

  /// Opens the world group: metres, y up.
  void beginWorld()
  {
    out_ += "<g class=\"world\" transform=\"matrix(" + num(scale_) + " 0 0 " + num(-scale_) + " " +
            num(tx_) + " " + num(ty_) + ")\">\n";
  }

  void group(const std::string& cls) { out_ += "<g class=\"" + cls + "\">\n"; }
  void endGroup() { out_ += "</g>\n"; }

  void rect(const Rect& r, const std::string& attrs)
  {
    out_ += "<rect x=\"" + num(r.min[0]) + "\" y=\"" + num(r.min[1]) + "\" width=\"" +
            num(r.max[0] - r.min[0]) + "\" height=\"" + num(r.max[1] - r.min[1]) + "\" " + attrs +
            "/>\n";
  }
  template <std::size_t N>
  void polygon(const std::array<Pt, N>& pts, const std::string& attrs)
  {
    out_ += "<polygon points=\"" + pointList(pts.begin(), pts.end()) + "\" " + attrs + "/>\n";
  }
  void polyline(const std::vector<Pt>& pts, const std::string& attrs)
  {
    if (pts.size() < 2)
      return;
    out_ += "<polyline points=\"" + pointList(pts.begin(), pts.end()) + "\" fill=\"none\" " +
            attrs + "/>\n";
  }
  void line(Pt a, Pt b, const std::string& attrs)
  {
    out_ += "<line x1=\"" + num(a.x) + "\" y1=\"" + num(a.y) + "\" x2=\"" + num(b.x) + "\" y2=\"" +
            num(b.y) + "\" " + attrs + "/>\n";
  }
  void circle(Pt c, double r, const std::string& attrs)
  {
    out_ += "<circle cx=\"" + num(c.x) + "\" cy=\"" + num(c.y) + "\" r=\"" + num(r) + "\" " +
            attrs + "/>\n";
  }
  /// Text vertically centred on `c` (canvas pixels); `anchor` is "start", "middle" or "end".
  void text(Pt c, double size, const std::string& content, const std::string& attrs,
            const char* anchor = "middle")
  {
    out_ += "<text x=\"" + num(c.x) + "\" y=\"" + num(c.y + 0.35 * size) + "\" font-size=\"" +
            num(size) + "\" text-anchor=\"" + anchor + "\" " + attrs + ">" + xmlEscape(content) +
            "</text>\n";
  }

 private:
  template <typename It>
  static std::string pointList(It first, It last)
  {
    std::string s;
    for (It it = first; it != last; ++it)
      s += (s.empty() ? "" : " ") + num(it->x) + "," + num(it->y);
    return s;
  }
  void hatch(const std::string& id, double unit)
  {
    const std::string w = num(8.0 * unit);
    out_ += "<pattern id=\"" + id + "\" patternUnits=\"userSpaceOnUse\" width=\"" + w +
            "\" height=\"" + w + "\" patternTransform=\"rotate(45)\">" + "<rect width=\"" + w +
            "\" height=\"" + w + "\" fill=\"#fbf4dc\"/>" +
            "<line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"" + w + "\" stroke=\"#dcc57f\" stroke-width=\"" +
            num(3.0 * unit) + "\"/></pattern>\n";
  }

  std::string out_;
  double scale_ = 50.0;
  double width_ = 0.0, height_ = 0.0;
  double tx_ = 0.0, ty_ = 0.0;
};

}  // namespace svg_detail
}  // namespace asm_planner
