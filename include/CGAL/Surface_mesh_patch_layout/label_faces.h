// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 7 of the pipeline, for users who must keep their mesh: every face of the input
// takes the cell of the patch layout that holds most of its area.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_LABEL_FACES_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_LABEL_FACES_H

#include <CGAL/Surface_mesh_patch_layout/Patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/Feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/internal/face_geometry.h>
#include <CGAL/Surface_mesh_patch_layout/internal/large_arrays.h>
#include <CGAL/Surface_mesh_patch_layout/internal/plane_cut.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {

namespace internal {

// A piece of a layout curve inside one face, with the cells on its left and right.
struct Curve_piece
{
  Vec3 p, q;
  std::size_t left, right;
};

// The face patch of each region of the graph, by region index (`none` for a region
// without one).
template <class TriangleMesh, class FT>
std::vector<std::size_t> face_patch_of_each_region(const Feature_graph<TriangleMesh>& graph,
                                                   const Patch_layout<TriangleMesh, FT>& layout)
{
  std::vector<std::size_t> face_patch(graph.regions.size(), Patch_layout<TriangleMesh, FT>::none);
  for(std::size_t i = 0; i < layout.cells.size(); ++i)
    if(layout.cells[i].type == Cell_type::FACE_PATCH && layout.cells[i].source < face_patch.size())
      face_patch[layout.cells[i].source] = i;
  return face_patch;
}

// The cells on the left and on the right of each curve of the layout (in the direction of
// its vertices, seen from the side of the face normals): an offset curve has its face
// patch away from the feature curve and its fillet towards it; a node curve has its node
// patch on its left (it runs from the left to the right offset node of its edge, seen
// from the node); at a split, the node patch is on the side of the node; a border curve
// has its face patch on the left.
template <class TriangleMesh, class FT, class NamedParameters>
std::vector<std::pair<std::size_t, std::size_t>> curve_sides(const TriangleMesh& tm, const Feature_graph<TriangleMesh>& graph,
                                                              const Patch_layout<TriangleMesh, FT>& layout,
                                                              const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef Patch_layout<TriangleMesh, FT> Layout;
  const std::size_t none = Layout::none;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  auto P = [&](typename boost::graph_traits<TriangleMesh>::vertex_descriptor v) { return Vec3::from(get(vpm, v)); };
  auto point = [&](const typename Layout::Face_location& l) {
    const auto h = halfedge(l.first, tm);
    return P(source(h, tm)) * CGAL::to_double(l.second[0]) + P(target(h, tm)) * CGAL::to_double(l.second[1]) +
           P(target(next(h, tm), tm)) * CGAL::to_double(l.second[2]);
  };
  const std::vector<std::size_t> face_patch_of_region = face_patch_of_each_region(graph, layout);
  std::map<std::size_t, std::size_t> fillet_of_edge, node_patch_of_node;
  for(std::size_t i = 0; i < layout.cells.size(); ++i)
  {
    const auto& c = layout.cells[i];
    if(c.type == Cell_type::FACE_PATCH) continue;
    if(c.type == Cell_type::FILLET) fillet_of_edge[c.source] = i;
    else
    {
      node_patch_of_node[c.source] = i;
      for(const auto& cycle : c.boundary)
        for(const auto& u : cycle) node_patch_of_node[layout.curves[u.curve].node] = i;
    }
  }
  auto find = [&](const std::map<std::size_t, std::size_t>& m, std::size_t k) {
    auto it = m.find(k);
    return it == m.end() ? none : it->second;
  };
  auto face_patch_of = [&](std::size_t region) { return region < face_patch_of_region.size() ? face_patch_of_region[region] : none; };
  std::vector<std::pair<std::size_t, std::size_t>> sides(layout.curves.size(), std::make_pair(none, none));
  for(std::size_t ci = 0; ci < layout.curves.size(); ++ci)
  {
    const auto& c = layout.curves[ci];
    std::size_t left = none, right = none;
    switch(c.type)
    {
      case Layout_curve_type::OFFSET:
        left = face_patch_of(c.region);
        right = find(fillet_of_edge, c.edge);
        if(c.side == 1) std::swap(left, right);
        break;
      case Layout_curve_type::BORDER:
      case Layout_curve_type::CREASE:
        left = c.fillet != none ? find(fillet_of_edge, c.fillet) : face_patch_of(c.region);
        break;
      case Layout_curve_type::NODE:
        if(c.fillet != none) // a seam between two fillets
        {
          left = find(fillet_of_edge, c.edge);
          right = find(fillet_of_edge, c.fillet);
          break;
        }
        left = c.region != none && c.edge != none ? find(fillet_of_edge, c.edge) : find(node_patch_of_node, c.node);
        if(c.region == none) { if(c.edge != none) right = find(fillet_of_edge, c.edge); }
        else if(!c.locations.empty())
        {
          // it closes off a face patch; the node lies on the other side
          right = face_patch_of(c.region);
          const auto& mid_l = c.locations[c.locations.size() / 2];
          const Vec3 a = point(c.locations.front()), b = point(c.locations.back()), mid = point(mid_l);
          const auto h = halfedge(mid_l.first, tm);
          const Vec3 n = cross(P(target(h, tm)) - P(source(h, tm)), P(target(next(h, tm), tm)) - P(source(h, tm)));
          if(dot(cross(b - a, P(graph.nodes[c.node].vertex) - mid), n) < 0) std::swap(left, right);
        }
        break;
    }
    sides[ci] = std::make_pair(left, right);
  }
  return sides;
}

// Labels the faces that the flood from the curves left unlabelled (`unlabelled` in
// `label`, a read-write map from faces to 32-bit cells): those of a mesh component that
// no layout curve crosses. Such a component takes the face patch of the region of its
// initial faces; one with none, the most common cell around it; on a part with no flat
// face at all, the face patch of the first region without cells. `source` maps each face
// of `tm` to the index of the face of the graph's mesh it lies in (the identity, or the
// input face of a face of the cut mesh).
template <class TriangleMesh, class FT, class LabelMap, class SourceMap, class Across>
void label_unreached_faces(const TriangleMesh& tm, const Feature_graph<TriangleMesh>& graph,
                           const Patch_layout<TriangleMesh, FT>& layout, LabelMap label, SourceMap source, const Across& across)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  const std::size_t none = Patch_layout<TriangleMesh, FT>::none;
  const std::uint32_t unlabelled = std::numeric_limits<std::uint32_t>::max(), visiting = unlabelled - 1;
  bool any = false;
  for(face_descriptor f : faces(tm)) if(get(label, f) == unlabelled) { any = true; break; }
  if(!any) return; // the usual case: the flood reached every face

