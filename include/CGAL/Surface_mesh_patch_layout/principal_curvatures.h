// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 1 of the pipeline (paper §3.1): principal curvatures and directions per vertex,
// estimated with the normal-cycle curvature tensor of Cohen-Steiner and Morvan (no
// fitting), and their average per face.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_PRINCIPAL_CURVATURES_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_PRINCIPAL_CURVATURES_H

#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/internal/crease_cut.h>
#include <CGAL/Surface_mesh_patch_layout/internal/curvature_classes.h>
#include <CGAL/Surface_mesh_patch_layout/internal/face_geometry.h>
#include <CGAL/Surface_mesh_patch_layout/internal/input_checks.h>
#include <CGAL/Surface_mesh_patch_layout/internal/large_arrays.h>
#include <CGAL/Surface_mesh_patch_layout/internal/normal_cycle_diffusion.h>
#include <CGAL/Surface_mesh_patch_layout/internal/parameter_checks.h>
#include <CGAL/Surface_mesh_patch_layout/internal/principal_frame.h>
#include <CGAL/Surface_mesh_patch_layout/internal/parallel_for.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/tags.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

The principal curvatures and directions at a point of a surface.

Curvatures are signed: with outward-oriented faces, a convex part has positive
curvature. They are ordered by magnitude, `abs(k_max) >= abs(k_min)`, as in the paper:
`k_max` is the curvature across a fillet, `k_min` the one along it.
The directions are unit vectors in the tangent plane, `d_max` orthogonal to `d_min`,
each defined up to sign.

\tparam GeomTraits a model of `Kernel`
*/
template <class GeomTraits>
struct Principal_curvatures
{
  typedef typename GeomTraits::FT FT;             ///< number type
  typedef typename GeomTraits::Vector_3 Vector_3; ///< vector type

  FT k_max = FT(0);                   ///< curvature of largest magnitude
  FT k_min = FT(0);                   ///< curvature of smallest magnitude
  Vector_3 d_max = Vector_3(0, 0, 0); ///< unit direction of `k_max`
  Vector_3 d_min = Vector_3(0, 0, 0); ///< unit direction of `k_min`

  /// Gaussian curvature `k_max * k_min`.
  FT gaussian_curvature() const { return k_max * k_min; }
  /// Mean curvature `(k_max + k_min) / 2`.
  FT mean_curvature() const { return (k_max + k_min) / FT(2); }
  /// `abs(k_max - k_min)`: how well the principal directions are defined (paper §3.3).
  FT anisotropy() const { return CGAL::abs(k_max - k_min); }
};

