// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 7 of the pipeline: the layout curves inserted into the mesh, so that every cell of
// the patch layout becomes an exact set of faces.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_SPLIT_ALONG_PATCH_LAYOUT_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_SPLIT_ALONG_PATCH_LAYOUT_H

#include <CGAL/Surface_mesh_patch_layout/Patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/Feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/internal/face_geometry.h>
#include <CGAL/Surface_mesh_patch_layout/internal/plane_cut.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>
#include <CGAL/Surface_mesh_patch_layout/label_faces.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Inserts every curve of `layout` into `tm`, so that every cell becomes an exact set of
faces, and labels the faces.

Each curve is followed across the faces of the mesh; where it crosses an edge, the edge
is split there (a crossing closer than `snapping_tolerance` times the edge length to a vertex of the
edge, or to another crossing on it, uses that vertex or that crossing instead, so that no
sliver triangles appear); the face between two consecutive crossings is split between
them, and the pieces are triangulated. A curve vertex inside a face is replaced by the
straight piece between the crossings around it (its curve is smooth at the scale of a
face), except an end of a curve inside a face (an offset node made by a split), which
moves to the nearest vertex of its face. New vertices lie on the edges of the input, so
the cut mesh covers exactly the input surface.

Faces are then labelled by flooding from the inserted curves, whose two sides are known
cells (an offset curve separates its face patch from its fillet, a node curve its fillet
or face patch from its node patch); the faces of a mesh component that no curve crosses
take the face patch of the region of their initial faces. A face patch lies inside its
region: faces of a region that the flood gave to the face patch of another (through a
gap between curves that should meet) go back to their region's face patch where they
touch it. Last, the smaller pieces of a cell that the cut left in several (slivers where
curves meet at a sharp angle) join the neighbouring cell they share most edges with.

\tparam TriangleMesh a model of `MutableFaceGraph` and `FaceListGraph`
\tparam FacePatchMap, FaceTypeMap, FaceSourceMap models of `WritablePropertyMap` from faces
        to `std::size_t` (cell index), `Cell_type` and `std::size_t` (index of the input
        face); they must accept the faces this function creates (as the property maps of
        `CGAL::Surface_mesh` do)

