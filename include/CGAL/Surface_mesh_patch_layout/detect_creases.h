// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Creases: the mesh edges where the part has a C0 edge (an unfilleted edge, a chamfer's
// border, a hole's rim), told from the edges of fillets and from noise by how the
// surface turns some edges away from them.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_DETECT_CREASES_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_DETECT_CREASES_H

#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/internal/input_checks.h>
#include <CGAL/Surface_mesh_patch_layout/internal/parallel_for.h>
#include <CGAL/Surface_mesh_patch_layout/internal/straightest_geodesic.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Union_find.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// On a crease, the edge turns by at least this fraction of the turn of the surface
// between its two sides `crease_reach` mean edge lengths away.
constexpr double crease_concentration = 0.75;
constexpr double crease_reach = 4;
// ... or, where that fails, this many mean edge lengths away: a face narrower than the
// first reach (a chamfer or a plane strip two or three edges wide between two creases)
// lets the far geodesics run across the next crease, and the edge then has only part of
// the turn between its sides; the nearer sides still lie on the faces beside the edge.
constexpr double crease_near_reach = 2;
// ... and at least this many times as much as each of its faces turns against its own
// side there (on a noisy fillet the edge's turn is noise, and each face turns with the
// fillet towards its side).
constexpr double crease_side_ratio = 2.5;
// Degrees: an edge that turns this much is a crease whatever the surface beside it does:
// a blend resolved by fewer than two triangles across, or an edge of a part meshed so
// coarsely that the geodesics leave the faces beside it.
constexpr double certain_crease_angle = 60;
// Degrees: an edge within this of the direction of a crease it meets at a vertex runs on from it.
constexpr double crease_continuation = 30;
// A candidate turns by at least this many times the median turn of the mesh's edges
// (the turn noise gives an edge inside a face).
constexpr double crease_above_noise = 3;
// ... and an edge is a crease by its turn alone only if that is this many times the median.
constexpr double crease_certain_above_noise = 6;
// Mean edge lengths: the least length of a chain of creases.
constexpr double crease_least_chain = 6;

inline double angle_between(const Vec3& a, const Vec3& b)
{
  return std::acos((std::max)(-1., (std::min)(1., dot(a, b))));
}

// The crease flags of the edges, by edge index (see detect_creases()). Besides the flags,
// it keeps the face normals in float for one pass, then only the candidate edges (a few
// per cent of the edges on a CAD part), so that the memory stays small beside the mesh.
template <class ConcurrencyTag = CGAL::Sequential_tag, class TriangleMesh, class VertexPointMap, class VertexIndexMap,
          class FaceIndexMap, class EdgeIndexMap>