namespace internal {

template <class GT>
Principal_curvatures<GT> to_principal_curvatures(const Principal_frame& f)
{
  typedef typename GT::Vector_3 Vector_3;
  Principal_curvatures<GT> c;
  c.k_max = f.k_max;
  c.k_min = f.k_min;
  c.d_max = Vector_3(f.d_max.x, f.d_max.y, f.d_max.z);
  c.d_min = Vector_3(f.d_min.x, f.d_min.y, f.d_min.z);
  return c;
}

template <class GT>
Principal_frame to_principal_frame(const Principal_curvatures<GT>& c)
{
  Principal_frame f;
  f.k_max = CGAL::to_double(c.k_max);
  f.k_min = CGAL::to_double(c.k_min);
  f.d_max = Vec3::from(c.d_max);
  f.d_min = Vec3::from(c.d_min);
  return f;
}

// A read-write property map over frames stored in float, by the index of its keys
// (vertices or faces): it reads and writes them as the kernel's type.
template <class GT, class IndexMap>
struct Stored_frame_map
{
  typedef typename boost::property_traits<IndexMap>::key_type key_type;
  typedef Principal_curvatures<GT> value_type;
  typedef value_type reference;
  typedef boost::read_write_property_map_tag category;
  std::vector<Stored_frame>* frames;
  IndexMap index;
  friend value_type get(const Stored_frame_map& m, key_type k)
  { return to_principal_curvatures<GT>((*m.frames)[get(m.index, k)].frame()); }
  friend void put(const Stored_frame_map& m, key_type k, const value_type& c)
  { (*m.frames)[get(m.index, k)] = to_principal_frame(c); }
};

// The diffusion of estimate_vertex_principal_curvatures() with its named parameters;
// `emit(diffusion)` reads the result (frames by diffusion position). Returns the radius used.
template <class TriangleMesh, class NamedParameters, class Emit>
double diffuse_vertex_curvatures(const TriangleMesh& tm, const NamedParameters& np, const char* where, Emit emit)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef internal::Concurrency_tag_of<NamedParameters> Concurrency_tag;

  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  check_input_mesh<Concurrency_tag>(tm, vpm, where);
  const bool adapt_to_noise = parameters::is_default_parameter<NamedParameters, internal_np::ball_radius_t>::value;
  const double h = mean_edge_length<Concurrency_tag>(tm, vpm);
  const double radius = choose_parameter(get_parameter(np, internal_np::ball_radius), 2. * h); // default_curvature_ball_radius()
  check_range(where, "ball_radius", radius, 0, largest_ball_radius(h), false, "50 times the mean edge length");

  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  Normal_cycle_diffusion<TriangleMesh, std::decay_t<decltype(vpm)>, std::decay_t<decltype(vim)>> diffusion(tm, vpm, vim,
                                                                                                                   Concurrency_tag());
  auto steps_for = [&](double r) { return std::max<std::size_t>(1, std::size_t(std::lround((r / h) * (r / h)))); };

  if(!adapt_to_noise)
  {
    diffusion.template diffuse_until<Concurrency_tag>(steps_for(radius));
    emit(diffusion);
    return radius;
  }

  // How far apart the flat and the curved faces' |k_max| are after the steps done so far.
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const std::vector<float> face_area = face_areas<Concurrency_tag>(tm, vpm, fim);
  auto class_separation = [&]() {
    std::vector<float> face_k = large_array<float>(num_faces(tm));
    std::vector<std::array<float, 2>> vertex_k = large_array<std::array<float, 2>>(diffusion.size());
    parallel_for<Concurrency_tag>(diffusion.size(), [&](std::size_t i) {
      const Principal_frame frame = diffusion.frame(i);
      vertex_k[i] = {float(frame.k_max), float(frame.k_min)};
    });
    parallel_for_each_in<Concurrency_tag>(faces(tm), [&](const auto f) {
      const auto hf = halfedge(f, tm);
      double k1 = 0, k2 = 0;
      for(const auto v : {source(hf, tm), target(hf, tm), target(next(hf, tm), tm)})
      {
        k1 += vertex_k[diffusion.position(v)][0] / 3.;
        k2 += vertex_k[diffusion.position(v)][1] / 3.;
      }
      face_k[get(fim, f)] = float(std::max(std::abs(k1), std::abs(k2)));
    });
    return split_curvature_classes(face_k, face_area, h).separation();
  };
  // A clean mesh takes the finest kernel, one step (about an edge length): a plane strip
  // between two fillets only a few edges wide keeps flat faces in its middle, which the
  // kernel of the default radius blurs away.
  diffusion.template diffuse_until<Concurrency_tag>(1);
  if(class_separation() >= clean_mesh_separation)
  {
    emit(diffusion);
    return h;
  }
  // Noise raises the curvature of the flat faces towards that of the blends; the
  // diffusion goes on from the default radius (the same steps as a larger radius) until
  // the two classes of face curvature are clearly apart again, or the radius reaches
  // twice the default.
  double used = radius;
  for(double factor = 1.25; ; factor *= 1.25)
  {
    diffusion.template diffuse_until<Concurrency_tag>(steps_for(used));
    if(used >= 2 * radius) break;
    // one class only (a sphere, a torus: nothing to tell apart), or two clearly apart
    const double separation = class_separation();
    if(separation < single_class_separation || separation >= noise_free_separation) break;
    used = std::min(radius * factor, 2 * radius);
  }
  emit(diffusion);
  return used;
}

} // namespace internal

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

