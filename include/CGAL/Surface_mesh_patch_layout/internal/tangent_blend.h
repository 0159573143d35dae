// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The radius of a rolling-ball blend from the two faces it joins: a blend of constant
// radius r between two faces is tangent to both, so its section is a circle of radius r
// tangent to the sections of the two faces, and its centre is fixed by r. One parameter
// is fitted instead of the five of a free cylinder (or the seven of a free torus), which
// matters where the blend is one or two edges wide and its vertices span a short arc.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_TANGENT_BLEND_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_TANGENT_BLEND_H

#include <CGAL/Surface_mesh_patch_layout/internal/surface_fits.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// A plane in which the blend and its two faces are curves: across the line where two
// planes meet (ACROSS_EDGE: coordinates along `u` and `w` from `origin`), or through the
// common axis of two faces of revolution (MERIDIAN: the distance from the axis through
// `origin` along `axis`, and the position along it).
struct Blend_section
{
  enum Kind { ACROSS_EDGE, MERIDIAN } kind = ACROSS_EDGE;
  Vec3 origin, u, w, axis;
  // each face as the line n . x = c of the section, n of unit length
  std::array<std::array<double, 2>, 2> n;
  std::array<double, 2> c;

  std::array<double, 2> coordinates(const Vec3& p) const
  {
    const Vec3 d = p - origin;
    if(kind == ACROSS_EDGE) return {{dot(d, u), dot(d, w)}};
    const double along = dot(d, axis);
    return {{norm(d - axis * along), along}};
  }
};

// Directions closer than this (sine of the angle) are parallel, and axis lines closer than
// this share of the radius of the faces about them are one.
constexpr double parallel_sine = 0.02;

// The section line of a face of revolution about `axis` through `origin` (a plane across the
// axis, a cylinder or a cone about it); false for any other face.
inline bool meridian_line(const Primitive_fit& f, const Vec3& origin, const Vec3& axis, std::array<double, 2>& n,
                          double& c)
{
  if(f.kind == Fitted_kind::PLANE)
  {
    if(norm(cross(f.axis, axis)) > parallel_sine) return false;
    n = {{0., 1.}};
    c = dot(f.point - origin, axis);
    return true;
  }
  if(f.kind != Fitted_kind::CYLINDER && f.kind != Fitted_kind::CONE) return false;
  if(norm(cross(f.axis, axis)) > parallel_sine) return false;
  const Vec3 off = tangential(f.point - origin, axis);
  const double scale = f.kind == Fitted_kind::CYLINDER ? f.radius : norm(f.point - origin);
  if(norm(off) > parallel_sine * (std::max)(scale, 1e-300)) return false;
  if(f.kind == Fitted_kind::CYLINDER)
  {
    n = {{1., 0.}};
    c = f.radius;
    return true;
  }
  // the cone's lines: distance from the axis = (z - apex) tan(half angle) along its axis
  const double s = dot(f.axis, axis) > 0 ? 1. : -1.;
  const double apex = dot(f.point - origin, axis);
  n = {{f.cos_half_angle, -s * f.sin_half_angle}};
  c = -s * apex * f.sin_half_angle;
  return true;
}

// The section of a blend between faces `a` and `b`: two planes that are not parallel, or two
// faces of revolution about one axis of which at least one is a cylinder or a cone; false
// for any other pair.
inline bool blend_section(const Primitive_fit& a, const Primitive_fit& b, Blend_section& out)
{
  if(!a.valid || !b.valid) return false;
  if(a.kind == Fitted_kind::PLANE && b.kind == Fitted_kind::PLANE)
  {
    const Vec3 e = cross(a.axis, b.axis);
    const double sine = norm(e);
    if(!(sine > parallel_sine)) return false;
    out.kind = Blend_section::ACROSS_EDGE;
    out.axis = e / sine;
    out.u = a.axis;
    out.w = cross(out.axis, out.u);
    // the point of the edge line nearest to a's point
    const double offset_b = dot(b.point - a.point, b.axis);
    const double along_w = offset_b / dot(out.w, b.axis);
    out.origin = a.point + out.w * along_w;
    for(int k = 0; k < 2; ++k)
    {
      const Vec3& m = k == 0 ? a.axis : b.axis;
      out.n[k] = {{dot(m, out.u), dot(m, out.w)}};
      out.c[k] = 0;
    }
    return true;
  }
  const Primitive_fit& round = a.kind == Fitted_kind::PLANE ? b : a;
  if(round.kind != Fitted_kind::CYLINDER && round.kind != Fitted_kind::CONE) return false;
  out.kind = Blend_section::MERIDIAN;
  out.axis = round.axis;
  out.origin = round.point;
  return meridian_line(a, out.origin, out.axis, out.n[0], out.c[0]) &&
         meridian_line(b, out.origin, out.axis, out.n[1], out.c[1]) &&
         std::abs(out.n[0][0] * out.n[1][1] - out.n[0][1] * out.n[1][0]) > parallel_sine;
}

