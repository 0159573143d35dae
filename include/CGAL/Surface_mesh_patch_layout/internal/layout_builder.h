// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The construction of a patch layout from a feature graph (paper §4): offset nodes,
// distance functions and offset curves, node curves, cells. Used by
// compute_patch_layout() in patch_layout.h, which documents the method.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_LAYOUT_BUILDER_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_LAYOUT_BUILDER_H

#include <CGAL/Surface_mesh_patch_layout/Patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/internal/bent_tangency_line.h>
#include <CGAL/Surface_mesh_patch_layout/internal/corner_arc.h>
#include <CGAL/Surface_mesh_patch_layout/internal/inliers.h>
#include <CGAL/Surface_mesh_patch_layout/internal/lazy_vertex_values.h>
#include <CGAL/Surface_mesh_patch_layout/internal/parallel_for.h>
#include <CGAL/Surface_mesh_patch_layout/internal/plane_cut.h>
#include <CGAL/Surface_mesh_patch_layout/internal/straightest_geodesic.h>
#include <CGAL/Surface_mesh_patch_layout/internal/surface_projection.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>
#include <CGAL/Surface_mesh_patch_layout/smooth_feature_curves.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <set>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// Smooths `d` (samples at uniform spacing over [a, b]) by convolution with a hat of
// half-width `half_width` samples, after extending it by point mirroring at both ends
// (d(a - x) = 2 d(a) - d(a + x)), which keeps the end values; periodic if `closed`.
inline std::vector<double> convolve_with_hat(const std::vector<double>& d, double half_width, bool closed)
{
  const long n = long(d.size());
  if(n < 3 || !(half_width > 0)) return d;
  long w = std::max(1L, long(std::ceil(half_width)));
  if(!closed) w = std::min(w, n - 1); // one mirror image on each side suffices
  auto value = [&](long k) -> double {
    if(closed) return d[std::size_t(((k % n) + n) % n)];
    if(k < 0) return 2 * d[0] - d[std::size_t(-k)];
    if(k >= n) return 2 * d[std::size_t(n - 1)] - d[std::size_t(2 * (n - 1) - k)];
    return d[std::size_t(k)];
  };
  std::vector<double> out(d.size());
  for(long i = 0; i < n; ++i)
  {
    double s = 0, ws = 0;
    for(long j = -w; j <= w; ++j)
    {
      const double weight = 1 - std::abs(double(j)) / (double(w) + 1);
      s += weight * value(i + j);
      ws += weight;
    }
    out[std::size_t(i)] = s / ws;
  }
  if(!closed) { out.front() = d.front(); out.back() = d.back(); } // equal by symmetry; exact here
  return out;
}

template <class TriangleMesh, class VertexPointMap, class VertexIndexMap, class FaceIndexMap, class GT, class FT>
class Layout_builder
{
public:
  typedef Patch_layout<TriangleMesh, FT> Layout;
  typedef typename Layout::Face_location Face_location;
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;
  typedef Feature_graph<TriangleMesh> Graph;
  typedef Feature_curve<TriangleMesh, FT> Curve_in;
  static constexpr std::size_t none = Layout::none;

  Layout_builder(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim, FaceIndexMap fim, const Graph& graph,
                 const std::vector<Curve_in>& feature_curves, const std::vector<Face_k>& face_curvature,
                 double support, double split_angle, const Surface_projection<TriangleMesh, VertexPointMap, GT>& projection,
                 std::vector<std::size_t> region = {})
    : tm_(tm), vpm_(vpm), vim_(vim), fim_(fim), graph_(graph), feature_curves_(feature_curves),
      support_(support), split_angle_(split_angle), projection_(projection), walker_(tm, vpm), cutter_(tm, vpm),
      vertex_k_(num_vertices(tm))
  {
    abs_k_max_.resize(face_curvature.size());
    for(std::size_t i = 0; i < face_curvature.size(); ++i) abs_k_max_[i] = std::abs(face_curvature[i].k_max);
    initial_.assign(num_faces(tm_), 0);
    for(const auto& r : graph_.regions)
      for(face_descriptor f : r.initial_faces) initial_[get(fim_, f)] = 1;
    // the regions of the faces: the caller's (by face index), or recovered from the graph
    if(region.empty()) label_regions();
    else region_.swap(region);
    mean_edge_ = 0;
    for(auto e : edges(tm)) mean_edge_ += distance(point(source(halfedge(e, tm), tm)), point(target(halfedge(e, tm), tm)));
    mean_edge_ /= double(std::max<std::size_t>(1, num_edges(tm)));
    measure_flat_normal_angle();
  }

  template <class ConcurrencyTag>
  Layout build()
  {
    blend_curvature();
    find_tiny_edges();
    make_offset_nodes();
    make_corner_arcs();
    find_splits();
    refine_offset_nodes();
    merge_coinciding_offset_nodes();
    place_fillet_ends();
    layout_.curves.clear();
    // offset curves: computed independently per (edge, side), then appended in order
    std::vector<std::pair<std::size_t, std::size_t>> jobs;
    for(std::size_t e = 0; e < graph_.edges.size(); ++e)
      if(!graph_.edges[e].is_border())
        for(std::size_t side = 0; side < 2; ++side) jobs.emplace_back(e, side);
    std::vector<Offset_job> results(jobs.size());
    parallel_for<ConcurrencyTag>(jobs.size(), [&](std::size_t j) { results[j] = offset_curve(jobs[j].first, jobs[j].second); });
    for(Offset_job& r : results) add_offset_curve(r);
    add_border_curves();
    add_node_curves();
    make_cells();
    return layout_;
  }

private:
  // ---- geometry helpers -------------------------------------------------------------
  Vec3 point(vertex_descriptor v) const { return Vec3::from(get(vpm_, v)); }
  Vec3 point(const Face_location& l) const { return walker_.point(l); }
  double face_area(face_descriptor f) const
  {
    const halfedge_descriptor h = halfedge(f, tm_);
    return 0.5 * norm(cross(point(target(h, tm_)) - point(source(h, tm_)), point(target(next(h, tm_), tm_)) - point(source(h, tm_))));
  }
  // |k_max| at vertex v: the area-weighted mean over its faces (computed when first
  // read: the rays and searches read it only near the curves)
  double vertex_k(vertex_descriptor v) const
  {
    return vertex_k_.get(get(vim_, v), [&] {
      double k = 0, weight = 0;
      for(face_descriptor f : faces_around_target(halfedge(v, tm_), tm_))
      {
        if(f == Graph_traits::null_face()) continue;
        const double a = face_area(f);
        k += a * abs_k_max_[get(fim_, f)];
        weight += a;
      }
      return weight > 0 ? k / weight : 0.;
    });
  }
  // interpolated inside a face
  double k_at(const Face_location& l) const
  {
    const auto c = walker_.corners(l.first);
    double k = 0;
    for(int i = 0; i < 3; ++i) k += CGAL::to_double(l.second[i]) * vertex_k(c[i]);
    return k;
  }
  std::size_t region_of(face_descriptor f) const { return region_[get(fim_, f)]; }