\param tm the triangle mesh the layout was computed on; it is modified
\param graph its feature graph
\param layout its patch layout
\param face_patch receives the cell of every face of the cut mesh
\param face_type receives the type of that cell
\param source_face receives, for every face of the cut mesh, the index (in face order of
       the input) of the input face it lies in
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{snapping_tolerance}
    \cgalParamDescription{a crossing of a curve with an edge closer than this fraction of the
      edge's length to one of its vertices, or to another crossing on the edge, is moved there}
    \cgalParamType{`double`, in [0, 0.5)}
    \cgalParamDefault{0.1}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{the points of the vertices; the new vertices get theirs through it}
    \cgalParamType{a model of `ReadWritePropertyMap` from vertices to the mesh's point type}
    \cgalParamDefault{`get(CGAL::vertex_point, tm)`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns the number of curve pieces that could not be inserted (0 on a valid layout)
\throws Invalid_input for `snapping_tolerance` outside [0, 0.5)
*/
template <class TriangleMesh, class FT, class FacePatchMap, class FaceTypeMap, class FaceSourceMap,
          class NamedParameters = parameters::Default_named_parameters>
std::size_t split_along_patch_layout(TriangleMesh& tm, const Feature_graph<TriangleMesh>& graph,
                                     const Patch_layout<TriangleMesh, FT>& layout, FacePatchMap face_patch,
                                     FaceTypeMap face_type, FaceSourceMap source_face,
                                     const NamedParameters& np = parameters::default_values())
{
  using namespace internal;
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  typedef Patch_layout<TriangleMesh, FT> Layout;
  typedef typename Layout::Face_location Face_location;
  const std::size_t none = Layout::none;

  auto vpm = parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                         get_property_map(CGAL::vertex_point, tm));
  const double snap = parameters::choose_parameter(parameters::get_parameter(np, internal_np::snapping_tolerance), 0.1);
  if(!(snap >= 0 && snap < 0.5))
    throw Invalid_input("split_along_patch_layout: snapping_tolerance must be in [0, 0.5), not " + std::to_string(snap));
  typedef typename boost::property_traits<decltype(vpm)>::value_type Point;
  auto P = [&](vertex_descriptor v) { return Vec3::from(get(vpm, v)); };

  // ---- before any change: input face indices, the sides of the curves, and every
  // curve as a chain of vertex and edge crossings
  // the index of every input face, in face order; it becomes the source of the faces cut from it
  // (32 bits: the input checks bound the number of faces)
  auto origin_map = get(CGAL::dynamic_face_property_t<std::uint32_t>(), tm);
  {
    std::uint32_t i = 0;
    for(face_descriptor f : faces(tm)) put(origin_map, f, i++);
  }
  const std::vector<std::pair<std::size_t, std::size_t>> sides = curve_sides(tm, graph, layout, parameters::vertex_point_map(vpm));

  // a crossing: a vertex, or a point on an edge (halfedge h, at parameter t from source(h));
  // the points on edges become new vertices, the `slot`-th of them
  struct Crossing
  {
    vertex_descriptor vertex = GT::null_vertex();
    halfedge_descriptor h = GT::null_halfedge();
    double t = 0;
    std::size_t slot = 0;
  };
  const Face_geometry<TriangleMesh, decltype(vpm)> geometry(tm, vpm);
  auto corners = [&](face_descriptor f) { return geometry.corners(f); };

  // the crossing of a location; `end` allows a point inside the face (moved to its nearest corner)
  auto crossing_of = [&](const Face_location& l, bool end, bool& inside) {
    const auto c = corners(l.first);
    double w[3];
    int zeros = 0;
    for(int k = 0; k < 3; ++k) { w[k] = CGAL::to_double(l.second[k]); if(w[k] <= 1e-12) ++zeros; }
    Crossing x;
    inside = false;
    if(zeros >= 2 || (zeros == 0 && end))
    {
      int best = 0;
      for(int k = 1; k < 3; ++k) if(w[k] > w[best]) best = k;
      x.vertex = c[best];
      return x;
    }
    if(zeros == 0) { inside = true; return x; }
    int z = 0;
    while(w[z] > 1e-12) ++z;
    // the edge opposite corner z: from corner z+1 to corner z+2
    const vertex_descriptor a = c[(z + 1) % 3], b = c[(z + 2) % 3];
    halfedge_descriptor h = halfedge(l.first, tm);
    while(!(source(h, tm) == a && target(h, tm) == b)) h = next(h, tm);
    x.h = h;
    x.t = w[(z + 2) % 3] / (w[(z + 1) % 3] + w[(z + 2) % 3]);
    return x;
  };

  const Plane_cut<TriangleMesh, decltype(vpm), FT> cutter(tm, vpm);
  std::vector<std::vector<Crossing>> chains(layout.curves.size());
  std::size_t failures = 0;
  for(std::size_t ci = 0; ci < layout.curves.size(); ++ci)
  {
    const auto& c = layout.curves[ci];
    const std::vector<Face_location> dense = curve_with_crossings(c.locations, c.closed, geometry, cutter, failures);
    for(std::size_t k = 0; k < dense.size(); ++k)
    {
      const bool end = !c.closed && (k == 0 || k + 1 == dense.size());
      bool inside = false;
      const Crossing x = crossing_of(dense[k], end, inside);
      if(!inside) chains[ci].push_back(x);
    }
    if(c.closed && chains[ci].size() > 1) chains[ci].push_back(chains[ci].front());
  }

  // ---- crossings per edge, snapped to vertices and to each other: every point on an
  // edge, sorted by edge and parameter, the close ones merged. A point is seen from the
  // smaller of its edge's two halfedges, the same for the crossings of every curve
  // whichever face each came from (not halfedge(edge(h)): a Surface_mesh edge made from
  // h gives h back).
  auto canonical = [&](const Crossing& x, double& t) {
    const halfedge_descriptor o = opposite(x.h, tm);
    const bool flip = o < x.h;
    t = flip ? 1 - x.t : x.t;
    return flip ? o : x.h;
  };
  typedef std::pair<halfedge_descriptor, double> Edge_point;
  std::vector<Edge_point> along;
  for(auto& chain : chains)
    for(Crossing& x : chain)
    {
      if(x.h == GT::null_halfedge()) continue;
      if(x.t < snap) { x.vertex = source(x.h, tm); x.h = GT::null_halfedge(); continue; }
      if(x.t > 1 - snap) { x.vertex = target(x.h, tm); x.h = GT::null_halfedge(); continue; }
      double t;
      const halfedge_descriptor e = canonical(x, t);
      along.emplace_back(e, t);
    }
  std::sort(along.begin(), along.end());
  {
    std::size_t kept = 0;
    for(std::size_t k = 0; k < along.size(); ++k)
      if(kept == 0 || along[kept - 1].first != along[k].first || along[k].second - along[kept - 1].second > snap)
        along[kept++] = along[k];
    along.resize(kept);
    along.shrink_to_fit();
  }
  // the slot of every crossing on an edge: the nearest kept point of its edge
  for(auto& chain : chains)
    for(Crossing& x : chain)
    {
      if(x.h == GT::null_halfedge()) continue;
      double t;
      const halfedge_descriptor e = canonical(x, t);
      const auto above = std::lower_bound(along.begin(), along.end(), Edge_point(e, t));
      std::size_t best = std::size_t(-1);
      double d = 2;
      if(above != along.end() && above->first == e) { best = std::size_t(above - along.begin()); d = above->second - t; }
      if(above != along.begin() && std::prev(above)->first == e && t - std::prev(above)->second < d)
        best = std::size_t(std::prev(above) - along.begin());
      x.slot = best;
    }
  const std::size_t new_vertices = along.size();
  // Room for everything the cut adds, reserved at once: a mesh grows its arrays by
  // doubling, and its first insertion would otherwise double the memory of the mesh.
  // Each new vertex on an edge adds at most three edges and two triangles once its faces
  // are triangulated again (Euler's formula: fewer on the border).
  reserve(tm, static_cast<typename GT::vertices_size_type>(num_vertices(tm) + new_vertices),
          static_cast<typename GT::edges_size_type>(num_edges(tm) + 3 * new_vertices),
          static_cast<typename GT::faces_size_type>(num_faces(tm) + 2 * new_vertices));
  std::vector<vertex_descriptor> inserted(new_vertices);
  for(std::size_t first = 0; first < along.size();)
  {
    std::size_t last = first;
    while(last < along.size() && along[last].first == along[first].first) ++last;
    // split from the far end: each split leaves the part next to the source to split again
    halfedge_descriptor h = along[first].first;
    const Vec3 a = P(source(h, tm)), b = P(target(h, tm));
    for(std::size_t k = last; k-- > first;)
    {
      const halfedge_descriptor hn = CGAL::Euler::split_edge(h, tm);
      const Vec3 q = a * (1 - along[k].second) + b * along[k].second;
      put(vpm, target(hn, tm), Point(q.x, q.y, q.z));
      inserted[k] = target(hn, tm);
      h = hn;
    }
    first = last;
  }
  std::vector<Edge_point>().swap(along);
  auto vertex_of = [&](const Crossing& x) {
    if(x.h == GT::null_halfedge()) return x.vertex;
    return x.slot < inserted.size() ? inserted[x.slot] : GT::null_vertex();
  };

  // the shortest path of mesh edges from a to b (as halfedges from a towards b), searched
  // near a only; empty if b is not close
  auto edge_path = [&](vertex_descriptor a, vertex_descriptor b) {
    std::map<vertex_descriptor, double> dist;
    std::map<vertex_descriptor, halfedge_descriptor> via;
    typedef std::pair<double, vertex_descriptor> Entry;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> q;
    dist[a] = 0;
    q.emplace(0., a);
    std::size_t settled = 0;
    std::vector<halfedge_descriptor> path;
    while(!q.empty() && settled < 200)
    {
      const Entry top = q.top();
      q.pop();
      if(top.first > dist[top.second]) continue;
      ++settled;
      if(top.second == b)
      {
        for(vertex_descriptor v = b; v != a; v = source(via[v], tm)) path.push_back(via[v]);
        std::reverse(path.begin(), path.end());
        return path;
      }
      for(halfedge_descriptor h : halfedges_around_source(top.second, tm))
      {
        const vertex_descriptor w = target(h, tm);
        const double d = top.first + distance(P(top.second), P(w));
        auto it = dist.find(w);
        if(it == dist.end() || d < it->second) { dist[w] = d; via[w] = h; q.emplace(d, w); }
      }
    }
    return path;
  };

  // ---- the source of every face, kept through the splits
  struct Origin
  {
    decltype(origin_map) map;
    std::size_t operator[](face_descriptor f) const { return get(map, f); }
    void set(face_descriptor f, std::size_t i) { put(map, f, i); }
  } origin{origin_map};

  // ---- connect consecutive crossings: along an edge, or by splitting their face
  std::vector<std::pair<halfedge_descriptor, std::size_t>> curve_halfedge; // halfedges along the curves, with their curve
  for(std::size_t ci = 0; ci < chains.size(); ++ci)
  {
    std::vector<vertex_descriptor> vs;
    for(const Crossing& x : chains[ci])
    {
      const vertex_descriptor v = vertex_of(x);
      if(v != GT::null_vertex() && (vs.empty() || vs.back() != v)) vs.push_back(v);
    }
    for(std::size_t k = 0; k + 1 < vs.size(); ++k)
    {
      const vertex_descriptor a = vs[k], b = vs[k + 1];
      halfedge_descriptor found = GT::null_halfedge();
      for(halfedge_descriptor h : halfedges_around_target(halfedge(b, tm), tm))
        if(source(h, tm) == a) { found = h; break; }
      if(found == GT::null_halfedge())
      {
        // a face around a that has b on its boundary
        halfedge_descriptor ha = GT::null_halfedge(), hb = GT::null_halfedge();
        for(halfedge_descriptor h : halfedges_around_target(halfedge(a, tm), tm))
        {
          if(face(h, tm) == GT::null_face()) continue;
          for(halfedge_descriptor g : halfedges_around_face(h, tm))
            if(target(g, tm) == b) { ha = h; hb = g; break; }
          if(ha != GT::null_halfedge()) break;
        }
        if(ha == GT::null_halfedge())
        {
          // no face holds both (a snap moved one of them): follow the shortest path of
          // existing edges between them, so that the cells still close
          const std::vector<halfedge_descriptor> path = edge_path(a, b);
          if(path.empty()) { ++failures; continue; }
          for(halfedge_descriptor h : path) curve_halfedge.emplace_back(h, ci);
          continue;
        }
        const face_descriptor f = face(ha, tm);
        const std::size_t src = origin[f];
        const halfedge_descriptor nh = CGAL::Euler::split_face(ha, hb, tm); // from a to b
        origin.set(face(nh, tm), src);
        origin.set(face(opposite(nh, tm), tm), src);
        found = nh;
        if(source(found, tm) != a) found = opposite(found, tm);
      }
      curve_halfedge.emplace_back(found, ci);
    }
  }

  // ---- triangulate the split faces, keeping their sources. Their corners lie on the
  // boundary of their input triangle, in order, so they are convex (up to straight
  // angles): ears are cut, the best-shaped first, each by one Euler split; no
  // constrained triangulation (which loops on the self-touching outlines that snapping
  // can make).
  std::vector<face_descriptor> polygons;
  for(face_descriptor f : faces(tm))
    if(halfedges_around_face(halfedge(f, tm), tm).size() > 3) polygons.push_back(f);
  for(face_descriptor f : polygons)
  {
    const std::size_t src = origin[f];
    Vec3 normal; // Newell's normal of the outline
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
      normal += cross(P(source(h, tm)), P(target(h, tm)));
    normal = normalized(normal);
    face_descriptor current = f;
    while(halfedges_around_face(halfedge(current, tm), tm).size() > 3)
    {
      // the ear at the target of h: from source(h) over target(h) to target(next(h))
      halfedge_descriptor best = GT::null_halfedge();
      double best_quality = -std::numeric_limits<double>::infinity();
      for(halfedge_descriptor h : halfedges_around_face(halfedge(current, tm), tm))
      {
        const Vec3 a = P(source(h, tm)), b = P(target(h, tm)), c = P(target(next(h, tm), tm));
        const double twice_area = dot(cross(b - a, c - b), normal); // > 0: a convex corner
        const double longest = std::max({squared_distance(a, b), squared_distance(b, c), squared_distance(c, a)});
        const double quality = longest > 0 ? twice_area / longest : -1; // ~ the smallest angle
        if(quality > best_quality) { best_quality = quality; best = h; }
      }
      // cut the triangle (source(best), target(best), target(next(best))) off the face
      const halfedge_descriptor from = prev(best, tm), to = next(best, tm);
      const halfedge_descriptor nh = CGAL::Euler::split_face(from, to, tm);
      origin.set(face(nh, tm), src);
      origin.set(face(opposite(nh, tm), tm), src);
      current = halfedges_around_face(halfedge(face(nh, tm), tm), tm).size() > 3 ? face(nh, tm) : face(opposite(nh, tm), tm);
    }
  }

  // ---- labels: flood from the curves' sides, the rest from the input labels
  const std::uint32_t unlabelled = std::numeric_limits<std::uint32_t>::max();
  auto label_map = get(CGAL::dynamic_face_property_t<std::uint32_t>(), tm);
  for(face_descriptor f : faces(tm)) put(label_map, f, unlabelled);
  std::deque<face_descriptor> queue;
  auto seed = [&](face_descriptor f, std::size_t cell) {
    if(f == GT::null_face() || cell == none || get(label_map, f) != unlabelled) return;
    put(label_map, f, std::uint32_t(cell));
    queue.push_back(f);
  };
  auto constrained = get(CGAL::dynamic_edge_property_t<bool>(), tm);
  for(edge_descriptor e : edges(tm)) put(constrained, e, false);
  for(const auto& hc : curve_halfedge) put(constrained, edge(hc.first, tm), true);
  for(const auto& hc : curve_halfedge)
  {
    seed(face(hc.first, tm), sides[hc.second].first);
    seed(face(opposite(hc.first, tm), tm), sides[hc.second].second);
  }
  while(!queue.empty())
  {
    const face_descriptor f = queue.front();
    queue.pop_front();
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
      if(!get(constrained, edge(h, tm))) seed(face(opposite(h, tm), tm), get(label_map, f));
  }
  // faces of a mesh component that no curve crosses
  label_unreached_faces(tm, graph, layout, label_map, origin_map);
  return_faces_to_their_face_patch(tm, graph, layout, label_map, origin_map);
  struct Label_ref
  {
    decltype(label_map)* map;
    struct Ref
    {
      decltype(label_map)* map; face_descriptor f;
      operator std::size_t() const { return get(*map, f); }
      Ref& operator=(std::size_t v) { put(*map, f, std::uint32_t(v)); return *this; }
    };
    Ref operator()(face_descriptor f) const { return Ref{map, f}; }
  } label_of{&label_map};
  keep_cells_connected(tm, label_of);
  for(face_descriptor f : faces(tm))
  {
    const std::size_t src = origin[f];
    const std::size_t cell = get(label_map, f);
    put(face_patch, f, cell);
    put(face_type, f, layout.cells[cell].type);
    put(source_face, f, src);
  }
  return failures;
}

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
