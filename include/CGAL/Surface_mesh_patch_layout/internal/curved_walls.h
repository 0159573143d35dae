// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Curved walls: cylinders of a part that are faces of their own rather than blends (the
// wall of a round hole or of a boss, the side of a disc, a plate's rounded end, a hinge's
// knuckle). Their curvature lies between the planes' and the blends', above any flatness
// threshold that keeps the blends' blurred edges out of the planes; step 2 makes each an
// initial region of its own.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_CURVED_WALLS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_CURVED_WALLS_H

#include <CGAL/Surface_mesh_patch_layout/internal/curvature_classes.h>
#include <CGAL/Surface_mesh_patch_layout/internal/face_adjacency.h>
#include <CGAL/Surface_mesh_patch_layout/internal/principal_frame.h>
#include <CGAL/Surface_mesh_patch_layout/internal/surface_fits.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// A face is cylindrical where |k_min| is below this share of |k_max|: walls and fillets
// are, the spheres and saddles of node blends are not (which keeps a ring of fillets
// joined by corner blends from passing for a wall).
constexpr double wall_cylinder_ratio = 0.35;
// A wall's faces have curvatures within this factor of its least curved face (the
// estimate varies by a few percent on a clean cylinder; the blur towards the much more
// curved blends beside it is cut off). On a noisy mesh it varies by a factor 2 between
// the 10th and the 90th percentile of a wall's faces (noise of 7 % of an edge).
constexpr double wall_curvature_band = 1.3;
constexpr double noisy_wall_curvature_band = 2;
// A wall turns at least this far about its axis (radians): a whole cylinder, a half one
// (a plate's rounded end, tangent to the plate's sides), but not the quarter turn of a
// fillet between perpendicular faces, nor a fillet between faces at 30 degrees or more.
// A strip that turns less, but at least partial_wall_min_turn, is a wall only where what
// lies around it says so (see partial_walls.h); one that turns less than that is no face
// of its own that curvature tells from a plane (noise on a plane makes strips above the
// flatness threshold that turn by a few degrees).
constexpr double wall_min_turn = 5 * M_PI / 6, partial_wall_min_turn = M_PI / 9;
// A wall is at least this many mean edge lengths high (its area over its arc length) and
// wide (its arc length), the second on a noisy mesh: where a wall's curvature rises into a blend's (by a factor 2.5
// or more, see wall_blend_separation) over the blur of a couple of edges, a ring of
// curvatures within wall_curvature_band of each other is less than an edge high, within
// noisy_wall_curvature_band less than two.
constexpr double wall_height_edges = 2, noisy_wall_height_edges = 4;
// The blends must be this many times more curved than a wall (comparing the median of
// the wall's faces with that of the blends) for the wall to be told from a blend of a
// large radius.
constexpr double wall_blend_separation = 2.5;
// ... unless the strip turns by more than half a turn and this margin (radians) about
// its axis. A blend is tangent to the two faces it joins, so it turns by the angle between
// their normals, at most half a turn (a full round between parallel faces); what turns
// further is a face, however curved the blends beside it. The margin covers the
// overshoot of a half cylinder's measured turn (a few degrees, from the blur of the faces
// on either side of it), so that a half-round end stays as ambiguous as it is.
constexpr double wall_past_half_turn_margin = M_PI / 18;
// A strip is a cylinder, for the test above, where the second moment of its normals along
// its axis is at most this share of the whole: normals within about 13 degrees (RMS) of
// the plane perpendicular to the axis. A torus (a fillet round a hole's rim, which turns
// a full turn about the hole's axis) or a sphere spreads its normals over much more.
constexpr double wall_axis_spread = 0.05;

// The angle a cylindrical strip turns about its axis, from the length m of the
// area-weighted mean of its unit normals (as a share of its area): sin(t/2)/(t/2) = m for
// an arc of angle t, decreasing from 1 at t = 0 to 0 at t = 2 pi (solved by bisection).
inline double cylinder_turn_angle(double m)
{
  if(!(m < 1)) return 0;
  if(!(m > 0)) return 2 * M_PI;
  double lo = 0, hi = 2 * M_PI;
  for(int it = 0; it < 40; ++it)
  {
    const double t = 0.5 * (lo + hi), x = 0.5 * t;
    (std::sin(x) / x > m ? lo : hi) = t;
  }
  return 0.5 * (lo + hi);
}

// The frame of a cylindrical strip of faces (face indices `members`, with unit normals
// `normal` and areas `area` by face index): its axis, along which its normals have their
// least second moment (they lie in the plane perpendicular to it), the share `spread` of
// that moment along the axis, and the angle of a normal about the axis from the strip's
// mean normal, in (-pi, pi].
struct Strip_frame
{
  Vec3 axis, e1, e2;
  double spread = 1;
  double turn_of(const Vec3& n) const { return std::atan2(dot(n, e2), dot(n, e1)); }
};

