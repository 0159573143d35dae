// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What each cell of a labelled mesh is: the surface fitted to it, the radius of a blend,
// its area and the cells beside it.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_FIT_CELL_GEOMETRY_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_FIT_CELL_GEOMETRY_H

#include <CGAL/Surface_mesh_patch_layout/Cell_geometry.h>
#include <CGAL/Surface_mesh_patch_layout/Patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/internal/cell_boundaries.h>
#include <CGAL/Surface_mesh_patch_layout/internal/fillet_spine.h>
#include <CGAL/Surface_mesh_patch_layout/internal/input_checks.h>
#include <CGAL/Surface_mesh_patch_layout/internal/parameter_checks.h>
#include <CGAL/Surface_mesh_patch_layout/internal/surface_fits.h>
#include <CGAL/Surface_mesh_patch_layout/internal/tangent_blend.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <CGAL/tags.h>
#include <CGAL/use.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Surface_mesh_patch_layout {

namespace internal {

// Radians: a fit's normals agree with the vertex normals as closely as the closest fit's
// where their RMS angles differ by at most 10 % and this (a degree), as its distances do
// within 10 % and a hundredth of an edge length.
constexpr double normal_agreement = M_PI / 180;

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
sphere, cylinder, cone or torus that fits it, the radius of a blend, the path and length
of a fillet, and the cells beside it in order around it.
The mesh is typically the output of `split_along_patch_layout()` (whose cells are exact
face sets) or a mesh labelled by `label_faces_with_patch_layout()`, but any labelling
will do.

Each cell is fitted with a plane (least squares on its vertices), a sphere (algebraic fit
refined by Gauss-Newton steps on the geometric distances), a cylinder (its axis the
direction its face normals are orthogonal to, its section a circle fitted to the vertices
projected along it) and a cone (its axis the direction its face normals make a constant
angle with, its apex the point nearest to all tangent planes); a blend also with a torus
(from the circle of its balls' centres). The surface reported is the one of fewest
parameters (plane, sphere, cylinder, cone, torus) whose RMS distance to the vertices is
within 1.1 times the best fit's (plus a hundredth of the mean edge length), so that a
fit with more freedom is taken only where it fits clearly better, and whose normals at
the vertices agree with the vertex normals (RMS angle) within 1.1 times the closest of
those fits' (plus a degree): the vertices of a cylinder or a cone meshed as one strip of
triangles between its rims, as CAD systems export them, lie on two coaxial circles,
which a sphere passes through too, but the faces between them turn as the cylinder's or
the cone's do. It is FREE_FORM when
even the best fit is farther than `fitting_tolerance`. The vertices weigh a third of the
area of their faces in the cell. A face patch may reach into the blends beside it, and
the vertices that `split_along_patch_layout()` puts on the mesh's faces lie on their
chords, inside a curved surface: each fit is made again without the vertices and faces
beyond two robust standard deviations of the fit before (at least half the tolerance),
until that band stops shrinking; a face patch is judged by the RMS distance of the
vertices left where they are at least half of it (`Cell_geometry::outlier_share`): its
surface is what most of it is.

Fillets and node patches also get the radius of the balls whose envelope they are
(`Cell_geometry::blend_radius`): a fillet of constant radius `r` along an edge is the
surface swept by a ball of radius `r`, so every vertex moved by `r` against its normal
lands on the ball's path; the radius is the one that brings the moved vertices closest to
a line or a circle (a fillet along a straight edge or a circular one). A fillet's spine
follows the balls' centres along it from one end to the other, station by station (by
the distance along the cell's edges from its first end, or by the angle about its centre
for a ring), each station with its own radius (the circle through the positions of its
vertices, whose centre and radius may vary along the station, where it agrees with the
radius its normals give: the normals of a fillet a few edges wide turn too little across
it), so that a variable-radius fillet gets its two end radii (a robust parabola, or a
line where the stations show no bend, through the stations next to each end, taken at
the end) and its range of radii (`Cell_geometry::end_radii`,
`Cell_geometry::radius_range`).

The topology comes from the labels alone: the boundary of every cell walked as loops of
runs of one neighbour each, the neighbours with the length and the mean dihedral angle of
the boundary shared with each (the angle of a crease between two face patches, about 0
where a fillet meets the faces it is tangent to), the two face patches every fillet
joins. Two cells touching along less than about an edge length meet, in the part, at a
point (a corner where several blends meet).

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
  \cgalParamNBegin{concurrency_tag}
    \cgalParamDescription{fits the cells in parallel with TBB, the largest first; the result is the same}
    \cgalParamType{`CGAL::Sequential_tag`, `CGAL::Parallel_tag` or `CGAL::Parallel_if_available_tag`}
    \cgalParamDefault{`CGAL::Sequential_tag`}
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