  const std::vector<std::size_t> face_patch_of_region = face_patch_of_each_region(graph, layout);
  // the region of the initial faces, by source face (the initial faces are faces of the
  // graph's mesh; a face split by a cut keeps its descriptor for one of its pieces)
  std::size_t sources = 0;
  for(face_descriptor f : faces(tm)) sources = (std::max)(sources, std::size_t(get(source, f)) + 1);
  std::vector<std::uint32_t> region = large_array<std::uint32_t>(sources, unlabelled);
  for(std::size_t r = 0; r < graph.regions.size(); ++r)
    for(face_descriptor f : graph.regions[r].initial_faces) region[get(source, f)] = std::uint32_t(r);
  // a region without initial faces (a face too small for a flat part, bounded by creases)
  // is known by the graph's labels
  if(graph.face_regions.size() == sources)
    for(std::size_t i = 0; i < sources; ++i)
      if(region[i] == unlabelled && graph.regions[graph.face_regions[i]].initial_faces.empty())
        region[i] = std::uint32_t(graph.face_regions[i]);
  auto region_of = [&](face_descriptor f) -> std::size_t { const std::uint32_t r = region[get(source, f)]; return r == unlabelled ? none : r; };
  for(face_descriptor f : faces(tm))
  {
    if(get(label, f) != unlabelled) continue;
    std::vector<face_descriptor> component(1, f), stack(1, f);
    put(label, f, visiting);
    std::size_t r = region_of(f);
    while(!stack.empty())
    {
      const face_descriptor x = stack.back();
      stack.pop_back();
      for(halfedge_descriptor h : halfedges_around_face(halfedge(x, tm), tm))
      {
        const face_descriptor g = across(h);
        if(g == GT::null_face() || get(label, g) != unlabelled) continue;
        put(label, g, visiting);
        if(r == none) r = region_of(g);
        component.push_back(g);
        stack.push_back(g);
      }
    }
    std::size_t cell = r < face_patch_of_region.size() ? face_patch_of_region[r] : none;
    if(cell == none) // enclosed by faces that are labelled: the most common cell around it
    {
      std::map<std::size_t, int> around;
      for(face_descriptor x : component)
        for(halfedge_descriptor h : halfedges_around_face(halfedge(x, tm), tm))
        {
          const face_descriptor g = face(opposite(h, tm), tm);
          if(g != GT::null_face() && get(label, g) < layout.cells.size()) ++around[get(label, g)];
        }
      int most = 0;
      for(const auto& a : around) if(a.second > most) { most = a.second; cell = a.first; }
    }
    if(cell == none) // no flat face at all: the face patch of the first region without cells
      for(const std::size_t fp : face_patch_of_region)
        if(fp != none && layout.cells[fp].boundary.empty()) { cell = fp; break; }
    for(face_descriptor g : component) put(label, g, cell == none ? unlabelled : std::uint32_t(cell));
  }
}

