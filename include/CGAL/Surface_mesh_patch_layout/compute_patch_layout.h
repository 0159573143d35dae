// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 6 of the pipeline (paper §4, Algorithm 4): the patch layout of a feature graph,
// its offset nodes, offset curves and node curves, and the cells they bound.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_COMPUTE_PATCH_LAYOUT_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_COMPUTE_PATCH_LAYOUT_H

#include <CGAL/Surface_mesh_patch_layout/Patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/Feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/internal/face_curvature_input.h>
#include <CGAL/Surface_mesh_patch_layout/internal/layout_beside_creases.h>
#include <CGAL/Surface_mesh_patch_layout/internal/layout_builder.h>
#include <CGAL/Surface_mesh_patch_layout/internal/parallel_for.h>
#include <CGAL/Surface_mesh_patch_layout/internal/layout_context.h>
#include <CGAL/Surface_mesh_patch_layout/smooth_feature_curves.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {
template <class T> struct is_vector : std::false_type {};
template <class T, class A> struct is_vector<std::vector<T, A>> : std::true_type {};
} // namespace internal

namespace internal {

// The layout of a graph with creases, built on the mesh cut along them (see
// layout_beside_creases.h), with the curvatures of that mesh unless the caller gives them.
template <class ConcurrencyTag, class TriangleMesh, class VertexPointMap, class VertexIndexMap, class FaceIndexMap, class FT,
          class NamedParameters>
Patch_layout<TriangleMesh, FT> layout_beside_creases(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim, FaceIndexMap fim,
                                                     const Feature_graph<TriangleMesh>& graph,
                                                     const std::vector<Feature_curve<TriangleMesh, FT>>& feature_curves,
                                                     const NamedParameters& np, double support, double split_angle)
{
  typedef typename Crease_cut<TriangleMesh>::Mesh Cut_mesh;
  typedef typename Crease_cut<TriangleMesh>::Kernel Cut_kernel;
  const auto him = CGAL::get_initialized_halfedge_index_map(tm, np);
  const Graph_beside_creases<TriangleMesh> beside = graph_beside_creases(tm, vpm, vim, fim, him, graph);
  const Cut_mesh& mesh = beside.cut.mesh;
  const auto cut_curves = feature_curves_beside_creases(beside, graph, feature_curves, fim);
  std::vector<Face_k> curvature;
  if constexpr(!parameters::is_default_parameter<NamedParameters, internal_np::face_curvature_map_t>::value)
    curvature = face_curvatures_of<Face_k>(tm, np);
  else
  {
    std::vector<Stored_frame> frames;
    curvatures_beside_creases(beside.cut, np, frames);
    curvature.assign(frames.begin(), frames.end());
  }
  const auto cut_vpm = get(CGAL::vertex_point, mesh);
  const Projection_for<Cut_mesh, parameters::Default_named_parameters> projection(mesh, cut_vpm);
  typedef Layout_context<Cut_mesh, std::decay_t<decltype(cut_vpm)>, typename boost::property_map<Cut_mesh, boost::vertex_index_t>::const_type,
                         typename boost::property_map<Cut_mesh, boost::face_index_t>::const_type, Cut_kernel, FT> Context;
  const Context context(mesh, cut_vpm, get(boost::vertex_index, mesh), get(boost::face_index, mesh), beside.graph, cut_curves,
                        curvature, projection);
  return layout_on_input(tm, him, graph, beside, build_patch_layout<ConcurrencyTag>(context, support, split_angle));
}

// compute_patch_layout(), with the projection of the caller if it gives one
template <class TriangleMesh, class FT, class NamedParameters>
Patch_layout<TriangleMesh, FT> compute_patch_layout_impl(const TriangleMesh& tm, const Feature_graph<TriangleMesh>& graph,
                                                         const std::vector<Feature_curve<TriangleMesh, FT>>& feature_curves,
                                                         const NamedParameters& np,
                                                         const Projection_for<TriangleMesh, NamedParameters>* shared_projection)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
  typedef internal::Concurrency_tag_of<NamedParameters> Concurrency_tag;
  if(feature_curves.size() != graph.edges.size())
    throw Invalid_input("compute_patch_layout: one feature curve per edge of the graph is needed");
  const double support = choose_parameter(get_parameter(np, internal_np::convolution_support), 0.5);
  const double split_angle = choose_parameter(get_parameter(np, internal_np::node_split_angle), 120.);
  if(!(support > 0) || !(support <= 1))
    throw Invalid_input("compute_patch_layout: convolution_support must be in (0, 1]");
  if(!(split_angle > 0) || !(split_angle <= 180))
    throw Invalid_input("compute_patch_layout: node_split_angle must be in (0, 180] degrees");

  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  if(!graph.face_regions.empty() && graph.face_regions.size() != num_faces(tm))
    throw Invalid_input("compute_patch_layout: the graph's face_regions do not have one region per face of the mesh");
  if(graph.number_of_creases() > 0)
    return layout_beside_creases<Concurrency_tag>(tm, vpm, vim, fim, graph, feature_curves, np, support, split_angle * M_PI / 180);
  std::optional<Projection_for<TriangleMesh, NamedParameters>> own_projection;
  const auto& projection = shared_projection ? *shared_projection : own_projection.emplace(tm, vpm);
  typedef Layout_context<TriangleMesh, std::decay_t<decltype(vpm)>, std::decay_t<decltype(vim)>,
                         std::decay_t<decltype(fim)>, GT, FT> Context;
  const Context context(tm, vpm, vim, fim, graph, feature_curves, face_curvatures_of<Face_k>(tm, np), projection);
  return build_patch_layout<Concurrency_tag>(context, support, split_angle * M_PI / 180);
}

} // namespace internal

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Computes the patch layout of `graph` on `tm` (paper §4, Algorithm 4) from its smoothed
feature curves:

