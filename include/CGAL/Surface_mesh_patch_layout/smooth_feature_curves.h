// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 5 of the pipeline (paper §3.4, equations 1 and 2): the jagged feature edges of
// the feature graph become smooth curves on the surface, aligned with the field of
// minimal principal directions, by explicit Euler steps on the alignment energy.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_SMOOTH_FEATURE_CURVES_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_SMOOTH_FEATURE_CURVES_H

#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/Feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/internal/face_curvature_input.h>
#include <CGAL/Surface_mesh_patch_layout/internal/parallel_for.h>
#include <CGAL/Surface_mesh_patch_layout/internal/principal_direction_field.h>
#include <CGAL/Surface_mesh_patch_layout/internal/surface_projection.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/for_each.h>
#include <CGAL/use.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/range/counting_range.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <optional>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

A curve on the surface of a mesh, as the sequence of its vertices, each a
`CGAL::Polygon_mesh_processing::Face_location` (a face and barycentric coordinates), so
that every vertex lies exactly on the mesh. Its edges are straight segments between them.

\tparam TriangleMesh a model of `FaceListGraph`
\tparam FT the number type of the barycentric coordinates
*/
template <class TriangleMesh, class FT = double>
struct Feature_curve
{
  typedef CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, FT> Face_location; ///< a face and barycentric coordinates

  std::size_t edge = 0;                  ///< the feature-graph edge it smooths
  bool closed = false;                   ///< a loop: the last vertex connects to the first (not repeated)
  std::vector<Face_location> locations;  ///< from the source node to the target node of the edge
  /// The alignment energy (eq. 1) of the edge-based curve, then after each accepted step:
  /// decreasing; its last value is that of `locations`.
  std::vector<double> energy;
};

namespace internal {

// Solves (I - beta D) x = r for the second-difference operator D along a curve, in place:
// open curves with x = 0 at both ends (fixed nodes: r[0] and r[n-1] are ignored),
// closed curves periodic. Thomas' algorithm; Sherman-Morrison for the periodic case.
inline void solve_curve_smoothing(std::vector<Vec3>& r, double beta, bool closed)
{
  const std::size_t n = r.size();
  if(n < 3) { for(Vec3& x : r) x = Vec3(); return; }
  const double a = -beta, b = 1 + 2 * beta; // sub/super diagonal a, diagonal b
  auto thomas = [&](std::vector<Vec3>& d, std::size_t m, double b_first, double b_last) {
    std::vector<double> c(m);
    double denom = b_first;
    c[0] = a / denom;
    d[0] = d[0] / denom;
    for(std::size_t i = 1; i < m; ++i)
    {
      const double bi = (i + 1 == m) ? b_last : b;
      denom = bi - a * c[i - 1];
      c[i] = a / denom;
      d[i] = (d[i] - d[i - 1] * a) / denom;
    }
    for(std::size_t i = m - 1; i-- > 0;) d[i] -= d[i + 1] * c[i];
  };
  if(!closed)
  {
    std::vector<Vec3> d(r.begin() + 1, r.end() - 1);
    thomas(d, d.size(), b, b);
    r.front() = Vec3();
    r.back() = Vec3();
    std::copy(d.begin(), d.end(), r.begin() + 1);
    return;
  }
  // periodic: A = T + u v^T with T tridiagonal, u = (gamma, 0, ..., 0, a), v = (1, 0, ..., 0, a / gamma)
  const double gamma = -b;
  std::vector<Vec3> y = r;
  thomas(y, n, b - gamma, b - a * a / gamma);
  std::vector<Vec3> z(n);
  z.front() = Vec3(gamma, gamma, gamma);
  z.back() = Vec3(a, a, a);
  thomas(z, n, b - gamma, b - a * a / gamma);
  const double vz = z.front().x + a / gamma * z.back().x; // same for every coordinate
  const Vec3 vy = y.front() + y.back() * (a / gamma);
  const Vec3 factor(vy.x / (1 + vz), vy.y / (1 + vz), vy.z / (1 + vz));
  for(std::size_t i = 0; i < n; ++i)
    r[i] = Vec3(y[i].x - factor.x * z[i].x, y[i].y - factor.y * z[i].y, y[i].z - factor.z * z[i].z);
}

// One curve being smoothed: its vertices on the surface and their 3D points.
template <class Projection, class Field>
class Curve_smoother
{
  typedef typename Projection::Face_location Face_location;

public:
  Curve_smoother(const Projection& projection, const Field& field, bool closed, double spacing)
    : proj_(projection), field_(field), closed_(closed), spacing_(spacing)
  {}

