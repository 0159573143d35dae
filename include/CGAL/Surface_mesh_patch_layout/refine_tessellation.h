// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Coarse tessellations (the STL export of a CAD system: planes as a few long triangles,
// curved faces as strips of facets) refined into a mesh the pipeline can read: triangles
// of about one size, on the smooth surface the facets stand for, creases kept.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_REFINE_TESSELLATION_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_REFINE_TESSELLATION_H

#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/internal/input_checks.h>
#include <CGAL/Surface_mesh_patch_layout/internal/phong_surface.h>
#include <CGAL/Surface_mesh_patch_layout/internal/surface_projection.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// A triangle this elongated (longest edge over 2 sqrt(3) times the inradius: 1 for an
// equilateral one) is a sliver of a plane or a facet strip of a tessellation; a mesher
// for simulation or a scanner makes almost none.
constexpr double elongated_aspect_ratio = 3;
// ... and a tessellation has at least this share of them.
constexpr double coarse_tessellation_share = 0.05;
// Degrees: a tessellation splits a curved face into facets that turn by less than this;
// an edge that turns more is a crease of the part.
constexpr double tessellation_crease_angle = 30;
// The refined edge length: this quantile of the tessellation's edge lengths, which are
// the chords of the tightest curves (the ends of the facet strips of the smallest fillets).
constexpr double refined_edge_quantile = 0.05;
// The refined edge need not be shorter than the tightest radius the facets stand for
// divided by this: a quarter turn of that radius is then six edges long, as fine as the
// pipeline needs a fillet (a finer export's chords would only multiply the faces).
constexpr double refined_edges_per_radius = 4;
// Degrees: an edge whose facets turn by less than this is taken as flat for the radius
// estimate (round-off of the export).
constexpr double smallest_facet_turn = 0.5;
// The tightest radius: this quantile of the radii that the edges of the curved faces stand for.
constexpr double tightest_radius_quantile = 0.05;
// Without `maximum_number_of_faces`: the refined mesh has at most about this many faces
// (or as many as the input, if that is more). The remeshing takes most of the time of the
// refinement, some 5 to 10 seconds per 100,000 faces made.
constexpr std::size_t default_maximum_refined_faces = 300000;
// The mean edge of isotropic_remeshing()'s result, as a fraction of its target (it splits
// edges above 4/3 of the target and collapses those below 4/5).
constexpr double remeshed_edge_ratio = 0.85;

inline double aspect_ratio(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const double ab = distance(a, b), bc = distance(b, c), ca = distance(c, a);
  const double area = 0.5 * norm(cross(b - a, c - a));
  if(!(area > 0)) return HUGE_VAL;
  const double inradius = 2 * area / (ab + bc + ca);
  return (std::max)({ab, bc, ca}) / (2 * std::sqrt(3.) * inradius);
}

} // namespace internal

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Tells whether `tm` is a coarse tessellation (as a CAD system's STL export makes: planes
split into a few long triangles, cylinders into strips of facets between their
boundaries), to be refined with `refine_tessellation()` before the pipeline runs on it:
at least 5 % of its faces have an aspect ratio above 3 (longest edge over \f$ 2\sqrt{3}\f$
times the inradius, 1 for an equilateral triangle). Meshes made for simulation or from
scans have almost none.

\tparam TriangleMesh a model of `FaceListGraph`

\param tm the triangle mesh
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{the points of the vertices}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  \cgalParamNEnd
\cgalNamedParamsEnd
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
bool is_coarse_tessellation(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, tm));
  std::size_t elongated = 0, count = 0;
  for(auto f : faces(tm))
  {
    const auto h = halfedge(f, tm);
    const internal::Vec3 a = internal::Vec3::from(get(vpm, source(h, tm))), b = internal::Vec3::from(get(vpm, target(h, tm))),
                         c = internal::Vec3::from(get(vpm, target(next(h, tm), tm)));
    elongated += internal::aspect_ratio(a, b, c) > internal::elongated_aspect_ratio;
    ++count;
  }
  return count > 0 && double(elongated) >= internal::coarse_tessellation_share * double(count);
}

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Refines the tessellation `tm` into `refined`: a mesh of triangles of about one size, on
the smooth surface that the facets of `tm` stand for, with the creases of `tm` kept, for
the pipeline to run on (its curvatures, regions and layout need several triangles across
every fillet and triangles of about one shape).

