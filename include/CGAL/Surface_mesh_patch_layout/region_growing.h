// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 3 of the pipeline (paper §3.3, Algorithm 2): two-stage priority-queue growing of
// the initial regions until every face belongs to a region F_i.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_REGION_GROWING_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_REGION_GROWING_H

#include <CGAL/Surface_mesh_patch_layout/initial_regions.h>
#include <CGAL/Surface_mesh_patch_layout/internal/large_arrays.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <queue>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {

namespace internal {

// What a face is to the region growing (paper §3.3).
enum class Face_kind : unsigned char
{
  INITIAL,  // in an initial region I_i
  STABLE,   // free, with |k_max - k_min| >= t or |k_max| < t: fillets and tangency zones
  UNSTABLE  // free, with |k_max - k_min| < t <= |k_max|: nearly umbilic (spherical node blends)
};

// The stability threshold: half the typical curvature of the free faces (their
// area-weighted median |k_max|). On a fillet |k_max - k_min| is about its curvature,
// on a spherical node blend it is near zero: half the typical blend curvature separates
// them at any scale.
inline double median_stability_threshold(const std::vector<Face_k>& curv, const std::vector<float>& area,
                                         const std::vector<std::size_t>& initial)
{
  std::vector<std::pair<double, double>> values;
  reserve_large(values, curv.size());
  for(std::size_t i = 0; i < curv.size(); ++i)
    if(initial[i] == no_region) values.emplace_back(std::abs(curv[i].k_max), area[i]);
  return 0.5 * weighted_quantile(values, 0.5);
}

// Stable or unstable (§3.3). A free face curved less than t is stable whatever its
// anisotropy: both curvatures are small there only because it lies in the zone where a
// face turns into a fillet, its directions do not matter, and calling it unstable
// would lay a band of unstable faces around every initial region, along which the
// second stage would let one region run around the others.
inline Face_kind face_kind(const Face_k& c, double t)
{
  return (std::abs(c.k_max - c.k_min) < t && std::abs(c.k_max) >= t) ? Face_kind::UNSTABLE : Face_kind::STABLE;
}

// One growing stage of Algorithm 2: from every face already in a region, lowest key
// first, regions take the free neighbours for which `allowed` holds.
//
// The key is the feature function plus `compactness` times the length of the path by
// which the region reached the face (a compact watershed). On a fillet of constant
// radius the feature function is a plateau that only noise varies; the plain watershed
// then lets one front race along the ridge through whatever faces noise made lower
// (invasion percolation), while with the path term the fronts cross the plateau at the
// same pace and meet on its middle line. Ties are broken by insertion order.
template <class Allowed, class Feature>
void grow_stage(const Face_adjacency& adjacency, const std::vector<Vec3f>& centroid, std::vector<std::size_t>& region,
                std::vector<float>& path, const Allowed& allowed, const Feature& feature, double compactness)
{
  typedef std::tuple<double, std::uint64_t, std::size_t> Entry; // key, order, face
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::uint64_t order = 0;
  auto key = [&](std::size_t i) { return feature(i) + compactness * path[i]; };
  // only faces with a free neighbour can grow (the others would pop and do nothing)
  auto on_front = [&](std::size_t i) {
    for(const Face_adjacency::Index j : adjacency[i])
      if(j != Face_adjacency::none && region[j] == no_region) return true;
    return false;
  };
  for(std::size_t i = 0; i < region.size(); ++i)
    if(region[i] != no_region && on_front(i)) queue.emplace(key(i), order++, i);
  while(!queue.empty())
  {
    const std::size_t i = std::get<2>(queue.top());
    queue.pop();
    for(const Face_adjacency::Index j : adjacency[i])
    {
      if(j == Face_adjacency::none || region[j] != no_region || !allowed(j)) continue;
      region[j] = region[i];
      path[j] = float(path[i] + distance(centroid[i], centroid[j]));
      queue.emplace(key(j), order++, j);
    }
  }
}

// Algorithm 2 with the stages of the text of §3.3 (the listing swaps N and E):
// 1. into the stable faces E, keyed by |k_max|: fillets are split along their ridge;
// 2. into the unstable faces N, keyed by |K_G|: nodes settle where K_G peaks;
// 3. into the faces still free (stable faces reachable only through unstable ones),
//    keyed by |k_max|;
// 4. faces no region reaches (a mesh component with no flat face) form one new region
//    per connected set, with no initial faces.
// `typical` is the typical curvature of the free faces (twice
// median_stability_threshold()). Returns the number of regions.
inline std::size_t grow_regions_impl(const Face_adjacency& adjacency, const std::vector<Face_k>& curv, double typical,
                                     const std::vector<Vec3f>& centroid, std::size_t n_initial, double t,
                                     std::vector<std::size_t>& region)
{
  std::vector<Face_kind> kind = large_array<Face_kind>(region.size());
  for(std::size_t i = 0; i < region.size(); ++i)
    kind[i] = region[i] != no_region ? Face_kind::INITIAL : face_kind(curv[i], t);

  auto abs_k_max = [&](std::size_t i) { return std::abs(curv[i].k_max); };
  auto abs_gaussian = [&](std::size_t i) { return std::abs(curv[i].k_max * curv[i].k_min); };
  // Compactness: a path of one mean edge length costs 5% of the typical curvature of the
  // free faces (of its square for |K_G|), more than curvature noise varies between
  // neighbours, far less than the curvature varies across a tangency zone.
  double mean_spacing = 0;
  std::size_t pairs = 0;
  for(std::size_t i = 0; i < adjacency.size(); ++i)
    for(const Face_adjacency::Index j : adjacency[i])
      if(j != Face_adjacency::none) { mean_spacing += distance(centroid[i], centroid[j]); ++pairs; }
  mean_spacing = pairs > 0 ? mean_spacing / double(pairs) : 1.;
  const double compactness = 0.05 * typical / mean_spacing;
  std::vector<float> path = large_array<float>(region.size(), 0.f);
  grow_stage(adjacency, centroid, region, path, [&](std::size_t j) { return kind[j] == Face_kind::STABLE; },
             abs_k_max, compactness);
  grow_stage(adjacency, centroid, region, path, [&](std::size_t j) { return kind[j] == Face_kind::UNSTABLE; },
             abs_gaussian, compactness * typical);
  grow_stage(adjacency, centroid, region, path, [](std::size_t) { return true; }, abs_k_max, compactness);

  std::size_t n = n_initial;
  std::vector<std::size_t> stack;
  for(std::size_t seed = 0; seed < region.size(); ++seed)
  {
    if(region[seed] != no_region) continue;
    region[seed] = n;
    stack.assign(1, seed);
    while(!stack.empty())
    {
      const std::size_t i = stack.back();
      stack.pop_back();
      for(const Face_adjacency::Index j : adjacency[i])
        if(j != Face_adjacency::none && region[j] == no_region) { region[j] = n; stack.push_back(j); }
    }
    ++n;
  }
  return n;
}

// The growing that grow_regions() and compute_feature_graph() both run: the stability
// threshold `t` (the caller's, or half the typical blend curvature of the free faces),
// then the watershed from the initial regions in `label`. `area` is released before the
// growing, whose memory peak is then lower.
struct Grown_regions
{
  std::size_t count = 0;            // regions in all
  double stability_threshold = 0;   // the `t` they were grown with
};
template <class TriangleMesh, class VertexPointMap, class FaceIndexMap, class NamedParameters>
Grown_regions grow_from_initial_regions(const TriangleMesh& tm, VertexPointMap vpm, FaceIndexMap fim,
                                        const Face_adjacency& adjacency, const std::vector<Face_k>& curv,
                                        std::vector<float> area, std::size_t n_initial, const NamedParameters& np,
                                        std::vector<std::size_t>& label)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Grown_regions out;
  const double half_typical = median_stability_threshold(curv, area, label);
  out.stability_threshold = choose_parameter(get_parameter(np, internal_np::stability_threshold), half_typical);
  std::vector<float>().swap(area);
  out.count = grow_regions_impl(adjacency, curv, 2 * half_typical, face_centroids(tm, vpm, fim), n_initial,
                                out.stability_threshold, label);
  return out;
}

} // namespace internal

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Grows the initial regions until every face of `tm` belongs to exactly one region
(paper §3.3, Algorithm 2, a watershed with a priority queue, lowest key first).

