// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What every phase of the patch layout (paper §4) reads and none changes: the mesh with
// its maps, the feature graph and its smoothed curves, the curvature of the faces and
// vertices, the regions of the faces, and what follows from them once: the blend
// curvature of every feature edge, the tiny edges, the flatness of the flat faces, and
// the topology of the graph around a node.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_LAYOUT_CONTEXT_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_LAYOUT_CONTEXT_H

#include <CGAL/Surface_mesh_patch_layout/Feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/Patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/internal/feature_polyline.h>
#include <CGAL/Surface_mesh_patch_layout/internal/large_arrays.h>
#include <CGAL/Surface_mesh_patch_layout/internal/lazy_vertex_values.h>
#include <CGAL/Surface_mesh_patch_layout/internal/plane_cut.h>
#include <CGAL/Surface_mesh_patch_layout/internal/straightest_geodesic.h>
#include <CGAL/Surface_mesh_patch_layout/internal/surface_projection.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>
#include <CGAL/Surface_mesh_patch_layout/smooth_feature_curves.h>

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

template <class TriangleMesh, class VertexPointMap, class VertexIndexMap, class FaceIndexMap, class GT, class FT>
class Layout_context
{
public:
  typedef TriangleMesh Triangle_mesh;
  typedef Patch_layout<TriangleMesh, FT> Layout;
  typedef typename Layout::Face_location Face_location;
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;
  typedef Feature_graph<TriangleMesh> Graph;
  typedef Feature_curve<TriangleMesh, FT> Curve_in;
  typedef Feature_polyline<face_descriptor> Polyline;
  typedef Surface_projection<TriangleMesh, VertexPointMap, GT> Projection;
  static constexpr std::size_t none = Layout::none;

  // Edges between two nodes shorter than this many mean edge lengths are tiny (see is_tiny()).
  static constexpr double tiny_edge_length = 2;
  // Degrees: the median angle between adjacent flat faces of a clean mesh is below the
  // first; there a face within the second of the plane's normal is flat.
  static constexpr double clean_normal_noise = 0.1;
  static constexpr double flat_normal_tolerance = 0.5;

  Layout_context(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim, FaceIndexMap fim, const Graph& graph,
                 const std::vector<Curve_in>& feature_curves, const std::vector<Face_k>& face_curvature,
                 const Projection& projection)
    : tm_(tm), vpm_(vpm), vim_(vim), fim_(fim), graph_(graph), feature_curves_(feature_curves), projection_(projection),
      walker_(tm, vpm), cutter_(tm, vpm), vertex_k_(num_vertices(tm))
  {
    assign_large(abs_k_max_, face_curvature.size());
    for(std::size_t i = 0; i < face_curvature.size(); ++i) abs_k_max_[i] = std::abs(face_curvature[i].k_max);
    assign_large(initial_, num_faces(tm_), char(0));
    for(const auto& r : graph_.regions)
      for(face_descriptor f : r.initial_faces) initial_[get(fim_, f)] = 1;
    // the regions of the faces: the graph's own labels, or recovered from the graph when
    // it was assembled without them
    if(graph_.face_regions.size() == num_faces(tm_)) region_ = &graph_.face_regions;
    else
    {
      recovered_region_ = recover_regions();
      region_ = &recovered_region_;
    }
    mean_edge_ = 0;
    for(auto e : edges(tm)) mean_edge_ += distance(point(source(halfedge(e, tm), tm)), point(target(halfedge(e, tm), tm)));
    mean_edge_ /= double((std::max<std::size_t>)(1, num_edges(tm)));
    flat_normal_angle_ = measure_flat_normal_angle();
    kappa_ = blend_curvatures();
    tiny_ = find_tiny_edges();
  }

  // ---- the mesh -----------------------------------------------------------------------
  const TriangleMesh& mesh() const { return tm_; }
  const Graph& graph() const { return graph_; }
  const Straightest_geodesic<TriangleMesh, VertexPointMap, FT>& walker() const { return walker_; }
  const Plane_cut<TriangleMesh, VertexPointMap, FT>& cutter() const { return cutter_; }
  const Projection& projection() const { return projection_; }
  std::size_t face_index(face_descriptor f) const { return get(fim_, f); }
  std::size_t vertex_index(vertex_descriptor v) const { return get(vim_, v); }
  double mean_edge() const { return mean_edge_; }

