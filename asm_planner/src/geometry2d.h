/// @file geometry2d.h
/// Small planar geometry used by goal validation and the lattice generator (internal header).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "asm_planner/goal.h"

namespace asm_planner
{
namespace geometry
{
/// Tolerance for touching shapes: boxes that merely touch do not overlap.
constexpr double EPS = 1e-9;

/// A planar vector.
struct Vec2
{
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b)
{
  return {a.x + b.x, a.y + b.y};
}
inline Vec2 operator-(Vec2 a, Vec2 b)
{
  return {a.x - b.x, a.y - b.y};
}
inline Vec2 operator*(double s, Vec2 a)
{
  return {s * a.x, s * a.y};
}
inline double dot(Vec2 a, Vec2 b)
{
  return a.x * b.x + a.y * b.y;
}
inline double cross(Vec2 a, Vec2 b)
{
  return a.x * b.y - a.y * b.x;
}
inline double norm(Vec2 a)
{
  return std::hypot(a.x, a.y);
}

/// Rotates `p` by `yaw` and then translates it by `(t.x, t.y)`.
inline Vec2 transform(const Pose2D& t, Vec2 p)
{
  const double c = std::cos(t.yaw);
  const double s = std::sin(t.yaw);
  return {t.x + c * p.x - s * p.y, t.y + s * p.x + c * p.y};
}

/// A rectangle of half extents `half` centred at `center`, rotated by `yaw`.
struct OrientedBox
{
  Vec2 center;
  Vec2 half;
  double yaw = 0.0;
};

/// The four corners of a box, counter-clockwise.
inline std::array<Vec2, 4> corners(const OrientedBox& b)
{
  const Vec2 u{std::cos(b.yaw), std::sin(b.yaw)};
  const Vec2 v{-u.y, u.x};
  const Vec2 du = b.half.x * u;
  const Vec2 dv = b.half.y * v;
  return {{b.center - du - dv, b.center + du - dv, b.center + du + dv, b.center - du + dv}};
}

/// Separating-axis test: true when the interiors of the boxes intersect (touching is not overlap).
inline bool overlap(const OrientedBox& a, const OrientedBox& b)
{
  const Vec2 axes[4] = {{std::cos(a.yaw), std::sin(a.yaw)},
                        {-std::sin(a.yaw), std::cos(a.yaw)},
                        {std::cos(b.yaw), std::sin(b.yaw)},
                        {-std::sin(b.yaw), std::cos(b.yaw)}};
  const Vec2 d = b.center - a.center;
  for (const Vec2& axis : axes)
  {
    const double ra =
        a.half.x * std::fabs(dot(axis, axes[0])) + a.half.y * std::fabs(dot(axis, axes[1]));
    const double rb =
        b.half.x * std::fabs(dot(axis, axes[2])) + b.half.y * std::fabs(dot(axis, axes[3]));
    if (std::fabs(dot(axis, d)) >= ra + rb - EPS)
      return false;
  }
  return true;
}

/// The axis-aligned rectangle as an oriented box.
inline OrientedBox toBox(const Rect& r)
{
  return {{0.5 * (r.min[0] + r.max[0]), 0.5 * (r.min[1] + r.max[1])},
          {0.5 * (r.max[0] - r.min[0]), 0.5 * (r.max[1] - r.min[1])},
          0.0};
}

/// Axis-aligned bounds of an oriented box.
inline Rect aabb(const OrientedBox& b)
{
  Rect r{{{b.center.x, b.center.y}}, {{b.center.x, b.center.y}}};
  for (const Vec2& c : corners(b))
  {
    r.min = {{std::min(r.min[0], c.x), std::min(r.min[1], c.y)}};
    r.max = {{std::max(r.max[0], c.x), std::max(r.max[1], c.y)}};
  }
  return r;
}

/// True when every corner of `b` lies inside `r` (boundary included).
inline bool inside(const OrientedBox& b, const Rect& r)
{
  for (const Vec2& p : corners(b))
  {
    if (p.x < r.min[0] - EPS || p.x > r.max[0] + EPS || p.y < r.min[1] - EPS ||
        p.y > r.max[1] + EPS)
      return false;
  }
  return true;
}

/// True when `inner` lies inside `outer` (boundary included).
inline bool inside(const Rect& inner, const Rect& outer)
{
  return inner.min[0] >= outer.min[0] - EPS && inner.min[1] >= outer.min[1] - EPS &&
         inner.max[0] <= outer.max[0] + EPS && inner.max[1] <= outer.max[1] + EPS;
}

/// Distance from point `p` to segment `a`-`b` (which may be a single point).
inline double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b)
{
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  double t = len2 > 0.0 ? dot(p - a, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return norm(p - (a + t * ab));
}

/// Distance between segments `a0`-`a1` and `b0`-`b1` (0 when they cross).
inline double segmentDistance(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1)
{
  const Vec2 da = a1 - a0;
  const Vec2 db = b1 - b0;
  const double d1 = cross(da, b0 - a0);
  const double d2 = cross(da, b1 - a0);
  const double d3 = cross(db, a0 - b0);
  const double d4 = cross(db, a1 - b0);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return 0.0;
  return std::min(std::min(pointSegmentDistance(a0, b0, b1), pointSegmentDistance(a1, b0, b1)),
                  std::min(pointSegmentDistance(b0, a0, a1), pointSegmentDistance(b1, a0, a1)));
}

}  // namespace geometry
}  // namespace asm_planner