// The same, across every edge.
template <class TriangleMesh, class FT, class LabelMap, class SourceMap>
void label_unreached_faces(const TriangleMesh& tm, const Feature_graph<TriangleMesh>& graph,
                           const Patch_layout<TriangleMesh, FT>& layout, LabelMap label, SourceMap source)
{
  label_unreached_faces(tm, graph, layout, label, source,
                        [&](typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h) { return face(opposite(h, tm), tm); });
}

// Gives back to its region's face patch every face that the flood labelled with the face
// patch of another region and that touches its own face patch, directly or through such
// faces. A face patch lies inside its region (its offset curves run into the region, its
// crease and border curves on the region's boundary), so such a face is a leak: the flood
// of the other face patch reached it through a gap in the curves between them (a piece
// that the cut could not insert, or curves that end a face apart where they should
// meet). Left there, it takes over part of its own face patch, or severs it, and
// keep_cells_connected() would then give the severed part to a neighbour.
// `label` is a read-write map from faces to 32-bit cells, `source` as for
// label_unreached_faces(); nothing is done without the graph's region of every face.
template <class TriangleMesh, class FT, class LabelMap, class SourceMap>
void return_faces_to_their_face_patch(const TriangleMesh& tm, const Feature_graph<TriangleMesh>& graph,
                                      const Patch_layout<TriangleMesh, FT>& layout, LabelMap label, SourceMap source)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::face_descriptor face_descriptor;
  const std::size_t none = Patch_layout<TriangleMesh, FT>::none;
  const std::vector<std::size_t> face_patch_of_region = face_patch_of_each_region(graph, layout);
  // the face patch of the region of f, none if unknown
  auto own_face_patch = [&](face_descriptor f) {
    const std::size_t src = std::size_t(get(source, f));
    if(src >= graph.face_regions.size() || graph.face_regions[src] >= face_patch_of_region.size()) return none;
    return face_patch_of_region[graph.face_regions[src]];
  };
  // in the face patch of another region than its own
  auto misplaced = [&](face_descriptor f) {
    const std::size_t cell = get(label, f), own = own_face_patch(f);
    return cell < layout.cells.size() && layout.cells[cell].type == Cell_type::FACE_PATCH && own != none && own != cell;
  };
  std::vector<face_descriptor> misplaced_faces;
  for(face_descriptor f : faces(tm)) if(misplaced(f)) misplaced_faces.push_back(f);
  if(misplaced_faces.empty()) return; // the usual case: no leak
  // from the misplaced faces beside their own face patch, through the misplaced faces of
  // the same region
  std::deque<face_descriptor> queue;
  auto give_back_if_beside = [&](face_descriptor g, face_descriptor f) {
    if(g == GT::null_face() || f == GT::null_face() || !misplaced(g) || get(label, f) != own_face_patch(g)) return;
    put(label, g, std::uint32_t(own_face_patch(g)));
    queue.push_back(g);
  };
  for(face_descriptor g : misplaced_faces)
    for(auto h : halfedges_around_face(halfedge(g, tm), tm)) give_back_if_beside(g, face(opposite(h, tm), tm));
  while(!queue.empty())
  {
    const face_descriptor f = queue.front();
    queue.pop_front();
    for(auto h : halfedges_around_face(halfedge(f, tm), tm)) give_back_if_beside(face(opposite(h, tm), tm), f);
  }
}