The creases of the tessellation are its edges whose faces turn by 30 degrees or more (a
CAD system splits a curved face into facets that turn by less) and its border. The
triangles are remeshed with `CGAL::Polygon_mesh_processing::isotropic_remeshing()` at
`target_edge_length`, every vertex of `tm` and every crease kept (creases are split, not
moved), the new vertices on the surface of `tm`. Then each new vertex moves to the smooth
surface over the point of `tm` where it lies: Phong tessellation of the faces of `tm`
(Boubekeur and Alexa 2008, shape factor 1/2, with which a point of a chord of a circle
lands on the circle up to the fourth order in the chord's angle), with a normal per
corner that the faces between two creases around a vertex share (the normal of the plane
of the tessellation there that has four times the area of any other, so that a plane
stays flat up to a fillet tangent to it; else the mean of the face normals weighted by
their angles), and the same construction along the creases with the tangents of their
chains (where two creases meet at less than 30 degrees off a straight line). Planes stay
planes; a cylinder split into facets that turn by 22.5 degrees comes back within 0.2 % of
its radius.

A facet strip that turns by 30 degrees or more (a fillet of a quarter turn split into two
facets or fewer) is taken for a plane between two creases, as `detect_creases()` takes a
blend that one triangle spans.

\tparam TriangleMesh a model of `FaceListGraph` and `MutableFaceGraph` with an internal
        vertex point property map (`CGAL::Surface_mesh`, `CGAL::Polyhedron_3`)

\param tm the tessellation
\param refined receives the refined mesh (its previous content is cleared); must not be `tm`
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{target_edge_length}
    \cgalParamDescription{the edge length of the refined mesh}
    \cgalParamType{`double`}
    \cgalParamDefault{the 5th percentile of the edge lengths of `tm` (the chords of its
      tightest curves), but not less than a quarter of the tightest radius its facets stand
      for (the 5th percentile, over the edges that turn by 0.5 to 30 degrees, of the widths
      of their two facets over twice the turn), enlarged where needed so that `refined` has
      at most about `maximum_number_of_faces` faces}
  \cgalParamNEnd
  \cgalParamNBegin{maximum_number_of_faces}
    \cgalParamDescription{the most faces the default edge length gives `refined`}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{300,000, or the number of faces of `tm` if that is more (the remeshing
      makes some 10,000 to 20,000 faces a second)}
  \cgalParamNEnd
  \cgalParamNBegin{number_of_iterations}
    \cgalParamDescription{the iterations of `isotropic_remeshing()`}
    \cgalParamType{`unsigned int`}
    \cgalParamDefault{3}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{the points of the vertices of `tm`}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns per face of `refined`, by its index (`get_initialized_face_index_map(refined)`),
the face of `tm` it lies on, to carry the results back to `tm` or to the faces of a file

\throws Invalid_input for a mesh that `compute_feature_graph()` refuses, for `refined`
being `tm`, and for a `target_edge_length` that is not a positive number
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>
refine_tessellation(const TriangleMesh& tm, TriangleMesh& refined, const NamedParameters& np = parameters::default_values())
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;
  typedef typename Graph_traits::edge_descriptor edge_descriptor;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using internal::Vec3;
  const char* where = "refine_tessellation";
  if(&tm == &refined) throw Invalid_input(std::string(where) + ": the refined mesh must not be the input mesh");
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type Vertex_point_map;
  const Vertex_point_map vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, tm));
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  internal::check_input_mesh(tm, vpm, where);
  const auto eim = CGAL::get_initialized_edge_index_map(tm);
  const auto him = CGAL::get_initialized_halfedge_index_map(tm);
  auto point = [&](vertex_descriptor v) { return Vec3::from(get(vpm, v)); };

  // the edge length
  double length = choose_parameter(get_parameter(np, internal_np::target_edge_length), 0.);
  if constexpr(!parameters::is_default_parameter<NamedParameters, internal_np::target_edge_length_t>::value)
  {
    if(!(length > 0) || !std::isfinite(length))
      throw Invalid_input(std::string(where) + ": target_edge_length must be a positive number, not " + std::to_string(length));
  }
  else
  {
    std::vector<double> lengths;
    lengths.reserve(num_edges(tm));
    for(edge_descriptor e : edges(tm)) lengths.push_back(distance(point(source(e, tm)), point(target(e, tm))));
    const std::size_t k = std::size_t(internal::refined_edge_quantile * double(lengths.size()));
    std::nth_element(lengths.begin(), lengths.begin() + k, lengths.end());
    length = lengths[k];
    // the tightest radius of the curved faces: across an edge that turns by theta (less
    // than a crease), its two facets, of widths w1 and w2 across it, stand for an arc of
    // radius about (w1 + w2) / (2 theta); an export finer than a quarter of that radius
    // needs no finer refinement
    {
      const double lowest = internal::smallest_facet_turn * M_PI / 180, highest = internal::tessellation_crease_angle * M_PI / 180;
      std::vector<double> radii;
      for(edge_descriptor e : edges(tm))
      {
        const halfedge_descriptor h = halfedge(e, tm), o = opposite(h, tm);
        if(is_border(h, tm) || is_border(o, tm)) continue;
        const internal::Vec3 a = point(source(h, tm)), b = point(target(h, tm));
        const internal::Vec3 c = point(target(next(h, tm), tm)), d = point(target(next(o, tm), tm));
        const internal::Vec3 n1 = cross(b - a, c - a), n2 = cross(a - b, d - b);
        const double l = distance(a, b), s1 = norm(n1), s2 = norm(n2);
        if(!(l > 0) || !(s1 > 0) || !(s2 > 0)) continue;
        const double theta = std::acos((std::max)(-1., (std::min)(1., dot(n1, n2) / (s1 * s2))));
        if(theta < lowest || theta >= highest) continue;
        radii.push_back((s1 / l + s2 / l) / (2 * theta)); // s / l: the height of a facet over the edge
      }
      if(!radii.empty())
      {
        const std::size_t q = std::size_t(internal::tightest_radius_quantile * double(radii.size()));
        std::nth_element(radii.begin(), radii.begin() + q, radii.end());
        length = (std::max)(length, radii[q] / internal::refined_edges_per_radius);
      }
    }
    double area = 0;
    for(face_descriptor f : faces(tm))
    {
      const halfedge_descriptor h = halfedge(f, tm);
      area += 0.5 * norm(cross(point(target(h, tm)) - point(source(h, tm)), point(target(next(h, tm), tm)) - point(source(h, tm))));
    }
    const std::size_t most = choose_parameter(get_parameter(np, internal_np::maximum_number_of_faces),
                                              (std::max)(internal::default_maximum_refined_faces, std::size_t(num_faces(tm))));
    // an equilateral triangle of edge l has the area sqrt(3) / 4 l^2
    length = (std::max)(length, std::sqrt(4 * area / (std::sqrt(3.) * double((std::max<std::size_t>)(1, most)))) /
                                  internal::remeshed_edge_ratio);
  }

  // the creases of the tessellation: edges that turn by the crease angle or more, and the border
  std::vector<char> crease(num_edges(tm), 0);
  {
    const double turn = std::cos(internal::tessellation_crease_angle * M_PI / 180);
    const internal::Face_geometry<TriangleMesh, Vertex_point_map> geometry(tm, vpm);
    for(edge_descriptor e : edges(tm))
    {
      const halfedge_descriptor h = halfedge(e, tm);
      crease[get(eim, e)] = is_border(e, tm) || dot(geometry.normal(face(h, tm)), geometry.normal(face(opposite(h, tm), tm))) <= turn;
    }
  }
  auto is_crease = [&](halfedge_descriptor h) { return crease[get(eim, edge(h, tm))] != 0; };
  const internal::Phong_surface<TriangleMesh, Vertex_point_map, decltype(him), decltype(is_crease)> smooth(
    tm, vpm, him, is_crease, internal::tessellation_crease_angle);

  // the remeshing, on a copy whose vertices from tm and creases are constrained
  TriangleMesh work;
  std::vector<std::pair<halfedge_descriptor, halfedge_descriptor>> copied; // (in tm, in work)
  CGAL::copy_face_graph(tm, work, CGAL::parameters::vertex_point_map(vpm).halfedge_to_halfedge_output_iterator(std::back_inserter(copied)));
  auto constrained_edge = get(CGAL::dynamic_edge_property_t<bool>(), work);
  auto constrained_vertex = get(CGAL::dynamic_vertex_property_t<bool>(), work);
  for(edge_descriptor e : edges(work)) put(constrained_edge, e, false);
  for(vertex_descriptor v : vertices(work)) put(constrained_vertex, v, false);
  for(const auto& hh : copied)
  {
    put(constrained_vertex, target(hh.second, work), true);
    if(is_crease(hh.first)) put(constrained_edge, edge(hh.second, work), true);
  }
  CGAL::Polygon_mesh_processing::isotropic_remeshing(
    faces(work), length, work,
    CGAL::parameters::number_of_iterations(choose_parameter(get_parameter(np, internal_np::number_of_iterations), 3u))
      .edge_is_constrained_map(constrained_edge)
      .vertex_is_constrained_map(constrained_vertex)
      .protect_constraints(false));

  // the new vertices onto the smooth surface: on a crease along it, elsewhere over the face of tm they lie on
  const internal::Surface_projection<TriangleMesh, Vertex_point_map, Kernel> on_tm(tm, vpm);
  const auto work_vpm = get(CGAL::vertex_point, work);
  std::vector<std::pair<vertex_descriptor, Vec3>> moved;
  for(vertex_descriptor v : vertices(work))
  {
    if(get(constrained_vertex, v)) continue;
    const Vec3 p = Vec3::from(get(work_vpm, v));
    const auto l = on_tm.project(p);
    std::array<double, 3> w;
    for(int k = 0; k < 3; ++k) w[k] = CGAL::to_double(l.second[k]);
    bool on_crease = false;
    for(halfedge_descriptor g : halfedges_around_target(halfedge(v, work), work))
      on_crease = on_crease || get(constrained_edge, edge(g, work));
    Vec3 q = smooth.surface_point(l.first, w);
    if(on_crease)
    {
      // the edge of the face the point lies on: opposite its smallest weight
      const int k = int(std::min_element(w.begin(), w.end()) - w.begin());
      halfedge_descriptor h = halfedge(l.first, tm); // from corner 0 to corner 1
      for(int i = 0; i < (k + 1) % 3; ++i) h = next(h, tm); // from corner k + 1 to corner k + 2
      const double a = w[(k + 1) % 3], b = w[(k + 2) % 3];
      if(is_crease(h) && a + b > 0) q = smooth.crease_point(h, b / (a + b));
    }
    moved.emplace_back(v, q);
  }
  for(const auto& vq : moved) put(work_vpm, vq.first, Point(vq.second.x, vq.second.y, vq.second.z));

  // the result, without the removed elements of the copy; the face of tm under each face
  clear(refined);
  CGAL::copy_face_graph(work, refined);
  const auto fim = CGAL::get_initialized_face_index_map(refined);
  const auto refined_vpm = get(CGAL::vertex_point, refined);
  std::vector<face_descriptor> source_face(num_faces(refined), Graph_traits::null_face());
  for(face_descriptor f : faces(refined))
  {
    const halfedge_descriptor h = halfedge(f, refined);
    const Vec3 c = (Vec3::from(get(refined_vpm, source(h, refined))) + Vec3::from(get(refined_vpm, target(h, refined))) +
                    Vec3::from(get(refined_vpm, target(next(h, refined), refined)))) / 3.;
    source_face[get(fim, f)] = on_tm.project(c).first;
  }
  return source_face;
}

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
