// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 2 of the pipeline (paper §3.2): the flat initial regions I_i, connected sets of
// faces with |k_max| < tau (and the exactly planar faces of plane strips too narrow for
// that), and the default of tau.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INITIAL_REGIONS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INITIAL_REGIONS_H

#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/identifiers.h>
#include <CGAL/Surface_mesh_patch_layout/internal/curvature_classes.h>
#include <CGAL/Surface_mesh_patch_layout/internal/curved_walls.h>
#include <CGAL/Surface_mesh_patch_layout/internal/face_adjacency.h>
#include <CGAL/Surface_mesh_patch_layout/internal/face_curvature_input.h>
#include <CGAL/Surface_mesh_patch_layout/internal/face_geometry.h>
#include <CGAL/Surface_mesh_patch_layout/internal/input_checks.h>
#include <CGAL/Surface_mesh_patch_layout/internal/large_arrays.h>
#include <CGAL/Surface_mesh_patch_layout/internal/parameter_checks.h>
#include <CGAL/Surface_mesh_patch_layout/internal/partial_walls.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>
#include <CGAL/Surface_mesh_patch_layout/principal_curvatures.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {

namespace internal {

// The flatness threshold: between the two classes of split_curvature_classes(), planes
// and blends, whatever the scale of the part, its sampling or its noise. Returns 0
// (nothing is flat) when the curvature does not split into two classes far apart, a
// factor of at least 4 between their means (a sphere, a torus), and a threshold above
// every curvature when the part is flat everywhere.
inline double otsu_flatness_threshold(const Curvature_classes& classes)
{
  if(classes.flat_everywhere) return std::numeric_limits<double>::infinity();
  if(!classes.split || classes.separation() < 4) return 0;
  return classes.threshold;
}

// split_curvature_classes() of the faces' |k_max|
inline Curvature_classes face_curvature_classes(const std::vector<Face_k>& curv, const std::vector<float>& area,
                                                double mean_edge)
{
  std::vector<float> abs_k = large_array<float>(curv.size());
  for(std::size_t i = 0; i < curv.size(); ++i) abs_k[i] = std::abs(curv[i].k_max);
  return split_curvature_classes(abs_k, area, mean_edge);
}

// Faces of a clean mesh whose blurred curvature is not below tau though they lie in a
// plane with all their neighbours (see exactly_flat_faces()), and for each the other such
// faces and the flat ones that share a corner with it in its plane.
struct Exactly_flat
{
  std::vector<char> face;                                      // by face index
  std::vector<std::pair<std::uint32_t, std::uint32_t>> links;  // sorted by the first
  bool empty() const { return face.empty(); }
};

// Labels the connected components of the flat faces (|k_max| < tau, adjacent across
// edges); components of area below `min_area` and of fewer than `min_faces` faces are
// noise and get `no_region`. Then, if given, the components of the exactly flat faces
// (joined across edges and corners) with the flat faces left without a region that they
// reach, that touch no flat face with one: planes too narrow for any face to have a
// blurred curvature below tau (a strip two edges wide between two fillets, or between a
// crease and a fillet, where a few faces may be flat but too few to count alone). Last,
// if given, the components of the faces on curved walls (see curved_walls.h).
inline std::size_t label_flat_components(const Face_adjacency& adjacency, const std::vector<Face_k>& curv,
                                         const std::vector<float>& area, double tau, double min_area,
                                         std::size_t min_faces, std::vector<std::size_t>& label, const Exactly_flat& exact = {},
                                         const std::vector<char>& wall = {})
{
  assign_large(label, adjacency.size(), no_region);
  std::vector<char> visited = large_array<char>(adjacency.size(), 0);
  std::vector<std::size_t> component, stack;
  auto flat = [&](std::size_t i) { return std::abs(curv[i].k_max) < tau; };
  std::size_t count = 0;
  // pass 0: the flat faces; 1: the exactly flat ones that touch no flat component of pass
  // 0, with the flat faces of those pass 0 left out (too small alone); 2: the curved walls
  for(int pass = 0; pass < 3; ++pass)
  {
    if(pass == 1 && !exact.empty())
      for(std::size_t i = 0; i < adjacency.size(); ++i)
        if(flat(i) && label[i] == no_region) visited[i] = 0;
    for(std::size_t seed = 0; seed < adjacency.size(); ++seed)
    {
      if((pass == 1 && exact.empty()) || (pass == 2 && wall.empty())) break;
      const auto member = [&](std::size_t i) {
        return pass == 0 ? flat(i) : pass == 1 ? exact.face[i] || (flat(i) && label[i] == no_region) : bool(wall[i]);
      };
      if(visited[seed] || !member(seed) || (pass == 1 && !exact.face[seed])) continue;
      component.clear();
      stack.assign(1, seed);
      visited[seed] = 1;
      double component_area = 0;
      bool touches_flat = false;
      auto reach = [&](std::size_t j) {
        touches_flat = touches_flat || (pass == 1 && flat(j) && label[j] != no_region);
        if(!visited[j] && member(j)) { visited[j] = 1; stack.push_back(j); }
      };
      while(!stack.empty())
      {
        const std::size_t i = stack.back();
        stack.pop_back();
        component.push_back(i);
        component_area += area[i];
        for(const Face_adjacency::Index j : adjacency[i]) if(j != Face_adjacency::none) reach(j);
        if(pass == 1)
          for(auto l = std::lower_bound(exact.links.begin(), exact.links.end(), std::make_pair(std::uint32_t(i), std::uint32_t(0)));
              l != exact.links.end() && l->first == i; ++l)
            reach(l->second);
      }
      if((component_area < min_area && component.size() < min_faces) || touches_flat) continue;
      for(std::size_t i : component) label[i] = count;
      ++count;
    }
  }
  return count;
}

constexpr double exactly_flat_angle = 1e-4; // radians (0.006 degrees): planar to rounding

// The exactly flat faces of Exactly_flat: the faces that lie in a plane with their
// neighbours across the edges that are no crease (normals within exactly_flat_angle) but
// whose curvature is not below tau. A plane strip two edges wide between two fillets, or
// between a crease and a fillet, has no face whose blurred curvature is below tau, and
// its exactly flat faces touch one another only at their corners. On a noisy mesh no
// face is exactly flat.
template <class TriangleMesh, class VertexPointMap, class FaceIndexMap>
Exactly_flat exactly_flat_faces(const TriangleMesh& tm, VertexPointMap vpm, FaceIndexMap fim, const Face_adjacency& adjacency,
                                const std::vector<Face_k>& curv, double tau)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  const Face_geometry<TriangleMesh, VertexPointMap> geometry(tm, vpm);
  // the normals of the faces not below tau and of their neighbours (most faces of a
  // part lie inside its planes, below tau, and need none)
  std::vector<char> needed = large_array<char>(adjacency.size(), 0);
  for(std::size_t i = 0; i < adjacency.size(); ++i)
    if(!(std::abs(curv[i].k_max) < tau))
    {
      needed[i] = 1;
      for(const Face_adjacency::Index j : adjacency[i]) if(j != Face_adjacency::none) needed[j] = 1;
    }
  std::vector<Vec3f> normal = large_array<Vec3f>(adjacency.size());
  for(auto f : faces(tm)) if(needed[get(fim, f)]) normal[get(fim, f)] = geometry.normal(f);
  // float normals resolve the sine of the angle, not its cosine
  auto coplanar = [&](std::size_t a, std::size_t b) {
    const Vec3 na = normal[a], nb = normal[b];
    return dot(na, nb) > 0 && squared_norm(cross(na, nb)) < exactly_flat_angle * exactly_flat_angle;
  };
  Exactly_flat out;
  out.face.assign(adjacency.size(), 0);
  bool any = false;
  for(auto f : faces(tm))
  {
    const std::size_t i = get(fim, f);
    if(std::abs(curv[i].k_max) < tau) continue;
    // a side on a crease has no neighbour in `adjacency`: the face lies in the plane of
    // those it has (one at least); a face on the border of the mesh is not exactly flat,
    // as what the part does beyond the border is unknown (looked at only for the few
    // faces that are otherwise)
    bool all = true, any_neighbour = false;
    for(const Face_adjacency::Index j : adjacency[i])
      if(j != Face_adjacency::none)
      {
        all = all && coplanar(i, j);
        any_neighbour = true;
      }
    bool exact = all && any_neighbour;
    if(exact)
      for(auto h : halfedges_around_face(halfedge(f, tm), tm)) exact = exact && !is_border(opposite(h, tm), tm);
    out.face[i] = exact;
    any = any || exact;
  }
  if(!any) { out.face.clear(); return out; }
  // the faces around the corners of each exactly flat face (a few along the tangency
  // lines of the planes and in narrow strips: not a pass over every vertex)
  for(auto f : faces(tm))
  {
    const std::size_t a = get(fim, f);
    if(!out.face[a]) continue;
    for(auto h : halfedges_around_face(halfedge(f, tm), tm))
      for(auto g : faces_around_target(h, tm))
      {
        if(g == GT::null_face()) continue;
        const std::size_t b = get(fim, g);
        if(b != a && (out.face[b] || std::abs(curv[b].k_max) < tau) && coplanar(a, b))
          out.links.emplace_back(std::uint32_t(a), std::uint32_t(b));
      }
  }
  std::sort(out.links.begin(), out.links.end());
  out.links.erase(std::unique(out.links.begin(), out.links.end()), out.links.end());
  return out;
}