inline Strip_frame strip_frame(const std::vector<std::size_t>& members, const std::vector<Vec3f>& normal,
                               const std::vector<float>& area)
{
  std::vector<Vec3> n;
  std::vector<double> w;
  n.reserve(members.size());
  w.reserve(members.size());
  Vec3 mean;
  for(const std::size_t i : members)
  {
    n.push_back(Vec3(normal[i]));
    w.push_back(area[i]);
    mean += n.back() * w.back();
  }
  std::array<double, 3> values;
  std::array<Vec3, 3> vectors;
  moment_eigenvectors(n, w, Vec3(), values, vectors);
  Strip_frame frame;
  frame.axis = normalized(vectors[0]);
  const double total = values[0] + values[1] + values[2];
  frame.spread = total > 0 ? values[0] / total : 1;
  // where the mean lies on the axis (none across it), any direction across the axis serves
  const Vec3 across = mean - frame.axis * dot(mean, frame.axis);
  frame.e1 = norm(across) > 0 ? normalized(across) : normalized(vectors[2]);
  frame.e2 = cross(frame.axis, frame.e1);
  return frame;
}

// The angle a cylindrical strip turns about its axis, from the angles of its normals
// (between their 1st and 99th area percentiles, so that a few stray faces do not count),
// or 0 if its normals are not those of a cylinder (see wall_axis_spread).
inline double strip_turn(const std::vector<std::size_t>& members, const std::vector<Vec3f>& normal,
                         const std::vector<float>& area)
{
  const Strip_frame frame = strip_frame(members, normal, area);
  if(!(frame.spread <= wall_axis_spread)) return 0;
  std::vector<std::pair<double, double>> angle; // (angle about the axis, area)
  angle.reserve(members.size());
  for(const std::size_t i : members) angle.emplace_back(frame.turn_of(Vec3(normal[i])), area[i]);
  return weighted_quantile(angle, 0.99) - weighted_quantile(angle, 0.01);
}

struct Curved_walls
{
  std::size_t count = 0;  // walls found
  std::vector<char> face; // by face index: on a wall (empty if there is none)
};

// The largest |k_max| a face of a wall can have: a wall is at least wall_blend_separation
// times less curved than the blends, whose curvature is at most that of the sharpest
// (the 99th area percentile of the faces at or above tau), and its faces lie within
// `band` of its least curved one. Only the faces below it need looking at.
inline double wall_curvature_cap(const std::vector<Face_k>& curv, const std::vector<float>& area, double tau, double band)
{
  std::vector<std::pair<double, double>> curved; // (|k_max|, area)
  for(std::size_t i = 0; i < curv.size(); ++i)
    if(std::abs(curv[i].k_max) >= tau) curved.emplace_back(std::abs(curv[i].k_max), area[i]);
  return curved.empty() ? 0. : weighted_quantile(curved, 0.99) / wall_blend_separation * band;
}