The free faces (those in no initial region) are unstable, `N`, where
`|k_max - k_min| < t`, and stable, `E`, elsewhere; except that a face with `|k_max| < t` is
always stable: it lies in the zone where a face turns into a fillet, where both
curvatures are small because the estimate blurs the tangency, not because the surface is
spherical. The regions grow
1. into `E`, keyed by `|k_max|`, which splits fillets along their ridge;
2. then into `N`, keyed by the Gaussian curvature `|k_max k_min|`, which places the
   nodes where it is highest, as the text of §3.3 says (its listing swaps `N` and `E`);
3. then into whatever is still free (stable faces that only unstable ones lead to), keyed
   by `|k_max|`.
Faces that no region reaches, which only happens in a connected component of the mesh
without any initial region (a sphere), form one new region per connected set, with no
initial faces; their ids follow those of the initial regions.

\tparam TriangleMesh a model of `FaceListGraph`
\tparam FaceRegionMap a model of `ReadWritePropertyMap` from faces to `std::size_t`

\param tm the triangle mesh
\param region on input the initial regions (ids in `[0, n)` or `no_region`), as filled by
       `detect_initial_regions()`; on output the region of every face
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{face_curvature_map}
    \cgalParamDescription{the face curvatures}
    \cgalParamType{a model of `ReadablePropertyMap` from faces to `Principal_curvatures<GT>`}
    \cgalParamDefault{computed on the fly}
  \cgalParamNEnd
  \cgalParamNBegin{stability_threshold}
    \cgalParamDescription{`t`: free faces with `|k_max - k_min| < t` are unstable. It must lie
      between the anisotropy of the node blends (about 0 on spheres) and that of the
      fillets (about their curvature `1/r`).}
    \cgalParamType{`double`, in [0, 10 / h] (`h` the mean edge length)}
    \cgalParamDefault{half the area-weighted median of `|k_max|` over the free faces,
      i.e. half the typical blend curvature; independent of the scale of the part}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns the number of regions