  typedef internal::Concurrency_tag_of<NamedParameters> Concurrency_tag;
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
  std::vector<Cell_type> type_of(number_of_cells, Cell_type::FACE_PATCH);
  for(std::size_t c = 0; c < number_of_cells; ++c)
    if(!faces_of(c).empty()) type_of[c] = get(face_type, faces_of(c).front());
  // the boundaries, and from them the neighbours
  const auto loops = cell_boundaries(tm, number_of_cells, [&](face_descriptor f) { return std::size_t(get(face_patch, f)); }, point);
  typedef Boundary_run<typename Graph_traits::halfedge_descriptor> Run;
  for(std::size_t c = 0; c < number_of_cells; ++c)
  {
    Cell_geometry<GT>& cell = out[c];
    cell.type = type_of[c];
    std::vector<Run> runs; // every run beside another cell, by neighbour
    for(const auto& loop : loops[c])
    {
      cell.boundary.emplace_back();
      for(const Run& r : loop)
      {
        Cell_boundary_run<typename GT::FT> run;
        run.cell = r.cell;
        run.length = r.length;
        cell.boundary.back().push_back(run);
        if(r.cell != Run::no_cell) runs.push_back(Run{r.cell, r.length, r.angle_times_length, {}});
      }
    }
    std::sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.cell < b.cell; });
    for(std::size_t k = 0; k < runs.size();)
    {
      Cell_neighbor<typename GT::FT> n;
      n.cell = runs[k].cell;
      double angle = 0;
      for(; k < runs.size() && runs[k].cell == n.cell; ++k) { n.length += runs[k].length; angle += runs[k].angle_times_length; }
      n.angle = n.length > 0 ? angle / n.length : 0;
      cell.neighbors.push_back(n);
    }
    if(cell.type != Cell_type::FILLET) continue;
    // the two face patches of the longest shared boundary
    std::vector<std::pair<double, std::size_t>> faces_beside;
    for(const auto& n : cell.neighbors)
      if(type_of[n.cell] == Cell_type::FACE_PATCH) faces_beside.emplace_back(n.length, n.cell);
    std::sort(faces_beside.rbegin(), faces_beside.rend());
    for(std::size_t k = 0; k < 2 && k < faces_beside.size(); ++k) cell.joined_faces[k] = faces_beside[k].second;
  }

  // what fitting one cell writes besides its Cell_geometry: one per thread
  struct Workspace
  {
    std::vector<std::size_t> slot;             // a vertex's sample in the current cell
    std::vector<vertex_descriptor> vertex_of;  // the vertex of a vertex index
    Surface_samples inner;                     // the samples inside the cell (inner_samples())
    explicit Workspace(std::size_t n) : slot(n, std::size_t(-1)), vertex_of(n) {}
  };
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
  // whether each sample of cell c (`used`: the vertex indices of the samples) is inside
  // it: at its boundary a vertex normal averages the faces of one side only and leans
  // into the cell by half a face's turn
  auto interior_samples = [&](const std::vector<std::size_t>& used, std::size_t c, const Workspace& ws) {
    std::vector<bool> interior(used.size(), true);
    for(std::size_t k = 0; k < used.size(); ++k)
      for(auto hd : halfedges_around_target(halfedge(ws.vertex_of[used[k]], tm), tm))
      {
        const face_descriptor g = face(hd, tm);
        if(g == Graph_traits::null_face() || get(face_patch, g) != c) { interior[k] = false; break; }
      }
    return interior;
  };
  // the samples inside the cell; all of them where too few are inside
  auto inner_samples = [&](const Surface_samples& s, const std::vector<bool>& interior, Workspace& ws) -> const Surface_samples& {
    Surface_samples& inner = ws.inner;
    inner = Surface_samples();
    for(std::size_t k = 0; k < interior.size(); ++k)
    {
      if(!interior[k]) continue;
      inner.point.push_back(s.point[k]);
      inner.point_weight.push_back(s.point_weight[k]);
      inner.point_normal.push_back(s.point_normal[k]);
    }
    return inner.point.size() >= 8 ? inner : s;
  };
  // the spine of fillet c from its samples (`ws.slot` holds their indices): its ends are the
  // runs of its longest boundary loop beside cells other than the two it joins, the two
  // longest groups of consecutive such runs; a fillet whose longest loop has none is a ring
  auto spine_of_fillet = [&](std::size_t c, const Surface_samples& s, const std::vector<bool>& interior,
                             const std::array<std::size_t, 2>& joined, double radius, const Workspace& ws) {
    const std::vector<std::size_t>& slot = ws.slot;
    std::vector<std::pair<std::size_t, std::size_t>> cell_edges;
    for(face_descriptor fd : faces_of(c))
      for(auto hd : halfedges_around_face(halfedge(fd, tm), tm))
        cell_edges.emplace_back(slot[get(vim, source(hd, tm))], slot[get(vim, target(hd, tm))]);
    std::vector<std::pair<double, std::vector<std::size_t>>> ends; // length, samples
    if(!loops[c].empty())
    {
      const auto& loop = loops[c].front();
      auto is_end = [&](const Run& r) { return r.cell != joined[0] && r.cell != joined[1]; };
      // start the walk after a side run, so that no group of end runs is split
      std::size_t k0 = 0;
      while(k0 < loop.size() && is_end(loop[k0])) ++k0;
      bool open = false;
      for(std::size_t i = 0; i < loop.size(); ++i)
      {
        const Run& r = loop[(k0 + i) % loop.size()];
        if(!is_end(r)) { open = false; continue; }
        if(!open) ends.emplace_back(0., std::vector<std::size_t>());
        open = true;
        ends.back().first += r.length;
        for(auto hd : r.halfedges)
          for(auto v : {source(hd, tm), target(hd, tm)}) ends.back().second.push_back(slot[get(vim, v)]);
      }
      std::sort(ends.begin(), ends.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    }
    const std::vector<std::size_t> none;
    const bool ring = ends.empty() && loops[c].size() >= 2;
    const std::vector<std::size_t>& start = ends.empty() ? none : ends[0].second;
    const std::vector<std::size_t>& finish = ends.size() < 2 ? none : ends[1].second;
    if(!ring && start.empty()) return Fillet_spine(); // one loop beside the two faces only: no ends to go from
    return fillet_spine(s, interior.empty() ? std::vector<bool>(s.point.size(), true) : interior, cell_edges, start, finish,
                        radius, (std::max)(0.5 * std::abs(radius), 2 * h));
  };
  // the surface fitted to each face patch (invalid for the other cells and where none fits)
  std::vector<Primitive_fit> face_fit(number_of_cells);
  // fits cell c: writes out[c] and face_fit[c] only, and reads face_fit of the face patches
  // a fillet joins
  auto fit_cell = [&](std::size_t c, Workspace& ws) {
    std::vector<std::size_t>& slot = ws.slot;
    Cell_geometry<GT>& cell = out[c];
    if(faces_of(c).empty()) return;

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
          ws.vertex_of[get(vim, v)] = v;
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

    const Cell_type type = type_of[c];
    const bool blend = type == Cell_type::FILLET || type == Cell_type::NODE_PATCH;
    // the primitives, in order of their number of parameters, fitted to at most a few
    // thousand of the cell's samples and measured on all; the torus where the cell is a
    // blend that no cylinder or sphere fits closely, or where none of the others fits
    // (its start is the spine of the blend)
    const Surface_samples few = subsample(s, 4000);
    Primitive_fit fits[5];
    const Surface_type types[5] = {Surface_type::PLANE, Surface_type::SPHERE, Surface_type::CYLINDER, Surface_type::CONE,
                                   Surface_type::TORUS};
    // how closely a fit follows the cell: the RMS distance of its vertices; of a face
    // patch, the RMS of those within the inlier band where at least half of it is
    auto quality = [&](const Primitive_fit& f) {
      return type == Cell_type::FACE_PATCH && f.outlier_share <= 0.5 ? f.inlier_rms : f.rms;
    };
    auto best_rms = [&]() {
      double best = std::numeric_limits<double>::infinity();
      for(const Primitive_fit& f : fits)
        if(f.valid) best = (std::min)(best, quality(f));
      return best;
    };
    // the first that fits within 1.1 times the best RMS, or a hundredth of an edge length,
    // and whose normals agree with the vertex normals within 1.1 times the closest of
    // those, or a degree
    auto choose = [&](double best) {
      if(!(best <= tolerance)) return -1;
      auto close = [&](const Primitive_fit& f) { return f.valid && quality(f) <= 1.1 * best + 0.01 * h; };
      double best_normal = std::numeric_limits<double>::infinity();
      for(const Primitive_fit& f : fits)
        if(close(f)) best_normal = (std::min)(best_normal, f.normal_rms);
      for(int k = 0; k < 5; ++k)
        if(close(fits[k]) && fits[k].normal_rms <= 1.1 * best_normal + normal_agreement) return k;
      return -1;
    };
    // in turn, until one fits within a hundredth of an edge length: none after it can be
    // chosen, and none before it can be with a better best
    auto fit_of_kind = [](const Surface_samples& x, int k) {
      return k == 0 ? fit_plane(x) : k == 1 ? fit_sphere(x) : k == 2 ? fit_cylinder(x) : fit_cone(x);
    };
    for(int k = 0; k < 4; ++k)
    {
      fits[k] = fit_of_kind(few, k);
      measure_on(few, fits[k]);
      if(fits[k].valid)
      {
        // a face patch may reach into the blends beside it, and the vertices a cut put
        // on the mesh's faces lie on chords, inside a curved surface: fitted again
        // without the samples beyond the inlier band of the fit before, until the band
        // stops shrinking (on the subsample; measured on all samples at the end)
        double band = inlier_band(few, fits[k], 0.5 * tolerance);
        for(int round = 0; round < 4; ++round)
        {
          Primitive_fit refit = fit_of_kind(inliers_of(few, fits[k], band), k);
          measure_on(few, refit);
          if(!refit.valid) break;
          fits[k] = refit;
          const double next_band = inlier_band(few, fits[k], 0.5 * tolerance);
          const bool settled = next_band >= 0.9 * band;
          band = next_band;
          if(settled) break;
        }
        measure_with_inliers(s, fits[k], band);
        measure_normals(s, fits[k]);
      }
      if(fits[k].valid && quality(fits[k]) <= 0.01 * h && fits[k].normal_rms <= normal_agreement && choose(best_rms()) == k)
        break;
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
    std::vector<bool> interior;
    if(blend || simple < 0)
    {
      interior = interior_samples(used, c, ws);
      spine_samples = &inner_samples(s, interior, ws);
    }
    if(spine_samples && !(blend && round && quality(fits[simple]) <= 0.25 * tolerance))
    {
      const Surface_samples spine_few = subsample(*spine_samples, 4000);
      signed_blend = fit_blend_radius(spine_few, curvature_radius_of_cell(c), sign, spread);
      if(signed_blend != 0)
      {
        fits[4] = fit_torus(few, spine_of(spine_few, signed_blend), signed_blend);
        measure_on(s, fits[4]);
        measure_normals(s, fits[4]);
      }
    }
    else if(spine_samples)
    {
      signed_blend = sign * fits[simple].radius;
      spread = spine_residual(*spine_samples, signed_blend);
    }
    const int chosen = choose(best_rms());
    Primitive_fit f = chosen >= 0 ? fits[chosen] : fits[0];
    if(type == Cell_type::FACE_PATCH && chosen >= 0) face_fit[c] = f;
    // a fillet of constant radius is tangent to the faces it joins (see tangent_refit())
    if(type == Cell_type::FILLET && signed_blend != 0 && cell.joined_faces[0] < number_of_cells &&
       cell.joined_faces[1] < number_of_cells)
    {
      const Primitive_fit tangent =
          tangent_refit(f, face_fit[cell.joined_faces[0]], face_fit[cell.joined_faces[1]], few, 0.5 * tolerance);
      if(tangent.valid)
      {
        f = tangent;
        measure_on(s, f);
        signed_blend = (signed_blend > 0 ? 1. : -1.) * (f.kind == Fitted_kind::TORUS ? f.minor_radius : f.radius);
        if(spine_samples) spread = spine_residual(*spine_samples, signed_blend);
      }
    }
    cell.surface = chosen >= 0 ? types[chosen] : Surface_type::FREE_FORM;
    cell.point = to_point(chosen >= 0 || !fits[0].valid ? f.point : weighted_mean(s.point, s.point_weight));
    cell.axis = to_vector(f.axis);
    cell.radius = f.radius;
    cell.minor_radius = f.minor_radius;
    cell.half_angle = f.half_angle;
    cell.rms_distance = f.valid ? f.rms : 0;
    cell.max_distance = f.valid ? f.max : 0;
    if(type == Cell_type::FACE_PATCH && f.valid && std::isfinite(f.inlier_rms))
    {
      cell.inlier_rms_distance = f.inlier_rms;
      cell.outlier_share = f.outlier_share;
    }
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
    if(type == Cell_type::FILLET && cell.blend_radius != 0)
    {
      const Fillet_spine spine = spine_of_fillet(c, s, interior, cell.joined_faces, cell.blend_radius, ws);
      for(const Vec3& p : spine.points) cell.spine.push_back(to_point(p));
      cell.spine_length = spine.length;
      cell.end_radii = {{spine.radius_at_start, spine.radius_at_end}};
      cell.radius_range = {{spine.min_radius, spine.max_radius}};
    }
    for(std::size_t v : used) slot[v] = std::size_t(-1);
  };
  // the face patches first, then the blends, which read the surfaces of the faces they
  // join; within each, the cells are independent: in parallel, the largest first, as they
  // come free, each thread with a workspace of its own; the result is the same in either mode
  std::vector<std::size_t> order(number_of_cells);
  for(std::size_t c = 0; c < number_of_cells; ++c) order[c] = c;
  const auto blends = std::stable_partition(order.begin(), order.end(),
                                            [&](std::size_t c) { return type_of[c] == Cell_type::FACE_PATCH; });
#ifdef CGAL_LINKED_WITH_TBB
  if(std::is_convertible<Concurrency_tag, CGAL::Parallel_tag>::value)
  {
    const std::size_t number_of_face_patches = std::size_t(blends - order.begin());
    auto larger = [&](std::size_t a, std::size_t b) { return faces_of(a).size() > faces_of(b).size(); };
    std::stable_sort(order.begin(), blends, larger);
    std::stable_sort(blends, order.end(), larger);
    tbb::enumerable_thread_specific<Workspace> workspaces([&]() { return Workspace(num_vertices(tm)); });
    for(const auto& range : {std::make_pair(std::size_t(0), number_of_face_patches),
                             std::make_pair(number_of_face_patches, number_of_cells)})
      tbb::parallel_for(tbb::blocked_range<std::size_t>(range.first, range.second, 1),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          Workspace& ws = workspaces.local();
                          for(std::size_t i = r.begin(); i != r.end(); ++i) fit_cell(order[i], ws);
                        });
    return out;
  }
#else
  static_assert(!std::is_convertible<Concurrency_tag, CGAL::Parallel_tag>::value,
                "CGAL::Parallel_tag requested but TBB is not linked");
#endif
  CGAL_USE(blends);
  Workspace ws(num_vertices(tm));
  for(std::size_t c : order) fit_cell(c, ws);
  return out;
}

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