A read-write property map of `Principal_curvatures<GeomTraits>` that stores them in
single precision: 32 bytes a key instead of the 64 of `Principal_curvatures` with a
double kernel. The stages of the pipeline keep the curvatures they read from a
`face_curvature_map` in single precision, so that this map as the `face_curvature_map`
(e.g. filled by `estimate_face_principal_curvatures()`) changes no result of theirs and
halves the memory of the caller's curvatures. Copies share their storage.

\tparam GeomTraits a model of `Kernel`
\tparam IndexMap a readable property map from the keys (faces or vertices) to indices in
        `[0, n)`, e.g. `boost::property_map<Mesh, boost::face_index_t>::const_type`
*/
template <class GeomTraits, class IndexMap>
class Single_precision_curvature_map
{
public:
  typedef typename boost::property_traits<IndexMap>::key_type key_type; ///< a face or vertex descriptor
  typedef Principal_curvatures<GeomTraits> value_type;                  ///< read and written as this
  typedef value_type reference;                                         ///< `get()` returns a value
  typedef boost::read_write_property_map_tag category;                  ///< readable and writable

  /// a map of no key, holding no memory (assigning it to a map frees that map's storage if no copy shares it)
  Single_precision_curvature_map() = default;
  /// a map of `n` keys (zero curvatures), indexed by `index`
  Single_precision_curvature_map(std::size_t n, IndexMap index)
    : m_frames(std::make_shared<std::vector<internal::Stored_frame>>(internal::large_array<internal::Stored_frame>(n))), m_index(index)
  {}

  /// the curvatures of `k`, in the precision of `GeomTraits::FT`
  friend value_type get(const Single_precision_curvature_map& m, key_type k)
  { return internal::to_principal_curvatures<GeomTraits>((*m.m_frames)[get(m.m_index, k)].frame()); }
  /// stores `c` as the curvatures of `k`, rounded to single precision
  friend void put(const Single_precision_curvature_map& m, key_type k, const value_type& c)
  { (*m.m_frames)[get(m.m_index, k)] = internal::to_principal_frame(c); }

private:
  std::shared_ptr<std::vector<internal::Stored_frame>> m_frames;
  IndexMap m_index;
};

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Returns the radius of the neighbourhood over which
`estimate_vertex_principal_curvatures()` integrates the curvature tensor on a noisy mesh
when it is given no radius, before it enlarges it to the noise: twice the mean edge
length of `tm`. It adapts to the sampling of the mesh and to its scale. On a clean mesh
that function takes half of it, the mean edge length.

\tparam TriangleMesh a model of `FaceListGraph`
\tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