1. **Offset nodes** (§4.1). For each node and each region around it, the vertex of the
   flat part of the region closest to the node by Dijkstra distance on the mesh graph. The
   flat part is where the curvature `|k_max|` has fallen below half of that of the blends
   there (the node blend at the node, the fillets of the edges bounding the region, the
   smallest of them): this is where the blurred curvature step of a tangency crosses half
   its height, i.e. the tangency line itself (a vertex below it counts only with a
   neighbour below it: on a noisy mesh single vertices inside a blend dip below). The
   region's initial faces `I_i` count as flat in any case. At a convex corner of the region's flat part, which the blurred
   curvature rounds off, the offset node moves to the corner itself: where the tangency
   lines of the two fillets meet, each a line fitted to the points where rays from its
   feature curve enter the flat part between 1.5 and 10 fillet radii from the node
   (where the radius changes by more than a quarter over that window, over 1.5 radii
   from half an edge past the first guess, and bent to the tangent of a parabola fitted
   there: the tangency line of a fillet of variable radius bends; and the parallel to
   the feature curve through the median of those points where the fitted line crosses
   the curve by more than 15 degrees beyond what the change of radius explains: an edge
   as short as its radius, whose points all lie near the blends at its ends). Offset nodes of one region that then lie
   at one point at the resolution of the mesh (those of two nodes of an edge, closer than
   the mean edge length) are one. At a
   reflex corner, where the flat part ends in an arc around the node blend, a circle arc
   tangent to the two lines is fitted to those points near the node; its ends become two
   offset nodes and the arc a node curve.
2. **Offset curves** (§4.2). Each feature curve is sampled uniformly by arc length between
   the foot points of its two offset nodes; from each sample a straightest geodesic is shot
   perpendicular to the curve into the region until it enters the flat part (where
   `|k_max|` falls below half of its largest value along the ray, or an initial face;
   this adapts to fillets of variable radius; on a noisy mesh, whose largest value lies
   above the ridge by the noise, half of the ridge's curvature where the ray starts, the
   median of five samples of the feature curve there, except within two radii of a node;
   on a clean mesh, whose flat faces are
   exactly flat, a ray that gets there within two edge lengths stops at the first face
   whose normal is within half a degree of the plane's, if that comes first: a blend
   narrower than the blur of the curvature, a shallow ridge, has its half height
   further out). Its length is
   the distance function `d`, undefined where the ray leaves the region first. Undefined
   values are interpolated, `d` is extended by mirroring at both ends,
   `d(a - x) = 2 d(a) - d(a + x)` and `d(b + x) = 2 d(b) - d(b - x)`, so that the values at
   the ends (the distances to the offset nodes) are kept, and convolved with a hat
   function of support `convolution_support`; loops are convolved periodically. Shooting
   the rays again with the smoothed lengths gives the offset curve, from offset node to
   offset node.
