// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What each cell of a labelled mesh is: the surface fitted to it, the radius of a blend,
// its area and the cells beside it.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_FIT_CELL_GEOMETRY_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_FIT_CELL_GEOMETRY_H

#include <CGAL/Surface_mesh_patch_layout/Patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/internal/input_checks.h>
#include <CGAL/Surface_mesh_patch_layout/internal/parameter_checks.h>
#include <CGAL/Surface_mesh_patch_layout/internal/surface_fits.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {

/// \ingroup PkgSurfaceMeshPatchLayoutRef
/// The kind of surface fitted to a cell (see `fit_cell_geometry()`).
enum class Surface_type : unsigned char
{
  PLANE = 0,    ///< `point` on it, `axis` its unit normal (oriented as the faces)
  CYLINDER = 1, ///< `point` on its axis, `axis` the unit axis, `radius`
  CONE = 2,     ///< `point` its apex, `axis` the unit axis pointing into the cone, `half_angle`
  SPHERE = 3,   ///< `point` its centre, `radius`
  TORUS = 4,    ///< `point` its centre, `axis` the unit axis, `radius` the major radius, `minor_radius`
  FREE_FORM = 5 ///< none of the above within the fitting tolerance
};

/// \ingroup PkgSurfaceMeshPatchLayoutRef
/// The name of a surface type: "plane", "cylinder", "cone", "sphere", "torus" or "free-form".
inline const char* surface_type_name(Surface_type t)
{
  switch(t)
  {
    case Surface_type::PLANE: return "plane";
    case Surface_type::CYLINDER: return "cylinder";
    case Surface_type::CONE: return "cone";
    case Surface_type::SPHERE: return "sphere";
    case Surface_type::TORUS: return "torus";
    default: return "free-form";
  }
}

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

The geometry of one cell of a labelled mesh, as `fit_cell_geometry()` finds it.

\tparam GeomTraits a model of `Kernel`
*/
template <class GeomTraits>
struct Cell_geometry
{
  typedef typename GeomTraits::FT FT;             ///< number type
  typedef typename GeomTraits::Point_3 Point_3;   ///< point type
  typedef typename GeomTraits::Vector_3 Vector_3; ///< vector type

  std::size_t number_of_faces = 0; ///< its faces
  FT area = 0;                     ///< the sum of their areas
  /// The surface of fewest parameters that fits its vertices about as well as any of
  /// plane, sphere, cylinder, cone and torus; FREE_FORM when none fits within the tolerance.
  Surface_type surface = Surface_type::FREE_FORM;
  Point_3 point;   ///< see `Surface_type`; for FREE_FORM, the area-weighted centroid
  Vector_3 axis;   ///< see `Surface_type`; for FREE_FORM, the normal of the least-squares plane
  FT radius = 0;     ///< CYLINDER and SPHERE: the radius; TORUS: the major radius
  FT minor_radius = 0; ///< TORUS: the minor radius
  FT half_angle = 0; ///< CONE: the angle between its axis and its surface lines, in radians
  FT rms_distance = 0; ///< the root mean square distance of its vertices to the surface (area-weighted; to the least-squares plane for FREE_FORM)
  FT max_distance = 0; ///< the largest distance of a vertex to the surface
  /// FILLET and NODE_PATCH cells: the radius of the balls whose envelope it is (a
  /// constant-radius blend along a straight or circular edge), positive where the cell is
  /// convex (its normals point away from the centres of the balls), negative where it is
  /// concave; 0 for other cells.
  FT blend_radius = 0;
  /// With `blend_radius`: the root mean square distance of the balls' centres (each vertex
  /// moved by the radius against its normal) to the line or circle they run along; small
  /// against the radius for a constant-radius blend, large for a variable one.
  FT blend_spread = 0;
  /// The cells that share an edge with it, by increasing index, with the length of the
  /// boundary shared with each.
  std::vector<std::pair<std::size_t, FT>> neighbors;
};

