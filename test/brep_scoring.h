// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A partition of a CAD part's mesh into patches scored against the B-rep ground truth:
// share of the area whose patch type is the B-rep class, B-rep surfaces matched one to
// one by a patch with IoU > 0.8, and distance from the patch boundaries to the B-rep
// boundaries. Used by the tests and by benchmark/score_parts, for our layout and for
// the peers (which give patches without types). Also the geometry of the B-rep surfaces
// (NAME.brep, from scripts/brep_geometry.py).

#ifndef SMPL_TEST_BREP_SCORING_H
#define SMPL_TEST_BREP_SCORING_H

#include "aabb_compat.h"
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace scoring {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Face_index face_descriptor;

constexpr int cut_open_class = 4; // blends cut open by the mesh border: no defined answer
constexpr int no_type = -1;

struct Partition_score
{
  double type_share = std::numeric_limits<double>::quiet_NaN(); // NaN without types
  // F1 score by area of the blends (fillets and node patches, classes 1 and 2) against the
  // patches typed fillet or node patch: 2 |both| / (|B-rep blends| + |blend patches|);
  // NaN without types or where neither has any area
  double blend_f1 = std::numeric_limits<double>::quiet_NaN();
  std::size_t surfaces = 0;      // B-rep surfaces with a defined answer
  std::size_t matched = 0;       // matched one to one by a patch with IoU > 0.8
  std::size_t planes = 0, matched_planes = 0; // the same for the planes (class 0) alone
  double mean_distance = 0, p95_distance = 0; // of patch boundaries to B-rep boundaries, in mean edge lengths
  std::map<int, std::pair<int, double>> best_iou; // per B-rep surface: its class and the IoU of the patch nearest to it
  std::map<int, std::size_t> match; // per B-rep surface matched one to one: its patch
};

// Segments between faces of different labels (no border edges).
template <class Label>
std::vector<K::Segment_3> label_boundaries(const Mesh& m, const Label& label)
{
  std::vector<K::Segment_3> out;
  for(auto e : m.edges())
  {
    const auto h = m.halfedge(e);
    const face_descriptor a = m.face(h), b = m.face(m.opposite(h));
    if(a == Mesh::null_face() || b == Mesh::null_face() || label(a) == label(b)) continue;
    out.emplace_back(m.point(m.source(h)), m.point(m.target(h)));
  }
  return out;
}

inline double mean_edge_length(const Mesh& m)
{
  double h = 0;
  for(auto e : m.edges()) h += std::sqrt(CGAL::to_double(CGAL::squared_distance(m.point(m.source(m.halfedge(e))), m.point(m.target(m.halfedge(e))))));
  return h / double(std::max<std::size_t>(1, m.number_of_edges()));
}

// `m` is the input mesh or a refinement of it: face f of `m` lies in input face
// source[f]; surface[i] and cls[i] are the ground truth of input face i; patch[f] the
// patch of face f and, if given, type[f] its type (0 face patch, 1 fillet, 2 node patch).
// All per-face vectors of `m` are indexed by face index.
inline Partition_score score_partition(const Mesh& input, const Mesh& m, const std::vector<std::size_t>& source,
                                       const std::vector<int>& surface, const std::vector<int>& cls,
                                       const std::vector<std::size_t>& patch, const std::vector<int>* type = nullptr)
{
  Partition_score s;
  double total = 0, right = 0;
  double blend_brep = 0, blend_patch = 0, blend_both = 0;
  const auto is_blend = [](int c) { return c == 1 || c == 2; };
  std::map<int, double> surface_area;
  std::map<std::size_t, double> patch_area;
  std::map<std::pair<int, std::size_t>, double> both;
  for(face_descriptor f : m.faces())
  {
    const std::size_t src = source[f];
    if(cls[src] == cut_open_class) continue;
    const double a = CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, m));
    total += a;
    if(type && (*type)[f] == cls[src]) right += a;
    if(type)
    {
      if(is_blend(cls[src])) blend_brep += a;
      if(is_blend((*type)[f])) blend_patch += a;
      if(is_blend(cls[src]) && is_blend((*type)[f])) blend_both += a;
    }
    surface_area[surface[src]] += a;
    patch_area[patch[f]] += a;
    both[{surface[src], patch[f]}] += a;
  }
  if(type && total > 0) s.type_share = right / total;
  if(type && blend_brep + blend_patch > 0) s.blend_f1 = 2 * blend_both / (blend_brep + blend_patch);
  s.surfaces = surface_area.size();
  std::map<int, int> class_of;
  for(face_descriptor f : input.faces()) class_of[surface[f]] = cls[f];
  std::set<std::size_t> used;
  for(const auto& sa : surface_area)
  {
    const bool plane = class_of[sa.first] == 0;
    if(plane) ++s.planes;
    auto& best = s.best_iou[sa.first];
    best = std::make_pair(class_of[sa.first], 0.);
    for(const auto& pa : patch_area)
    {
      auto it = both.find({sa.first, pa.first});
      if(it != both.end()) best.second = std::max(best.second, it->second / (sa.second + pa.second - it->second));
    }
    for(const auto& pa : patch_area)
    {
      auto it = both.find({sa.first, pa.first});
      if(it == both.end()) continue;
      if(it->second / (sa.second + pa.second - it->second) > 0.8 && used.insert(pa.first).second)
      {
        ++s.matched;
        s.match[sa.first] = pa.first;
        if(plane) ++s.matched_planes;
        break;
      }
    }
  }

  // boundary distances: from the midpoints of patch boundary edges to the B-rep boundaries
  const auto brep = label_boundaries(input, [&](face_descriptor f) { return surface[f]; });
  const auto cells = label_boundaries(m, [&](face_descriptor f) { return patch[f]; });
  if(brep.empty() || cells.empty()) return s;
  const double h = mean_edge_length(input);
  typedef std::vector<K::Segment_3>::const_iterator Iterator;
  typedef aabb::Segment_primitive<K, Iterator> Primitive;
  CGAL::AABB_tree<aabb::Traits<K, Primitive>> tree(brep.begin(), brep.end());
  tree.accelerate_distance_queries();
  std::vector<double> d;
  for(const K::Segment_3& seg : cells)
    d.push_back(std::sqrt(CGAL::to_double(tree.squared_distance(CGAL::midpoint(seg.source(), seg.target())))) / h);
  for(double x : d) s.mean_distance += x / double(d.size());
  std::sort(d.begin(), d.end());
  s.p95_distance = d[std::size_t(0.95 * double(d.size() - 1))];
  return s;
}