std::vector<char> crease_flags(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim, FaceIndexMap fim,
                               EdgeIndexMap eim, double sharpness_angle)
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;
  typedef typename Graph_traits::edge_descriptor edge_descriptor;
  typedef Straightest_geodesic<TriangleMesh, VertexPointMap, double> Walker;
  auto point = [&](vertex_descriptor v) { return Vec3::from(get(vpm, v)); };
  auto normal = [&](face_descriptor f) { // unit; zero for a face of zero area
    const halfedge_descriptor h = halfedge(f, tm);
    const Vec3 p = point(source(h, tm));
    return normalized(cross(point(target(h, tm)) - p, point(target(next(h, tm), tm)) - p));
  };
  const double mean_edge = mean_edge_length<ConcurrencyTag>(tm, vpm);

  // The turn of every edge between its two faces, as a histogram (for the median) of the
  // chord 2 sin(turn / 2) = |n_f - n_g| of the two unit normals, which grows with the turn
  // and needs no arc cosine, and, for the edges that turn by about the angle or more, in full.
  const double angle = sharpness_angle * M_PI / 180;
  const std::size_t bins = 2000; // over chords from 0 to 2
  std::vector<std::size_t> histogram(bins + 1, 0);
  struct Candidate { edge_descriptor e; double turn; };
  std::vector<Candidate> candidates;
  auto turn_of = [&](edge_descriptor e) {
    const halfedge_descriptor h = halfedge(e, tm);
    const auto f = face(h, tm), g = face(opposite(h, tm), tm);
    if(f == Graph_traits::null_face() || g == Graph_traits::null_face()) return -1.;
    const Vec3 nf = normal(f), ng = normal(g);
    if(squared_norm(nf) == 0 || squared_norm(ng) == 0) return -1.;
    return angle_between(nf, ng);
  };
  // the face normals in float for this pass over the edges only (the pass reads each
  // face three times: computing its normal each time costs a fifth of the pipeline's
  // time per face on a large mesh stored in a mesher's order)
  std::vector<std::array<float, 3>> face_normal(num_faces(tm));
  parallel_for_each_in<ConcurrencyTag>(faces(tm), [&](const face_descriptor f) {
    const Vec3 n = normal(f);
    face_normal[get(fim, f)] = {float(n.x), float(n.y), float(n.z)};
  });
  const double near_angle = 2 * std::sin(0.45 * angle); // the chord of 0.9 times the angle
  // each edge's histogram bin (in parallel), then the histogram and the candidates in
  // the order of the edges
  const std::vector<edge_descriptor> all_edges(edges(tm).begin(), edges(tm).end());
  constexpr std::uint16_t not_counted = 0xFFFF, near_bit = 0x8000; // bins < near_bit
  std::vector<std::uint16_t> bin_of(all_edges.size());
  parallel_for<ConcurrencyTag>(all_edges.size(), [&](std::size_t i) {
    const halfedge_descriptor h = halfedge(all_edges[i], tm);
    const auto f = face(h, tm), g = face(opposite(h, tm), tm);
    bin_of[i] = not_counted;
    if(f == Graph_traits::null_face() || g == Graph_traits::null_face()) return;
    const auto &a = face_normal[get(fim, f)], &b = face_normal[get(fim, g)];
    if((a[0] == 0 && a[1] == 0 && a[2] == 0) || (b[0] == 0 && b[1] == 0 && b[2] == 0)) return;
    const double chord = std::sqrt(double(a[0] - b[0]) * (a[0] - b[0]) + double(a[1] - b[1]) * (a[1] - b[1]) + double(a[2] - b[2]) * (a[2] - b[2]));
    bin_of[i] = std::uint16_t((std::min)(bins, std::size_t(chord * 0.5 * bins)) | (chord < near_angle ? 0 : near_bit));
  });
  std::vector<std::array<float, 3>>().swap(face_normal);
  std::size_t counted = 0;
  for(std::size_t i = 0; i < all_edges.size(); ++i)
  {
    if(bin_of[i] == not_counted) continue;
    ++histogram[bin_of[i] & ~near_bit];
    ++counted;
    if(!(bin_of[i] & near_bit)) continue;
    const double t = turn_of(all_edges[i]); // in double, as the tests below read it
    if(t >= angle) candidates.push_back(Candidate{all_edges[i], t});
  }
  // The candidates: edges whose two faces turn by the angle or more, and by more than
  // noise makes them turn. On a CAD part most edges lie inside its faces, so that the
  // median turn is that of noise (zero on a clean mesh); where it reaches the angle, the
  // mesh is coarse (a box of twelve triangles, a cylinder of a few strips), not noisy.
  double noise_turn = 0;
  for(std::size_t b = 0, below = 0; b <= bins && counted > 0; ++b)
  {
    below += histogram[b];
    if(2 * below > counted) { noise_turn = 2 * std::asin((std::min)(1., (double(b) + 0.5) / bins)); break; }
  }
  if(noise_turn >= angle) noise_turn = 0;
  const double candidate_angle = (std::max)(angle, crease_above_noise * noise_turn);
  candidates.erase(std::remove_if(candidates.begin(), candidates.end(), [&](const Candidate& c) { return c.turn < candidate_angle; }),
                   candidates.end());

  // The normal of the surface one to `crease_reach` mean edge lengths from the middle of
  // the edge of h on the side of face(h), along the straightest geodesic perpendicular to
  // the edge. On a crease the surface turns between its two sides about as much as
  // across the edge (plus what the faces beside it curve along those geodesics); on a
  // fillet much more (its turn is spread over its width: a fillet meshed as strips of
  // triangles turns at each strip's edge); across noise hardly at all.
  const Walker walker(tm, vpm);
  auto far_normal = [&](halfedge_descriptor h, double reach_edges) {
    const auto f = face(h, tm);
    const auto c = walker.corners(f);
    typename Walker::Face_location start;
    start.first = f;
    for(int k = 0; k < 3; ++k) start.second[k] = (c[k] == source(h, tm) || c[k] == target(h, tm)) ? 0.5 : 0.;
    const Vec3 a = point(source(h, tm)), b = point(target(h, tm));
    Vec3 dir = normalized(cross(normal(f), b - a));
    if(dot(dir, point(target(next(h, tm), tm)) - (a + b) * 0.5) < 0) dir = -dir;
    // the faces the geodesic crosses in the second half of its way, weighted by the
    // length it runs in each: one face's normal would be as noisy as the mesh
    const double reach = reach_edges * mean_edge;
    const auto path = walker.walk(start, dir, reach, [](face_descriptor) { return true; });
    Vec3 sum;
    for(std::size_t k = 0; k + 1 < path.points.size(); ++k)
    {
      const double from = (std::max)(path.points[k].length, 0.5 * reach), to = path.points[k + 1].length;
      if(to > from) sum += normal(path.points[k + 1].location.first) * (to - from);
    }
    if(squared_norm(sum) == 0) sum = normal(path.points.back().location.first);
    return normalized(sum);
  };
  // An edge that turns by `certain_crease_angle` is a crease whatever its sides, unless
  // noise makes edges turn that much (a median turn above a sixth of it): the surface
  // must then turn between its sides too.
  const double certain_angle = certain_crease_angle * M_PI / 180;
  const bool certain_beyond_noise = certain_angle >= crease_certain_above_noise * noise_turn;
  std::vector<char> crease(candidates.size(), 0); // by candidate
  for(std::size_t i = 0; i < candidates.size(); ++i)
  {
    const halfedge_descriptor h = halfedge(candidates[i].e, tm), o = opposite(h, tm);
    const double turn = candidates[i].turn;
    // whether the surface `reach` edges away on either side turns as a crease's does; the
    // angle between the sides goes to `far` when asked for
    auto concentrated = [&](double reach, double* far_out) {
      const Vec3 left = far_normal(h, reach), right = far_normal(o, reach);
      const double far = angle_between(left, right);
      if(far_out) *far_out = far;
      // each face turns against its own side much less than across the edge
      const double side = (std::max)(angle_between(normal(face(h, tm)), left), angle_between(normal(face(o, tm)), right));
      return far >= candidate_angle && turn >= crease_concentration * far && turn >= crease_side_ratio * side;
    };
    double far = 0;
    const bool at_reach = concentrated(crease_reach, &far);
    const bool certain = turn >= certain_angle && (certain_beyond_noise || far >= candidate_angle);
    crease[i] = at_reach || certain || concentrated(crease_near_reach, nullptr);
  }

  // the candidates at each vertex (by vertex index; only the candidates' vertices)
  std::unordered_map<std::size_t, std::vector<std::size_t>> candidates_at;
  for(std::size_t i = 0; i < candidates.size(); ++i)
  {
    candidates_at[get(vim, source(halfedge(candidates[i].e, tm), tm))].push_back(i);
    candidates_at[get(vim, target(halfedge(candidates[i].e, tm), tm))].push_back(i);
  }
  // A C0 edge of a part runs for many mesh edges; noise in a fillet turns a few edges
  // here and there. The creases that meet at vertices form chains: a chain shorter than
  // `crease_least_chain` mean edge lengths is not a crease. Applied to the creases the
  // tests above found, before they are run on (so that a chain of noise is not run on
  // along the candidates noise makes around it), and again after.
  auto drop_short_chains = [&]() {
    CGAL::Union_find<std::size_t> chains;
    std::vector<typename CGAL::Union_find<std::size_t>::handle> chain_of(candidates.size());
    for(std::size_t i = 0; i < candidates.size(); ++i)
      if(crease[i]) chain_of[i] = chains.make_set(i);
    for(const auto& at : candidates_at)
    {
      std::size_t first = candidates.size();
      for(std::size_t i : at.second)
      {
        if(!crease[i]) continue;
        if(first == candidates.size()) first = i;
        else chains.unify_sets(chain_of[first], chain_of[i]);
      }
    }
    std::map<std::size_t, double> chain_length; // by the chain's representative candidate
    auto length_of = [&](std::size_t i) { const halfedge_descriptor h = halfedge(candidates[i].e, tm); return distance(point(source(h, tm)), point(target(h, tm))); };
    for(std::size_t i = 0; i < candidates.size(); ++i) if(crease[i]) chain_length[*chains.find(chain_of[i])] += length_of(i);
    std::vector<char> keep(candidates.size(), 0);
    for(std::size_t i = 0; i < candidates.size(); ++i)
      keep[i] = crease[i] && chain_length[*chains.find(chain_of[i])] >= crease_least_chain * mean_edge;
    crease.swap(keep);
  };
  drop_short_chains();

  // Near a corner where creases meet, or where noise turns a face, the geodesics of an
  // edge can end beyond another crease. A candidate that runs on from the end of a crease
  // (within `crease_continuation` of its direction) and turns at least half as much is a
  // crease too, until none is added.
  auto direction_from = [&](std::size_t i, vertex_descriptor v) {
    const halfedge_descriptor h = halfedge(candidates[i].e, tm);
    return normalized(point(source(h, tm) == v ? target(h, tm) : source(h, tm)) - point(v));
  };
  const double continuation = std::cos(crease_continuation * M_PI / 180);
  for(bool added = true; added;)
  {
    std::vector<std::size_t> runs_on;
    for(std::size_t i = 0; i < candidates.size(); ++i)
    {
      if(crease[i]) continue;
      bool found = false;
      const halfedge_descriptor h = halfedge(candidates[i].e, tm);
      for(vertex_descriptor v : {source(h, tm), target(h, tm)})
        for(std::size_t j : candidates_at[get(vim, v)])
          found = found || (crease[j] && dot(direction_from(i, v), direction_from(j, v)) < -continuation &&
                            2 * candidates[i].turn >= candidates[j].turn);
      if(found) runs_on.push_back(i);
    }
    for(std::size_t i : runs_on) crease[i] = 1;
    added = !runs_on.empty();
  }
  drop_short_chains();

  std::vector<char> flags(num_edges(tm), 0);
  for(std::size_t i = 0; i < candidates.size(); ++i)
    if(crease[i]) flags[get(eim, candidates[i].e)] = 1;
  return flags;
}