  // The alignment energy sum_e <e, J X_e>^2 / |e| of the curve `loc` (eq. 1 discretized).
  double energy(const std::vector<Face_location>& loc, const std::vector<Vec3>& p) const
  {
    const Field_along X = field_along(loc, p);
    double E = 0;
    for(std::size_t k = 0; k < number_of_segments(p); ++k)
    {
      const std::size_t i = k, j = (k + 1) % p.size();
      const Vec3 JX = rotated_mean_field(X, i, j);
      const Vec3 e = p[j] - p[i];
      const double L = norm(e);
      const double w = segment_weight(X, i, j);
      if(L > 0) E += w * dot(e, JX) * dot(e, JX) / L + (1 - w) * tension * L;
    }
    return E;
  }

  // Runs at most `steps` explicit Euler steps of size `step` (a length) on `loc`,
  // appending the energy after each accepted step to `energy`. A step is accepted only if
  // it decreases the energy (else it is retried with half the size); the resampling after
  // it is kept only if it does not increase the energy either, so the recorded energy
  // decreases monotonically.
  void smooth(std::vector<Face_location>& loc, std::size_t steps, double step, std::vector<double>& energy) const
  {
    std::vector<Vec3> p = points(loc);
    double E = energy.empty() ? this->energy(loc, p) : energy.back();
    if(energy.empty()) energy.push_back(E);
    double lambda = step;
    std::vector<Face_location> trial_loc;
    std::vector<Vec3> trial_p;
    for(std::size_t s = 0; s < steps && p.size() > 2; ++s)
    {
      // The gradient of eq. 2, preconditioned by (I - beta D)^-1 along the curve (a
      // Sobolev gradient): a descent direction still, in which the long waves of the
      // jagged start, which a plain gradient removes at a pace that falls with the square
      // of their length, move as fast as the short ones.
      std::vector<Vec3> g = gradient(loc, p);
      solve_curve_smoothing(g, 4., closed_);
      bool accepted = false;
      for(int attempt = 0; attempt < 12 && !accepted; ++attempt)
      {
        trial_loc = loc;
        trial_p = p;
        for(std::size_t i = 0; i < p.size(); ++i)
        {
          if(!closed_ && (i == 0 || i + 1 == p.size())) continue; // the nodes are fixed
          trial_loc[i] = proj_.project(p[i] - g[i] * lambda, loc[i].first);
          trial_p[i] = proj_.point(trial_loc[i]);
        }
        const double E_trial = this->energy(trial_loc, trial_p);
        if(E_trial < E) { accepted = true; E = E_trial; }
        else lambda *= 0.5;
      }
      if(!accepted) break; // no descent even for tiny steps: converged
      loc.swap(trial_loc);
      p.swap(trial_p);
      if(resample(loc, p, trial_loc, trial_p))
      {
        const double E_resampled = this->energy(trial_loc, trial_p);
        if(E_resampled <= E) { loc.swap(trial_loc); p.swap(trial_p); E = E_resampled; }
      }
      energy.push_back(E);
      lambda = std::min(step * double(p.size()), lambda * 2);
      if(energy.size() > 10 && energy[energy.size() - 11] - E < 1e-6 * energy[energy.size() - 11]) break;
    }
  }

  std::vector<Vec3> points(const std::vector<Face_location>& loc) const
  {
    std::vector<Vec3> p(loc.size());
    for(std::size_t i = 0; i < loc.size(); ++i) p[i] = proj_.point(loc[i]);
    return p;
  }

private:
  std::size_t number_of_segments(const std::vector<Vec3>& p) const
  {
    return closed_ ? p.size() : (p.empty() ? 0 : p.size() - 1);
  }