3. **Node curves** (§4.3). Around each node, for each feature edge, the two offset nodes of
   the edge's regions are joined by the cut of the mesh with the plane that contains both
   and the mean of their normals. Where two feature edges bounding a region meet at a node
   at an angle above `node_split_angle` (each edge's direction taken two fillet radii
   from the node; for an edge shorter than six radii, whose curve runs in the node blends
   at its ends for much of its length, that of its chord where the two differ by more
   than 45 degrees), the offset node is split in two, each the end of
   its edge's offset curve at the first valid value of its distance function, joined by a
   node curve (figure 7, right); unless the two tangency lines meet at a clear corner
   (at more than 15 degrees, near the first guess), which is then the one offset node of
   both curves, as at a corner below that angle. Where fillets of clearly different radii
   meet at a corner of three faces (all convex or all concave), or one of them tapers,
   the two offset nodes of a fillet lie at different places along it; on a clean mesh,
   its node curve is then its cross-section through the one further from the node, and
   in the other face its offset curve runs on to that section: that face's offset node
   is split, its halves joined by a node curve, as the CAD kernel's blend is bounded
   (at a tapered fillet, only if the radii of the other fillets at the two corners
   explain the shift to half an edge).
4. **Cells**: one face patch per region, bounded by its offset curves; one fillet per
   feature edge, bounded by its two offset curves and two node curves; one node patch per
   node, bounded by its node curves. Where the offset nodes of the two ends of an edge
   coincide on a side (a very short edge), the edge is not offset, and the node patches of
   its nodes are one (figure 9, bottom right). An edge between two nodes shorter than two
   mean edge lengths is such an edge in any case: where four faces meet at one vertex,
   the regions grown on the mesh often meet at two vertices instead. Its direction is
   noise: it splits no offset node, its nodes' offset nodes are one in both its regions,
   and the corner of each is where the tangency lines of the edges beyond it meet.

Border edges (on an open mesh) are kept as border curves of the face patches they bound.
Where a fillet ends on the border (a single feature edge reaches it at a node), each of
its sides ends where the border enters the flat part of its region, and the pieces of
border between those points and the node bound the fillet: no node patch is made there.
That point is sought on the half (by length) of the border edge at the node's end: where
a fillet's two nodes lie close together (a fillet one or two mesh edges long, the rest
of its face's boundary one crease running round from one node to the other), the pieces
of each end then take no more than their half, and the crease bounds the face patch.
Where two fillets end on the border side by side, a region between them (two filleted
edges of a face meeting at a corner above a crease or the border), the two are joined
along a seam: a node curve from the node on the border to that region's corner, in the
plane of the crease it continues, with one fillet on each side (`Patch_layout::Curve::fillet`
names the second), as CAD kernels mitre such fillets; again no node patch.

Creases (edges of the graph with `Feature_graph::Edge::crease`) get no fillet and no
offset curve. The layout is built on the mesh cut open along them, where each crease is a
border, and told in terms of `tm`: each side of a crease is a curve of type
`Layout_curve_type::CREASE` on the crease's mesh edges (cut at the nodes on it), which
bounds the face patch of its region, or the fillet that ends there. A fillet that ends at
a crease thus ends on it, as at the border; where only creases meet (a corner of a box
without fillets), the crease curves meet at one offset node at the corner's vertex and
there is no node patch. Without a `face_curvature_map`, the curvatures are those of the
cut mesh.

\tparam TriangleMesh a model of `FaceListGraph`