// What step 2 gives the later steps: the face curvatures and areas it worked on, the
// thresholds it used, and the initial region of every face (by face index).
struct Flat_parts
{
  std::vector<Face_k> curvature;
  std::vector<float> area;
  double mean_edge = 0, tau = 0, min_area = 0;
  std::size_t min_faces = 0; // a component of at least these many faces is kept whatever its area
  std::vector<std::size_t> label;
  std::size_t count = 0;
  std::size_t curved_walls = 0; // initial regions that are curved walls (see curved_walls.h)
  std::vector<char> wall_face;   // by face index: on a curved wall (empty if there is none)
  Face_adjacency adjacency; // the face neighbours the growing walks next
};

// Step 2 with the named parameters of detect_initial_regions(), on the face curvatures
// `curvature` and the face neighbours `adjacency` (both by face index; on a mesh with
// creases, those of the mesh cut along them); `where` names the caller.
template <class TriangleMesh, class VertexPointMap, class FaceIndexMap, class NamedParameters>
Flat_parts flat_parts(const TriangleMesh& tm, VertexPointMap vpm, FaceIndexMap fim, const NamedParameters& np,
                      std::vector<Face_k> curvature, Face_adjacency adjacency)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef Concurrency_tag_of<NamedParameters> Concurrency_tag;
  Flat_parts fp;
  fp.curvature = std::move(curvature);
  fp.adjacency = std::move(adjacency);
  fp.area = face_areas<Concurrency_tag>(tm, vpm, fim);
  fp.mean_edge = mean_edge_length<Concurrency_tag>(tm, vpm);
  const Curvature_classes classes = face_curvature_classes(fp.curvature, fp.area, fp.mean_edge);
  fp.tau = choose_parameter(get_parameter(np, internal_np::flatness_threshold), otsu_flatness_threshold(classes));
  // noise makes flat components of a few triangles on a noisy mesh only
  const bool clean_mesh = classes.separation() >= clean_mesh_separation;
  const double min_area_in_edges = clean_mesh ? 4 : 25; // squared mean edge lengths
  fp.min_area = choose_parameter(get_parameter(np, internal_np::minimum_region_area),
                                 min_area_in_edges * fp.mean_edge * fp.mean_edge);
  // Where a mesher graded the mesh towards a small feature, its faces there are smaller
  // than the mean and a face of the part has less area than the mean resolution asks: by
  // default a component is kept also when it has as many faces as equilateral triangles
  // of mean edge length fill that area (an equilateral triangle of edge a has area
  // sqrt(3) / 4 a^2). A minimum_region_area given is an area only.
  fp.min_faces = parameters::is_default_parameter<NamedParameters, internal_np::minimum_region_area_t>::value
                     ? std::size_t(std::ceil(min_area_in_edges / (std::sqrt(3.) / 4)))
                     : std::numeric_limits<std::size_t>::max();
  const Exactly_flat exact = fp.tau > 0 && std::isfinite(fp.tau) ? exactly_flat_faces(tm, vpm, fim, fp.adjacency, fp.curvature, fp.tau)
                                                                  : Exactly_flat();
  Curved_walls walls;
  if(choose_parameter(get_parameter(np, internal_np::detect_curved_walls), true) && fp.tau > 0 && std::isfinite(fp.tau))
  {
    const Face_geometry<TriangleMesh, VertexPointMap> geometry(tm, vpm);
    // on a clean mesh the planes and the blends lie orders of magnitude apart (130 to 630
    // times on our parts), on a noisy one ten times (see curvature_classes.h)
    const bool clean = classes.separation() >= clean_mesh_separation;
    const double band = clean ? wall_curvature_band : noisy_wall_curvature_band;
    const double cap = wall_curvature_cap(fp.curvature, fp.area, fp.tau, band);
    std::vector<Vec3f> normal = large_array<Vec3f>(fp.curvature.size()); // of the faces a wall can have
    parallel_for_each_in<Concurrency_tag>(faces(tm), [&](const auto f) {
      const double k = std::abs(fp.curvature[get(fim, f)].k_max);
      if(k >= fp.tau && k < cap) normal[get(fim, f)] = geometry.normal(f);
    });
    walls = find_curved_walls(fp.curvature, fp.area, normal, fp.adjacency, fp.tau, band, cap, fp.mean_edge,
                              Partial_wall_test<TriangleMesh, VertexPointMap, FaceIndexMap>(tm, vpm, fim, fp.adjacency, fp.curvature));
  }
  fp.curved_walls = walls.count;
  fp.count = label_flat_components(fp.adjacency, fp.curvature, fp.area, fp.tau, fp.min_area, fp.min_faces, fp.label, exact,
                                   walls.face);
  fp.wall_face.swap(walls.face);
  return fp;
}