namespace internal {

// The curvature radius across a blend, to start the search of its ball radius: the
// dihedral angle over the distance of the face centroids, on the edges inside the cell,
// its 80th percentile (the directions across the blend, where it is largest).
inline double curvature_radius_of_edges(std::vector<double> curvature)
{
  if(curvature.empty()) return 0;
  const std::size_t k = std::min(curvature.size() - 1, std::size_t(0.8 * double(curvature.size())));
  std::nth_element(curvature.begin(), curvature.begin() + std::ptrdiff_t(k), curvature.end());
  return curvature[k] > 0 ? 1. / curvature[k] : 0.;
}

} // namespace internal

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Fits a surface to every cell of a labelled mesh and measures it: its area, the plane,
sphere, cylinder or cone that fits it, the radius of a blend, and the cells beside it.
The mesh is typically the output of `split_along_patch_layout()` (whose cells are exact
face sets) or a mesh labelled by `label_faces_with_patch_layout()`, but any labelling
will do.

Each cell is fitted with a plane (least squares on its vertices), a sphere (algebraic fit
refined by Gauss-Newton steps on the geometric distances), a cylinder (its axis the
direction its face normals are orthogonal to, its section a circle fitted to the vertices
projected along it) and a cone (its axis the direction its face normals make a constant
angle with, its apex the point nearest to all tangent planes). The surface reported is
the one of fewest parameters (plane, sphere, cylinder, cone) whose RMS distance to the
vertices is within 1.5 times the best fit's (plus a hundredth of the mean edge length), so
that a fit with more freedom is taken only where it fits clearly better; it is
FREE_FORM when even the best fit is farther than `fitting_tolerance`. The vertices
weigh a third of the area of their faces in the cell.

Fillets and node patches also get the radius of the balls whose envelope they are
(`Cell_geometry::blend_radius`): a fillet of constant radius `r` along an edge is the
surface swept by a ball of radius `r`, so every vertex moved by `r` against its normal
lands on the ball's path; the radius is the one that brings the moved vertices closest to
a line or a circle (a fillet along a straight edge or a circular one).

\tparam TriangleMesh a model of `FaceListGraph`
\tparam FacePatchMap a model of `ReadablePropertyMap` from faces to `std::size_t`, the cell of each face, in `[0, number_of_cells)`
\tparam FaceTypeMap a model of `ReadablePropertyMap` from faces to `Cell_type`