// The circle of a blend in its section, and how closely the blend's points follow it.
struct Tangent_circle
{
  bool valid = false;
  double radius = 0;
  std::array<double, 2> centre = {{0., 0.}};
  double rms = 0;           // of the points on its arc within the inlier band
  std::vector<bool> inlier; // by point: on its arc and within the inlier band
};

// The radius of the circle tangent to the two lines of `section` on the side of each where
// the points `q` (weights `w`) lie, that those of the points on the arc between its two
// points of tangency fit best: Gauss-Newton on their distances to the circle from radius
// `r0`, the points farther than two robust standard deviations (at least `least_band`)
// left out, the arc and the band taken again at every step. The points beyond the arc lie
// on the faces and say nothing of the radius. Invalid where fewer than four points are on
// the arc or the two lines are parallel.
inline Tangent_circle fit_tangent_circle(const Blend_section& section, const std::vector<std::array<double, 2>>& q,
                                         const std::vector<double>& w, double r0, double least_band)
{
  Tangent_circle out;
  std::array<std::array<double, 2>, 2> n = section.n;
  std::array<double, 2> c = section.c;
  // each line turned so that the points lie on its positive side
  double total = 0;
  std::array<double, 2> mean = {{0., 0.}};
  for(std::size_t i = 0; i < q.size(); ++i)
  {
    mean[0] += w[i] * q[i][0];
    mean[1] += w[i] * q[i][1];
    total += w[i];
  }
  if(!(total > 0) || !(r0 > 0)) return out;
  mean = {{mean[0] / total, mean[1] / total}};
  for(int k = 0; k < 2; ++k)
    if(n[k][0] * mean[0] + n[k][1] * mean[1] - c[k] < 0) { n[k] = {{-n[k][0], -n[k][1]}}; c[k] = -c[k]; }
  // the corner x where the lines cross, and the direction v of the centres: n_k . v = 1
  const double det = n[0][0] * n[1][1] - n[0][1] * n[1][0];
  if(!(std::abs(det) > parallel_sine)) return out;
  auto solve = [&](double b0, double b1) {
    return std::array<double, 2>{{(b0 * n[1][1] - n[0][1] * b1) / det, (n[0][0] * b1 - b0 * n[1][0]) / det}};
  };
  const std::array<double, 2> x = solve(c[0], c[1]), v = solve(1., 1.);
  const double v_length = std::hypot(v[0], v[1]);
  // |v| = 1 / cos(half the turn between the faces): faces that barely turn fix no radius
  if(!(v_length - 1 > 1e-3)) return out;
  double r = r0;
  std::vector<std::pair<double, double>> residual; // |distance|, weight of the points on the arc
  for(int step = 0; step < 30; ++step)
  {
    const std::array<double, 2> centre = {{x[0] + r * v[0], x[1] + r * v[1]}};
    // the points on the arc: their direction from the centre is a positive combination of
    // -n_0 and -n_1
    struct On_arc { double f, g, w; std::size_t i; };
    std::vector<On_arc> arc;
    residual.clear();
    for(std::size_t i = 0; i < q.size(); ++i)
    {
      const double d0 = q[i][0] - centre[0], d1 = q[i][1] - centre[1];
      const double a = -(d0 * n[1][1] - n[1][0] * d1) / det, b = -(n[0][0] * d1 - d0 * n[0][1]) / det;
      const double length = std::hypot(d0, d1);
      if(a < 0 || b < 0 || !(length > 0)) continue;
      const double f = length - r;
      arc.push_back({f, -(d0 * v[0] + d1 * v[1]) / length - 1, w[i], i});
      residual.emplace_back(std::abs(f), w[i]);
    }
    if(arc.size() < 4) return Tangent_circle();
    const double band = robust_band(residual, least_band);
    double fg = 0, gg = 0, ff = 0, inlier_weight = 0;
    out.inlier.assign(q.size(), false);
    for(const On_arc& p : arc)
    {
      if(std::abs(p.f) > band) continue;
      out.inlier[p.i] = true;
      fg += p.w * p.f * p.g;
      gg += p.w * p.g * p.g;
      ff += p.w * p.f * p.f;
      inlier_weight += p.w;
    }
    if(!(gg > 1e-12 * inlier_weight)) return Tangent_circle();
    const double delta = -fg / gg;
    out.rms = std::sqrt(ff / inlier_weight);
    if(!(r + delta > 0)) return Tangent_circle();
    r += delta;
    if(std::abs(delta) <= 1e-9 * r) break;
  }
  out.valid = true;
  out.radius = r;
  out.centre = {{x[0] + r * v[0], x[1] + r * v[1]}};
  return out;
}

