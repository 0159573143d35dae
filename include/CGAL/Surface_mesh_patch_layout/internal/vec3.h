// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_VEC3_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_VEC3_H

#include <CGAL/number_utils.h>

#include <cmath>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// A plain double 3-vector. The inner loops of the package run in double whatever the
// kernel is (an exact kernel would make them orders of magnitude slower for no gain:
// curvatures and curves are approximations anyway); results are converted back to the
// kernel's types at the interface.
struct Vec3
{
  double x = 0, y = 0, z = 0;
  Vec3() = default;
  Vec3(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}
  template <class P> static Vec3 from(const P& p)
  { return Vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())); }

  Vec3 operator+(const Vec3& o) const { return Vec3(x + o.x, y + o.y, z + o.z); }
  Vec3 operator-(const Vec3& o) const { return Vec3(x - o.x, y - o.y, z - o.z); }
  Vec3 operator-() const { return Vec3(-x, -y, -z); }
  Vec3 operator*(double s) const { return Vec3(x * s, y * s, z * s); }
  Vec3 operator/(double s) const { return Vec3(x / s, y / s, z / s); }
  Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
  Vec3& operator-=(const Vec3& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  Vec3& operator*=(double s) { x *= s; y *= s; z *= s; return *this; }
  double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

// A float 3-vector for the per-face and per-vertex arrays of large meshes (half the
// memory); the computations on them run in Vec3.
struct Vec3f
{
  float x = 0, y = 0, z = 0;
  Vec3f() = default;
  Vec3f(const Vec3& v) : x(float(v.x)), y(float(v.y)), z(float(v.z)) {}
  operator Vec3() const { return Vec3(x, y, z); }
};

inline Vec3 operator*(double s, const Vec3& v) { return v * s; }
inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{ return Vec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }
inline double squared_norm(const Vec3& a) { return dot(a, a); }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline double squared_distance(const Vec3& a, const Vec3& b) { return squared_norm(a - b); }
inline double distance(const Vec3& a, const Vec3& b) { return norm(a - b); }

// `a / |a|`, or the zero vector when `a` is (numerically) zero.
inline Vec3 normalized(const Vec3& a)
{
  const double n = norm(a);
  return n > 0 ? a / n : Vec3();
}

// A unit vector orthogonal to the unit vector `n`.
inline Vec3 any_orthogonal(const Vec3& n)
{
  const Vec3 helper = std::abs(n.x) < 0.6 ? Vec3(1, 0, 0) : (std::abs(n.y) < 0.6 ? Vec3(0, 1, 0) : Vec3(0, 0, 1));
  return normalized(cross(n, helper));
}

// The component of `v` orthogonal to the unit vector `n`.
inline Vec3 tangential(const Vec3& v, const Vec3& n) { return v - n * dot(v, n); }

inline bool is_finite(const Vec3& a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); }

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