  // The principal direction followed at each vertex: d_min, except where the frames of
  // the faces along the curve swap minimal and maximal directions (near a node, where a
  // crossing fillet's d_max runs along this curve): there the direction that continues
  // the previous vertex's one, d_max (§3.4, last paragraph). Propagated from an anchor:
  // the vertex whose face is most cylinder-like (|k_max| - |k_min| largest, which rules
  // out the saddles and spheres of the nodes, whose d_min need not run along the fillet)
  // and whose d_min runs along the curve there (weighted by the squared cosine of its
  // angle to the curve's secant over `field_window` vertices on each side). Without the
  // second factor the anchor can be an end of the curve that lies on a crossing fillet
  // more curved than the curve's own: its d_min runs across the curve, and the whole
  // curve then follows d_max. Signs made consistent along the curve.
  struct Field_along
  {
    std::vector<Vec3> X, normal;
    std::vector<double> reliability;
  };

  // `p`: the points of `loc`.
  Field_along field_along(const std::vector<Face_location>& loc, const std::vector<Vec3>& p) const
  {
    const std::size_t n = loc.size();
    Field_along f;
    f.X.resize(n);
    f.normal.resize(n);
    f.reliability.resize(n);
    if(n == 0) return f;
    std::vector<Direction_sample> samples(n);
    for(std::size_t i = 0; i < n; ++i)
    {
      samples[i] = field_.at(loc[i]);
      f.normal[i] = samples[i].normal;
      f.reliability[i] = samples[i].reliability;
    }
    std::size_t anchor = 0;
    double best = -1;
    for(std::size_t i = 0; i < n; ++i)
    {
      const Vec3 secant = closed_ ? p[(i + field_window) % n] - p[(i + n - field_window % n) % n]
                                  : p[std::min(n - 1, i + field_window)] - p[i >= field_window ? i - field_window : 0];
      const double length = std::sqrt(dot(secant, secant));
      const double along = length > 0 ? dot(samples[i].d_min, secant) / length : 1.;
      const double score = samples[i].cylindricity * along * along;
      if(score > best) { best = score; anchor = i; }
    }
    f.X[anchor] = samples[anchor].d_min;
    auto follow = [&](std::size_t i, const Vec3& previous) {
      const Direction_sample& d = samples[i];
      Vec3 x = std::abs(dot(d.d_min, previous)) >= std::abs(dot(d.d_max, previous)) ? d.d_min : d.d_max;
      return dot(x, previous) < 0 ? -x : x;
    };
    for(std::size_t i = anchor + 1; i < n; ++i) f.X[i] = follow(i, f.X[i - 1]);
    for(std::size_t i = anchor; i-- > 0;) f.X[i] = follow(i, f.X[i + 1]);
    // Average over a window of `field_window` vertices on each side along the curve: the
    // curvature directions of a noisy scan vary by several degrees from face to face,
    // and a curve following them vertex by vertex would zigzag.
    std::vector<Vec3> sum(n + 1);
    for(std::size_t i = 0; i < n; ++i) sum[i + 1] = sum[i] + f.X[i];
    std::vector<Vec3> averaged(n);
    for(std::size_t i = 0; i < n; ++i)
    {
      if(closed_)
      {
        Vec3 a;
        for(long k = -long(field_window); k <= long(field_window); ++k) a += f.X[std::size_t((long(i) + k + long(n) * 4) % long(n))] * (dot(f.X[std::size_t((long(i) + k + long(n) * 4) % long(n))], f.X[i]) < 0 ? -1. : 1.);
        averaged[i] = normalized(a);
      }
      else
      {
        const std::size_t lo = i >= field_window ? i - field_window : 0, hi = std::min(n, i + field_window + 1);
        averaged[i] = normalized(sum[hi] - sum[lo]);
      }
    }
    f.X.swap(averaged);
    return f;
  }

  static constexpr std::size_t field_window = 3;
  // Weight of the length of a segment where the field is undefined, against its
  // alignment cost (at most its length) where it is defined: small, so that the straight
  // run through a node blend does not pull the ends of the fillet part askew.
  static constexpr double tension = 0.2;