\param tm the mesh
\param np optional `vertex_point_map`
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
double default_curvature_ball_radius(const TriangleMesh& tm,
                                     const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  return 2. * internal::mean_edge_length(tm, vpm);
}

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Estimates the principal curvatures and directions at every vertex of `tm` with the
normal-cycle curvature tensor of Cohen-Steiner and Morvan (the paper's reference [4]),
without any fitting.

Each edge `e` carries the measure \f$ \beta(e)\, |e|\, \bar e \bar e^T \f$, where `beta(e)`
is its signed dihedral angle (positive where the surface is convex) and `ē` its unit
direction; each face carries its area. Both measures are integrated around each vertex
with the same smooth weight of radius about `ball_radius`, and their ratio is the
curvature tensor `T(v)`. Restricted to the tangent plane, the eigenvector of the
eigenvalue of largest magnitude is the direction of minimal curvature (edges along it
bend most), that eigenvalue is `k_max`, and the other pair gives `d_max`, `k_min`.

The weight is a diffusion kernel over the mesh graph: each vertex starts with half of the
measure of its edges and a third of the area of its faces, then
`n = max(1, round((ball_radius / h)^2))` lazy averaging steps with the neighbours spread
them (`h` the mean edge length, so that the weight reaches about `ball_radius` on the
surface). This follows the surface, so the other side of a thin wall never leaks in, and
it costs `O(n)` passes over the edges, far less than gathering a ball per vertex.

\tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
\tparam VertexCurvatureMap a model of `WritablePropertyMap` with
        `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and
        `Principal_curvatures<GT>` as value type, `GT` the geometric traits
\tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

\param tm the triangle mesh; outward-oriented faces give convex parts positive curvature
\param vcm the property map that receives the curvatures of each vertex
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{a property map associating points to the vertices of `tm`}
    \cgalParamType{a model of `ReadablePropertyMap` with `Point_3` as value type}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  \cgalParamNEnd
  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{an instance of a geometric traits class}
    \cgalParamType{a model of `Kernel`}
    \cgalParamDefault{a CGAL kernel deduced from the point type}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_index_map, edge_index_map, face_index_map}
    \cgalParamDescription{index maps of the mesh elements}
    \cgalParamType{models of `ReadablePropertyMap` to `std::size_t`}
    \cgalParamDefault{the internal index maps, or maps built on the fly}
  \cgalParamNEnd
  \cgalParamNBegin{ball_radius}
    \cgalParamDescription{radius of the neighbourhood over which the tensor is integrated.
      Larger neighbourhoods average out noise but blur narrow features; one edge length
      suits clean meshes, three to five times that noisy scans.}
    \cgalParamType{`double`, in (0, 50 h] (`h` the mean edge length)}
    \cgalParamDefault{the mean edge length on a clean mesh, where the faces' `|k_max|`
      at that radius splits into a flat and a curved class more than 50 times apart (on
      the tessellation of a CAD model they are hundreds of times apart): the finest
      kernel keeps a plane strip a few edges wide between two fillets flat in its middle.
      Otherwise `default_curvature_ball_radius(tm, np)`, twice the mean edge length,
      enlarged by steps of 25 % up to twice that while the two classes are only 2 to 6
      times apart (noise; on a sphere or a torus there is one class). A given radius is
      used as it is.}
  \cgalParamNEnd
  \cgalParamNBegin{concurrency_tag}
    \cgalParamDescription{runs the loops over vertices, edges and faces in parallel with TBB
      (`vcm` then receives the vertices from several threads: a map into a vector, or a
      `Surface_mesh` property map, allows that); the result is the same, bit for bit}
    \cgalParamType{`CGAL::Sequential_tag`, `CGAL::Parallel_tag` or `CGAL::Parallel_if_available_tag`}
    \cgalParamDefault{`CGAL::Sequential_tag`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns the radius used (`ball_radius` if given)

\throws Invalid_input if `tm` has no face, is not a triangle mesh, has a non-finite
        coordinate, or if `ball_radius` is outside (0, 50 h].
*/
template <class TriangleMesh, class VertexCurvatureMap,
          class NamedParameters = parameters::Default_named_parameters>
double estimate_vertex_principal_curvatures(const TriangleMesh& tm, VertexCurvatureMap vcm,
                                          const NamedParameters& np = parameters::default_values())
{
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
  typedef internal::Concurrency_tag_of<NamedParameters> Concurrency_tag;
  return internal::diffuse_vertex_curvatures(tm, np, "estimate_vertex_principal_curvatures",
                                             [&](const auto& diffusion) {
    internal::parallel_for<Concurrency_tag>(diffusion.size(), [&](std::size_t i) {
      put(vcm, diffusion.vertex(i), internal::to_principal_curvatures<GT>(diffusion.frame(i)));
    });
  });
}

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Assigns to every face of `tm` the average of the principal curvatures of its three
vertices, as the paper's §3.1 does: the curvatures are averaged, and each direction is
averaged after flipping the vertex directions to agree in sign with the first vertex's
(`d` and `-d` are the same direction), then projected into the plane of the face.
`d_min` is then made orthogonal to `d_max` in that plane. If the averages end up with
`abs(k_max) < abs(k_min)`, values and directions are swapped to keep the order.

\tparam TriangleMesh a model of `FaceListGraph`
\tparam VertexCurvatureMap a model of `ReadablePropertyMap` from vertices to `Principal_curvatures<GT>`
\tparam FaceCurvatureMap a model of `WritablePropertyMap` from faces to `Principal_curvatures<GT>`
\tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

\param tm the triangle mesh
\param vcm the vertex curvatures, as filled by `estimate_vertex_principal_curvatures()`
\param fcm the property map that receives the face curvatures
\param np optional `vertex_point_map`, `geom_traits` and `concurrency_tag`, as for
       `estimate_vertex_principal_curvatures()` (in parallel, `fcm` receives the faces from
       several threads)
*/
template <class TriangleMesh, class VertexCurvatureMap, class FaceCurvatureMap,
          class NamedParameters = parameters::Default_named_parameters>
void average_principal_curvatures_per_face(const TriangleMesh& tm, VertexCurvatureMap vcm,
                                           FaceCurvatureMap fcm,
                                           const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using namespace internal;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  typedef internal::Concurrency_tag_of<NamedParameters> Concurrency_tag;

  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  parallel_for_each_in<Concurrency_tag>(faces(tm), [&](const auto f) {
    const halfedge_descriptor h = halfedge(f, tm);
    const auto v0 = source(h, tm), v1 = target(h, tm), v2 = target(next(h, tm), tm);
    const Vec3 p0 = Vec3::from(get(vpm, v0)), p1 = Vec3::from(get(vpm, v1)), p2 = Vec3::from(get(vpm, v2));
    const Vec3 n = normalized(cross(p1 - p0, p2 - p0));

    Principal_frame c[3] = {to_principal_frame(get(vcm, v0)), to_principal_frame(get(vcm, v1)),
                            to_principal_frame(get(vcm, v2))};
    Principal_frame avg;
    for(int k = 0; k < 3; ++k)
    {
      avg.k_max += c[k].k_max / 3.;
      avg.k_min += c[k].k_min / 3.;
      avg.d_max += dot(c[k].d_max, c[0].d_max) < 0 ? -c[k].d_max : c[k].d_max;
      avg.d_min += dot(c[k].d_min, c[0].d_min) < 0 ? -c[k].d_min : c[k].d_min;
    }
    if(squared_norm(n) > 0)
    {
      Vec3 d_max = normalized(tangential(avg.d_max, n));
      if(squared_norm(d_max) == 0) d_max = normalized(cross(n, tangential(avg.d_min, n)));
      if(squared_norm(d_max) == 0) d_max = any_orthogonal(n);
      Vec3 d_min = cross(n, d_max);
      if(dot(d_min, avg.d_min) < 0) d_min = -d_min;
      avg.d_max = d_max;
      avg.d_min = d_min;
    }
    else
    {
      avg.d_max = normalized(avg.d_max);
      avg.d_min = normalized(avg.d_min);
    }
    if(std::abs(avg.k_max) < std::abs(avg.k_min))
    {
      std::swap(avg.k_max, avg.k_min);
      std::swap(avg.d_max, avg.d_min);
    }
    put(fcm, f, to_principal_curvatures<GT>(avg));
  });
}

namespace internal {

// estimate_face_principal_curvatures() across every edge of `tm`
template <class TriangleMesh, class FaceCurvatureMap, class NamedParameters>
double face_curvatures_across_all_edges(const TriangleMesh& tm, FaceCurvatureMap fcm, const NamedParameters& np)
{
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
  typedef internal::Concurrency_tag_of<NamedParameters> Concurrency_tag;
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  // the vertex frames in float, read through a map that gives them as the kernel's type
  // (allocated once the diffusion steps are done: they need twice the measures)
  std::vector<internal::Stored_frame> frame;
  const double radius = internal::diffuse_vertex_curvatures(tm, np, "estimate_face_principal_curvatures",
                                                            [&](const auto& diffusion) {
    assign_large(frame, num_vertices(tm));
    parallel_for<Concurrency_tag>(diffusion.size(), [&](std::size_t i) { frame[get(vim, diffusion.vertex(i))] = diffusion.frame(i); });
  });
  average_principal_curvatures_per_face(tm, internal::Stored_frame_map<GT, std::decay_t<decltype(vim)>>{&frame, vim},
                                        fcm, np);
  return radius;
}

// The face curvatures of the mesh cut along its creases, by face index, with the
// curvature named parameters of `np` (`ball_radius`, `concurrency_tag`): on either side of
// a crease the tensor is integrated over that side only. Returns the radius used.
template <class TriangleMesh, class NamedParameters>
double curvatures_beside_creases(const Crease_cut<TriangleMesh>& cut, const NamedParameters& np, std::vector<Stored_frame>& frames)
{
  typedef internal::Concurrency_tag_of<NamedParameters> Concurrency_tag;
  assign_large(frames, num_faces(cut.mesh), Stored_frame());
  const auto fim = get(boost::face_index, cut.mesh);
  const Stored_frame_map<typename Crease_cut<TriangleMesh>::Kernel, decltype(fim)> map{&frames, fim};
  if constexpr(parameters::is_default_parameter<NamedParameters, internal_np::ball_radius_t>::value)
    return face_curvatures_across_all_edges(cut.mesh, map, parameters::concurrency_tag(Concurrency_tag()));
  else
    return face_curvatures_across_all_edges(cut.mesh, map, parameters::concurrency_tag(Concurrency_tag())
                                                             .ball_radius(parameters::get_parameter(np, internal_np::ball_radius)));
}

} // namespace internal

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Convenience: `estimate_vertex_principal_curvatures()` into a temporary vertex map, then
`average_principal_curvatures_per_face()` into `fcm`. Takes the named parameters of both;
returns the curvature radius used.

With an `edge_is_feature_map` (the creases, e.g. from `detect_creases()`), the curvatures
do not cross the creases: the mesh is cut open along them first, so that on either side
of a crease the tensor of a face is integrated over that side only (a plane beside a
crease stays flat up to it, a cylinder keeps `1/r`).

\cgalNamedParamsBegin
  \cgalParamNBegin{edge_is_feature_map}
    \cgalParamDescription{the creases: a property map from edges to `bool`}
    \cgalParamDefault{no creases}
  \cgalParamNEnd
  \cgalParamNBegin{ball_radius, concurrency_tag, vertex_point_map, vertex_index_map, face_index_map, geom_traits}
    \cgalParamDescription{as for `estimate_vertex_principal_curvatures()`}
  \cgalParamNEnd
\cgalNamedParamsEnd
*/
template <class TriangleMesh, class FaceCurvatureMap,
          class NamedParameters = parameters::Default_named_parameters>
double estimate_face_principal_curvatures(const TriangleMesh& tm, FaceCurvatureMap fcm,
                                          const NamedParameters& np = parameters::default_values())
{
  if constexpr(!parameters::is_default_parameter<NamedParameters, internal_np::edge_is_feature_t>::value)
  {
    typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
    typedef internal::Concurrency_tag_of<NamedParameters> Concurrency_tag;
    const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                                  get_const_property_map(CGAL::vertex_point, tm));
    internal::check_input_mesh<Concurrency_tag>(tm, vpm, "estimate_face_principal_curvatures");
    const auto fim = CGAL::get_initialized_face_index_map(tm, np);
    const auto creases = parameters::get_parameter(np, internal_np::edge_is_feature);
    const auto cut = internal::cut_along_creases(tm, vpm, fim, [&](typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h) {
      return bool(get(creases, edge(h, tm)));
    });
    std::vector<internal::Stored_frame> frames;
    const double radius = internal::curvatures_beside_creases(cut, np, frames);
    internal::parallel_for_each_in<Concurrency_tag>(faces(tm), [&](const auto f) {
      put(fcm, f, internal::to_principal_curvatures<GT>(frames[get(fim, f)].frame()));
    });
    return radius;
  }
  else
    return internal::face_curvatures_across_all_edges(tm, fcm, np);
}

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PATCH_LAYOUT_PRINCIPAL_CURVATURES_H