  Vec3 point(vertex_descriptor v) const { return Vec3::from(get(vpm_, v)); }
  Vec3 point(const Face_location& l) const { return walker_.point(l); }
  Vec3 face_normal(face_descriptor f) const { return walker_.face_normal(f); }
  double face_area(face_descriptor f) const
  {
    const halfedge_descriptor h = halfedge(f, tm_);
    return 0.5 * norm(cross(point(target(h, tm_)) - point(source(h, tm_)), point(target(next(h, tm_), tm_)) - point(source(h, tm_))));
  }
  Face_location project(const Vec3& p, face_descriptor near) const { return projection_.project(p, near); }

  // ---- curvature ----------------------------------------------------------------------
  // |k_max| at vertex v: the area-weighted mean over its faces (computed when first read:
  // the rays and searches read it only near the curves)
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
  // |k_max| interpolated inside a face
  double k_at(const Face_location& l) const
  {
    const auto c = walker_.corners(l.first);
    double k = 0;
    for(int i = 0; i < 3; ++i) k += CGAL::to_double(l.second[i]) * vertex_k(c[i]);
    return k;
  }
  // the blend curvature of edge e: the median |k_max| along its feature curve
  double kappa(std::size_t e) const { return kappa_[e]; }
  // How flat the flat faces are (see measure_flat_normal_angle()); 0 on a noisy mesh,
  // where the normals cannot mark a tangency line.
  double flat_normal_angle() const { return flat_normal_angle_; }

  // ---- the regions --------------------------------------------------------------------
  std::size_t region_of(face_descriptor f) const { return (*region_)[get(fim_, f)]; }
  bool is_initial(face_descriptor f) const { return initial_[get(fim_, f)] != 0; }

  // vertex v as a location in a face of region r (any face of v if none is in r)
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