\throws Invalid_input for a mesh that is empty, not triangulated or has non-finite coordinates,
and for `stability_threshold` outside its range
*/
template <class TriangleMesh, class FaceRegionMap, class NamedParameters = parameters::Default_named_parameters>
std::size_t grow_regions(const TriangleMesh& tm, FaceRegionMap region,
                         const NamedParameters& np = parameters::default_values())
{
  const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                                get_const_property_map(CGAL::vertex_point, tm));
  internal::check_input_mesh(tm, vpm, "grow_regions");
  if constexpr(internal::has_region_parameters<NamedParameters>())
    internal::check_region_parameters(np, internal::mean_edge_length(tm, vpm), "grow_regions");
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const std::vector<internal::Face_k> curv = internal::face_curvatures_of<internal::Face_k>(tm, np);
  std::vector<std::size_t> label(num_faces(tm));
  std::size_t n_initial = 0;
  for(auto f : faces(tm))
  {
    const std::size_t r = get(region, f);
    label[get(fim, f)] = r;
    if(r != no_region) n_initial = (std::max)(n_initial, r + 1);
  }
  const internal::Grown_regions grown = internal::grow_from_initial_regions(
    tm, vpm, fim, internal::Face_adjacency(tm, fim), curv, internal::face_areas(tm, vpm, fim), n_initial, np, label);
  for(auto f : faces(tm)) put(region, f, label[get(fim, f)]);
  return grown.count;
}

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