// The curved walls among the faces at or above the flatness threshold `tau`: connected
// sets of cylindrical faces of nearly equal curvature (flooded from the least curved face
// not yet reached, across edges, within `band` of it: wall_curvature_band, or
// noisy_wall_curvature_band on a noisy mesh) that are high enough and turn at least
// wall_min_turn about their axis, or less where `is_partial_wall(faces, normal, area,
// median |k_max|)` says that they are faces all the same, each one clearly less curved
// than the other curved faces (the blends), or turning past half a turn (see
// wall_past_half_turn_margin). `cap` is wall_curvature_cap(); `normal` holds
// the unit normal of every face with |k_max| in [tau, cap), by face index.
template <class PartialWallTest>
Curved_walls find_curved_walls(const std::vector<Face_k>& curv, const std::vector<float>& area,
                               const std::vector<Vec3f>& normal, const Face_adjacency& adjacency, double tau,
                               double band, double cap, double mean_edge, PartialWallTest&& is_partial_wall)
{
  Curved_walls out;
  if(!(tau > 0) || !std::isfinite(tau) || !(cap > tau) || !(mean_edge > 0)) return out;
  const std::size_t n = curv.size();
  auto abs_k = [&](std::size_t i) { return double(std::abs(curv[i].k_max)); };
  auto cylindrical = [&](std::size_t i) {
    return abs_k(i) >= tau && abs_k(i) < cap && std::abs(curv[i].k_min) < wall_cylinder_ratio * abs_k(i);
  };
  std::vector<std::size_t> seeds;
  for(std::size_t i = 0; i < n; ++i) if(cylindrical(i)) seeds.push_back(i);
  std::sort(seeds.begin(), seeds.end(), [&](std::size_t a, std::size_t b) { return abs_k(a) < abs_k(b); });
  const double min_height = (band > wall_curvature_band ? noisy_wall_height_edges : wall_height_edges) * mean_edge;
  std::vector<char> reached(n, 0), in_candidate(n, 0);
  double wall_k = 0; // |k_max| below which the faces of every candidate lie
  // the candidates' faces, one candidate after the other, and where each one ends
  std::vector<std::size_t> members, candidate_end, stack, strip;
  std::vector<std::pair<double, double>> wall_faces; // (|k_max|, area) of a strip
  for(const std::size_t seed : seeds)
  {
    if(reached[seed]) continue;
    const double k0 = abs_k(seed), k1 = k0 * band;
    const std::size_t begin = members.size();
    stack.assign(1, seed);
    reached[seed] = 1;
    double a = 0;
    Vec3 normal_sum;
    while(!stack.empty())
    {
      const std::size_t i = stack.back();
      stack.pop_back();
      members.push_back(i);
      a += area[i];
      normal_sum += Vec3(normal[i]) * double(area[i]);
      for(const Face_adjacency::Index j : adjacency[i])
        if(j != Face_adjacency::none && !reached[j] && cylindrical(j) && abs_k(j) < k1) { reached[j] = 1; stack.push_back(j); }
    }
    const double turn = a > 0 ? cylinder_turn_angle(norm(normal_sum) / a) : 0.;
    // high and wide enough: the blur between a wall and the plane it runs on into is a strip
    // of curvatures within the band too, as high as the wall but less than an edge wide
    bool wall = turn > 0 && a * k0 / turn >= min_height && turn / k0 >= min_height;
    if(wall && turn < wall_min_turn)
    {
      wall = turn >= partial_wall_min_turn;
      if(wall)
      {
        strip.assign(members.begin() + std::ptrdiff_t(begin), members.end());
        wall_faces.clear();
        for(const std::size_t i : strip) wall_faces.emplace_back(abs_k(i), area[i]);
        wall = is_partial_wall(strip, normal, area, weighted_quantile(wall_faces, 0.5));
      }
    }
    if(!wall)
    {
      members.resize(begin);
      continue;
    }
    candidate_end.push_back(members.size());
    wall_k = std::max(wall_k, k1);
    for(std::size_t m = begin; m < members.size(); ++m) in_candidate[members[m]] = 1;
  }
  if(candidate_end.empty()) return out;
  // the blends: the curved faces above the candidates' curvature, outside them
  std::vector<std::pair<double, double>> blends, wall; // (|k_max|, area)
  for(std::size_t i = 0; i < n; ++i)
    if(!in_candidate[i] && abs_k(i) >= wall_k) blends.emplace_back(abs_k(i), area[i]);
  if(blends.empty()) return out;
  const double blend_k = weighted_quantile(blends, 0.5);
  std::vector<char> in_wall(n, 0), in_strip(n, 0);
  // Whether the candidate members[begin, end) turns past half a turn: measured on it and
  // on the faces less curved than it that it runs on into (outside every candidate, at or
  // above tau: the blur into the faces beside it, which the band of curvatures cuts off
  // where the estimate varies along a turn).
  auto turns_past_half = [&](std::size_t begin, std::size_t end) {
    const double k0 = abs_k(members[begin]); // the seed, its least curved face
    strip.assign(members.begin() + std::ptrdiff_t(begin), members.begin() + std::ptrdiff_t(end));
    for(const std::size_t i : strip) in_strip[i] = 1;
    for(std::size_t s = 0; s < strip.size(); ++s)
      for(const Face_adjacency::Index j : adjacency[strip[s]])
        if(j != Face_adjacency::none && !in_strip[j] && !in_candidate[j] && abs_k(j) >= tau && abs_k(j) < k0)
        {
          in_strip[j] = 1;
          strip.push_back(j);
        }
    for(const std::size_t i : strip) in_strip[i] = 0;
    return strip_turn(strip, normal, area) > M_PI + wall_past_half_turn_margin;
  };
  for(std::size_t c = 0, begin = 0; c < candidate_end.size(); begin = candidate_end[c++])
  {
    wall.clear();
    for(std::size_t m = begin; m < candidate_end[c]; ++m) wall.emplace_back(abs_k(members[m]), area[members[m]]);
    if(!(blend_k >= wall_blend_separation * weighted_quantile(wall, 0.5)) && !turns_past_half(begin, candidate_end[c]))
      continue;
    ++out.count;
    for(std::size_t m = begin; m < candidate_end[c]; ++m) in_wall[members[m]] = 1;
  }
  if(out.count > 0) out.face.swap(in_wall);
  return out;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