// The creases a stage of the pipeline works with, by edge index (the `edge_index_map` of
// `np`): the caller's `edge_is_feature_map`, or those detect_creases() finds at
// `sharpness_angle` (none at 180 degrees). `where` names the caller in errors.
template <class TriangleMesh, class VertexPointMap, class NamedParameters>
std::vector<char> crease_flags_of(const TriangleMesh& tm, VertexPointMap vpm, const NamedParameters& np, const char* where)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto eim = CGAL::get_initialized_edge_index_map(tm, np);
  std::vector<char> crease(num_edges(tm), 0);
  if constexpr(!parameters::is_default_parameter<NamedParameters, internal_np::edge_is_feature_t>::value)
  {
    const auto given = get_parameter(np, internal_np::edge_is_feature);
    for(auto e : edges(tm)) crease[get(eim, e)] = get(given, e) ? 1 : 0;
    return crease;
  }
  else
  {
    const double angle = choose_parameter(get_parameter(np, internal_np::sharpness_angle), 20.);
    if(!(angle > 0) || !(angle <= 180))
      throw Invalid_input(std::string(where) + ": sharpness_angle must be in (0, 180] degrees, not " + std::to_string(angle));
    if(angle >= 180) return crease;
    return crease_flags<Concurrency_tag_of<NamedParameters>>(tm, vpm, CGAL::get_initialized_vertex_index_map(tm, np),
                                                             CGAL::get_initialized_face_index_map(tm, np), eim, angle);
  }
}

} // namespace internal

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Marks the creases of `tm`: the mesh edges where the part it was meshed from has an edge
that is not smooth (C0: an unfilleted edge, the border of a chamfer, the rim of a hole or
of a boss), and leaves every other edge unmarked.