  // ---- the feature edges --------------------------------------------------------------
  const Curve_in& feature_curve(std::size_t e) const { return feature_curves_[e]; }
  // The smoothed curve of edge e as a 3D polyline with its arc length.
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
  // Edges between two nodes shorter than `tiny_edge_length` edges: where four faces meet
  // at one vertex of the B-rep, the regions grown on the mesh rarely meet at one vertex,
  // and the node becomes two nodes and such an edge. Its direction is noise: it takes no
  // part in a split, and the offset nodes of its two nodes are one in each region, so
  // that the two nodes get one node patch.
  bool is_tiny(std::size_t e) const { return tiny_[e] != 0; }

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
  // Border node n and the nodes inside the mesh a tiny edge away from it: where fillets end
  // on the border side by side, the graph can put their meeting a tiny edge away from the
  // border, which the regions beside the border reach on both sides of it.
  std::vector<std::size_t> border_end_nodes(std::size_t n) const
  {
    std::vector<std::size_t> out(1, n);
    for(std::size_t e : graph_.nodes[n].edges)
    {
      const auto& edge = graph_.edges[e];
      if(edge.is_border() || edge.is_closed() || !is_tiny(e)) continue;
      const std::size_t m = edge.source_node == n ? edge.target_node : edge.source_node;
      if(m != n && !graph_.nodes[m].on_border && std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
    }
    return out;
  }
  // The edges along which fillets end on the mesh border (on a mesh cut along its creases:
  // on a crease) at border node n: the edges of the nodes of border_end_nodes(n) but the
  // border edges and the tiny edges between them, when none of them is closed or a loop
  // (or another tiny edge), and when each region along the border at n is beside exactly
  // one of them; empty if n is not such a node. One fillet ends there between the border's
  // two sides; two or more end side by side, as where a crease runs into the meeting of two
  // fillets, each pair of them beside a region between.
  std::vector<std::size_t> fillets_ending_on_border(std::size_t n) const
  {
    std::vector<std::size_t> found;
    if(!graph_.nodes[n].on_border) return found;
    const std::vector<std::size_t> group = border_end_nodes(n);
    for(std::size_t m : group)
      for(std::size_t e : graph_.nodes[m].edges)
      {
        const auto& edge = graph_.edges[e];
        if(edge.is_border()) continue;
        if(edge.is_closed() || edge.source_node == edge.target_node) return {};
        const std::size_t other = edge.source_node == m ? edge.target_node : edge.source_node;
        const bool inside_group = std::find(group.begin(), group.end(), other) != group.end();
        if(inside_group && group.size() > 1) continue; // a tiny edge between them
        if(is_tiny(e) && m != n) return {};
        if(std::find(found.begin(), found.end(), e) == found.end()) found.push_back(e);
      }
    // each region along the border there is the outer side of exactly one of them (a region
    // on both sides of the border would be the outer side of two: no such end)
    for(std::size_t r : graph_.nodes[n].regions)
    {
      if(border_edge_at(n, r) == none) continue;
      std::size_t beside = 0;
      for(std::size_t e : found) beside += graph_.edges[e].left_region == r || graph_.edges[e].right_region == r;
      if(beside != 1) return {};
    }
    return found;
  }
  // Where fillets end on the border at border node n: the one among them that has region r
  // on a side (none if not exactly one).
  std::size_t fillet_beside_border(std::size_t n, std::size_t r) const
  {
    std::size_t found = none;
    for(std::size_t e : fillets_ending_on_border(n))
      if(graph_.edges[e].left_region == r || graph_.edges[e].right_region == r)
      {
        if(found != none) return none;
        found = e;
      }
    return found;
  }
  // Whether region r lies between two fillets that end side by side on the border at node
  // n (no border edge of r there): they meet along a seam from the border to r's corner,
  // which is one point, neither split nor rounded (see node_curves.h).
  bool between_fillets_ending_on_border(std::size_t n, std::size_t r) const
  {
    return border_edge_at(n, r) == none && !fillets_ending_on_border(n).empty();
  }
  // the border edge of region r that ends at node n (none if there is none)
  std::size_t border_edge_at(std::size_t n, std::size_t r) const
  {
    for(std::size_t e : graph_.nodes[n].edges)
      if(graph_.edges[e].is_border() && graph_.edges[e].left_region == r && !graph_.edges[e].is_closed()) return e;
    return none;
  }
  // the edge of region r at node n other than e; none if there is not exactly one
  std::size_t other_edge(std::size_t n, std::size_t r, std::size_t e) const
  {
    std::size_t found = none;
    for(const auto& b : bounding_edges(n, r))
      if(b.first != e) { if(found != none) return none; found = b.first; }
    return found;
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
  // The direction in which edge e leaves node n: its feature curve's tangent where it
  // runs in its fillet, two fillet radii from the node (or at its middle if shorter; or
  // its chord, see below). Right at the node the three curves of a corner always meet
  // like a Y, at 120 degrees, whatever the angle between the fillets.
  Vec3 tangent_at_node(std::size_t e, std::size_t n) const
  {
    const Polyline pl = polyline_of(e);
    if(pl.p.size() < 2 || !(pl.length() > 0)) return Vec3();
    const bool at_start = graph_.edges[e].source_node == n;
    const double away = (std::min)(0.5 * pl.length(), kappa_[e] > 0 ? 2 / kappa_[e] : 0.5 * pl.length());
    Vec3 t = pl.at(at_start ? away : pl.length() - away).second;
    // An edge shorter than six radii runs in the node blends at its ends for much of its
    // length, and its curve can hook there: its chord, from node to node, where the two
    // differ by more than 45 degrees.
    if(!(kappa_[e] > 0) || 6 / kappa_[e] >= pl.length())
    {
      const Vec3 chord = normalized(pl.p.back() - pl.p.front());
      if(squared_norm(chord) > 0 && dot(chord, t) < std::cos(M_PI / 4)) t = chord; // both from source to target
    }
    return at_start ? t : -t;
  }
  // Arc length along edge e from its end at node n to the point of its curve closest to x.
  double distance_along_from(std::size_t e, std::size_t n, const Vec3& x) const
  {
    const Polyline pl = polyline_of(e);
    const double t = pl.closest(x);
    return graph_.edges[e].source_node == n ? t : pl.length() - t;
  }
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
  // the radius of edge e's fillet at its cross-section through point q
  double radius_near(std::size_t e, const Vec3& q) const
  {
    const Polyline pl = polyline_of(e);
    return pl.p.size() < 2 ? 0. : radius_along(e, pl.index_at(pl.closest(q)));
  }

private:
  // The region of every face, from the graph: the connected components of the mesh cut
  // along the graph's edges, each the region of the faces beside its edges or of its
  // initial faces.
  std::vector<std::size_t> recover_regions() const
  {
    std::vector<char> on_edge(num_edges(tm_), 0);
    const auto eim = CGAL::get_initialized_edge_index_map(tm_);
    for(const auto& e : graph_.edges)
      for(halfedge_descriptor h : e.halfedges) on_edge[get(eim, edge(h, tm_))] = 1;
    std::vector<std::size_t> component(num_faces(tm_));
    const std::size_t count = CGAL::Polygon_mesh_processing::connected_components(
      tm_, boost::make_iterator_property_map(component.begin(), fim_),
      CGAL::parameters::edge_is_constrained_map(boost::make_iterator_property_map(on_edge.begin(), eim)).face_index_map(fim_));
    std::vector<std::size_t> region_of_component(count, none);
    auto name = [&](face_descriptor f, std::size_t r) {
      if(f == Graph_traits::null_face() || r == none) return;
      std::size_t& c = region_of_component[component[get(fim_, f)]];
      if(c == none) c = r;
    };
    for(const auto& e : graph_.edges)
      for(halfedge_descriptor h : e.halfedges)
      {
        name(face(h, tm_), e.left_region);
        name(face(opposite(h, tm_), tm_), e.right_region);
      }
    for(std::size_t r = 0; r < graph_.regions.size(); ++r)
      for(face_descriptor f : graph_.regions[r].initial_faces) name(f, r);
    std::vector<std::size_t> region(num_faces(tm_));
    for(face_descriptor f : faces(tm_)) region[get(fim_, f)] = region_of_component[component[get(fim_, f)]];
    return region;
  }

  // How flat the flat faces are: the median angle between the normals of two adjacent
  // initial faces of one region. Zero on a clean CAD mesh, whose planes are exactly
  // planar; a tenth of a degree or more on a noisy one, where the normals cannot mark the
  // tangency line. Returns the tolerance within which a face counts as flat by its
  // normal, 0 when the normals are not to be used.
  double measure_flat_normal_angle() const
  {
    std::vector<double> angles;
    // a sample of some ten thousand faces tells the median
    const std::size_t stride = (std::max<std::size_t>)(1, num_faces(tm_) / 10000);
    std::size_t k = 0;
    for(face_descriptor f : faces(tm_))
    {
      if(k++ % stride != 0 || !initial_[get(fim_, f)]) continue;
      const Vec3 nf = walker_.face_normal(f);
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm_), tm_))
      {
        const face_descriptor g = face(opposite(h, tm_), tm_);
        if(g == Graph_traits::null_face() || !(get(fim_, g) < get(fim_, f)) || !initial_[get(fim_, g)] || region_of(g) != region_of(f)) continue;
        angles.push_back(std::acos((std::max)(-1., (std::min)(1., dot(nf, walker_.face_normal(g))))));
      }
    }
    if(angles.empty()) return 0;
    std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
    const double median = angles[angles.size() / 2];
    return median < clean_normal_noise * M_PI / 180 ? flat_normal_tolerance * M_PI / 180 : 0.;
  }

  std::vector<double> blend_curvatures() const
  {
    std::vector<double> kappa(graph_.edges.size(), 0.);
    for(std::size_t e = 0; e < graph_.edges.size(); ++e)
    {
      std::vector<double> k;
      for(const auto& l : feature_curves_[e].locations) k.push_back(k_at(l));
      if(k.empty()) continue;
      std::nth_element(k.begin(), k.begin() + k.size() / 2, k.end());
      kappa[e] = k[k.size() / 2];
    }
    return kappa;
  }

  std::vector<char> find_tiny_edges() const
  {
    std::vector<char> tiny(graph_.edges.size(), 0);
    for(std::size_t e = 0; e < graph_.edges.size(); ++e)
    {
      const auto& edge = graph_.edges[e];
      if(edge.is_border() || edge.is_closed() || edge.source_node == edge.target_node) continue;
      tiny[e] = polyline_of(e).length() < tiny_edge_length * mean_edge_;
    }
    return tiny;
  }

  const TriangleMesh& tm_;
  VertexPointMap vpm_;
  VertexIndexMap vim_;
  FaceIndexMap fim_;
  const Graph& graph_;
  const std::vector<Curve_in>& feature_curves_;
  const Projection& projection_; // closest points, shared with the smoothing
  Straightest_geodesic<TriangleMesh, VertexPointMap, FT> walker_;
  Plane_cut<TriangleMesh, VertexPointMap, FT> cutter_;
  std::vector<float> abs_k_max_;        // |k_max| by face index
  Lazy_vertex_values<double> vertex_k_; // see vertex_k()
  const std::vector<std::size_t>* region_ = nullptr; // by face index
  std::vector<std::size_t> recovered_region_;         // when the graph has no labels
  std::vector<char> initial_;
  double mean_edge_ = 0;
  double flat_normal_angle_ = 0;
  std::vector<double> kappa_;
  std::vector<char> tiny_;
};

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