  // The region of every face, from the graph: flood fill from the faces along its edges
  // and from the initial faces, never across a region boundary.
  void label_regions()
  {
    region_.assign(num_faces(tm_), none);
    std::vector<char> boundary(num_halfedges(tm_), 0);
    const auto him = CGAL::get_initialized_halfedge_index_map(tm_);
    std::vector<face_descriptor> stack;
    auto seed = [&](face_descriptor f, std::size_t r) {
      if(f == Graph_traits::null_face() || r == none || region_[get(fim_, f)] != none) return;
      region_[get(fim_, f)] = r;
      stack.push_back(f);
    };
    for(const auto& e : graph_.edges)
      for(halfedge_descriptor h : e.halfedges)
      {
        boundary[get(him, h)] = boundary[get(him, opposite(h, tm_))] = 1;
        seed(face(h, tm_), e.left_region);
        seed(face(opposite(h, tm_), tm_), e.right_region);
      }
    for(std::size_t r = 0; r < graph_.regions.size(); ++r)
      for(face_descriptor f : graph_.regions[r].initial_faces) seed(f, r);
    while(!stack.empty())
    {
      const face_descriptor f = stack.back();
      stack.pop_back();
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm_), tm_))
        if(!boundary[get(him, h)]) seed(face(opposite(h, tm_), tm_), region_[get(fim_, f)]);
    }
  }

  // How flat the flat faces are: the median angle between the normals of two adjacent
  // initial faces of one region. Zero on a clean CAD mesh, whose planes are exactly
  // planar; a tenth of a degree or more on a noisy one, where the normals cannot mark the
  // tangency line (tangency_by_normals() is then off).
  void measure_flat_normal_angle()
  {
    std::vector<double> angles;
    // a sample of some ten thousand faces tells the median
    const std::size_t stride = std::max<std::size_t>(1, num_faces(tm_) / 10000);
    std::size_t k = 0;
    for(face_descriptor f : faces(tm_))
    {
      if(k++ % stride != 0 || !initial_[get(fim_, f)]) continue;
      const Vec3 nf = walker_.face_normal(f);
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm_), tm_))
      {
        const face_descriptor g = face(opposite(h, tm_), tm_);
        if(g == Graph_traits::null_face() || !(get(fim_, g) < get(fim_, f)) || !initial_[get(fim_, g)] || region_of(g) != region_of(f)) continue;
        angles.push_back(std::acos(std::max(-1., std::min(1., dot(nf, walker_.face_normal(g))))));
      }
    }
    flat_normal_angle_ = 0;
    if(angles.empty()) return;
    std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
    const double median = angles[angles.size() / 2];
    if(median < clean_normal_noise * M_PI / 180) flat_normal_angle_ = flat_normal_tolerance * M_PI / 180;
  }
  static constexpr double clean_normal_noise = 0.1;   // degrees: the flat faces of a clean mesh turn less
  static constexpr double flat_normal_tolerance = 0.5; // degrees: a face this close to the plane's normal is flat

  // ---- blend curvature per edge ------------------------------------------------------
  void blend_curvature()
  {
    kappa_.assign(graph_.edges.size(), 0.);
    for(std::size_t e = 0; e < graph_.edges.size(); ++e)
    {
      std::vector<double> k;
      for(const auto& l : feature_curves_[e].locations) k.push_back(k_at(l));
      if(k.empty()) continue;
      std::nth_element(k.begin(), k.begin() + k.size() / 2, k.end());
      kappa_[e] = k[k.size() / 2];
    }
  }

  // Edges between two nodes shorter than two edge lengths: where four faces meet at one
  // vertex of the B-rep (the eave corner of a hip roof), the regions grown on the mesh
  // rarely meet at one vertex, and the node becomes two nodes and such an edge. Its
  // direction is noise: it takes no part in a split, and the offset nodes of its two
  // nodes are one in each region, so that the two nodes get one node patch.
  void find_tiny_edges()
  {
    tiny_.assign(graph_.edges.size(), 0);
    for(std::size_t e = 0; e < graph_.edges.size(); ++e)
    {
      const auto& edge = graph_.edges[e];
      if(edge.is_border() || edge.is_closed() || edge.source_node == edge.target_node) continue;
      tiny_[e] = polyline_of(e).length() < 2 * mean_edge_;
    }
  }

  // The curvature below which region r counts as flat around node `n`: half of the
  // smallest blend curvature around there, that of the node blend itself (at the node)
  // or of the edges of the node that bound r.
  double flat_threshold(std::size_t n, std::size_t r) const
  {
    double k = vertex_k(graph_.nodes[n].vertex);
    for(std::size_t e : graph_.nodes[n].edges)
    {
      const auto& edge = graph_.edges[e];
      if(!edge.is_border() && (edge.left_region == r || edge.right_region == r)) k = std::min(k, kappa_[e]);
    }
    return std::isfinite(k) ? 0.5 * k : 0.;
  }

  // Whether vertex v is in the flat part of region r (threshold `flat`): on an initial
  // face of r, or below the threshold together with a neighbour. On a noisy mesh the
  // curvature of a single vertex in a blend dips below half the blend's (sb_noisy's node
  // blends: 1.4 among neighbours of 2.5 to 4), and the offset node would be taken
  // there, five edges from the face's corner; the flat part's vertices have flat ones
  // beside them.
  bool flat_vertex(vertex_descriptor v, std::size_t r, double flat) const
  {
    bool in_region = false, initial = false;
    for(face_descriptor f : faces_around_target(halfedge(v, tm_), tm_))
    {
      if(f == Graph_traits::null_face() || region_of(f) != r) continue;
      in_region = true;
      initial = initial || initial_[get(fim_, f)];
    }
    if(!in_region) return false;
    if(initial) return true;
    if(!(vertex_k(v) < flat)) return false;
    for(halfedge_descriptor h : halfedges_around_target(halfedge(v, tm_), tm_))
      if(vertex_k(source(h, tm_)) < flat) return true;
    return false;
  }

  Face_location location_of_vertex_in_region(vertex_descriptor v, std::size_t r) const
  {
    for(halfedge_descriptor h : halfedges_around_target(halfedge(v, tm_), tm_))
    {
      const face_descriptor f = face(h, tm_);
      if(f == Graph_traits::null_face() || region_of(f) != r) continue;
      Face_location l;
      l.first = f;
      const auto c = walker_.corners(f);
      for(int k = 0; k < 3; ++k) l.second[k] = FT(c[k] == v ? 1 : 0);
      return l;
    }
    return CGAL::Polygon_mesh_processing::locate_vertex<FT>(v, tm_);
  }

  // ---- offset nodes (§4.1) -----------------------------------------------------------
  void make_offset_nodes()
  {
    layout_.offset_nodes.clear();
    offset_node_of_.clear();
    for(std::size_t n = 0; n < graph_.nodes.size(); ++n)
      for(std::size_t r : graph_.nodes[n].regions)
      {
        const vertex_descriptor w = nearest_flat_vertex(graph_.nodes[n].vertex, r, flat_threshold(n, r));
        if(w == Graph_traits::null_vertex()) continue;
        typename Layout::Offset_node o;
        o.node = n;
        o.region = r;
        o.location = location_of_vertex_in_region(w, r);
        offset_node_of_[std::make_pair(n, r)] = layout_.offset_nodes.size();
        layout_.offset_nodes.push_back(o);
      }
  }

  // Offset nodes of one region that lie at the same point at the resolution of the mesh
  // are one (paper §4.1, the nearby nodes of figure 9): those at the same point, and
  // those of two nodes joined by an edge within 1.5 edge lengths of each other (the face
  // corners are placed to half an edge: two corners half an edge apart can come out 1.5
  // apart) or by a tiny edge (see find_tiny_edges()). Done once
  // every offset node sits where its own tangency lines put it: the first guesses of
  // the two nodes of an edge shorter than the blends (a hip roof's ridge) meet halfway,
  // though the face's corners there are the edge's length apart.
  static constexpr double coinciding_offset_nodes = 1.0; // mean edge lengths, see below
  void merge_coinciding_offset_nodes()
  {
    std::map<std::pair<std::size_t, std::array<double, 3>>, std::size_t> at_point; // (region, position): offset node
    for(auto& entry : offset_node_of_) // by node: the nodes before n are done
    {
      const std::size_t n = entry.first.first, r = entry.first.second;
      if(is_split(n, r)) continue;
      const Vec3 p = point(layout_.offset_nodes[entry.second].location);
      const auto same = at_point.find(std::make_pair(r, std::array<double, 3>{p.x, p.y, p.z}));
      if(same != at_point.end()) { entry.second = same->second; continue; }
      bool merged = false;
      for(std::size_t e : graph_.nodes[n].edges)
      {
        const auto& edge = graph_.edges[e];
        if(edge.is_closed()) continue;
        const std::size_t m = edge.source_node == n ? edge.target_node : edge.source_node;
        const auto other = offset_node_of_.find(std::make_pair(m, r));
        if(m >= n || other == offset_node_of_.end() || is_split(m, r)) continue;
        merged = tiny_[e] || distance(p, point(layout_.offset_nodes[other->second].location)) < coinciding_offset_nodes * mean_edge_;
        if(merged) { entry.second = other->second; break; }
      }
      if(!merged) at_point.emplace(std::make_pair(r, std::array<double, 3>{p.x, p.y, p.z}), entry.second);
    }
    drop_unused_offset_nodes();
  }

  // Dijkstra on the mesh graph from v to the nearest vertex of the flat part of region r.
  vertex_descriptor nearest_flat_vertex(vertex_descriptor v, std::size_t r, double flat) const
  {
    // by vertex index: the distance so far and the vertex (a hash map: the search covers
    // a fillet radius around the node, thousands of vertices on a fine mesh)
    std::unordered_map<std::size_t, std::pair<double, vertex_descriptor>> reached;
    typedef std::pair<double, std::size_t> Entry;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    reached[get(vim_, v)] = {0., v};
    queue.emplace(0., get(vim_, v));
    const double limit = 1e3 * mean_edge_;
    while(!queue.empty())
    {
      const Entry top = queue.top();
      queue.pop();
      const auto& at = reached[top.second];
      if(top.first > at.first) continue;
      const vertex_descriptor u = at.second;
      if(flat_vertex(u, r, flat)) return u;
      if(top.first > limit) break;
      for(halfedge_descriptor h : halfedges_around_target(halfedge(u, tm_), tm_))
      {
        const vertex_descriptor w = source(h, tm_);
        const double d = top.first + distance(point(u), point(w));
        auto it = reached.emplace(get(vim_, w), std::make_pair(std::numeric_limits<double>::infinity(), w)).first;
        if(d < it->second.first)
        {
          it->second.first = d;
          queue.emplace(d, it->first);
        }
      }
    }
    return Graph_traits::null_vertex();
  }

  // The tangency line of the side `side` of edge e near node n, as a line fitted to the
  // points where rays from the feature curve enter the flat part, between `from` and `to`
  // fillet radii from the node (by default 1.5 and 10: along the fillet, past the blur of
  // the corner), and at most up to as far from the other end. A long window: the line is
  // extrapolated to the corner, where an error in its direction counts several times
  // (on a noisy mesh, the hits scatter by a fifth of an edge). False if there are too few.
  // On a tapered fillet the line is bent (see bent_tangency_line.h) to be the tangent of
  // the tangency curve nearest to `near`, when given.
  bool tangency_line_near(std::size_t e, std::size_t side, std::size_t n, Vec3& origin, Vec3& direction,
                          double from_radii = 1.5, double to_radii = 10, const Vec3* near = nullptr,
                          bool* tapered_fillet = nullptr) const
  {
    const auto& edge = graph_.edges[e];
    const std::size_t r = side == 0 ? edge.left_region : edge.right_region;
    const Polyline pl = polyline_of(e);
    const double L = pl.length();
    if(pl.p.size() < 2 || !(kappa_[e] > 0) || !(L > 0)) return false;
    const double rad = 1 / kappa_[e];
    double from = std::min(from_radii * rad, 0.3 * L);
    double to = std::min(to_radii * rad, L - from);
    if(!(to > from)) return false;
    const bool at_start = edge.source_node == n;
    double s0 = at_start ? from : L - from;
    double s1 = at_start ? to : L - to;
    const double r0 = radius_along(e, pl.index_at(s0));
    double r1 = radius_along(e, pl.index_at(s1));
    // A fillet whose radius changes along the window (by more than a quarter; noise
    // changes the estimate by up to a fifth) has a tangency line that bends: CAD kernels
    // vary the radius smoothly, slowest at the ends. Near the node only, then; for a
    // face's corner (`near` given) as near as the blur of the node blend allows, and
    // bent to the curve there.
    const bool tapered = std::abs(r1 - r0) > 0.25 * std::max(r0, r1) && to_radii > from_radii + tapered_window;
    if(tapered_fillet != nullptr) *tapered_fillet = tapered;
    if(tapered)
    {
      if(near != nullptr)
      {
        // from half an edge past the start of the flat part (the first guess, the flat
        // vertex nearest to the node: the blur of the node blend ends there)
        from = std::min(distance_along_from(e, n, *near) + 0.5 * mean_edge_, 0.3 * L);
        to = std::min(from + tapered_corner_window * rad, L - from);
        if(!(to > from)) return false;
      }
      else to = std::min(to, from + tapered_window * rad);
      s0 = at_start ? from : L - from;
      s1 = at_start ? to : L - to;
      r1 = radius_along(e, pl.index_at(s1));
    }
    std::vector<Vec3> hits;
    // a ray per edge length, but at most 48: the error of the fitted direction falls with
    // the square root of their number, and on a fine mesh a ray per edge over 8.5 radii
    // costs as much as all the offset curves together
    const std::size_t samples = std::min<std::size_t>(48, std::max<std::size_t>(4, std::size_t((to - from) / mean_edge_) + 1));
    for(std::size_t k = 0; k < samples; ++k)
    {
      const double s = from + (to - from) * double(k) / double(samples - 1);
      const auto start = ray_start(pl, at_start ? s : L - s, side);
      const double d = shoot(start.first, start.second, r, 6 * rad, ridge_k(e, pl, at_start ? s : L - s));
      if(std::isfinite(d)) hits.push_back(point(shoot_to(start.first, start.second, d)));
    }
    if(!fit_line(hits, origin, direction)) return false;
    // A fillet's tangency line runs along its spine, or as far off it as the radius
    // changes along the window (a tapered fillet: atan of the change of radius over the
    // window's length). On an edge about as short as its radius the window lies in the
    // node blends at both ends, the hits bend with them and the fitted line can cross the
    // spine by 40 degrees: if it is more than 15 degrees further off than the taper
    // explains, the line is the parallel to the spine through the hit at the median
    // distance, within the face.
    const Vec3 a = pl.at(s0).first;
    const Vec3 spine = normalized(pl.at(s1).first - a);
    const double taper = std::atan(std::abs(r1 - r0) / (to - from));
    if(std::acos(std::min(1., std::abs(dot(spine, direction)))) < taper + max_tangency_line_tilt * M_PI / 180)
    {
      if(tapered && near != nullptr)
      {
        const Vec3 normal = walker_.face_normal(projection_.project(origin, pl.face[pl.index_at(s0)]).first);
        const Vec3 across = normalized(cross(normal, direction));
        if(squared_norm(across) > 0) bend_to_parabola(hits, *near, across, 0.25 * mean_edge_, mean_edge_, origin, direction);
      }
      return true;
    }
    std::vector<std::pair<double, std::size_t>> off(hits.size());
    for(std::size_t k = 0; k < hits.size(); ++k) off[k] = std::make_pair(distance_to_line(hits[k], a, spine), k);
    std::nth_element(off.begin(), off.begin() + off.size() / 2, off.end());
    origin = hits[off[off.size() / 2].second];
    const Vec3 normal = walker_.face_normal(projection_.project(origin, pl.face[pl.index_at(s0)]).first);
    direction = normalized(tangential(spine, normal));
    return squared_norm(direction) > 0;
  }
  static constexpr double max_tangency_line_tilt = 15; // degrees, beyond what a taper explains
  static constexpr double tapered_window = 3;          // fillet radii: the window on a tapered fillet
  static constexpr double tapered_corner_window = 1.5; // fillet radii: the same for a face's corner

  // The fillet radius of edge e near the i-th sample of its feature curve: the inverse
  // of the median |k_max| of the five samples around there.
  double radius_along(std::size_t e, std::size_t i) const
  {
    const auto& locations = feature_curves_[e].locations;
    std::vector<double> k;
    for(std::size_t j = i >= 2 ? i - 2 : 0; j <= i + 2 && j < locations.size(); ++j) k.push_back(k_at(locations[j]));
    std::nth_element(k.begin(), k.begin() + k.size() / 2, k.end());
    return k[k.size() / 2] > 0 ? 1 / k[k.size() / 2] : 0.;
  }

  // On a noisy mesh, the curvature of the ridge of edge e's blend at arc length s of its
  // feature curve pl: the median of the five samples around there (see radius_along()).
  // NaN on a clean mesh, where the largest value along a ray is the ridge's (see
  // shoot()), and within two radii of a node: the ridge runs into the node blend there,
  // whose curvature is not the fillet's (lower in the saddle where a convex and a concave
  // fillet meet).
  template <class Curve>
  double ridge_k(std::size_t e, const Curve& pl, double s) const
  {
    const double none_found = std::numeric_limits<double>::quiet_NaN();
    if(flat_normal_angle_ > 0) return none_found;
    const double rad = radius_along(e, pl.index_at(s));
    if(!(rad > 0)) return none_found;
    if(!graph_.edges[e].is_closed() && std::min(s, pl.length() - s) < 2 * rad) return none_found;
    return 1 / rad;
  }

  // The line through the points, robust to a few far off: a ray near the other end of
  // the edge can run along the next blend and enter the flat part far from the tangency
  // line, and one such point tilts a least-squares line by degrees. The line is fitted
  // again to the points within an edge length (or three times the median distance, on a
  // noisy mesh) of the last one. False if fewer than three points remain.
  bool fit_line(const std::vector<Vec3>& points, Vec3& origin, Vec3& direction) const
  {
    std::vector<char> inlier(points.size(), 1);
    std::vector<double> residual(points.size());
    for(int round = 0; round < 3; ++round)
    {
      std::size_t count = 0;
      Vec3 c;
      for(std::size_t i = 0; i < points.size(); ++i) if(inlier[i]) { c += points[i]; ++count; }
      if(count < 3) return false;
      c = c / double(count);
      Sym3 cov;
      for(std::size_t i = 0; i < points.size(); ++i) if(inlier[i]) cov.add_outer(points[i] - c, 1.);
      Vec3 d = normalized(points.back() - points.front());
      for(int it = 0; it < 20; ++it) d = normalized(cov.apply(d)); // power iteration: main axis
      if(!(squared_norm(d) > 0)) return false;
      origin = c;
      direction = d;
      for(std::size_t i = 0; i < points.size(); ++i)
      {
        const Vec3 u = points[i] - c;
        residual[i] = std::sqrt(std::max(0., squared_norm(u) - dot(u, d) * dot(u, d)));
      }
      if(!mark_inliers(residual, mean_edge_, inlier)) break;
    }
    return std::count(inlier.begin(), inlier.end(), char(1)) >= 3;
  }

  // Where two tangency lines of a face meet at a convex corner, the blurred curvature
  // rounds the corner off and the nearest flat vertex lies inside the face, off the
  // corner. The offset node then moves to the corner itself: the meeting point of the
  // tangency lines of the two edges of the region at the node, when they meet at a clear
  // angle and near the first guess. Such a corner is not split, whatever its angle: the
  // split (paper figure 7) is for edges running on nearly straight, where the corner is
  // lost in the blur (lines crossing at less than 15 degrees). At the 135 degree corners
  // of a hip roof's faces the rays of a short ridge would all enter the flat part beside
  // the hips' offset curves, and the ridge would get no offset curve and no fillet; at
  // the 160 degree corners of a gable's front face the B-rep node blend touches the face
  // in one point, where the split would give it a side. The directions of the lines, and
  // whether one is a tapered fillet's, are kept for place_fillet_ends().
  void refine_offset_nodes()
  {
    tapered_corner_.clear();
    corner_line_direction_.clear();
    for(auto& entry : offset_node_of_)
    {
      const std::size_t n = entry.first.first, r = entry.first.second;
      const auto bounding = bounding_edges(n, r); // (edge, side)
      if(bounding.size() != 2 || bounding[0].first == bounding[1].first) continue;
      // the two edges whose tangency lines make the corner, each with the node it is
      // fitted near: past a tiny edge, the next edge of r at the tiny edge's other node
      std::array<std::tuple<std::size_t, std::size_t, std::size_t>, 2> sides; // (edge, side, node)
      bool found = true;
      for(int k = 0; k < 2; ++k)
      {
        const std::size_t e = bounding[k].first;
        sides[k] = std::make_tuple(e, bounding[k].second, n);
        if(!tiny_[e]) continue;
        const std::size_t m = graph_.edges[e].source_node == n ? graph_.edges[e].target_node : graph_.edges[e].source_node;
        std::vector<std::pair<std::size_t, std::size_t>> next;
        for(const auto& b : bounding_edges(m, r)) if(b.first != e && !tiny_[b.first]) next.push_back(b);
        found = found && next.size() == 1;
        if(next.size() == 1) sides[k] = std::make_tuple(next[0].first, next[0].second, m);
      }
      if(!found) continue;
      const std::size_t e1 = std::get<0>(sides[0]), e2 = std::get<0>(sides[1]);
      const std::size_t n1 = std::get<2>(sides[0]), n2 = std::get<2>(sides[1]);
      if(e1 == e2) continue;
      // only at a convex corner: at a reflex one the flat part ends in an arc around the
      // node blend, which the nearest flat vertex already lies on
      if(interior_angle(n, r, e1, n1, e2, n2) > M_PI * 0.9) continue;
      Vec3 o1, d1, o2, d2;
      const Vec3 guess = point(layout_.offset_nodes[entry.second].location);
      bool tapered1 = false, tapered2 = false;
      if(!tangency_line_near(e1, std::get<1>(sides[0]), n1, o1, d1, 1.5, 10, &guess, &tapered1) ||
         !tangency_line_near(e2, std::get<1>(sides[1]), n2, o2, d2, 1.5, 10, &guess, &tapered2)) continue;
      const double c = dot(d1, d2);
      if(std::abs(c) > std::cos(15 * M_PI / 180)) continue; // nearly parallel: no clear corner
      // the closest points of the two lines
      const Vec3 w = o1 - o2;
      const double b = c, dd = dot(d1, w), e = dot(d2, w);
      const double den = 1 - b * b;
      const double s1 = (b * e - dd) / den, s2 = (e - b * dd) / den;
      const Vec3 corner = (o1 + d1 * s1 + o2 + d2 * s2) * 0.5;
      auto& node = layout_.offset_nodes[entry.second];
      if(distance(corner, point(node.location)) > 5 * mean_edge_) continue;
      const Face_location l = projection_.project(corner, node.location.first);
      if(region_of(l.first) != r) continue;
      node.location = l;
      split_.erase(entry.first);
      if(tapered1 || tapered2) tapered_corner_.insert(n);
      if(n1 == n) corner_line_direction_[std::make_tuple(n, r, e1)] = d1;
      if(n2 == n) corner_line_direction_[std::make_tuple(n, r, e2)] = d2;
    }
  }

  // ---- fillet ends at a node blend (§4.3) --------------------------------------------
  // A node curve is a cross-section of its fillet, through the two offset nodes. When
  // the fillets of a corner have different radii (or one tapers), the corners of the two
  // faces of a fillet lie at different places along it. The blend is then bounded by the
  // cross-section through the one further from the node (so OpenCASCADE builds it, in
  // the ground truth of the parts), and in the other face the fillet runs on along its
  // tangency line up to that cross-section. That face's corner is split (as at a corner
  // above the split angle): the fillet's half lies where its tangency line meets the
  // cross-section, the other half at the face's corner, or where its own other fillet
  // ends; the node patch gets a side between them.
  static constexpr double section_shift = 0.25; // mean edge lengths: smaller is noise
  static constexpr double max_section_corner_angle = 2 * M_PI / 3;
  // relative: an edge's radius, from its mean curvature, is within 6 % (mixed_radii_box:
  // 0.105, 0.150, 0.200 for 0.1, 0.15, 0.2)
  static constexpr double different_radii = 0.15;
  // the edge of region r at node n other than e; none if there is not exactly one
  std::size_t other_edge(std::size_t n, std::size_t r, std::size_t e) const
  {
    std::size_t found = none;
    for(const auto& b : bounding_edges(n, r))
      if(b.first != e) { if(found != none) return none; found = b.first; }
    return found;
  }
  // Whether edge e bends outwards at node n (each face's offset node below the other
  // face's plane), +1, or inwards, -1; 0 if it cannot tell.
  int bend_at(std::size_t e, std::size_t n) const
  {
    const auto& edge = graph_.edges[e];
    auto a = offset_node_of_.find(std::make_pair(n, edge.left_region)), b = offset_node_of_.find(std::make_pair(n, edge.right_region));
    if(a == offset_node_of_.end() || b == offset_node_of_.end()) return 0;
    const Face_location& la = layout_.offset_nodes[a->second].location;
    const Face_location& lb = layout_.offset_nodes[b->second].location;
    const double sa = dot(point(lb) - point(la), walker_.face_normal(la.first));
    const double sb = dot(point(la) - point(lb), walker_.face_normal(lb.first));
    return sa < 0 && sb < 0 ? 1 : sa > 0 && sb > 0 ? -1 : 0;
  }
  // A corner of three faces with fillets all convex (or all concave), each face meeting
  // node n at a clear angle (not a split): there the corners of fillets of one radius lie
  // at the same place along them, and a shift is a change of radius. Where a convex
  // fillet meets concave ones they do not, and the blend is bounded otherwise.
  bool is_box_corner(std::size_t n) const
  {
    if(graph_.nodes[n].regions.size() != 3 || graph_.nodes[n].edges.size() != 3) return false;
    for(std::size_t r : graph_.nodes[n].regions)
    {
      const auto b = bounding_edges(n, r);
      if(b.size() != 2 || tiny_[b[0].first] || tiny_[b[1].first] || interior_angle(n, r, b[0].first, b[1].first) > max_section_corner_angle) return false;
    }
    const int first = bend_at(graph_.nodes[n].edges[0], n);
    for(std::size_t e : graph_.nodes[n].edges) if(first == 0 || bend_at(e, n) != first) return false;
    return true;
  }
  void place_fillet_ends()
  {
    section_end_.clear();
    // on a noisy mesh the corners scatter by a third of an edge: a shift is not told from noise
    if(!(flat_normal_angle_ > 0)) return;
    std::map<std::size_t, std::size_t> uses; // how many (node, region) share an offset node
    for(const auto& entry : offset_node_of_) ++uses[entry.second];
    auto plain = [&](std::size_t n, std::size_t r) { // the offset node of n in r, if only its own, one point
      auto it = offset_node_of_.find(std::make_pair(n, r));
      if(it == offset_node_of_.end() || uses[it->second] != 1 || is_split(n, r) || corners_.count(std::make_pair(n, r))) return none;
      return it->second;
    };
    for(std::size_t e = 0; e < graph_.edges.size(); ++e)
    {
      const auto& edge = graph_.edges[e];
      if(edge.is_border() || edge.is_closed() || tiny_[e]) continue;
      for(std::size_t n : {edge.source_node, edge.target_node})
      {
        if(!is_box_corner(n)) continue;
        const std::size_t regions[2] = {edge.left_region, edge.right_region};
        const std::size_t o[2] = {plain(n, regions[0]), plain(n, regions[1])};
        if(o[0] == none || o[1] == none || o[0] == o[1]) continue;
        const Vec3 p[2] = {point(layout_.offset_nodes[o[0]].location), point(layout_.offset_nodes[o[1]].location)};
        // along the fillet: the feature curve itself bends into the node
        const Vec3 along = tangent_at_node(e, n);
        const double t[2] = {dot(p[0], along), dot(p[1], along)};
        if(std::abs(t[0] - t[1]) < section_shift * mean_edge_) continue;
        const std::size_t near = t[0] < t[1] ? 0 : 1, r = regions[near];
        if(bounding_edges(n, r).size() != 2) continue;
        // The shift must come from the radii: in each face the corner lies a radius of
        // the face's other fillet along e, so the near face's other fillet is the
        // narrower, clearly (by more than the estimates scatter). Else it is the corners'
        // error (a third of an edge in a strip of a few edges). Where a fillet tapers
        // its radius near the corner is not that of the whole edge: the shift must not
        // be larger than the difference of the radii there, at the corners, by more than
        // half an edge (a tapered fillet's small-end corner can be off by an edge).
        const std::size_t other_near = other_edge(n, r, e), other_far = other_edge(n, regions[1 - near], e);
        if(other_near == none || other_far == none) continue;
        if(!tapered_corner_.count(n))
        {
          const double r_near = 1 / kappa_[other_near], r_far = 1 / kappa_[other_far];
          if(!(r_far - r_near > different_radii * r_far)) continue;
        }
        else
        {
          const double r_near = radius_near(other_near, p[near]), r_far = radius_near(other_far, p[1 - near]);
          if(!(std::abs(t[0] - t[1]) <= std::max(0., r_far - r_near) + 0.5 * mean_edge_)) continue;
        }
        auto line = corner_line_direction_.find(std::make_tuple(n, r, e));
        if(line == corner_line_direction_.end()) continue;
        // along the tangency line from the near corner to the far corner's cross-section
        Vec3 d = line->second;
        if(dot(d, along) < 0) d = -d;
        if(!(dot(d, along) > 0.5)) continue;
        const Vec3 end = p[near] + d * (dot(p[1 - near] - p[near], along) / dot(d, along));
        const Face_location l = projection_.project(end, layout_.offset_nodes[o[near]].location.first);
        if(region_of(l.first) != r || distance(point(l), end) > 0.5 * mean_edge_) continue;
        section_end_[std::make_tuple(n, r, e)] = l;
      }
    }
    // each face corner with a fillet end moved is split: its other fillet ends at the
    // corner itself, unless moved too
    std::vector<std::tuple<std::size_t, std::size_t, std::size_t>> moved;
    for(const auto& entry : section_end_) moved.push_back(entry.first);
    for(const auto& key : moved)
    {
      const std::size_t n = std::get<0>(key), r = std::get<1>(key);
      split_.insert(std::make_pair(n, r));
      for(const auto& b : bounding_edges(n, r))
        section_end_.emplace(std::make_tuple(n, r, b.first), layout_.offset_nodes[offset_node_of_.at(std::make_pair(n, r))].location);
    }
  }
  // the radius of edge e's fillet at its cross-section through point q
  double radius_near(std::size_t e, const Vec3& q) const
  {
    const Polyline pl = polyline_of(e);
    return pl.p.size() < 2 ? 0. : radius_along(e, pl.index_at(pl.closest(q)));
  }
  // where the offset curve of edge e in region r ends at node n, when placed by
  // place_fillet_ends(); null if not
  const Face_location* section_end(std::size_t n, std::size_t r, std::size_t e) const
  {
    auto it = section_end_.find(std::make_tuple(n, r, e));
    return it == section_end_.end() ? nullptr : &it->second;
  }

  // ---- reflex corners ----------------------------------------------------------------
  // The edges of region r at node n, each with the side of it that r is on: open edges
  // that are not on the border.
  std::vector<std::pair<std::size_t, std::size_t>> bounding_edges(std::size_t n, std::size_t r) const
  {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    for(std::size_t e : graph_.nodes[n].edges)
    {
      const auto& edge = graph_.edges[e];
      if(edge.is_border() || edge.is_closed()) continue;
      if(edge.left_region == r) out.emplace_back(e, 0);
      else if(edge.right_region == r) out.emplace_back(e, 1);
    }
    return out;
  }

  // Where the rays from edge e (on `side`) enter the flat part, from node n up to
  // `until` along the curve.
  std::vector<Vec3> flat_hits_near(std::size_t e, std::size_t side, std::size_t n, double until) const
  {
    const auto& edge = graph_.edges[e];
    const std::size_t r = side == 0 ? edge.left_region : edge.right_region;
    const Polyline pl = polyline_of(e);
    const double L = pl.length();
    std::vector<Vec3> hits;
    if(pl.p.size() < 2 || !(kappa_[e] > 0) || !(L > 0)) return hits;
    until = std::min(until, L);
    const bool at_start = edge.source_node == n;
    // a ray every half edge: the arc near a node spans a few edges only, and the hits
    // (interpolated where the curvature falls) resolve it below the edge length; on a
    // mesh much finer than the fillet, 40 rays resolve it as well
    const std::size_t samples = std::min<std::size_t>(40, std::size_t(until / (0.5 * mean_edge_)) + 1);
    for(std::size_t k = 0; k <= samples; ++k)
    {
      const double s = until * double(k) / double(samples);
      const auto start = ray_start(pl, at_start ? s : L - s, side);
      const double d = shoot(start.first, start.second, r, 6 / kappa_[e], ridge_k(e, pl, at_start ? s : L - s));
      if(std::isfinite(d)) hits.push_back(point(shoot_to(start.first, start.second, d)));
    }
    return hits;
  }

  static double distance_to_line(const Vec3& q, const Vec3& origin, const Vec3& direction)
  {
    const Vec3 v = q - origin;
    return norm(v - direction * dot(v, direction));
  }

  // At a reflex corner of a region (interior angle well above 180 degrees: the inner
  // corner of an L-shaped face), the flat part ends in an arc around the node blend. The
  // offset node is replaced by the two ends of that arc, one for each edge, and the arc
  // itself becomes the node curve between them, so that the node patch is the whole blend.
  // The arc: the circle tangent to the two tangency lines that fits the points where rays
  // near the node enter the flat part. Left as it is when that fit fails.
  void make_corner_arcs()
  {
    std::vector<std::pair<std::size_t, std::size_t>> keys;
    for(const auto& entry : offset_node_of_) keys.push_back(entry.first);
    for(const auto& key : keys)
    {
      const std::size_t n = key.first, r = key.second;
      const auto bounding = bounding_edges(n, r);
      if(bounding.size() != 2 || bounding[0].first == bounding[1].first) continue;
      const std::size_t e1 = bounding[0].first, s1 = bounding[0].second, e2 = bounding[1].first, s2 = bounding[1].second;
      const double angle = interior_angle(n, r, e1, e2);
      const bool reflex = angle > reflex_angle;
      if(!reflex && angle > convex_angle) continue; // nearly straight: a split or nothing
      std::vector<Face_location> arc_locations;
      Vec3 start, end;
      double radius = 0;
      if(!fit_corner_arc_at(n, r, e1, s1, e2, s2, start, end, radius, arc_locations)) continue;
      // at a convex corner, a small arc is the blur of a sharp corner (a sphere blend
      // touches the face in one point); a large one is the trace of a blend that rolls
      // a small fillet around a large one

      if(!reflex && radius < std::max(3 * mean_edge_, 1 / std::max(kappa_[e1], kappa_[e2]))) continue;
      auto make_node = [&](std::size_t e, const Vec3& p, face_descriptor near) {
        typename Layout::Offset_node o;
        o.node = n;
        o.region = r;
        o.edge = e;
        o.location = projection_.project(p, near);
        layout_.offset_nodes.push_back(o);
        corner_node_of_[std::make_tuple(n, r, e)] = layout_.offset_nodes.size() - 1;
        return layout_.offset_nodes.size() - 1;
      };
      Corner_curve curve;
      curve.node = n;
      curve.start = make_node(e1, start, arc_locations.front().first);
      curve.end = make_node(e2, end, arc_locations.back().first);
      curve.locations = arc_locations;
      curve.locations.front() = layout_.offset_nodes[curve.start].location;
      curve.locations.back() = layout_.offset_nodes[curve.end].location;
      corner_curves_.push_back(curve);
      corners_.insert(key);
    }
    for(auto it = offset_node_of_.begin(); it != offset_node_of_.end();)
      it = corners_.count(it->first) ? offset_node_of_.erase(it) : std::next(it);
    drop_unused_offset_nodes();
  }

  // Offset nodes that no (node, region) and no corner uses any more are dropped.
  void drop_unused_offset_nodes()
  {
    std::vector<char> used(layout_.offset_nodes.size(), 0);
    for(const auto& entry : offset_node_of_) used[entry.second] = 1;
    for(const auto& entry : corner_node_of_) used[entry.second] = 1;
    std::vector<std::size_t> new_index(used.size(), none);
    std::vector<typename Layout::Offset_node> kept;
    for(std::size_t i = 0; i < used.size(); ++i)
      if(used[i]) { new_index[i] = kept.size(); kept.push_back(layout_.offset_nodes[i]); }
    layout_.offset_nodes.swap(kept);
    for(auto& entry : offset_node_of_) entry.second = new_index[entry.second];
    for(auto& entry : corner_node_of_) entry.second = new_index[entry.second];
    for(auto& c : corner_curves_) { c.start = new_index[c.start]; c.end = new_index[c.end]; }
  }

  // Arc length along edge e from its end at node n to the point of its curve closest to x.
  double distance_along_from(std::size_t e, std::size_t n, const Vec3& x) const
  {
    const Polyline pl = polyline_of(e);
    const double t = pl.closest(x);
    return graph_.edges[e].source_node == n ? t : pl.length() - t;
  }

  bool fit_corner_arc_at(std::size_t n, std::size_t r, std::size_t e1, std::size_t s1, std::size_t e2, std::size_t s2,
                         Vec3& start, Vec3& end, double& radius, std::vector<Face_location>& locations) const
  {
    const double rad1 = 1 / kappa_[e1], rad2 = 1 / kappa_[e2];
    double from1 = 1.5, from2 = 1.5; // where the tangency lines are fitted, in fillet radii from the node
    for(int attempt = 0; attempt < 2; ++attempt)
    {
      Vec3 o1, d1, o2, d2;
      if(!tangency_line_near(e1, s1, n, o1, d1, from1, from1 + 8.5) ||
         !tangency_line_near(e2, s2, n, o2, d2, from2, from2 + 8.5)) return false;
      // directed away from the node, along the fillets
      if(dot(d1, tangent_at_node(e1, n)) < 0) d1 = -d1;
      if(dot(d2, tangent_at_node(e2, n)) < 0) d2 = -d2;
      const double c = dot(d1, d2);
      if(std::abs(c) > std::cos(10 * M_PI / 180)) return false;
      const Vec3 w = o1 - o2;
      const double den = 1 - c * c, p = dot(d1, w), q = dot(d2, w);
      const double t1 = (c * q - p) / den, t2 = (q - c * p) / den;
      const Vec3 corner = (o1 + d1 * t1 + o2 + d2 * t2) * 0.5;
      if(distance(o1 + d1 * t1, o2 + d2 * t2) > 2 * mean_edge_) return false; // the lines do not meet
      // the outline near the node: hits off the straight lines
      std::vector<Vec3> samples;
      const double tol = 0.25 * mean_edge_;
      auto off_lines = [&](const Vec3& h) { return distance_to_line(h, o1, d1) > tol && distance_to_line(h, o2, d2) > tol; };
      for(const Vec3& h : flat_hits_near(e1, s1, n, from1 * rad1)) if(off_lines(h)) samples.push_back(h);
      for(const Vec3& h : flat_hits_near(e2, s2, n, from2 * rad2)) if(off_lines(h)) samples.push_back(h);
      const double max_radius = 10 * std::max(rad1, rad2);
      const Corner_arc arc = fit_corner_arc(corner, d1, d2, samples, max_radius);
      // a true arc: enough samples, all close to the circle (the outline of a blurred sharp
      // corner or of noise fits a circle far worse)
      if(!arc.valid || samples.size() < 5 || arc.rms > 0.05 * arc.radius) return false;
      // the arc must end before the part of the lines they were fitted to; else fit
      // them further out once more
      const double a1 = distance_along_from(e1, n, arc.start) / rad1, a2 = distance_along_from(e2, n, arc.end) / rad2;
      if(a1 > from1 || a2 > from2)
      {
        from1 = std::max(from1, a1 + 1);
        from2 = std::max(from2, a2 + 1);
        continue;
      }
      locations.clear();
      // walked from the first guess of the offset node, near the corner
      face_descriptor near = layout_.offset_nodes[offset_node_of_.at(std::make_pair(n, r))].location.first;
      for(const Vec3& x : arc.points(mean_edge_))
      {
        const Face_location l = projection_.project(x, near);
        near = l.first;
        if(region_of(l.first) != r) return false;
        locations.push_back(l);
      }
      start = arc.start;
      end = arc.end;
      radius = arc.radius;
      return true;
    }
    return false;
  }

  // the offset node where the offset curve of edge e in region r ends at node n
  std::size_t offset_node_at(std::size_t n, std::size_t r, std::size_t e) const
  {
    auto c = corner_node_of_.find(std::make_tuple(n, r, e));
    if(c != corner_node_of_.end()) return c->second;
    auto it = offset_node_of_.find(std::make_pair(n, r));
    return it == offset_node_of_.end() ? none : it->second;
  }

  // ---- splits (§4.3, figure 7 right) -------------------------------------------------
  // The direction in which edge e leaves node n: its feature curve's tangent where it
  // runs in its fillet, two fillet radii from the node (or at its middle if shorter; or
  // its chord, see below).
  // Right at the node the three curves of a corner always meet like a Y, at 120 degrees,
  // whatever the angle between the fillets.
  Vec3 tangent_at_node(std::size_t e, std::size_t n) const
  {
    const Polyline pl = polyline_of(e);
    if(pl.p.size() < 2 || !(pl.length() > 0)) return Vec3();
    const bool at_start = graph_.edges[e].source_node == n;
    const double away = std::min(0.5 * pl.length(), kappa_[e] > 0 ? 2 / kappa_[e] : 0.5 * pl.length());
    Vec3 t = pl.at(at_start ? away : pl.length() - away).second;
    // An edge shorter than six radii runs in the node blends at its ends for much of its
    // length, and its curve can hook there (coarse_tapered's upright fillets, 0.35 at one
    // end: the curve runs 75 degrees off the edge at its middle): its chord, from node to
    // node, where the two differ by more than 45 degrees.
    if(!(kappa_[e] > 0) || 6 / kappa_[e] >= pl.length())
    {
      const Vec3 chord = normalized(pl.p.back() - pl.p.front());
      if(squared_norm(chord) > 0 && dot(chord, t) < std::cos(M_PI / 4)) t = chord; // both from source to target
    }
    return at_start ? t : -t;
  }

  // The angle of region r at node n between its edges e1 and e2, measured inside the
  // region (0 to 2 pi): about 90 degrees at the corner of a box face, 180 where the edges
  // run straight on, 270 at the inner corner of an L- or U-shaped face. Past a tiny edge
  // (see refine_offset_nodes()) an edge leaves another node: e1 leaves n1, e2 leaves n2.
  double interior_angle(std::size_t n, std::size_t r, std::size_t e1, std::size_t e2) const
  {
    return interior_angle(n, r, e1, n, e2, n);
  }
  double interior_angle(std::size_t n, std::size_t r, std::size_t e1, std::size_t n1, std::size_t e2, std::size_t n2) const
  {
    const Vec3 t1 = tangent_at_node(e1, n1), t2 = tangent_at_node(e2, n2);
    const double unsigned_angle = std::acos(std::max(-1., std::min(1., dot(t1, t2))));
    auto it = offset_node_of_.find(std::make_pair(n, r));
    if(it == offset_node_of_.end()) return unsigned_angle;
    const Face_location& o = layout_.offset_nodes[it->second].location;
    const Vec3 normal = walker_.face_normal(o.first);
    auto ccw = [&](const Vec3& a, const Vec3& b) { // from a to b around the normal, in [0, 2 pi)
      const Vec3 pa = normalized(tangential(a, normal)), pb = normalized(tangential(b, normal));
      const double x = std::atan2(dot(cross(pa, pb), normal), dot(pa, pb));
      return x < 0 ? x + 2 * M_PI : x;
    };
    const double sector = ccw(t1, t2);
    // Which of the two sectors is r's: the edges know their sides. Going around the node
    // counterclockwise (seen from outside) r lies after e1 and before e2, or after e2 and
    // before e1. (The offset node's side of the node is no guide: on a noisy mesh it can
    // be a flat vertex inside the node blend, off to the other side.)
    const int left1 = region_on_left(e1, n1, r), left2 = region_on_left(e2, n2, r);
    if(left1 == 1 && left2 == 0) return sector;
    if(left1 == 0 && left2 == 1) return 2 * M_PI - sector;
    // a loop edge, or the region on both sides: the side the offset node lies on
    const Vec3 inside = tangential(point(o) - point(graph_.nodes[n].vertex), normal); // towards the region
    if(squared_norm(inside) == 0) return unsigned_angle;
    return ccw(t1, inside) < sector ? sector : 2 * M_PI - sector;
  }
  // 1 if region r lies on the left of edge e as it leaves node n (seen from outside, the
  // side counterclockwise from it), 0 on its right, -1 if that is not clear
  int region_on_left(std::size_t e, std::size_t n, std::size_t r) const
  {
    const auto& edge = graph_.edges[e];
    if(edge.is_closed() || edge.source_node == edge.target_node || edge.left_region == edge.right_region) return -1;
    const bool leaves_forward = edge.source_node == n;
    if(edge.left_region == r) return leaves_forward ? 1 : 0;
    if(edge.right_region == r) return leaves_forward ? 0 : 1;
    return -1;
  }

  void find_splits()
  {
    split_.clear();
    for(std::size_t n = 0; n < graph_.nodes.size(); ++n)
      for(std::size_t r : graph_.nodes[n].regions)
      {
        std::vector<std::size_t> bounding;
        for(std::size_t e : graph_.nodes[n].edges)
        {
          const auto& edge = graph_.edges[e];
          if(!edge.is_border() && (edge.left_region == r || edge.right_region == r)) bounding.push_back(e);
        }
        if(bounding.size() != 2 || bounding[0] == bounding[1] || corners_.count(std::make_pair(n, r))) continue;
        if(tiny_[bounding[0]] || tiny_[bounding[1]]) continue;
        const double c = dot(tangent_at_node(bounding[0], n), tangent_at_node(bounding[1], n));
        if(std::acos(std::max(-1., std::min(1., c))) > split_angle_) split_.insert(std::make_pair(n, r));
      }
  }
  bool is_split(std::size_t n, std::size_t r) const { return split_.count(std::make_pair(n, r)) > 0; }

  // ---- offset curves (§4.2) ----------------------------------------------------------
  struct Offset_job
  {
    std::size_t edge = none, side = 0, region = none;
    bool valid = false, closed = false;
    std::size_t start = none, end = none;               // offset nodes (none at a split end)
    bool start_split = false, end_split = false;
    Face_location start_split_location, end_split_location; // the new offset node at a split end
    std::vector<Face_location> locations;
    std::vector<double> raw_distance, distance;
  };

  // Samples of the feature curve: 3D polyline with cumulative arc length.
  struct Polyline
  {
    std::vector<Vec3> p;
    std::vector<face_descriptor> face; // of each point: where to look for points near it
    std::vector<double> s;
    bool closed = false;
    double length() const { return s.empty() ? 0 : s.back(); }
    // the point at arc length t, and the unit tangent there
    std::pair<Vec3, Vec3> at(double t) const
    {
      const std::size_t n = p.size();
      if(n == 1) return {p[0], Vec3()};
      t = wrapped(t);
      const std::size_t i = index_at(t);
      const Vec3& a = p[i];
      const Vec3& b = p[(i + 1) % n];
      const double seg = s[i + 1] - s[i];
      const double u = seg > 0 ? (t - s[i]) / seg : 0.;
      return {a * (1 - u) + b * u, normalized(b - a)};
    }
    // t brought into [0, length]: around a loop, clamped on an open curve
    double wrapped(double t) const
    {
      const double L = length();
      if(closed && L > 0) { t = std::fmod(t, L); if(t < 0) t += L; }
      return std::max(0., std::min(L, t));
    }
    // the index of the point that starts the segment at arc length t
    std::size_t index_at(double t) const
    {
      if(s.size() < 2) return 0;
      const std::size_t k = std::size_t(std::upper_bound(s.begin(), s.end(), wrapped(t)) - s.begin());
      return std::min(std::max<std::size_t>(k, 1), s.size() - 1) - 1;
    }
    double closest(const Vec3& q) const { return closest_with_distance(q).first; }
    double distance_to(const Vec3& q) const { return closest_with_distance(q).second; }
    // arc length of the point closest to q, and its distance to q
    std::pair<double, double> closest_with_distance(const Vec3& q) const
    {
      double best = std::numeric_limits<double>::infinity(), best_t = 0;
      const std::size_t segments = closed ? p.size() : p.size() - 1;
      for(std::size_t k = 0; k < segments; ++k)
      {
        const Vec3& a = p[k];
        const Vec3& b = p[(k + 1) % p.size()];
        const double L2 = squared_norm(b - a);
        const double u = L2 > 0 ? std::max(0., std::min(1., dot(q - a, b - a) / L2)) : 0.;
        const double d = squared_distance(a + (b - a) * u, q);
        if(d < best) { best = d; best_t = s[k] + u * (s[k + 1] - s[k]); }
      }
      return std::make_pair(best_t, std::sqrt(best));
    }
  };

  Polyline polyline_of(std::size_t e) const
  {
    Polyline pl;
    pl.closed = feature_curves_[e].closed;
    for(const auto& l : feature_curves_[e].locations) { pl.p.push_back(point(l)); pl.face.push_back(l.first); }
    pl.s.assign(1, 0.);
    const std::size_t segments = pl.closed ? pl.p.size() : pl.p.size() - 1;
    for(std::size_t k = 0; k < segments; ++k) pl.s.push_back(pl.s.back() + distance(pl.p[k], pl.p[(k + 1) % pl.p.size()]));
    return pl;
  }

  // Whether q, where a ray from edge e (curve pl) entered the flat part of region r near
  // node n, lies nearer to the curve of another edge of r at n than to e's: the ray ran
  // past the corner of the flat part into the strip of that edge, and q is not on e's
  // tangency line.
  bool nearer_to_other_edge(const Vec3& q, const Polyline& pl, std::size_t e, std::size_t n, std::size_t r) const
  {
    const double own = pl.distance_to(q);
    for(const auto& other : bounding_edges(n, r))
      if(other.first != e && polyline_of(other.first).distance_to(q) < own) return true;
    return false;
  }

  // A ray from the feature curve at arc length t into the region: where it starts, and
  // its direction (perpendicular to the curve, to its left for side 0).
  std::pair<Face_location, Vec3> ray_start(const Polyline& pl, double t, std::size_t side) const
  {
    const auto pt = pl.at(t);
    const Face_location l = projection_.project(pt.first, pl.face[pl.index_at(t)]);
    const Vec3 n = walker_.face_normal(l.first);
    // the tangent over two edge lengths on either side: the tangent of one segment flips
    // where a smoothed curve on a noisy mesh jitters back by a hair, and the ray with it
    const double reach = 2 * mean_edge_;
    const double t0 = pl.closed ? t - reach : std::max(0., t - reach);
    const double t1 = pl.closed ? t + reach : std::min(pl.length(), t + reach);
    Vec3 tangent = normalized(pl.at(t1).first - pl.at(t0).first);
    if(squared_norm(tangent) == 0) tangent = pt.second;
    Vec3 dir = normalized(cross(n, tangent));
    if(side == 1) dir = -dir;
    return {l, dir};
  }

  // The length of the ray until it enters the flat part of region r: where |k_max| falls
  // below half of the height of the step (the ray starts on the ridge of the blend, so
  // this is the half height of its blurred curvature step: the tangency line, for a
  // blend of any radius, variable or not), or into an initial face. NaN if it leaves the
  // region first or never gets there. The height is the largest value on the way, or
  // `ridge` when given (the curvature of the ridge where the ray starts, see ridge_k()):
  // on a noisy mesh the largest value lies above the ridge by the noise, and its half
  // height closer to the ridge (the tangency lines of rounded_box_noisy came out a tenth
  // of an edge into the fillets, its node patches 7 % too small).
  double shoot(const Face_location& start, const Vec3& dir, std::size_t r, double max_length,
               double ridge = std::numeric_limits<double>::quiet_NaN()) const
  {
    const bool fixed_height = std::isfinite(ridge) && ridge > 0;
    // the smoothed curve may run a little on the other side of the region boundary, so the
    // ray may cross other faces until it reaches r, but not after
    bool reached = region_of(start.first) == r;
    // The walk also stops after a face of r whose corners all lie below half of a
    // curvature the ray has already seen (every point of a face it entered before lies at
    // least as high as that face's lowest corner): the scan below finds its answer in that
    // face at the latest, and the rest of the way (rays reach several fillet radii) is
    // saved. The last point of a walk cut short lies in the next face; it is read as a
    // point of the face walked through, as it would be on the whole walk.
    double seen = fixed_height ? ridge : k_at(start);
    bool cut_next = false, cut = false;
    face_descriptor last_walked = start.first;
    auto keep_going = [&](face_descriptor f) {
      if(cut_next) { cut = true; return false; }
      reached = reached || region_of(f) == r;
      if(reached && region_of(f) != r && region_of(f) != none) return false;
      const auto c = walker_.corners(f);
      const double k0 = vertex_k(c[0]), k1 = vertex_k(c[1]), k2 = vertex_k(c[2]);
      cut_next = region_of(f) == r && std::max(k0, std::max(k1, k2)) < 0.5 * seen;
      if(!fixed_height) seen = std::max(seen, std::min(k0, std::min(k1, k2)));
      last_walked = f;
      return true;
    };
    const auto path = walker_.walk(start, dir, max_length, keep_going);
    const auto& pts = path.points;
    double highest = fixed_height ? ridge : pts.empty() ? 0. : k_at(pts[0].location);
    for(std::size_t k = 0; k + 1 < pts.size(); ++k)
    {
      const face_descriptor f = cut && k + 2 == pts.size() ? last_walked : pts[k + 1].location.first;
      if(region_of(f) == r && initial_[get(fim_, f)]) return narrow_blend_tangency(pts[k + 1].length, path, r, k + 1, cut, last_walked);
      const double k0 = k_at(pts[k].location), k1 = k_at(pts[k + 1].location);
      if(!fixed_height) highest = std::max(highest, k0);
      const double flat = 0.5 * highest;
      if(k1 < flat && region_of(f) == r)
      {
        const double u = k0 > k1 ? std::max(0., std::min(1., (k0 - flat) / (k0 - k1))) : 1.;
        return narrow_blend_tangency(pts[k].length + u * (pts[k + 1].length - pts[k].length), path, r, k + 1, cut, last_walked);
      }
    }
    return std::numeric_limits<double>::quiet_NaN();
  }

  // The half height of the blurred curvature step is the tangency line only for a blend
  // wider than the blur: a narrow one (a shallow ridge, 1.5 edges wide) blurs into a bump
  // whose half height lies further out, by up to the blur's radius. On a mesh whose flat
  // faces are flat, the tangency line is where the ray enters the first face as flat as
  // the plane beyond: its normal within `flat_normal_angle_` of that of the face where
  // the walk ended (in the plane). Infinite when the test cannot tell (a noisy mesh, or a
  // blend that turns too little for the noise of the normals), or finds nothing before
  // point `until`.
  template <class Path>
  double narrow_blend_tangency(double by_curvature, const Path& path, std::size_t r, std::size_t until, bool cut, face_descriptor last) const
  {
    if(by_curvature > 2 * mean_edge_) return by_curvature; // wider than the blur
    return std::min(by_curvature, tangency_by_normals(path, r, until, cut, last));
  }
  template <class Path>
  double tangency_by_normals(const Path& path, std::size_t r, std::size_t until, bool cut, face_descriptor last) const
  {
    const double none_found = std::numeric_limits<double>::infinity();
    const auto& pts = path.points;
    if(!(flat_normal_angle_ > 0) || pts.size() < 2) return none_found;
    const Vec3 plane = walker_.face_normal(last), blend = walker_.face_normal(pts[0].location.first);
    const double turned = std::acos(std::max(-1., std::min(1., dot(plane, blend))));
    if(turned < 4 * flat_normal_angle_) return none_found;
    const double cos_flat = std::cos(flat_normal_angle_);
    for(std::size_t k = 1; k <= until && k < pts.size(); ++k)
    {
      // the segment from point k - 1 to k lies in the face of point k (see shoot())
      const face_descriptor f = cut && k + 1 == pts.size() ? last : pts[k].location.first;
      if(region_of(f) == r && dot(walker_.face_normal(f), plane) > cos_flat) return pts[k - 1].length;
    }
    return none_found;
  }

  Face_location shoot_to(const Face_location& start, const Vec3& dir, double length) const
  {
    const auto path = walker_.walk(start, dir, length, [](face_descriptor) { return true; });
    return path.points.back().location;
  }

  Offset_job offset_curve(std::size_t e, std::size_t side) const
  {
    const auto& edge = graph_.edges[e];
    Offset_job job;
    job.edge = e;
    job.side = side;
    job.region = side == 0 ? edge.left_region : edge.right_region;
    job.closed = edge.is_closed();
    const std::size_t r = job.region;
    const Polyline pl = polyline_of(e);
    const double L = pl.length();
    if(pl.p.size() < 2 || !(L > 0) || !(kappa_[e] > 0)) return job;
    const double max_ray = 6. / kappa_[e]; // several fillet radii
    double a = 0, b = L;
    Face_location node_a, node_b;
    const Face_location *section_a = nullptr, *section_b = nullptr; // ends placed at a split corner
    if(!job.closed)
    {
      job.start = offset_node_at(edge.source_node, r, e);
      job.end = offset_node_at(edge.target_node, r, e);
      job.start_split = is_split(edge.source_node, r);
      job.end_split = is_split(edge.target_node, r);
      if((!job.start_split && job.start == none) || (!job.end_split && job.end == none)) return job;
      if(!job.start_split && !job.end_split && job.start == job.end) return job; // coinciding: not offset
      section_a = section_end(edge.source_node, r, e);
      section_b = section_end(edge.target_node, r, e);
      if(!job.start_split || section_a) { node_a = section_a ? *section_a : layout_.offset_nodes[job.start].location; a = pl.closest(point(node_a)); }
      if(!job.end_split || section_b) { node_b = section_b ? *section_b : layout_.offset_nodes[job.end].location; b = pl.closest(point(node_b)); }
      if(!(b > a)) return job;
    }
    const double spacing = std::max(mean_edge_, L / 2000.);
    const std::size_t intervals = std::max<std::size_t>(2, std::size_t(std::lround((b - a) / spacing)));
    const std::size_t samples = job.closed ? intervals : intervals + 1;
    const double dt = (b - a) / double(intervals);
    std::vector<double> d(samples, std::numeric_limits<double>::quiet_NaN());
    std::vector<std::pair<Face_location, Vec3>> starts(samples);
    for(std::size_t k = 0; k < samples; ++k)
    {
      starts[k] = ray_start(pl, a + dt * double(k), side);
      d[k] = shoot(starts[k].first, starts[k].second, r, max_ray, ridge_k(e, pl, a + dt * double(k)));
    }
    // the ends: distance to the offset node (an arc of the fillet's radius), or at a
    // split the first valid value from that end
    auto arc = [&](double chord) { const double rad = 1 / kappa_[e]; return chord < 2 * rad ? 2 * rad * std::asin(chord / (2 * rad)) : chord; };
    // At a split end, a ray near the node may run past the corner of the flat part into
    // the strip of the node's other edge of r (next to a short edge it even passes the
    // offset of that edge): a hit nearer to the other edge's curve than to e's is not e's.
    auto hit_of_other_edge = [&](std::size_t k, std::size_t node) {
      return nearer_to_other_edge(point(shoot_to(starts[k].first, starts[k].second, d[k])), pl, e, node, r);
    };
    std::size_t first = 0, last = samples - 1;
    if(!job.closed)
    {
      if(job.start_split && !section_a) { while(first < samples && (!std::isfinite(d[first]) || hit_of_other_edge(first, edge.source_node))) ++first; }
      else d[0] = arc(distance(pl.at(a).first, point(node_a)));
      if(job.end_split && !section_b) { while(last > first && (!std::isfinite(d[last]) || hit_of_other_edge(last, edge.target_node))) --last; }
      else d[samples - 1] = arc(distance(pl.at(b).first, point(node_b)));
      if(first >= last || !std::isfinite(d[first]) || !std::isfinite(d[last])) return job;
    }
    std::vector<double> dv(d.begin() + long(first), d.begin() + long(last) + 1);
    std::vector<std::pair<Face_location, Vec3>> sv(starts.begin() + long(first), starts.begin() + long(last) + 1);
    job.raw_distance = dv;
    // undefined values: linear between the nearest defined ones (periodically for loops)
    const std::size_t m = dv.size();
    std::vector<std::size_t> defined;
    for(std::size_t k = 0; k < m; ++k) if(std::isfinite(dv[k])) defined.push_back(k);
    if(defined.empty()) return job;
    for(std::size_t k = 0; k < m; ++k)
    {
      if(std::isfinite(dv[k])) continue;
      auto hi = std::upper_bound(defined.begin(), defined.end(), k);
      const bool has_hi = hi != defined.end(), has_lo = hi != defined.begin();
      if(has_lo && has_hi) { const std::size_t i0 = *(hi - 1), i1 = *hi; dv[k] = dv[i0] + (dv[i1] - dv[i0]) * double(k - i0) / double(i1 - i0); }
      else if(job.closed) { const std::size_t i0 = defined.back(), i1 = defined.front(); const double span = double(i1 + m - i0); const double u = double((k + m - i0) % m) / span; dv[k] = dv[i0] + (dv[i1] - dv[i0]) * u; }
      else dv[k] = has_lo ? dv[*(hi - 1)] : dv[*hi];
    }
    // the convolution: support a fraction of the curve's length
    const double length = dt * double(job.closed ? m : m - 1);
    job.distance = convolve_with_hat(dv, 0.5 * support_ * length / dt, job.closed);
    // the offset curve: the rays again, with the smoothed lengths
    for(std::size_t k = 0; k < m; ++k)
    {
      if(!job.closed && k == 0 && (!job.start_split || section_a)) { job.locations.push_back(node_a); continue; }
      if(!job.closed && k + 1 == m && (!job.end_split || section_b)) { job.locations.push_back(node_b); continue; }
      job.locations.push_back(shoot_to(sv[k].first, sv[k].second, job.distance[k]));
    }
    if(!job.closed) keep_in_order_along(pl, job.locations);
    if(job.start_split) job.start_split_location = job.locations.front();
    if(job.end_split) job.end_split_location = job.locations.back();
    job.valid = true;
    return job;
  }

  // Drops the inner points of an open offset curve that do not advance along the feature
  // curve pl: where the curve bends into a node its rays fan out, and on a noisy mesh the
  // hit of the last ray can fall behind the offset node, across the node curve there.
  void keep_in_order_along(const Polyline& pl, std::vector<Face_location>& locations) const
  {
    if(locations.size() < 3) return;
    const double last = pl.closest(point(locations.back()));
    std::vector<Face_location> kept(1, locations.front());
    double at = pl.closest(point(locations.front()));
    for(std::size_t k = 1; k + 1 < locations.size(); ++k)
    {
      const double t = pl.closest(point(locations[k]));
      if(t > at && t < last) { kept.push_back(locations[k]); at = t; }
    }
    kept.push_back(locations.back());
    locations.swap(kept);
  }

  void add_offset_curve(const Offset_job& job)
  {
    if(!job.valid) return; // e.g. its offset nodes coincide: this side is not offset
    typename Layout::Curve c;
    c.type = Layout_curve_type::OFFSET;
    c.edge = job.edge;
    c.side = job.side;
    c.region = job.region;
    c.closed = job.closed;
    c.locations = job.locations;
    c.raw_distance = job.raw_distance;
    c.distance = job.distance;
    if(!job.closed)
    {
      const auto& edge = graph_.edges[job.edge];
      c.start = job.start_split ? new_split_node(edge.source_node, job.region, job.edge, job.start_split_location) : job.start;
      c.end = job.end_split ? new_split_node(edge.target_node, job.region, job.edge, job.end_split_location) : job.end;
    }
    offset_curve_of_[std::make_pair(job.edge, job.side)] = layout_.curves.size();
    layout_.curves.push_back(c);
  }

  std::size_t new_split_node(std::size_t n, std::size_t r, std::size_t e, const Face_location& l)
  {
    typename Layout::Offset_node o;
    o.node = n;
    o.region = r;
    o.edge = e;
    o.location = l;
    split_nodes_[std::make_pair(n, r)].push_back(layout_.offset_nodes.size());
    layout_.offset_nodes.push_back(o);
    return layout_.offset_nodes.size() - 1;
  }

  void add_border_curves()
  {
    for(std::size_t e = 0; e < graph_.edges.size(); ++e)
    {
      const auto& edge = graph_.edges[e];
      if(!edge.is_border()) continue;
      typename Layout::Curve c;
      c.type = Layout_curve_type::BORDER;
      c.edge = e;
      c.region = edge.left_region;
      c.closed = edge.is_closed();
      for(vertex_descriptor v : graph_.edge_vertices(e, tm_)) c.locations.push_back(location_of_vertex_in_region(v, edge.left_region));
      if(c.closed && !c.locations.empty()) c.locations.pop_back();
      layout_.curves.push_back(c);
    }
  }

  // ---- node curves (§4.3) ------------------------------------------------------------
  // A node curve around node n from offset node `from` to `to`, crossing edge e (none if it
  // crosses none); `region`: the face patch it closes off, if any (see Layout::Curve).
  std::size_t add_node_curve(std::size_t n, std::size_t e, std::size_t from, std::size_t to, std::size_t region = none)
  {
    if(from == none || to == none || from == to) return none;
    const Face_location& a = layout_.offset_nodes[from].location;
    const Face_location& b = layout_.offset_nodes[to].location;
    typename Layout::Curve c;
    c.type = Layout_curve_type::NODE;
    c.edge = e;
    c.node = n;
    c.region = region;
    c.start = from;
    c.end = to;
    c.locations = cutter_.cut_either_way(a, b, walker_.face_normal(a.first), walker_.face_normal(b.first));
    if(c.locations.empty()) // the cut did not reach: the geodesic chord, projected
      for(int k = 0; k <= 8; ++k)
        c.locations.push_back(k == 0 ? a : (k == 8 ? b : projection_.project(point(a) + (point(b) - point(a)) * (k / 8.), c.locations.back().first)));
    layout_.curves.push_back(c);
    return layout_.curves.size() - 1;
  }

  // Where the face patch of r ends at node n beside edge e when e is not offset in r: the
  // offset node of (n, r), or at a split the end of the offset curve of r's other edge.
  std::size_t face_patch_end(std::size_t n, std::size_t r, std::size_t e) const
  {
    if(!is_split(n, r)) return offset_node_at(n, r, e);
    auto it = split_nodes_.find(std::make_pair(n, r));
    if(it != split_nodes_.end())
      for(std::size_t o : it->second)
        if(layout_.offset_nodes[o].edge != e) return o;
    return none;
  }

  void add_node_curves()
  {
    for(std::size_t e = 0; e < graph_.edges.size(); ++e)
    {
      const auto& edge = graph_.edges[e];
      if(edge.is_border() || edge.is_closed()) continue;
      const auto offset = [&](std::size_t side) { return offset_curve_of_.find(std::make_pair(e, side)); };
      const bool fillet = offset(0) != offset_curve_of_.end() || offset(1) != offset_curve_of_.end();
      // the ends of the fillet on each side: those of its offset curve, or where the face
      // patch ends if not offset on this side (its offset nodes coincide, or the edge is
      // shorter than the blend: then a curve closes the face patch off between them)
      std::size_t ends[2][2]; // [side][at the target]
      for(std::size_t side = 0; side < 2; ++side)
      {
        const std::size_t r = side == 0 ? edge.left_region : edge.right_region;
        auto it = offset(side);
        if(it != offset_curve_of_.end())
        {
          ends[side][0] = layout_.curves[it->second].start;
          ends[side][1] = layout_.curves[it->second].end;
          continue;
        }
        ends[side][0] = face_patch_end(edge.source_node, r, e);
        ends[side][1] = face_patch_end(edge.target_node, r, e);
        if(edge.source_node != edge.target_node)
          add_node_curve(edge.source_node, fillet ? e : none, ends[side][0], ends[side][1], r);
      }
      if(!fillet) continue;
      // from the left offset node to the right one, at both ends
      add_node_curve(edge.source_node, e, ends[1][0], ends[0][0]);
      add_node_curve(edge.target_node, e, ends[0][1], ends[1][1]);
    }
    // at a split offset node, its two halves joined
    for(const auto& s : split_nodes_)
      if(s.second.size() == 2) add_node_curve(s.first.first, none, s.second[0], s.second[1], s.first.second);
    // at a rounded corner (reflex, or convex with a large arc), the arc between its ends
    for(const Corner_curve& corner : corner_curves_)
    {
      typename Layout::Curve c;
      c.type = Layout_curve_type::NODE;
      c.node = corner.node;
      c.region = layout_.offset_nodes[corner.start].region;
      c.start = corner.start;
      c.end = corner.end;
      c.locations = corner.locations;
      layout_.curves.push_back(c);
    }
  }

  // ---- cells -------------------------------------------------------------------------
  void make_cells()
  {
    layout_.cells.clear();
    layout_.edges_not_offset.clear();
    typedef typename Layout::Cell Cell;
    // face patches
    for(std::size_t r = 0; r < graph_.regions.size(); ++r)
    {
      std::vector<std::size_t> ids;
      for(std::size_t i = 0; i < layout_.curves.size(); ++i)
      {
        const auto& c = layout_.curves[i];
        if(c.region == r) ids.push_back(i); // its offset, border and closing node curves
      }
      // A region bounded by feature edges but with no curve of its own has no flat part
      // the rays reached (a region of a user graph that is all blend): its faces belong to
      // the fillets and node patches around it. A region with no boundary at all (a closed
      // component, a sphere) is one face patch.
      if(ids.empty() && !graph_.regions[r].boundary_cycles.empty()) continue;
      Cell cell;
      cell.type = Cell_type::FACE_PATCH;
      cell.source = r;
      chain_into_cycles(layout_, ids, cell.boundary);
      layout_.cells.push_back(cell);
    }
    // fillets
    for(std::size_t e = 0; e < graph_.edges.size(); ++e)
    {
      if(graph_.edges[e].is_border()) continue;
      std::vector<std::size_t> ids;
      for(std::size_t i = 0; i < layout_.curves.size(); ++i)
      {
        const auto& c = layout_.curves[i];
        if((c.type == Layout_curve_type::OFFSET || c.type == Layout_curve_type::NODE) && c.edge == e) ids.push_back(i);
      }
      bool offset = false;
      for(std::size_t i : ids) offset = offset || layout_.curves[i].type == Layout_curve_type::OFFSET;
      if(!offset) { layout_.edges_not_offset.push_back(e); continue; }
      Cell cell;
      cell.type = Cell_type::FILLET;
      cell.source = e;
      chain_into_cycles(layout_, ids, cell.boundary);
      layout_.cells.push_back(cell);
    }
    // node patches: nodes joined by edges that got no fillet form one patch
    std::vector<std::size_t> group(graph_.nodes.size());
    std::iota(group.begin(), group.end(), std::size_t(0));
    std::function<std::size_t(std::size_t)> find = [&](std::size_t x) { return group[x] == x ? x : group[x] = find(group[x]); };
    for(std::size_t e : layout_.edges_not_offset)
      if(!graph_.edges[e].is_closed()) group[find(graph_.edges[e].source_node)] = find(graph_.edges[e].target_node);
    std::map<std::size_t, std::vector<std::size_t>> curves_of_group;
    for(std::size_t n = 0; n < graph_.nodes.size(); ++n) curves_of_group[find(n)];
    for(std::size_t i = 0; i < layout_.curves.size(); ++i)
    {
      const auto& c = layout_.curves[i];
      const bool between_face_patch_and_fillet = c.region != none && c.edge != none;
      if(c.type == Layout_curve_type::NODE && !between_face_patch_and_fillet) curves_of_group[find(c.node)].push_back(i);
    }
    for(const auto& g : curves_of_group)
    {
      Cell cell;
      cell.type = Cell_type::NODE_PATCH;
      cell.source = g.first;
      chain_into_cycles(layout_, g.second, cell.boundary);
      layout_.cells.push_back(cell);
    }
  }

  const TriangleMesh& tm_;
  VertexPointMap vpm_;
  VertexIndexMap vim_;
  FaceIndexMap fim_;
  const Graph& graph_;
  const std::vector<Curve_in>& feature_curves_;
  double support_, split_angle_;
  const Surface_projection<TriangleMesh, VertexPointMap, GT>& projection_; // closest points, shared with the smoothing
  Straightest_geodesic<TriangleMesh, VertexPointMap, FT> walker_;
  Plane_cut<TriangleMesh, VertexPointMap, FT> cutter_;

  std::vector<float> abs_k_max_;                   // |k_max| by face index
  Lazy_vertex_values<double> vertex_k_;            // see vertex_k()
  std::vector<double> kappa_;
  std::vector<std::size_t> region_;
  std::vector<char> initial_;
  double mean_edge_ = 0;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> offset_node_of_; // (node, region)
  std::set<std::pair<std::size_t, std::size_t>> split_;                      // (node, region)
  std::set<std::size_t> tapered_corner_; // nodes where a tapered fillet makes a face's corner
  std::map<std::tuple<std::size_t, std::size_t, std::size_t>, Vec3> corner_line_direction_; // (node, region, edge): its tangency line at the corner
  std::map<std::tuple<std::size_t, std::size_t, std::size_t>, Face_location> section_end_;   // (node, region, edge), see place_fillet_ends()
  std::vector<char> tiny_;                                                    // per edge, see find_tiny_edges()
  double flat_normal_angle_ = 0; // see measure_flat_normal_angle(); 0: the normals are not used
  struct Corner_curve { std::size_t node = none, start = none, end = none; std::vector<Face_location> locations; };
  std::map<std::tuple<std::size_t, std::size_t, std::size_t>, std::size_t> corner_node_of_; // (node, region, edge)
  std::set<std::pair<std::size_t, std::size_t>> corners_;                    // (node, region) with an arc
  std::vector<Corner_curve> corner_curves_;
  static constexpr double reflex_angle = 200 * M_PI / 180, convex_angle = 150 * M_PI / 180;
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> split_nodes_;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> offset_curve_of_; // (edge, side)
  Layout layout_;
};

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