\param tm the labelled triangle mesh
\param face_patch the cell of every face
\param face_type the type of every face's cell (the same for all faces of a cell)
\param number_of_cells the number of cells (e.g. `layout.cells.size()`)
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{fitting_tolerance}
    \cgalParamDescription{the largest RMS distance of a cell's vertices to its fitted plane,
      sphere, cylinder or cone; a cell that no primitive fits as closely is FREE_FORM}
    \cgalParamType{`double`, positive}
    \cgalParamDefault{a tenth of the mean edge length of `tm`: above the deviation of the
      vertices of a mesh of the primitive and its noise, below that of a face with
      curvature the primitives do not have}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_point_map, face_index_map, geom_traits}
    \cgalParamDescription{as in `CGAL::Polygon_mesh_processing`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns one `Cell_geometry` per cell, by cell index (a cell with no face keeps the defaults)
\throws Invalid_input for an empty mesh or one that is not triangulated, a face whose
        cell is not below `number_of_cells`, and a `fitting_tolerance` that is not positive
        (faces of zero area, which the cut may leave, are accepted and weigh nothing)
*/
template <class TriangleMesh, class FacePatchMap, class FaceTypeMap, class NamedParameters = parameters::Default_named_parameters>
std::vector<Cell_geometry<typename GetGeomTraits<TriangleMesh, NamedParameters>::type>>
fit_cell_geometry(const TriangleMesh& tm, FacePatchMap face_patch, FaceTypeMap face_type, std::size_t number_of_cells,
                  const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using namespace internal;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;

  const char* where = "fit_cell_geometry";
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, tm));
  // the cut of split_along_patch_layout() may leave faces of zero area: they weigh nothing
  if(faces(tm).empty()) throw Invalid_input(std::string(where) + ": the mesh has no faces");
  if(!CGAL::is_triangle_mesh(tm))
    throw Invalid_input(std::string(where) + ": the mesh is not a triangle mesh (CGAL::Polygon_mesh_processing::triangulate_faces)");
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const double h = mean_edge_length(tm, vpm);
  const double tolerance = choose_parameter(get_parameter(np, internal_np::fitting_tolerance), 0.1 * h);
  check_range(where, "fitting_tolerance", tolerance, 0, std::numeric_limits<double>::max(), false, "the largest double");

  // the faces of every cell, in one array by cell
  std::vector<std::size_t> first(number_of_cells + 1, 0);
  for(face_descriptor f : faces(tm))
  {
    const std::size_t c = get(face_patch, f);
    if(c >= number_of_cells)
      throw Invalid_input(std::string(where) + ": a face's cell " + std::to_string(c) + " is not below number_of_cells (" +
                          std::to_string(number_of_cells) + ")");
    ++first[c + 1];
  }
  for(std::size_t c = 0; c < number_of_cells; ++c) first[c + 1] += first[c];
  std::vector<face_descriptor> by_cell(first.back());
  {
    std::vector<std::size_t> fill(first.begin(), first.end() - 1);
    for(face_descriptor f : faces(tm)) by_cell[fill[get(face_patch, f)]++] = f;
  }
  struct Faces_of_cell
  {
    const face_descriptor *b, *e;
    const face_descriptor* begin() const { return b; }
    const face_descriptor* end() const { return e; }
    std::size_t size() const { return std::size_t(e - b); }
    bool empty() const { return b == e; }
    face_descriptor front() const { return *b; }
  };
  auto faces_of = [&](std::size_t c) { return Faces_of_cell{by_cell.data() + first[c], by_cell.data() + first[c + 1]}; };
  auto point = [&](vertex_descriptor v) { return Vec3::from(get(vpm, v)); };
  auto to_point = [](const Vec3& p) { return typename GT::Point_3(p.x, p.y, p.z); };
  auto to_vector = [](const Vec3& v) { return typename GT::Vector_3(v.x, v.y, v.z); };

  std::vector<Cell_geometry<GT>> out(number_of_cells);
  // the neighbours: the edges whose faces lie in two cells
  std::vector<std::vector<std::pair<std::size_t, double>>> beside(number_of_cells);
  for(auto e : edges(tm))
  {
    const auto hd = halfedge(e, tm);
    const face_descriptor f = face(hd, tm), g = face(opposite(hd, tm), tm);
    if(f == Graph_traits::null_face() || g == Graph_traits::null_face()) continue;
    const std::size_t a = get(face_patch, f), b = get(face_patch, g);
    if(a == b) continue;
    const double len = distance(point(source(hd, tm)), point(target(hd, tm)));
    beside[a].emplace_back(b, len);
    beside[b].emplace_back(a, len);
  }

  std::vector<std::size_t> slot(num_vertices(tm), std::size_t(-1)); // a vertex's sample in the current cell
  std::vector<vertex_descriptor> vertex_of(num_vertices(tm));
  auto unit_normal = [&](face_descriptor f) {
    const auto hf = halfedge(f, tm);
    const Vec3 a = point(source(hf, tm));
    return normalized(cross(point(target(hf, tm)) - a, point(target(next(hf, tm), tm)) - a));
  };
  auto centroid = [&](face_descriptor f) {
    const auto hf = halfedge(f, tm);
    return (point(source(hf, tm)) + point(target(hf, tm)) + point(target(next(hf, tm), tm))) / 3.;
  };
  // the curvature radius across cell c, from the dihedral angles of its inner edges
  auto curvature_radius_of_cell = [&](std::size_t c) {
    std::vector<double> curvature;
    for(face_descriptor fd : faces_of(c))
      for(auto hd : halfedges_around_face(halfedge(fd, tm), tm))
      {
        const face_descriptor g = face(opposite(hd, tm), tm);
        if(g == Graph_traits::null_face() || get(face_patch, g) != c || get(fim, g) < get(fim, fd)) continue; // each edge once
        const double gap = distance(centroid(fd), centroid(g));
        if(gap > 0) curvature.push_back(std::acos(std::clamp(dot(unit_normal(fd), unit_normal(g)), -1., 1.)) / gap);
      }
    return curvature_radius_of_edges(std::move(curvature));
  };
  // the samples of the vertices inside cell c (`used`: the vertex indices of `s`): at its
  // boundary a vertex normal averages the faces of one side only and leans into the cell
  // by half a face's turn; all of them where too few are inside
  Surface_samples inner;
  auto inner_samples = [&](const Surface_samples& s, const std::vector<std::size_t>& used, std::size_t c) -> const Surface_samples& {
    inner = Surface_samples();
    for(std::size_t k = 0; k < used.size(); ++k)
    {
      bool interior = true;
      for(auto hd : halfedges_around_target(halfedge(vertex_of[used[k]], tm), tm))
      {
        const face_descriptor g = face(hd, tm);
        if(g == Graph_traits::null_face() || get(face_patch, g) != c) { interior = false; break; }
      }
      if(!interior) continue;
      inner.point.push_back(s.point[k]);
      inner.point_weight.push_back(s.point_weight[k]);
      inner.point_normal.push_back(s.point_normal[k]);
    }
    return inner.point.size() >= 8 ? inner : s;
  };
  for(std::size_t c = 0; c < number_of_cells; ++c)
  {
    Cell_geometry<GT>& cell = out[c];
    std::sort(beside[c].begin(), beside[c].end());
    for(const auto& n : beside[c])
    {
      if(!cell.neighbors.empty() && cell.neighbors.back().first == n.first) cell.neighbors.back().second += n.second;
      else cell.neighbors.emplace_back(n.first, n.second);
    }
    if(faces_of(c).empty()) continue;

    Surface_samples s;
    const std::size_t nf = faces_of(c).size();
    for(auto* v : {&s.normal, &s.face_centroid}) v->reserve(nf);
    s.face_area.reserve(nf);
    // a disc of n faces has about n / 2 vertices, a strip up to n
    for(auto* v : {&s.point, &s.point_normal}) v->reserve(nf + 2);
    s.point_weight.reserve(nf + 2);
    std::vector<std::size_t> used;
    double area = 0;
    for(face_descriptor f : faces_of(c))
    {
      const auto hf = halfedge(f, tm);
      const vertex_descriptor corner[3] = {source(hf, tm), target(hf, tm), target(next(hf, tm), tm)};
      const Vec3 a = point(corner[0]), b = point(corner[1]), d = point(corner[2]);
      const Vec3 n = cross(b - a, d - a);
      const double fa = 0.5 * norm(n);
      area += fa;
      s.normal.push_back(normalized(n));
      s.face_area.push_back(fa);
      s.face_centroid.push_back((a + b + d) / 3.);
      for(vertex_descriptor v : corner)
      {
        std::size_t& k = slot[get(vim, v)];
        if(k == std::size_t(-1))
        {
          k = s.point.size();
          used.push_back(get(vim, v));
          vertex_of[get(vim, v)] = v;
          s.point.push_back(point(v));
          s.point_weight.push_back(0.);
          s.point_normal.push_back(Vec3());
        }
        s.point_weight[k] += fa / 3.;
        s.point_normal[k] += n; // area-weighted
      }
    }
    for(Vec3& n : s.point_normal) n = normalized(n);
    cell.number_of_faces = faces_of(c).size();
    cell.area = area;

    const Cell_type type = get(face_type, faces_of(c).front());
    const bool blend = type == Cell_type::FILLET || type == Cell_type::NODE_PATCH;
    // the primitives, in order of their number of parameters, fitted to at most a few
    // thousand of the cell's samples and measured on all; the torus where the cell is a
    // blend that no cylinder or sphere fits closely, or where none of the others fits
    // (its start is the spine of the blend)
    const Surface_samples few = subsample(s, 4000);
    Primitive_fit fits[5];
    const Surface_type types[5] = {Surface_type::PLANE, Surface_type::SPHERE, Surface_type::CYLINDER, Surface_type::CONE,
                                   Surface_type::TORUS};
    auto best_rms = [&]() {
      double best = std::numeric_limits<double>::infinity();
      for(const Primitive_fit& f : fits)
        if(f.valid) best = (std::min)(best, f.rms);
      return best;
    };
    // the first that fits within 1.1 times the best RMS, or a hundredth of an edge length
    auto choose = [&](double best) {
      if(!(best <= tolerance)) return -1;
      for(int k = 0; k < 5; ++k)
        if(fits[k].valid && fits[k].rms <= 1.1 * best + 0.01 * h) return k;
      return -1;
    };
    // in turn, until one fits within a hundredth of an edge length: none after it can be
    // chosen, and none before it can be with a better best
    for(int k = 0; k < 4; ++k)
    {
      fits[k] = k == 0 ? fit_plane(few) : k == 1 ? fit_sphere(few) : k == 2 ? fit_cylinder(few) : fit_cone(few);
      measure_on(s, fits[k]);
      if(fits[k].valid && fits[k].rms <= 0.01 * h && choose(best_rms()) == k) break;
    }
    const int simple = choose(best_rms());
    const bool round = simple == 1 || simple == 2; // a sphere or a cylinder
    // convex or concave: the vertex normals diverge or converge along the cell's edges
    double divergence = 0;
    for(face_descriptor fd : faces_of(c))
      for(auto hd : halfedges_around_face(halfedge(fd, tm), tm))
      {
        const std::size_t a = slot[get(vim, source(hd, tm))], b = slot[get(vim, target(hd, tm))];
        divergence += dot(s.point[b] - s.point[a], s.point_normal[b] - s.point_normal[a]);
      }
    const double sign = divergence >= 0 ? 1. : -1.;
    double signed_blend = 0, spread = 0;
    const Surface_samples* spine_samples = nullptr;
    if(blend || simple < 0)
      spine_samples = &inner_samples(s, used, c);
    if(spine_samples && !(blend && round && fits[simple].rms <= 0.25 * tolerance))
    {
      const Surface_samples spine_few = subsample(*spine_samples, 4000);
      signed_blend = fit_blend_radius(spine_few, curvature_radius_of_cell(c), sign, spread);
      if(signed_blend != 0)
      {
        fits[4] = fit_torus(few, spine_of(spine_few, signed_blend), signed_blend);
        measure_on(s, fits[4]);
      }
    }
    else if(spine_samples)
    {
      signed_blend = sign * fits[simple].radius;
      spread = spine_residual(*spine_samples, signed_blend);
    }
    const int chosen = choose(best_rms());
    const Primitive_fit& f = chosen >= 0 ? fits[chosen] : fits[0];
    cell.surface = chosen >= 0 ? types[chosen] : Surface_type::FREE_FORM;
    cell.point = to_point(chosen >= 0 || !fits[0].valid ? f.point : weighted_mean(s.point, s.point_weight));
    cell.axis = to_vector(f.axis);
    cell.radius = f.radius;
    cell.minor_radius = f.minor_radius;
    cell.half_angle = f.half_angle;
    cell.rms_distance = f.valid ? f.rms : 0;
    cell.max_distance = f.valid ? f.max : 0;
    if(blend && signed_blend != 0)
    {
      // the radius of the fitted surface where it is one of constant radius (a fit to the
      // positions, which noise disturbs less than the normals the spine is found with)
      const double sign = signed_blend > 0 ? 1. : -1.;
      double r = std::abs(signed_blend);
      if(cell.surface == Surface_type::CYLINDER || cell.surface == Surface_type::SPHERE) r = f.radius;
      else if(cell.surface == Surface_type::TORUS) r = f.minor_radius;
      cell.blend_radius = sign * r;
      cell.blend_spread = std::isfinite(spread) ? spread : 0;
    }
    for(std::size_t v : used) slot[v] = std::size_t(-1);
  }
  return out;
}

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
