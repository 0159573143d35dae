// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_FILLET_SPINE_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_FILLET_SPINE_H

#include <CGAL/Surface_mesh_patch_layout/internal/radius_line.h>
#include <CGAL/Surface_mesh_patch_layout/internal/surface_fits.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// The path of the balls whose envelope a fillet is, and their radius along it.
struct Fillet_spine
{
  std::vector<Vec3> points; // from one end to the other; a closed spine repeats its first point last
  double length = 0;        // of that polyline
  bool closed = false;
  // signed as the blend radius (positive: convex): of a variable-radius fillet, robust
  // lines through the stations' radii next to its ends, taken at the ends, and the range
  // of those and of the stations' radii (smoothed over three stations); of a constant one,
  // the fitted radius
  double radius_at_start = 0, radius_at_end = 0;
  double min_radius = 0, max_radius = 0;
};

// The local radius of a short piece of a fillet of tangent `t`: the signed r for which
// the vertices moved by r against their normals gather closest to one point across the
// fillet (least squares in the plane orthogonal to t: the centre of a circular section is
// p - r n for every point p of it). 0 where the normals hardly turn across the piece.
inline double local_blend_radius(const std::vector<Vec3>& p, const std::vector<Vec3>& n, const std::vector<double>& w,
                                 const Vec3& t)
{
  const Vec3 pm = weighted_mean(p, w), nm = weighted_mean(n, w);
  double covariance = 0, variance = 0, total = 0;
  for(std::size_t i = 0; i < p.size(); ++i)
  {
    const Vec3 dp = tangential(p[i] - pm, t), dn = tangential(n[i] - nm, t);
    covariance += w[i] * dot(dp, dn);
    variance += w[i] * squared_norm(dn);
    total += w[i];
  }
  // normals spanning less than about 10 degrees give no radius worth the name
  if(!(total > 0) || variance < 0.003 * total) return 0;
  return covariance / variance;
}

// The radius of a short piece of a fillet of tangent `t` from the positions `p` of its
// vertices alone: the circle in the plane orthogonal to t whose centre and radius vary
// linearly along t (six parameters: the centre and its drift, the radius and its slope,
// for a fillet whose radius varies), fitted by Gauss-Newton steps on the geometric
// distances from the algebraic circle of the projected points; its radius at the piece's
// mean point (weights `w`). 0 if the points fix no circle. The vertex normals near a
// fillet's border average faces that reach onto the flatter faces beside it and turn too
// little, so that local_blend_radius() comes out too large where a fillet is a few edges
// wide; the positions of the vertices, on the surface, carry no such bias.
inline double local_section_radius(const std::vector<Vec3>& p, const std::vector<double>& w, const Vec3& t)
{
  if(p.size() < 6) return 0;
  const Vec3 pm = weighted_mean(p, w);
  const Vec3 a = normalized(any_orthogonal(t)), b = cross(t, a);
  // at most a few hundred of the points (every k-th), which fix a circle as well as all
  // of a station on a fine mesh do
  const std::size_t stride = (p.size() + 255) / 256;
  std::vector<std::array<double, 2>> q;
  std::vector<double> along, weight;
  for(std::size_t i = 0; i < p.size(); i += stride)
  {
    q.push_back({dot(p[i] - pm, a), dot(p[i] - pm, b)});
    along.push_back(dot(p[i] - pm, t));
    weight.push_back(w[i]);
  }
  // points on a line across t fix no circle: the smaller spread of the projected points
  // a tiny part of the larger
  double sxx = 0, sxy = 0, syy = 0;
  for(std::size_t i = 0; i < q.size(); ++i)
  {
    sxx += weight[i] * q[i][0] * q[i][0];
    sxy += weight[i] * q[i][0] * q[i][1];
    syy += weight[i] * q[i][1] * q[i][1];
  }
  const double trace = sxx + syy, gap = std::sqrt((sxx - syy) * (sxx - syy) + 4 * sxy * sxy);
  if(!(trace - gap > 1e-12 * trace)) return 0;
  double cx = 0, cy = 0, r = 0;
  if(!fit_circle_2d(q, weight, cx, cy, r, 0)) return 0;
  typedef Eigen::Matrix<double, 6, 1> Vector6;
  typedef Eigen::Matrix<double, 6, 6> Matrix6;
  Vector6 x; // centre (2), its drift along t (2), radius, its slope along t
  x << cx, cy, 0, 0, r, 0;
  for(int step = 0; step < 10; ++step)
  {
    Matrix6 jtj = Matrix6::Zero();
    Vector6 jtr = Vector6::Zero();
    for(std::size_t i = 0; i < q.size(); ++i)
    {
      const double s = along[i];
      const double dx = q[i][0] - x[0] - x[2] * s, dy = q[i][1] - x[1] - x[3] * s, d = std::sqrt(dx * dx + dy * dy);
      if(d == 0) continue;
      Vector6 j;
      j << -dx / d, -dy / d, -dx / d * s, -dy / d * s, -1., -s;
      jtj += weight[i] * j * j.transpose();
      jtr += weight[i] * j * (d - x[4] - x[5] * s);
    }
    // a touch of damping, so that points at one place along t (no drift or slope to
    // find) leave the step defined
    jtj.diagonal().array() += 1e-12 * jtj.trace();
    const Vector6 delta = jtj.ldlt().solve(-jtr);
    if(!delta.allFinite()) return 0;
    x += delta;
    if(delta.norm() <= 1e-6 * std::abs(x[4])) break;
  }
  return x[4] > 0 && std::isfinite(x[4]) ? x[4] : 0.;
}