// Keeps the largest connected piece of every cell; the other pieces (slivers left where
// curves meet at a sharp angle or where a snap moved a crossing) join the neighbouring
// cell they share most edges with. `label` maps faces to cells.
template <class TriangleMesh, class LabelOf>
void keep_cells_connected(const TriangleMesh& tm, LabelOf& label)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::face_descriptor face_descriptor;
  const std::uint32_t unset = std::numeric_limits<std::uint32_t>::max();
  auto piece = get(CGAL::dynamic_face_property_t<std::uint32_t>(), tm);
  for(int round = 0; round < 8; ++round)
  {
    // the connected pieces of every cell
    for(face_descriptor f : faces(tm)) put(piece, f, unset);
    std::vector<std::vector<face_descriptor>> pieces;
    for(face_descriptor f : faces(tm))
    {
      if(get(piece, f) != unset) continue;
      const std::uint32_t id = std::uint32_t(pieces.size());
      pieces.emplace_back(1, f);
      put(piece, f, id);
      for(std::size_t k = 0; k < pieces[id].size(); ++k)
        for(auto h : halfedges_around_face(halfedge(pieces[id][k], tm), tm))
        {
          const face_descriptor g = face(opposite(h, tm), tm);
          if(g == GT::null_face() || get(piece, g) != unset || label(g) != label(f)) continue;
          put(piece, g, id);
          pieces[id].push_back(g);
        }
    }
    std::map<std::size_t, std::size_t> largest; // cell -> its largest piece
    for(std::size_t i = 0; i < pieces.size(); ++i)
    {
      const std::size_t cell = label(pieces[i].front());
      auto it = largest.find(cell);
      if(it == largest.end() || pieces[it->second].size() < pieces[i].size()) largest[cell] = i;
    }
    bool changed = false;
    for(std::size_t i = 0; i < pieces.size(); ++i)
    {
      const std::size_t cell = label(pieces[i].front());
      if(largest[cell] == i) continue;
      std::map<std::size_t, int> around;
      for(face_descriptor f : pieces[i])
        for(auto h : halfedges_around_face(halfedge(f, tm), tm))
        {
          const face_descriptor g = face(opposite(h, tm), tm);
          if(g != GT::null_face() && label(g) != cell) ++around[label(g)];
        }
      int most = 0;
      std::size_t to = cell;
      for(const auto& a : around) if(a.second > most) { most = a.second; to = a.first; }
      if(to == cell) continue;
      for(face_descriptor f : pieces[i]) label(f) = to;
      changed = true;
    }
    if(!changed) return;
  }
}

} // namespace internal