// Step 2 on the curvatures and the neighbours of the faces of `tm` itself.
template <class TriangleMesh, class VertexPointMap, class FaceIndexMap, class NamedParameters>
Flat_parts flat_parts(const TriangleMesh& tm, VertexPointMap vpm, FaceIndexMap fim, const NamedParameters& np,
                      const char* where)
{
  check_input_mesh(tm, vpm, where);
  if constexpr(has_region_parameters<NamedParameters>())
    check_region_parameters(np, mean_edge_length(tm, vpm), where);
  return flat_parts(tm, vpm, fim, np, face_curvatures_of<Face_k>(tm, np), Face_adjacency(tm, fim));
}

} // namespace internal

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Returns the default flatness threshold `tau` of `detect_initial_regions()`.

It is derived from the data, so that it needs no tuning and is independent of the scale
of the part: the area-weighted distribution of `log |k_max|` over the faces is split into
two classes by Otsu's method (the split that maximises the variance between the classes).
On a CAD part these are the planes, whose curvature is zero up to noise, and the blends,
whose curvature is about the inverse of their radius; the split falls in the gap between
them, wherever noise puts the planes. Scaling the part by `s` divides the threshold by
`s`. Returns 0 when the faces do not form two well separated classes (a part with no flat
face, e.g. a sphere), and infinity when the part is flat everywhere.

