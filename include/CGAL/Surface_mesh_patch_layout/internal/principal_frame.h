// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_PRINCIPAL_FRAME_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_PRINCIPAL_FRAME_H

#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <cmath>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// Symmetric 3x3 tensor, upper triangle.
struct Sym3
{
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  void add_outer(const Vec3& u, double w)
  {
    xx += w * u.x * u.x; xy += w * u.x * u.y; xz += w * u.x * u.z;
    yy += w * u.y * u.y; yz += w * u.y * u.z; zz += w * u.z * u.z;
  }
  void add(const Sym3& o, double w)
  {
    xx += w * o.xx; xy += w * o.xy; xz += w * o.xz; yy += w * o.yy; yz += w * o.yz; zz += w * o.zz;
  }
  Vec3 apply(const Vec3& u) const
  {
    return Vec3(xx * u.x + xy * u.y + xz * u.z, xy * u.x + yy * u.y + yz * u.z, xz * u.x + yz * u.y + zz * u.z);
  }
};

struct Principal_frame
{
  double k_max = 0, k_min = 0;
  Vec3 d_max, d_min;
};

// Eigen-decomposition of the tensor restricted to the tangent plane of unit normal `n`.
// For the normal-cycle tensor, the eigenvector of the eigenvalue of largest magnitude
// is the direction of *minimal* curvature (edges along it bend most), and that
// eigenvalue is k_max.
inline Principal_frame principal_frame_of_normal_cycle_tensor(const Sym3& T, const Vec3& n)
{
  const Vec3 t1 = any_orthogonal(n), t2 = cross(n, t1);
  const Vec3 Tt1 = T.apply(t1), Tt2 = T.apply(t2);
  const double a = dot(t1, Tt1), b = dot(t1, Tt2), d = dot(t2, Tt2);
  const double mean = 0.5 * (a + d), radius = std::sqrt(0.25 * (a - d) * (a - d) + b * b);
  const double theta = 0.5 * std::atan2(2 * b, a - d);
  const Vec3 e1 = t1 * std::cos(theta) + t2 * std::sin(theta); // eigenvalue mean + radius
  const Vec3 e2 = cross(n, e1);                                 // eigenvalue mean - radius
  const double l1 = mean + radius, l2 = mean - radius;
  Principal_frame f;
  if(std::abs(l1) >= std::abs(l2)) { f.k_max = l1; f.d_min = e1; f.k_min = l2; f.d_max = e2; }
  else                             { f.k_max = l2; f.d_min = e2; f.k_min = l1; f.d_max = e1; }
  return f;
}

// A principal frame stored in float (32 bytes instead of 64): what the stages keep per
// face and per vertex. Curvatures and unit directions need no more than float's 7
// digits; the computations on them run in double.
struct Stored_frame
{
  float k_max = 0, k_min = 0;
  float d_max[3] = {0, 0, 0}, d_min[3] = {0, 0, 0};

  Stored_frame() = default;
  Stored_frame(const Principal_frame& f)
    : k_max(float(f.k_max)), k_min(float(f.k_min)),
      d_max{float(f.d_max.x), float(f.d_max.y), float(f.d_max.z)},
      d_min{float(f.d_min.x), float(f.d_min.y), float(f.d_min.z)}
  {}
  Principal_frame frame() const
  {
    Principal_frame f;
    f.k_max = k_max;
    f.k_min = k_min;
    f.d_max = Vec3(d_max[0], d_max[1], d_max[2]);
    f.d_min = Vec3(d_min[0], d_min[1], d_min[2]);
    return f;
  }
};

// The two curvatures of a face, all the feature-graph stages need of it (8 bytes).
struct Face_k
{
  float k_max = 0, k_min = 0;
  Face_k() = default;
  Face_k(const Stored_frame& f) : k_max(f.k_max), k_min(f.k_min) {}
};

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