\param tm the triangle mesh
\param graph its feature graph, whose regions know their initial faces
\param feature_curves the smoothed feature curves of `graph`, from `smooth_feature_curves()`
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{convolution_support}
    \cgalParamDescription{the support of the hat function, as a fraction of the length of the feature curve}
    \cgalParamType{`double`}
    \cgalParamDefault{0.5 (half the curve length, as the paper suggests)}
  \cgalParamNEnd
  \cgalParamNBegin{node_split_angle}
    \cgalParamDescription{the angle, in degrees, between two feature edges at a node above which the offset node between them is split
      (where their tangency lines do not meet at a clear corner)}
    \cgalParamType{`double`}
    \cgalParamDefault{120}
  \cgalParamNEnd
  \cgalParamNBegin{face_curvature_map}
    \cgalParamDescription{the face curvatures}
    \cgalParamDefault{computed with `estimate_face_principal_curvatures()`}
  \cgalParamNEnd
  \cgalParamNBegin{concurrency_tag}
    \cgalParamDescription{fits the rounded corners and shoots the rays of the offset curves in parallel with
      TBB, and reads or computes the face curvatures in parallel; the result is the same}
    \cgalParamType{`CGAL::Sequential_tag`, `CGAL::Parallel_tag` or `CGAL::Parallel_if_available_tag`}
    \cgalParamDefault{`CGAL::Sequential_tag`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\throws Invalid_input if `feature_curves` does not match `graph`, if the graph's `face_regions`
do not match `tm`, or for parameters out of range
*/
template <class TriangleMesh, class FT, class NamedParameters = parameters::Default_named_parameters>
Patch_layout<TriangleMesh, FT> compute_patch_layout(const TriangleMesh& tm, const Feature_graph<TriangleMesh>& graph,
                                                    const std::vector<Feature_curve<TriangleMesh, FT>>& feature_curves,
                                                    const NamedParameters& np = parameters::default_values())
{
  return internal::compute_patch_layout_impl(tm, graph, feature_curves, np,
                                             static_cast<const internal::Projection_for<TriangleMesh, NamedParameters>*>(nullptr));
}

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Convenience: smooths the feature curves of `graph` with `smooth_feature_curves()` and
computes the patch layout from them. Takes the named parameters of both; without a
`face_curvature_map`, the face curvatures are computed once for the two.
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters
#ifndef DOXYGEN_RUNNING
          , class = std::enable_if_t<!internal::is_vector<NamedParameters>::value>
#endif
          >
Patch_layout<TriangleMesh, typename GetGeomTraits<TriangleMesh, NamedParameters>::type::FT>
compute_patch_layout(const TriangleMesh& tm, const Feature_graph<TriangleMesh>& graph,
                     const NamedParameters& np = parameters::default_values())
{
  using parameters::is_default_parameter;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
  // one closest-point structure (an AABB tree) for both stages
  const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                                get_const_property_map(CGAL::vertex_point, tm));
  const internal::Projection_for<TriangleMesh, NamedParameters> projection(tm, vpm);
  if constexpr(!is_default_parameter<NamedParameters, internal_np::face_curvature_map_t>::value)
    return internal::compute_patch_layout_impl(tm, graph, internal::smooth_feature_curves_impl(tm, graph, np, &projection), np,
                                               &projection);
  else
  {
    const auto fim = CGAL::get_initialized_face_index_map(tm, np);
    std::vector<Principal_curvatures<GT>> curvature(num_faces(tm));
    const auto fcm = boost::make_iterator_property_map(curvature.begin(), fim);
    if(graph.number_of_creases() > 0) // those of either side of each crease
    {
      const auto him = CGAL::get_initialized_halfedge_index_map(tm, np);
      const std::vector<char> crease = internal::creases_of_graph(tm, him, graph);
      const auto cut = internal::cut_along_creases(tm, vpm, fim, [&](typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h) {
        return crease[get(him, h)] != 0;
      });
      std::vector<internal::Stored_frame> frames;
      internal::curvatures_beside_creases(cut, np, frames);
      internal::parallel_for_each_in<internal::Concurrency_tag_of<NamedParameters>>(faces(tm), [&](const auto f) {
        put(fcm, f, internal::to_principal_curvatures<GT>(frames[get(fim, f)].frame()));
      });
    }
    else
      estimate_face_principal_curvatures(tm, fcm, np);
    const auto np_with_curvatures = np.face_curvature_map(fcm);
    typedef std::decay_t<decltype(np_with_curvatures)> NP2;
    static_assert(std::is_same<internal::Projection_for<TriangleMesh, NP2>, internal::Projection_for<TriangleMesh, NamedParameters>>::value,
                  "adding the face curvatures does not change the vertex point map or the traits");
    const internal::Projection_for<TriangleMesh, NP2>* shared = &projection;
    return internal::compute_patch_layout_impl(tm, graph, internal::smooth_feature_curves_impl(tm, graph, np_with_curvatures, shared),
                                               np_with_curvatures, shared);
  }
}

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