A user choosing `tau` by hand should take it well above the curvature noise on the
planes and well below the curvature `1/r` of the sharpest blend to be detected, e.g.
`0.3 / r`: a higher value ignores more noise but merges weakly curved blends into faces.

\tparam TriangleMesh a model of `FaceListGraph`
\param tm the mesh
\param np the named parameters of `detect_initial_regions()`: `face_curvature_map`, or the
          curvature parameters of `estimate_vertex_principal_curvatures()`
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
double default_flatness_threshold(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  internal::check_input_mesh(tm, vpm, "default_flatness_threshold");
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  return internal::otsu_flatness_threshold(internal::face_curvature_classes(internal::face_curvatures_of<internal::Face_k>(tm, np),
                                                                          internal::face_areas(tm, vpm, fim), internal::mean_edge_length(tm, vpm)));
}

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Detects the initial regions `I_i` of the paper's §3.2: the connected components (faces
adjacent across an edge) of the flat faces, those with `|k_max| < tau`. Components of area
below `minimum_region_area` are noise, not faces of the part: their faces get `no_region`.
On a clean mesh (whose planes and blends lie 50 times or more apart in curvature, see
`default_flatness_threshold()`) noise makes no flat component, and the default keeps
those of a few triangles: on a coarse mesh a face between fillets two or three triangles
wide is no more than that (a box at two edges per fillet radius keeps its six faces). On
a noisy one it takes about 60 triangles. By default a component of at least 10 faces (58
on a noisy mesh: as many as equilateral triangles of mean edge length fill the default
area) is kept whatever its area: where a mesher graded the mesh towards a small feature
(a short wall below a fillet of small radius), its faces are smaller than the mean and a
face of the part there has less area than the mean resolution asks.