// The spine of a fillet cell from its vertex samples `s` (`interior[i]`: sample i has all
// its faces in the cell, so that its normal is the surface's), the edges between them
// (`edges`, pairs of sample indices), the samples on its two ends (`start`, `finish`;
// `finish` may be empty, and both are empty for a closed fillet, a ring around a hole or a
// boss) and its fitted constant radius `signed_radius` (the station radius where a station
// has none of its own). Stations along the fillet, about `station_length` apart: by the
// edge-path distance from `start` for an open fillet, by the angle about the centroid of
// the balls' centres for a closed one; each station's point is the centre of the balls of
// its samples at the station's radius.
inline Fillet_spine fillet_spine(const Surface_samples& s, const std::vector<bool>& interior,
                                 const std::vector<std::pair<std::size_t, std::size_t>>& edges,
                                 const std::vector<std::size_t>& start, const std::vector<std::size_t>& finish,
                                 double signed_radius, double station_length)
{
  Fillet_spine spine;
  const std::size_t n = s.point.size();
  if(n < 4 || !(station_length > 0)) return spine;
  std::vector<double> t(n, std::numeric_limits<double>::infinity()); // the parameter of each sample
  double extent = 0;
  spine.closed = start.empty();
  if(!spine.closed)
  {
    // Dijkstra over the cell's edges from the start
    std::vector<std::size_t> first(n + 1, 0);
    for(const auto& e : edges) { ++first[e.first + 1]; ++first[e.second + 1]; }
    for(std::size_t i = 0; i < n; ++i) first[i + 1] += first[i];
    std::vector<std::size_t> other(first.back()), fill(first.begin(), first.end() - 1);
    for(const auto& e : edges) { other[fill[e.first]++] = e.second; other[fill[e.second]++] = e.first; }
    typedef std::pair<double, std::size_t> Entry;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    for(std::size_t i : start) { t[i] = 0; queue.emplace(0., i); }
    while(!queue.empty())
    {
      const Entry e = queue.top();
      queue.pop();
      if(e.first > t[e.second]) continue;
      for(std::size_t k = first[e.second]; k < first[e.second + 1]; ++k)
      {
        const std::size_t j = other[k];
        const double d = e.first + distance(s.point[e.second], s.point[j]);
        if(d < t[j]) { t[j] = d; queue.emplace(d, j); }
      }
    }
    for(double d : t)
      if(std::isfinite(d)) extent = (std::max)(extent, d);
    if(!(extent > 0)) return spine;
  }
  else
  {
    // the angle about the centre of the balls, in the plane they lie closest to
    std::vector<Vec3> q(n);
    for(std::size_t i = 0; i < n; ++i) q[i] = s.point[i] - s.point_normal[i] * signed_radius;
    const Vec3 c = weighted_mean(q, s.point_weight);
    std::array<double, 3> values;
    std::array<Vec3, 3> vectors;
    moment_eigenvectors(q, s.point_weight, c, values, vectors);
    const Vec3 u = normalized(vectors[2]), v = normalized(vectors[1]);
    double mean_distance = 0, total = 0;
    for(std::size_t i = 0; i < n; ++i)
    {
      t[i] = std::atan2(dot(q[i] - c, v), dot(q[i] - c, u)) + CGAL_PI; // in [0, 2 pi]
      mean_distance += s.point_weight[i] * distance(q[i], c);
      total += s.point_weight[i];
    }
    extent = 2 * CGAL_PI;
    station_length = total > 0 ? station_length / (mean_distance / total) : 0.; // as an angle
    if(!(station_length > 0)) return spine;
  }

  // the stations: samples grouped by their parameter
  const std::size_t stations =
      std::size_t(std::clamp(std::round(extent / station_length), spine.closed ? 3. : 1., 512.));
  struct Station
  {
    std::vector<Vec3> p, n;
    std::vector<double> w;
    double weight = 0; // of its inner samples: the sum of w
    Vec3 point_mean, normal_mean;
    double radius = 0;
  };
  std::vector<Station> at(stations);
  std::vector<double> all_weight(stations, 0.);
  std::vector<Vec3> all_point(stations), all_normal(stations);
  for(std::size_t i = 0; i < n; ++i)
  {
    if(!std::isfinite(t[i])) continue;
    const std::size_t k = (std::min)(stations - 1, std::size_t(t[i] / extent * double(stations)));
    all_point[k] += s.point[i] * s.point_weight[i];
    all_normal[k] += s.point_normal[i] * s.point_weight[i];
    all_weight[k] += s.point_weight[i];
    if(!interior[i]) continue;
    at[k].p.push_back(s.point[i]);
    at[k].n.push_back(s.point_normal[i]);
    at[k].w.push_back(s.point_weight[i]);
    at[k].weight += s.point_weight[i];
  }
  std::vector<std::size_t> used; // the stations with samples
  for(std::size_t k = 0; k < stations; ++k)
    if(all_weight[k] > 0)
    {
      at[k].point_mean = all_point[k] / all_weight[k];
      at[k].normal_mean = all_normal[k] / all_weight[k];
      used.push_back(k);
    }
  if(used.empty()) return spine;
  // the local radii, across the direction of the spine at each station: the direction in
  // which the station's normals do not turn (a fillet's normals turn across it only), where
  // they turn clearly more in both others; else the direction from the station before to
  // the one after, which on a fillet whose radius varies leans off the spine, as its
  // points move out with the radius
  for(std::size_t u = 0; u < used.size(); ++u)
  {
    Station& st = at[used[u]];
    const std::size_t before = u > 0 ? used[u - 1] : (spine.closed ? used.back() : used[u]);
    const std::size_t after = u + 1 < used.size() ? used[u + 1] : (spine.closed ? used.front() : used[u]);
    Vec3 tangent = normalized(at[after].point_mean - at[before].point_mean);
    if(st.p.size() >= 4)
    {
      std::array<double, 3> values;
      std::array<Vec3, 3> vectors;
      moment_eigenvectors(st.n, st.w, weighted_mean(st.n, st.w), values, vectors);
      if(values[1] > 4 * values[0] && squared_norm(vectors[0]) > 0.5)
        tangent = dot(vectors[0], tangent) < 0 ? -normalized(vectors[0]) : normalized(vectors[0]);
    }
    if(st.p.size() >= 4 && squared_norm(tangent) > 0.5) st.radius = local_blend_radius(st.p, st.n, st.w, tangent);
    if(st.radius != 0)
    {
      // the radius of the positions where it agrees with the normals' within their bias (a
      // tenth or so where the fillet is two edges wide); one further off is a circle fitted
      // to too short an arc or to too few points
      const double r = local_section_radius(st.p, st.w, tangent);
      if(r > 0 && std::abs(r / std::abs(st.radius) - 1) < 0.15) st.radius = st.radius > 0 ? r : -r;
    }
    // a radius of the other side or far from the fitted one is not this fillet's section
    if(st.radius * signed_radius <= 0 || std::abs(st.radius) > 4 * std::abs(signed_radius) ||
       std::abs(st.radius) < 0.25 * std::abs(signed_radius))
      st.radius = 0;
  }
  // Whether the radius varies along the fillet: a line through the stations' radii (over
  // the distance along the stations' mean points), robust to the stations that reach into
  // a corner blend, whose change over the fillet is more than 5 % of the radius and three
  // times the stations' scatter about it, and its slope more than three standard errors. A
  // ring, a short fillet and one whose radii show no trend beyond their scatter have the
  // fitted constant radius.
  bool variable = false;
  if(!spine.closed)
  {
    std::vector<Radius_sample> radii;
    double x = 0;
    for(std::size_t u = 0; u < used.size(); ++u)
    {
      if(u > 0) x += distance(at[used[u - 1]].point_mean, at[used[u]].point_mean);
      const Station& st = at[used[u]];
      if(st.radius != 0) radii.push_back({x, st.radius, st.weight});
    }
    // the stations' scatter about the line is the error of a station's radius, which along
    // a coarse fillet is not independent from one station to the next
    const Radius_line line = fit_radius_line(radii);
    const double change = std::abs(line.slope()) * x;
    variable = line.valid && change > 0.05 * std::abs(signed_radius) && change > 3 * line.scatter &&
               std::abs(line.slope()) > 3 * line.slope_error();
  }
  auto radius_of = [&](const Station& st) { return variable && st.radius != 0 ? st.radius : signed_radius; };
  auto centre_of = [&](const Station& st) { return st.point_mean - st.normal_mean * radius_of(st); };
  // the end points: the centres of the balls of the end samples
  auto end_point = [&](const std::vector<std::size_t>& end, const Station& nearest) {
    Vec3 p, nn;
    double w = 0;
    for(std::size_t i : end) { p += s.point[i] * s.point_weight[i]; nn += s.point_normal[i] * s.point_weight[i]; w += s.point_weight[i]; }
    return w > 0 ? (p - nn * radius_of(nearest)) / w : centre_of(nearest);
  };
  if(!spine.closed) spine.points.push_back(end_point(start, at[used.front()]));
  for(std::size_t k : used) spine.points.push_back(centre_of(at[k]));
  if(spine.closed) spine.points.push_back(spine.points.front());
  else if(!finish.empty()) spine.points.push_back(end_point(finish, at[used.back()]));
  std::vector<double> arc(spine.points.size(), 0.); // the arc length of each spine point
  for(std::size_t k = 1; k < spine.points.size(); ++k) arc[k] = arc[k - 1] + distance(spine.points[k - 1], spine.points[k]);
  spine.length = arc.back();

  spine.radius_at_start = spine.radius_at_end = spine.min_radius = spine.max_radius = signed_radius;
  if(!variable) return spine;
  // the radius along the spine: the stations with a radius of their own at their arc
  // length; at each end a robust parabola through those of the quarter of the spine next
  // to it (at least six), weighted down with the distance from the end (tricube), taken at
  // the end: a variable radius need not vary linearly over the whole fillet, and a smooth
  // law flattens towards its ends, which a line overshoots. The line where the parabola's
  // bend is within three standard errors of none, as on a noisy mesh.
  const std::size_t offset = spine.closed ? 0 : 1; // the station points after the start point
  std::vector<Radius_sample> radii;
  for(std::size_t u = 0; u < used.size(); ++u)
    if(at[used[u]].radius != 0) radii.push_back({arc[u + offset], at[used[u]].radius, at[used[u]].weight});
  if(radii.empty()) return spine;
  auto radius_at_end = [&](double end) {
    std::vector<double> d;
    for(const Radius_sample& r : radii) d.push_back(std::abs(r.x - end));
    std::vector<double> sorted = d;
    std::sort(sorted.begin(), sorted.end());
    const double reach = (std::max)(0.25 * spine.length, sorted[(std::min)(std::size_t(5), sorted.size() - 1)]) * (1 + 1e-9);
    std::vector<Radius_sample> near;
    for(std::size_t k = 0; k < radii.size(); ++k)
      if(d[k] <= reach)
      {
        const double v = 1 - std::pow(d[k] / reach, 3);
        near.push_back({radii[k].x - end, radii[k].r, radii[k].w * v * v * v});
      }
    const Radius_polynomial<2> parabola = fit_radius_polynomial<2>(near);
    if(parabola.valid && std::abs(parabola.c[2]) > 3 * parabola.error[2]) return parabola(0.);
    const Radius_line line = fit_radius_line(near);
    return line.valid ? line(0.) : signed_radius;
  };
  spine.radius_at_start = radius_at_end(0.);
  spine.radius_at_end = radius_at_end(spine.length);
  // the range: the end radii and the stations' radii, each the median of three consecutive
  // stations, so that one station's noise is no range
  spine.min_radius = (std::min)(spine.radius_at_start, spine.radius_at_end);
  spine.max_radius = (std::max)(spine.radius_at_start, spine.radius_at_end);
  for(std::size_t k = 0; k < radii.size(); ++k)
  {
    const double a = radii[k > 0 ? k - 1 : k].r, b = radii[k].r, c = radii[k + 1 < radii.size() ? k + 1 : k].r;
    const double median = (std::max)((std::min)(a, b), (std::min)((std::max)(a, b), c));
    spine.min_radius = (std::min)(spine.min_radius, median);
    spine.max_radius = (std::max)(spine.max_radius, median);
  }
  if(spine.min_radius < 0) std::swap(spine.min_radius, spine.max_radius); // by magnitude for a concave fillet
  return spine;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