// One line of NAME.brep (see scripts/brep_geometry.py).
struct Brep_surface
{
  int cls = 0;
  std::string kind; // plane, cylinder, cone, sphere, torus, bspline
  double radius = 0, end_radius[2] = {0, 0};
  K::Vector_3 axis = K::Vector_3(0, 0, 0);
  double half_angle_deg = 0;
  // of a B-spline surface: its balls' centres from one end to the other with their radii
  std::vector<K::Point_3> profile_centre;
  std::vector<double> profile_radius;
};

// Where p projects onto the polyline of the section centres of surface b (linear beyond
// its two ends: a fillet cell may end a little beyond the B-rep surface, in the corner
// blend): the distance from p and the radius there, interpolated between the sections; its
// radius and an infinite distance where it has no profile.
inline std::pair<double, double> profile_projection(const Brep_surface& b, const K::Point_3& p)
{
  const std::size_t m = b.profile_centre.size();
  double best = std::numeric_limits<double>::infinity(), radius = b.radius;
  if(m < 2) return {best, radius};
  for(std::size_t k = 0; k + 1 < m; ++k)
  {
    const K::Vector_3 d = b.profile_centre[k + 1] - b.profile_centre[k];
    const double dd = CGAL::to_double(d.squared_length());
    if(!(dd > 0)) continue;
    double t = CGAL::to_double((p - b.profile_centre[k]) * d) / dd;
    // within the segment, or beyond it only past the polyline's own ends
    const double lo = k == 0 ? -std::numeric_limits<double>::infinity() : 0., hi = k + 2 == m ? std::numeric_limits<double>::infinity() : 1.;
    t = std::clamp(t, lo, hi);
    const double dist = CGAL::to_double(CGAL::squared_distance(p, b.profile_centre[k] + t * d));
    if(dist < best)
    {
      best = dist;
      radius = b.profile_radius[k] + t * (b.profile_radius[k + 1] - b.profile_radius[k]);
    }
  }
  return {std::sqrt(best), radius};
}

// The radius of surface b where its balls are centred closest to p.
inline double radius_near(const Brep_surface& b, const K::Point_3& p) { return profile_projection(b, p).second; }

// The distance from p to the line of the section centres of surface b.
inline double profile_distance(const Brep_surface& b, const K::Point_3& p) { return profile_projection(b, p).first; }

// The surfaces of NAME.brep by id; empty if the file cannot be read.
inline std::map<int, Brep_surface> read_brep(const std::string& path)
{
  std::map<int, Brep_surface> out;
  std::ifstream is(path);
  std::string line;
  while(std::getline(is, line))
  {
    std::istringstream ls(line);
    int id;
    Brep_surface b;
    double x, y, z;
    if(ls >> id >> b.cls >> b.kind >> b.radius >> b.end_radius[0] >> b.end_radius[1] >> x >> y >> z >> b.half_angle_deg)
    {
      b.axis = K::Vector_3(x, y, z);
      std::size_t m = 0;
      double px, py, pz, r;
      if(ls >> m)
        for(std::size_t k = 0; k < m && (ls >> px >> py >> pz >> r); ++k)
        {
          b.profile_centre.emplace_back(px, py, pz);
          b.profile_radius.push_back(r);
        }
      out[id] = b;
    }
  }
  return out;
}

} // namespace scoring

#endif