A plane strip about two edges wide between two fillets has no face whose curvature,
blurred over an edge length, is below `tau`. On a clean mesh its faces that lie in the
plane with their neighbours (normals within 0.006 degrees: planar to rounding; a side on
a crease has none, a face on the border of the mesh is never exactly flat) are flat all
the same: their components (joined across edges, and across corners within the plane,
where such faces of a narrow strip touch, with the faces below `tau` they reach whose
own components were too small) that touch no initial region are initial regions too, if
not smaller than `minimum_region_area` (or of as many faces as above). On a noisy mesh no face is
flat in that sense, and only `tau` decides.

A curved wall (the cylinder of a round hole or of a boss, the side of a disc, the
half-round end of a plate or a slot) is a face of the part too, though its curvature
`1/R` is far above `tau`: each is an initial region of its own. A wall is a connected set
of faces at or above `tau` that are cylindrical (`|k_min| < 0.35 |k_max|`, which rules out
the spheres and saddles of node blends), of nearly equal curvature (within a factor 1.3
of the least curved one, 2 on a noisy mesh, whose planes and blends are less than 50
times as curved as each other), that turn at least 150 degrees about their axis (read
off the length `m` of the area-weighted mean of their unit normals: `sin(a/2) / (a/2) = m`
for an arc of angle `a`) and are at least two edge lengths high and wide, four on a noisy mesh (their area over their
arc length, and their arc length), and that the blends are at least 2.5 times as curved as (comparing the
wall's median with the blends'). A fillet turns less: a quarter turn between
perpendicular faces, 150 degrees only between faces at 30 degrees.

A wall that turns by more than half a turn and 10 degrees is a face however curved the
blends are (a hole whose rims are filleted with a radius less than 2.5 times smaller, a
knuckle of a hinge): a blend is tangent to the two faces it joins and turns by the angle
between their normals, at most half a turn. This turn is measured on the wall and on the
less curved faces at or above `tau` it runs on into (where the curvature estimate varies
along the turn, the band above cuts the wall short), between the 1st and the 99th area
percentiles of the angles of their normals about the axis, and only where the normals lie
within about 13 degrees of the plane perpendicular to it (second moment along the axis at
most 5 % of the whole): not on a torus, such as a fillet round a hole's rim.