  // J X_e: the mean field on segment (i, j), rotated by 90 degrees in the mean tangent plane.
  Vec3 rotated_mean_field(const Field_along& f, std::size_t i, std::size_t j) const
  {
    const Vec3 x = normalized(f.X[i] + (dot(f.X[i], f.X[j]) < 0 ? -f.X[j] : f.X[j]));
    const Vec3 n = normalized(f.normal[i] + f.normal[j]);
    return normalized(cross(n, x));
  }

  // How much segment (i, j) follows the field: the reliability of the field there, 1 on
  // fillets, 0 where the principal directions are undefined (the spherical part of a
  // node blend). Where it is 0 the segment costs `tension` times its length instead, so
  // that the curve runs straight through the node blend instead of following noise.
  double segment_weight(const Field_along& f, std::size_t i, std::size_t j) const
  {
    return 0.5 * (f.reliability[i] + f.reliability[j]);
  }

  // Gradient of the energy with respect to each vertex, the field held fixed.
  std::vector<Vec3> gradient(const std::vector<Face_location>& loc, const std::vector<Vec3>& p) const
  {
    const Field_along X = field_along(loc, p);
    std::vector<Vec3> g(p.size());
    for(std::size_t k = 0; k < number_of_segments(p); ++k)
    {
      const std::size_t i = k, j = (k + 1) % p.size();
      const Vec3 JX = rotated_mean_field(X, i, j);
      const Vec3 e = p[j] - p[i];
      const double L = norm(e);
      if(L == 0) continue;
      const double a = dot(e, JX);
      const double w = segment_weight(X, i, j);
      // d(a^2 / L)/dp_j = 2 a JX / L - a^2 e / L^3, dL/dp_j = e / L, and the opposite for p_i
      const Vec3 d = (JX * (2 * a / L) - e * (a * a / (L * L * L))) * w + e * ((1 - w) * tension / L);
      g[j] += d;
      g[i] -= d;
    }
    return g;
  }

  // Resamples `loc` into `out_loc` if its spacing leaves [0.5, 1.5] times `spacing_`:
  // a segment too long gets points on the surface in between, a vertex too close to the
  // previous one goes (the nodes stay). Returns false, leaving the outputs alone, if the
  // spacing is fine.
  bool resample(const std::vector<Face_location>& loc, const std::vector<Vec3>& p,
                std::vector<Face_location>& out_loc, std::vector<Vec3>& out_p) const
  {
    const std::size_t n = p.size();
    const std::size_t segments = number_of_segments(p);
    bool needed = false;
    for(std::size_t k = 0; k < segments && !needed; ++k)
    {
      const double L = distance(p[k], p[(k + 1) % n]);
      needed = L > 1.5 * spacing_ || L < 0.5 * spacing_;
    }
    if(!needed) return false;
    out_loc.clear();
    out_p.clear();
    for(std::size_t k = 0; k < n; ++k)
    {
      const bool fixed = !closed_ && (k == 0 || k + 1 == n);
      if(!fixed && !out_p.empty() && distance(out_p.back(), p[k]) < 0.5 * spacing_) continue;
      out_loc.push_back(loc[k]);
      out_p.push_back(p[k]);
      if(k < segments)
      {
        const Vec3& q = p[(k + 1) % n];
        const int pieces = int(std::ceil(distance(p[k], q) / (1.5 * spacing_)));
        for(int m = 1; m < pieces; ++m)
        {
          const Face_location l = proj_.project(p[k] + (q - p[k]) * (double(m) / pieces), loc[k].first);
          out_loc.push_back(l);
          out_p.push_back(proj_.point(l));
        }
      }
    }
    // an open curve whose last interior vertex got too close to the end node
    if(!closed_ && out_p.size() > 2 && distance(out_p[out_p.size() - 2], out_p.back()) < 0.5 * spacing_)
    {
      out_p.erase(out_p.end() - 2);
      out_loc.erase(out_loc.end() - 2);
    }
    if(closed_ && out_p.size() > 3 && distance(out_p.back(), out_p.front()) < 0.5 * spacing_)
    {
      out_p.pop_back();
      out_loc.pop_back();
    }
    return true;
  }

  const Projection& proj_;
  const Field& field_;
  bool closed_;
  double spacing_;
};

} // namespace internal

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