namespace internal {

// label_faces_with_patch_layout()
template <class TriangleMesh, class FT, class FacePatchMap, class FaceTypeMap, class NamedParameters>
void label_faces(const TriangleMesh& tm, const Feature_graph<TriangleMesh>& graph,
                 const Patch_layout<TriangleMesh, FT>& layout, FacePatchMap face_patch, FaceTypeMap face_type,
                 const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef Patch_layout<TriangleMesh, FT> Layout;
  typedef typename Layout::Face_location Face_location;
  const std::size_t none = Layout::none;

  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const Face_geometry<TriangleMesh, std::decay_t<decltype(vpm)>> geometry(tm, vpm);
  auto P = [&](vertex_descriptor v) { return geometry.point(v); };
  auto corners = [&](face_descriptor f) { return geometry.corners(f); };
  auto point = [&](const Face_location& l) { return geometry.point(l); };
  auto normal = [&](face_descriptor f) { return geometry.normal(f); };
  auto in_face = [&](const Face_location& l, face_descriptor f) { return geometry.contains(f, l); };

  const std::vector<std::pair<std::size_t, std::size_t>> sides = curve_sides(tm, graph, layout, np);
  // The creases: the mesh edges no flood crosses. A crease curve lies on them, so it
  // splits no face; the faces on its two sides are told apart by the flood from the
  // other curves, which stops there.
  const auto him = CGAL::get_initialized_halfedge_index_map(tm, np);
  std::vector<char> on_crease = large_array<char>(graph.number_of_creases() > 0 ? num_halfedges(tm) : 0, 0);
  for(const auto& e : graph.edges)
    if(e.crease)
      for(halfedge_descriptor h : e.halfedges) on_crease[get(him, h)] = on_crease[get(him, opposite(h, tm))] = 1;
  auto across = [&](halfedge_descriptor h) { // the face across h, if the flood may go there
    return !on_crease.empty() && on_crease[get(him, h)] ? GT::null_face() : face(opposite(h, tm), tm);
  };

  // the pieces of every curve, grouped by face: those of face i are
  // pieces[first_piece[i]] to pieces[first_piece[i + 1]] (an offset per face, not a list)
  std::vector<std::pair<std::uint32_t, Curve_piece>> by_face;
  const Plane_cut<TriangleMesh, std::decay_t<decltype(vpm)>, FT> cutter(tm, vpm);
  for(std::size_t ci = 0; ci < layout.curves.size(); ++ci)
  {
    const auto& c = layout.curves[ci];
    if(c.type == Layout_curve_type::CREASE) continue;
    const std::size_t left = sides[ci].first, right = sides[ci].second;
    std::size_t failures = 0; // a curve piece the plane cut did not reach: labelled from its ends' faces
    const std::vector<Face_location> path = curve_with_crossings(c.locations, c.closed, geometry, cutter, failures);
    for(std::size_t j = 0; j + 1 < path.size(); ++j)
    {
      const face_descriptor f = in_face(path[j + 1], path[j].first) ? path[j].first : path[j + 1].first;
      by_face.emplace_back(std::uint32_t(get(fim, f)), Curve_piece{point(path[j]), point(path[j + 1]), left, right});
    }
  }
  std::stable_sort(by_face.begin(), by_face.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::uint32_t> first_piece = large_array<std::uint32_t>(num_faces(tm) + 1, 0);
  for(const auto& fp : by_face) ++first_piece[fp.first + 1];
  for(std::size_t i = 0; i + 1 < first_piece.size(); ++i) first_piece[i + 1] += first_piece[i];
  std::vector<Curve_piece> pieces;
  pieces.reserve(by_face.size());
  for(const auto& fp : by_face) pieces.push_back(fp.second);
  std::vector<std::pair<std::uint32_t, Curve_piece>>().swap(by_face);
  auto crossed = [&](face_descriptor f) { const std::size_t i = get(fim, f); return first_piece[i] != first_piece[i + 1]; };

  // the cell at point x of a crossed face: the side of the nearest piece
  auto cell_at = [&](face_descriptor f, const Vec3& x) {
    const std::size_t i = get(fim, f);
    const Vec3 n = normal(f);
    double best = std::numeric_limits<double>::infinity();
    std::size_t cell = none;
    for(std::uint32_t k = first_piece[i]; k < first_piece[i + 1]; ++k)
    {
      const Curve_piece& pc = pieces[k];
      const Vec3 d = pc.q - pc.p;
      const double L2 = squared_norm(d);
      const double u = L2 > 0 ? std::max(0., std::min(1., dot(x - pc.p, d) / L2)) : 0.;
      const double dist = squared_distance(pc.p + d * u, x);
      if(dist < best && L2 > 0)
      {
        best = dist;
        cell = dot(cross(d, x - pc.p), n) >= 0 ? pc.left : pc.right;
      }
    }
    return cell;
  };

  // 32-bit labels (the input checks bound the number of faces): half the memory
  const std::uint32_t unlabelled = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> label = large_array<std::uint32_t>(num_faces(tm), unlabelled);
  std::deque<face_descriptor> queue;
  for(face_descriptor f : faces(tm))
  {
    if(!crossed(f)) continue;
    const auto c = corners(f);
    std::map<std::size_t, int> votes;
    for(int i = 0; i <= 5; ++i)
      for(int j = 0; i + j <= 5; ++j)
      {
        const double a = (i + 0.2) / 5.6, b = (j + 0.2) / 5.6; // strictly inside
        const Vec3 x = P(c[0]) * (1 - a - b) + P(c[1]) * a + P(c[2]) * b;
        const std::size_t cell = cell_at(f, x);
        if(cell != none) ++votes[cell];
      }
    int most = 0;
    for(const auto& v : votes) if(v.second > most) { most = v.second; label[get(fim, f)] = std::uint32_t(v.first); }
    // the uncrossed neighbours take the cell on their side of the shared edge
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
    {
      const face_descriptor g = across(h);
      if(g == GT::null_face() || crossed(g) || label[get(fim, g)] != unlabelled) continue;
      const std::size_t cell = cell_at(f, (P(source(h, tm)) + P(target(h, tm))) * 0.5);
      if(cell == none) continue;
      label[get(fim, g)] = std::uint32_t(cell);
      queue.push_back(g);
    }
  }
  // a crease curve, on mesh edges, labels the uncrossed faces along it on its own side
  // (its left), as a cut along it would
  for(std::size_t ci = 0; ci < layout.curves.size(); ++ci)
  {
    const auto& c = layout.curves[ci];
    if(c.type != Layout_curve_type::CREASE || sides[ci].first == none) continue;
    const std::size_t n = c.locations.size(), segments = c.closed ? n : n - 1;
    for(std::size_t k = 0; k < segments; ++k)
    {
      const auto h = halfedge(vertex_of_location(c.locations[k], tm), vertex_of_location(c.locations[(k + 1) % n], tm), tm);
      if(!h.second || is_border(h.first, tm)) continue;
      const face_descriptor f = face(h.first, tm);
      if(crossed(f) || label[get(fim, f)] != unlabelled) continue;
      label[get(fim, f)] = std::uint32_t(sides[ci].first);
      queue.push_back(f);
    }
  }
  // flood the uncrossed faces
  while(!queue.empty())
  {
    const face_descriptor f = queue.front();
    queue.pop_front();
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
    {
      const face_descriptor g = across(h);
      if(g == GT::null_face() || label[get(fim, g)] != unlabelled || crossed(g)) continue;
      label[get(fim, g)] = label[get(fim, f)];
      queue.push_back(g);
    }
  }
  // faces no curve bounds (a component with no layout curve)
  label_unreached_faces(tm, graph, layout, boost::make_iterator_property_map(label.begin(), fim), fim, across);
  return_faces_to_their_face_patch(tm, graph, layout, boost::make_iterator_property_map(label.begin(), fim), fim);
  auto label_of = [&](face_descriptor f) -> std::uint32_t& { return label[get(fim, f)]; };
  keep_cells_connected(tm, label_of);
  for(face_descriptor f : faces(tm))
  {
    const std::uint32_t l = label[get(fim, f)];
    if(l >= layout.cells.size())
      throw Invalid_input("label_faces_with_patch_layout: a face is in no cell of the layout");
    put(face_patch, f, l);
    put(face_type, f, layout.cells[l].type);
  }
}

} // namespace internal

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Labels every face of `tm` with the cell of `layout` that holds most of its area, without
changing the mesh: a face no curve crosses takes the cell it lies in; a face crossed by
curves is sampled at 21 points, each taking the cell on its side of the nearest curve
piece in the face, and takes the cell of most samples. Each curve knows its two cells
(an offset curve separates its face patch from its fillet, a node curve its fillet or
face patch from its node patch), so no cell is guessed. Crease curves lie on mesh edges
and split no face: the flood never crosses a crease of the graph, so that the faces on
its two sides take the cells the other curves give them, or, enclosed by creases only
(a face of a box without fillets), the face patch of their region. A face patch lies
inside its region: faces of a region that the flood gave to the face patch of another
(through a gap between curves that should meet) go back to their region's face patch
where they touch it.

\tparam TriangleMesh a model of `FaceListGraph`
\tparam FacePatchMap a model of `WritablePropertyMap` from faces to `std::size_t` (the index of the cell in `layout.cells`)
\tparam FaceTypeMap a model of `WritablePropertyMap` from faces to `Cell_type`

\param tm the triangle mesh the layout was computed on
\param graph its feature graph
\param layout its patch layout
\param face_patch receives the cell of every face
\param face_type receives the type of that cell
\param np optional `vertex_point_map`, `face_index_map`
*/
template <class TriangleMesh, class FT, class FacePatchMap, class FaceTypeMap,
          class NamedParameters = parameters::Default_named_parameters>
void label_faces_with_patch_layout(const TriangleMesh& tm, const Feature_graph<TriangleMesh>& graph,
                                   const Patch_layout<TriangleMesh, FT>& layout, FacePatchMap face_patch,
                                   FaceTypeMap face_type, const NamedParameters& np = parameters::default_values())
{
  internal::label_faces(tm, graph, layout, face_patch, face_type, np);
}

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