// The cylinder (ACROSS_EDGE) or torus (MERIDIAN) of radius `circle.radius` about the
// circle's centre in `section`.
inline Primitive_fit tangent_blend_surface(const Blend_section& section, const Tangent_circle& circle)
{
  Primitive_fit f;
  f.valid = circle.valid;
  f.axis = section.axis;
  if(section.kind == Blend_section::ACROSS_EDGE)
  {
    f.kind = Fitted_kind::CYLINDER;
    f.point = section.origin + section.u * circle.centre[0] + section.w * circle.centre[1];
    f.radius = circle.radius;
  }
  else
  {
    f.kind = Fitted_kind::TORUS;
    f.point = section.origin + section.axis * circle.centre[1];
    f.radius = circle.centre[0];
    f.minor_radius = circle.radius;
  }
  return f;
}

// The fit of a fillet of constant radius tangent to the faces `a` and `b` it joins, where
// its free fit `free` is a cylinder across two planes or a torus about the axis of two faces
// of revolution: the cylinder or torus of fit_tangent_circle() from the free fit's radius,
// on the samples `s`. It is taken (valid) where its radius is within 15 % of the free
// fit's and its RMS distance to the samples on its arc is at most twice the free fit's to
// the same samples. The free fit, with four more parameters, follows them more closely
// where the cell's vertices on chords (those a cut put on the mesh's edges) pull it inside
// the surface, by a few tens of percent; a fillet that is not tangent to the faces as
// they are fitted (a blend that is not a rolling ball, a face fitted to a part of the
// blend) is farther from the tangent fit by orders of magnitude, and keeps the free fit.
inline Primitive_fit tangent_refit(const Primitive_fit& free, const Primitive_fit& a, const Primitive_fit& b,
                                   const Surface_samples& s, double least_band)
{
  Blend_section section;
  if(!free.valid || (free.kind != Fitted_kind::CYLINDER && free.kind != Fitted_kind::TORUS) ||
     !blend_section(a, b, section) || (section.kind == Blend_section::ACROSS_EDGE) != (free.kind == Fitted_kind::CYLINDER))
    return Primitive_fit();
  std::vector<std::array<double, 2>> q(s.point.size());
  for(std::size_t i = 0; i < q.size(); ++i) q[i] = section.coordinates(s.point[i]);
  const double r0 = free.kind == Fitted_kind::CYLINDER ? free.radius : free.minor_radius;
  const Tangent_circle circle = fit_tangent_circle(section, q, s.point_weight, r0, least_band);
  if(!circle.valid || !(std::abs(circle.radius - r0) <= 0.15 * r0)) return Primitive_fit();
  double free_sum = 0, weight = 0;
  for(std::size_t i = 0; i < q.size(); ++i)
    if(circle.inlier[i])
    {
      const double d = distance_to(free, s.point[i]);
      free_sum += s.point_weight[i] * d * d;
      weight += s.point_weight[i];
    }
  if(!(weight > 0) || !(circle.rms <= 2 * std::sqrt(free_sum / weight))) return Primitive_fit();
  return tangent_blend_surface(section, circle);
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