The edge-based curve of edge `e` of `graph`: the mesh vertices of its chain, as face
locations, from its source node to its target node (a closed edge's first vertex is not
repeated). This is what `smooth_feature_curves()` starts from.
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Feature_curve<TriangleMesh, typename GetGeomTraits<TriangleMesh, NamedParameters>::type::FT>
edge_based_feature_curve(const TriangleMesh& tm, const Feature_graph<TriangleMesh>& graph, std::size_t e,
                         const NamedParameters& np = parameters::default_values())
{
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type::FT FT;
  CGAL_USE(np);
  Feature_curve<TriangleMesh, FT> c;
  c.edge = e;
  c.closed = graph.edges[e].is_closed();
  const auto vs = graph.edge_vertices(e, tm);
  const std::size_t n = c.closed ? vs.size() - 1 : vs.size();
  for(std::size_t i = 0; i < n; ++i)
    c.locations.push_back(CGAL::Polygon_mesh_processing::locate_vertex<FT>(vs[i], tm));
  return c;
}

namespace internal {

// The closest-point search on `tm` that the smoothing and the layout use: one AABB tree,
// built once when both run (see compute_patch_layout(tm, graph, np)).
template <class TriangleMesh, class NamedParameters>
using Projection_for = Surface_projection<TriangleMesh, typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type,
                                          typename GetGeomTraits<TriangleMesh, NamedParameters>::type>;

// smooth_feature_curves(), with the projection of the caller if it gives one
template <class TriangleMesh, class NamedParameters>
std::vector<Feature_curve<TriangleMesh, typename GetGeomTraits<TriangleMesh, NamedParameters>::type::FT>>
smooth_feature_curves_impl(const TriangleMesh& tm, const Feature_graph<TriangleMesh>& graph, const NamedParameters& np,
                           const Projection_for<TriangleMesh, NamedParameters>* shared_projection)
{
  typedef Projection_for<TriangleMesh, NamedParameters> Projection;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
  typedef typename GT::FT FT;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  typedef internal::Concurrency_tag_of<NamedParameters> Concurrency_tag;

  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const std::size_t steps = choose_parameter(get_parameter(np, internal_np::number_of_smoothing_steps), 200);
  const double step_size = choose_parameter(get_parameter(np, internal_np::smoothing_step_size), 0.2);
  if(!(step_size > 0) || !std::isfinite(step_size))
    throw Invalid_input("smooth_feature_curves: smoothing_step_size must be positive");

  std::vector<Feature_curve<TriangleMesh, FT>> curves(graph.edges.size());
  if(graph.edges.empty()) return curves;

  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  typedef Principal_direction_field<TriangleMesh, std::decay_t<decltype(vpm)>, std::decay_t<decltype(vim)>,
                                    std::decay_t<decltype(fim)>> Field;
  const Field field(tm, vpm, vim, fim, face_curvatures_of(tm, np));
  std::optional<Projection> own_projection;
  const Projection& projection = shared_projection ? *shared_projection : own_projection.emplace(tm, vpm);

  CGAL::for_each<Concurrency_tag>(boost::counting_range(std::size_t(0), graph.edges.size()), [&](std::size_t e) {
    Feature_curve<TriangleMesh, FT>& curve = curves[e];
    curve = edge_based_feature_curve(tm, graph, e, np);
    // spacing: the mean length of the mesh edges of the chain
    double spacing = 0;
    for(halfedge_descriptor h : graph.edges[e].halfedges)
      spacing += distance(Vec3::from(get(vpm, source(h, tm))), Vec3::from(get(vpm, target(h, tm))));
    spacing /= double(graph.edges[e].halfedges.size());
    const Curve_smoother<Projection, Field> smoother(projection, field, curve.closed, spacing);
    curve.energy.push_back(smoother.energy(curve.locations, smoother.points(curve.locations)));
    // border edges and creases stay on their mesh edges: they are where the part ends or turns
    if(!graph.edges[e].is_border() && !graph.edges[e].crease) smoother.smooth(curve.locations, steps, step_size * spacing, curve.energy);
    return true;
  });
  return curves;
}

} // namespace internal

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Smooths every feature edge of `graph` into a curve on the surface aligned with the field
`X` of minimal principal directions (paper §3.4), with its end nodes held fixed.