A strip that turns less (but at least 20 degrees) is a wall all the same where what lies
around it is not what lies around a fillet, which is tangent to its two faces along its
sides and ends in blends of about its own curvature, in creases or at the border: where
along at least a third of its arcs (the boundary near either end of the strip along its
axis) faces within two rings are 2.5 times as curved as the strip (fillets of its own
round it off), or where creases or the border bound at least half of its sides (the
boundary near either end of its turn). A strip along one of whose sides the faces are
more curved than it and along the other less is the blur between a face and a blend, and
no wall.

What the geometry alone leaves open, and what this decides: a plate's rounded end as
thick as twice its radius is also a fillet between the plate's top and bottom faces, a
half turn; it is a wall here, as CAD systems model it, a face of the outline, when the
blends are 2.5 times more curved; otherwise it is a blend (the margin of 10 degrees above
half a turn keeps it one). A quarter-round corner of an
outline whose top edge is filleted with a radius 2.5 times smaller is a wall too (a face
of the outline, with the fillet running along its arc), though a B-rep kernel makes the
same surface when it fillets a vertical edge first and the top edges after (a fillet, and
a blend between fillets). A partial cylinder that turns less than 150 degrees between
tangent faces with nothing much more curved at its ends (an arc of an outline, a fillet
whose ends are sharp or meet fillets of its own radius) is a blend.

\tparam TriangleMesh a model of `FaceListGraph`
\tparam FaceRegionMap a model of `WritablePropertyMap` from faces to `std::size_t`

\param tm the triangle mesh
\param initial_region receives, for each face, the index of its initial region in
       `[0, n)`, or `no_region` for a face in none
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{face_curvature_map}
    \cgalParamDescription{the face curvatures, e.g. from `estimate_face_principal_curvatures()`}
    \cgalParamType{a model of `ReadablePropertyMap` from faces to `Principal_curvatures<GT>`}
    \cgalParamDefault{computed on the fly with the named parameters of `estimate_vertex_principal_curvatures()`}
  \cgalParamNEnd
  \cgalParamNBegin{flatness_threshold}
    \cgalParamDescription{`tau`: faces with `|k_max| < tau` are flat}
    \cgalParamType{`double`, in (0, 10 / h] (`h` the mean edge length: a mesh resolves no tighter bend than a radius of h / 10)}
    \cgalParamDefault{`default_flatness_threshold(tm, np)`}
  \cgalParamNEnd
  \cgalParamNBegin{minimum_region_area}
    \cgalParamDescription{flat components of smaller area are noise and form no region}
    \cgalParamType{`double`, at least 0}
    \cgalParamDefault{4 times the squared mean edge length (about 10 triangles) on a clean mesh, 25 times (about 60) on a noisy one;
      by default a component of at least 10 faces (58 on a noisy mesh) is kept whatever its area (a mesh graded
      towards a small feature has smaller faces there); a value given is an area only}
  \cgalParamNEnd
  \cgalParamNBegin{detect_curved_walls}
    \cgalParamDescription{whether curved walls are initial regions; without, a wall is grown
      into by the regions at its ends, which meet in a loop across it}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_point_map, face_index_map}
    \cgalParamDescription{as in `estimate_vertex_principal_curvatures()`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns the number `n` of initial regions
\throws Invalid_input for a mesh that is empty, not triangulated or has non-finite coordinates,
and for `flatness_threshold` or `minimum_region_area` outside its range (the message says which)
*/
template <class TriangleMesh, class FaceRegionMap, class NamedParameters = parameters::Default_named_parameters>
std::size_t detect_initial_regions(const TriangleMesh& tm, FaceRegionMap initial_region,
                                   const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const internal::Flat_parts flat = internal::flat_parts(tm, vpm, fim, np, "detect_initial_regions");
  std::vector<std::size_t> label = flat.label;
  const std::size_t n = flat.count;
  for(auto f : faces(tm)) put(initial_region, f, label[get(fim, f)]);
  return n;
}

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