An edge is a crease where the normals of its two faces turn by at least
`sharpness_angle` and the surface turns about as much between its two sides some edges
away: the mean normals along straightest geodesics from the middle of the edge,
perpendicular to it, from two to four mean edge lengths away on either side differ by at
least `sharpness_angle`, the edge has at least three quarters of that turn, and each of
its faces turns against its own side by at most 1/2.5 of the edge's turn; or, where those
sides lie beyond the next crease (a chamfer or a plane strip two or three edges wide between
two creases), the same holds of the mean normals from one to two mean edge lengths away.
An edge that
turns by 60 degrees or more is a crease in any case (a blend resolved by fewer than two
triangles across, or a part meshed so coarsely that the geodesics leave the faces beside
the edge). A fillet's
turn is spread over its width, so that its sides turn much more than any one of its
edges (also where the mesh is made of strips along the fillet, each planar); noise turns
an edge, but not the surface beside it. Edges that run on from the end of a crease (at
most 30 degrees off its direction) and turn at least half as much are creases too: near
a corner the geodesics of an edge may end beyond another crease.

A blend narrower than the mesh resolves (one triangle across, whose two edges each turn by
half of the blend's angle) is two creases where those halves reach 60 degrees (a
quarter-turn fillet is not: its edges turn by 45 degrees, the geodesics cross it, and it
is taken for a blend). On a noisy mesh, edges inside a fillet that noise turns as much as
the fillet turns over the geodesics' reach can be taken for creases: at vertex noise of 8
to 9 % of an edge, about one edge in two thousand where the fillets are four edges wide,
one in 150 where they are seven or more (the reach then covers a smaller part of the
fillet's turn).

Last, creases that meet at vertices form chains; a chain shorter than six mean edge
lengths is dropped (a C0 edge of a part runs for many mesh edges, noise turns a few).

`compute_feature_graph()` calls this function (or takes the creases as its
`edge_is_feature_map`): no region grows across a crease, and the layout's curves there
are the creases themselves.

\tparam TriangleMesh a model of `FaceListGraph`
\tparam EdgeIsCreaseMap a model of `WritablePropertyMap` from edges to `bool`

\param tm the triangle mesh
\param edge_is_crease receives `true` for the creases, `false` for the other edges
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{sharpness_angle}
    \cgalParamDescription{the least angle, in degrees, between the normals of the two faces of a crease}
    \cgalParamType{`double`}
    \cgalParamDefault{20}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{the points of the vertices}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_index_map, face_index_map, edge_index_map}
    \cgalParamDescription{indices of the vertices, faces and edges from 0}
    \cgalParamDefault{the internal maps, initialised if needed}
  \cgalParamNEnd
  \cgalParamNBegin{concurrency_tag}
    \cgalParamDescription{runs the passes over all faces and edges in parallel with TBB (the tests of the few
      candidate edges stay sequential); the result is the same, bit for bit}
    \cgalParamType{`CGAL::Sequential_tag`, `CGAL::Parallel_tag` or `CGAL::Parallel_if_available_tag`}
    \cgalParamDefault{`CGAL::Sequential_tag`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns the number of creases

\throws Invalid_input for `sharpness_angle` outside (0, 180) and for a mesh that
`compute_feature_graph()` refuses
*/
template <class TriangleMesh, class EdgeIsCreaseMap, class NamedParameters = parameters::Default_named_parameters>
std::size_t detect_creases(const TriangleMesh& tm, EdgeIsCreaseMap edge_is_crease,
                           const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const double angle = choose_parameter(get_parameter(np, internal_np::sharpness_angle), 20.);
  if(!(angle > 0) || !(angle < 180))
    throw Invalid_input("detect_creases: sharpness_angle must be in (0, 180) degrees, not " + std::to_string(angle));
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, tm));
  typedef internal::Concurrency_tag_of<NamedParameters> Concurrency_tag;
  internal::check_input_mesh<Concurrency_tag>(tm, vpm, "detect_creases");
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const auto eim = CGAL::get_initialized_edge_index_map(tm, np);
  const std::vector<char> crease = internal::crease_flags<Concurrency_tag>(tm, vpm, vim, fim, eim, angle);
  std::size_t count = 0;
  for(auto e : edges(tm))
  {
    const bool is_crease = crease[get(eim, e)] != 0;
    put(edge_is_crease, e, is_crease);
    count += is_crease;
  }
  return count;
}

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