Each curve starts as the edge-based one (`edge_based_feature_curve()`) and minimises the
alignment energy of eq. 1, discretized over its segments `e` as
\f$ E(\gamma) = \sum_{e} w_e \langle e, J X_e \rangle^2 / |e| + (1 - w_e)\, \mu\, |e| \f$,
with `X_e` the mean of the field at the ends of `e` (averaged over three vertices on
either side, signs made consistent along the curve, since `X` and `-X` are the same
direction; the field is interpolated continuously inside the faces) and `J` the rotation
by 90 degrees in the tangent plane. The weight `w_e` in [0, 1] is the reliability of the
field, `((|k_max| - |k_min|) / |k_max|)^2`: 1 on a fillet, where this is eq. 1, and 0 on
the spherical part of a node blend, where the principal directions are undefined; there
the segment costs `mu = 0.2` times its length instead, so that the curve runs straight
through the node blend to its fixed node rather than following noise.

Each explicit Euler step moves the free vertices against the gradient of eq. 2 (the
field held fixed), smoothed along the curve by `(I - 4 D)^-1` (`D` the second
difference; a Sobolev gradient, which moves the long waves of the jagged start as fast
as the short ones), projects them back onto the surface, and keeps the sampling between
half and one and a half times the curve's spacing (the mean length of the mesh edges of
its chain), so that it neither bunches up nor skips across narrow fillets. A step that
would not decrease the energy is retried with half the step size, a resampling that
would increase it is not done, so the energy decreases monotonically; smoothing stops
after `number_of_smoothing_steps` steps, when no step decreases it any more, or when ten
steps together decreased it by less than a millionth.
Where the principal frames swap along the curve (near a node, the crossing fillet's
`d_max` runs along the curve), the curve follows the direction that continues the
previous one, as the last paragraph of §3.4 says. The direction is carried from the
vertex whose face is most cylinder-like among those whose `d_min` runs along the curve
(the largest `|k_max| - |k_min|` times the squared cosine of the angle between `d_min`
and the curve there), so that a curve whose end lies on a more curved crossing fillet
still follows its own fillet.

Loops (closed edges) are smoothed as closed curves with no fixed vertex. Border edges
are left as they are: they are the mesh border.

\tparam TriangleMesh a model of `FaceListGraph`

\param tm the triangle mesh
\param graph its feature graph, e.g. from `compute_feature_graph()`
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{number_of_smoothing_steps}
    \cgalParamDescription{the largest number of explicit Euler steps per curve}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{200}
  \cgalParamNEnd
  \cgalParamNBegin{smoothing_step_size}
    \cgalParamDescription{the Euler step, in units of the curve's spacing (about the mesh edge length)}
    \cgalParamType{`double`}
    \cgalParamDefault{0.2}
  \cgalParamNEnd
  \cgalParamNBegin{face_curvature_map}
    \cgalParamDescription{the face curvatures that give the field}
    \cgalParamDefault{computed with `estimate_face_principal_curvatures()`}
  \cgalParamNEnd
  \cgalParamNBegin{concurrency_tag}
    \cgalParamDescription{smooths the curves in parallel with TBB; the result is the same}
    \cgalParamType{`CGAL::Sequential_tag`, `CGAL::Parallel_tag` or `CGAL::Parallel_if_available_tag`}
    \cgalParamDefault{`CGAL::Sequential_tag`}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_point_map, geom_traits, face_index_map}
    \cgalParamDescription{as in `estimate_vertex_principal_curvatures()`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns one curve per edge of `graph`, in the order of `graph.edges`
\throws Invalid_input for a non-positive step size
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
std::vector<Feature_curve<TriangleMesh, typename GetGeomTraits<TriangleMesh, NamedParameters>::type::FT>>
smooth_feature_curves(const TriangleMesh& tm, const Feature_graph<TriangleMesh>& graph,
                      const NamedParameters& np = parameters::default_values())
{
  return internal::smooth_feature_curves_impl(tm, graph, np, static_cast<const internal::Projection_for<TriangleMesh, NamedParameters>*>(nullptr));
}

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
