// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_SURFACE_FITS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_SURFACE_FITS_H

#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#ifndef CGAL_EIGEN3_ENABLED
#error "fit_cell_geometry() needs Eigen: link CGAL::Eigen3_support (Debian: libeigen3-dev)"
#endif

#include <CGAL/Eigen_diagonalize_traits.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// What a fit reads of a piece of surface: its vertices with a weight each (a third of
// the area of their faces in the piece) and the unit normal, area and centroid of each of
// its faces.
struct Surface_samples
{
  std::vector<Vec3> point;
  std::vector<double> point_weight;
  std::vector<Vec3> normal;          // unit, by face
  std::vector<double> face_area;
  std::vector<Vec3> face_centroid;
  // the unit normal at each vertex: the area-weighted mean of its faces' normals
  std::vector<Vec3> point_normal;
};

enum class Fitted_kind { PLANE, CYLINDER, CONE, SPHERE, TORUS };

// A fitted primitive. PLANE: `point` on it, `axis` its unit normal. CYLINDER: `point` on
// the axis, `axis` unit, `radius`. CONE: `point` the apex, `axis` unit, pointing from the
// apex into the cone, `half_angle` in radians. SPHERE: `point` the centre, `radius`.
// TORUS: `point` the centre, `axis` unit, `radius` the major radius, `minor_radius`.
struct Primitive_fit
{
  Fitted_kind kind = Fitted_kind::PLANE;
  bool valid = false;
  Vec3 point, axis;
  double radius = 0, half_angle = 0, minor_radius = 0;
  double cos_half_angle = 1, sin_half_angle = 0; // CONE
  double rms = std::numeric_limits<double>::infinity(), max = std::numeric_limits<double>::infinity();
  // of the samples within the inlier band (see inlier_band()): their RMS distance, and the
  // share of the weight of those outside it
  double inlier_rms = std::numeric_limits<double>::infinity(), outlier_share = 1;
  // the RMS angle (radians) between the vertex normals and the surface's normals there
  // (see measure_normals())
  double normal_rms = std::numeric_limits<double>::infinity();
};

inline Vec3 weighted_mean(const std::vector<Vec3>& p, const std::vector<double>& w)
{
  Vec3 c;
  double total = 0;
  for(std::size_t i = 0; i < p.size(); ++i) { c += p[i] * w[i]; total += w[i]; }
  return total > 0 ? c / total : c;
}

// Eigenvectors of the weighted second moment sum w (v - c)(v - c)^T, by increasing
// eigenvalue, with the eigenvalues (CGAL's diagonalisation of a covariance matrix).
inline void moment_eigenvectors(const std::vector<Vec3>& v, const std::vector<double>& w, const Vec3& c,
                                std::array<double, 3>& values, std::array<Vec3, 3>& vectors)
{
  std::array<double, 6> m{}; // xx, xy, xz, yy, yz, zz
  for(std::size_t i = 0; i < v.size(); ++i)
  {
    const Vec3 d = v[i] - c;
    m[0] += w[i] * d.x * d.x; m[1] += w[i] * d.x * d.y; m[2] += w[i] * d.x * d.z;
    m[3] += w[i] * d.y * d.y; m[4] += w[i] * d.y * d.z; m[5] += w[i] * d.z * d.z;
  }
  std::array<double, 9> e{};
  CGAL::Eigen_diagonalize_traits<double, 3>::diagonalize_selfadjoint_covariance_matrix(m, values, e);
  for(int k = 0; k < 3; ++k) vectors[k] = Vec3(e[3 * k], e[3 * k + 1], e[3 * k + 2]);
}

// The weighted RMS and the largest of the distances `d(p)` of the sample points.
template <class Distance>
void measure_fit(const Surface_samples& s, Primitive_fit& fit, const Distance& d)
{
  double sum = 0, total = 0, largest = 0;
  for(std::size_t i = 0; i < s.point.size(); ++i)
  {
    const double x = d(s.point[i]);
    if(!std::isfinite(x)) { fit.valid = false; return; }
    sum += s.point_weight[i] * x * x;
    total += s.point_weight[i];
    largest = (std::max)(largest, std::abs(x));
  }
  fit.rms = total > 0 ? std::sqrt(sum / total) : 0;
  fit.max = largest;
  fit.valid = true;
}

inline double plane_distance(const Primitive_fit& f, const Vec3& p) { return dot(p - f.point, f.axis); }
inline double cylinder_distance(const Primitive_fit& f, const Vec3& p)
{
  return norm(tangential(p - f.point, f.axis)) - f.radius;
}
inline double sphere_distance(const Primitive_fit& f, const Vec3& p) { return distance(p, f.point) - f.radius; }
inline double cone_distance(const Primitive_fit& f, const Vec3& p)
{
  const Vec3 v = p - f.point;
  const double along = dot(v, f.axis), across = norm(v - f.axis * along);
  // distance to the nearer of the generatrix half-line and the apex
  const double c = f.cos_half_angle, s = f.sin_half_angle;
  const double t = along * c + across * s; // position along the generatrix
  return t >= 0 ? across * c - along * s : norm(v);
}

inline double torus_distance(const Primitive_fit& f, const Vec3& p)
{
  const Vec3 v = p - f.point;
  const double along = dot(v, f.axis), across = norm(v - f.axis * along);
  return std::sqrt((across - f.radius) * (across - f.radius) + along * along) - f.minor_radius;
}

// At most about `n` of the vertices and of the faces of `s`, every k-th, their weights
// scaled by k: the fits iterate over these, and measure the result on all of them
// (measure_on()), so that a large cell costs one pass more than a small one.
inline Surface_samples subsample(const Surface_samples& s, std::size_t n)
{
  const std::size_t kp = (s.point.size() + n - 1) / n, kf = (s.normal.size() + n - 1) / n;
  if(kp <= 1 && kf <= 1) return s;
  Surface_samples out;
  for(std::size_t i = 0; i < s.point.size(); i += kp)
  {
    out.point.push_back(s.point[i]);
    out.point_weight.push_back(s.point_weight[i] * double(kp));
    out.point_normal.push_back(s.point_normal[i]);
  }
  for(std::size_t i = 0; i < s.normal.size(); i += kf)
  {
    out.normal.push_back(s.normal[i]);
    out.face_area.push_back(s.face_area[i] * double(kf));
    out.face_centroid.push_back(s.face_centroid[i]);
  }
  return out;
}

inline double distance_to(const Primitive_fit& f, const Vec3& p);

// The RMS and largest distances of the points of `s` to the fitted surface.
inline void measure_on(const Surface_samples& s, Primitive_fit& f)
{
  if(f.valid) measure_fit(s, f, [&](const Vec3& p) { return distance_to(f, p); });
}

// Two robust standard deviations of the distances `d` (|distance|, weight; a standard
// deviation is 1.4826 times their weighted median), at least `least`; sorts `d`.
inline double robust_band(std::vector<std::pair<double, double>>& d, double least)
{
  double total = 0;
  for(const auto& x : d) total += x.second;
  std::sort(d.begin(), d.end());
  double below = 0, median = 0;
  for(const auto& x : d)
    if((below += x.second) >= 0.5 * total) { median = x.first; break; }
  return (std::max)(2 * 1.4826 * median, least);
}

// The distance within which a sample is an inlier of fit `f`: the robust_band() of the
// distances of the samples.
inline double inlier_band(const Surface_samples& s, const Primitive_fit& f, double least)
{
  std::vector<std::pair<double, double>> d; // |distance|, weight
  d.reserve(s.point.size());
  for(std::size_t i = 0; i < s.point.size(); ++i) d.emplace_back(std::abs(distance_to(f, s.point[i])), s.point_weight[i]);
  return robust_band(d, least);
}

// The samples of `s` within `band` of fit `f`: its vertices, and its faces by their centroid.
inline Surface_samples inliers_of(const Surface_samples& s, const Primitive_fit& f, double band)
{
  Surface_samples out;
  for(std::size_t i = 0; i < s.point.size(); ++i)
    if(std::abs(distance_to(f, s.point[i])) <= band)
    {
      out.point.push_back(s.point[i]);
      out.point_weight.push_back(s.point_weight[i]);
      out.point_normal.push_back(s.point_normal[i]);
    }
  for(std::size_t i = 0; i < s.normal.size(); ++i)
    if(std::abs(distance_to(f, s.face_centroid[i])) <= band)
    {
      out.normal.push_back(s.normal[i]);
      out.face_area.push_back(s.face_area[i]);
      out.face_centroid.push_back(s.face_centroid[i]);
    }
  return out;
}

// The RMS and largest distances of the samples of `s` to fit `f` (as measure_on()), and
// in one pass the RMS distance of those within `band` of it and the weight share of the
// others.
inline void measure_with_inliers(const Surface_samples& s, Primitive_fit& f, double band)
{
  if(!f.valid) return;
  double sum = 0, total = 0, largest = 0, inlier_sum = 0, inside = 0;
  for(std::size_t i = 0; i < s.point.size(); ++i)
  {
    const double x = distance_to(f, s.point[i]);
    if(!std::isfinite(x)) { f.valid = false; return; }
    const double w = s.point_weight[i];
    sum += w * x * x;
    total += w;
    largest = (std::max)(largest, std::abs(x));
    if(std::abs(x) <= band) { inlier_sum += w * x * x; inside += w; }
  }
  f.rms = total > 0 ? std::sqrt(sum / total) : 0;
  f.max = largest;
  f.inlier_rms = inside > 0 ? std::sqrt(inlier_sum / inside) : std::numeric_limits<double>::infinity();
  f.outlier_share = total > 0 ? 1 - inside / total : 1;
}

// Least-squares plane of the faces (their area-weighted second moment, through the
// weighted centroid of the vertices).
inline Primitive_fit fit_plane(const Surface_samples& s)
{
  Primitive_fit f;
  f.kind = Fitted_kind::PLANE;
  if(s.point.size() < 3) return f;
  f.point = weighted_mean(s.point, s.point_weight);
  std::array<double, 3> values;
  std::array<Vec3, 3> vectors;
  moment_eigenvectors(s.point, s.point_weight, f.point, values, vectors);
  f.axis = normalized(vectors[0]);
  if(squared_norm(f.axis) == 0) return f;
  // oriented as the faces' normals
  if(dot(f.axis, weighted_mean(s.normal, s.face_area)) < 0) f.axis = -f.axis;
  measure_fit(s, f, [&](const Vec3& p) { return plane_distance(f, p); });
  return f;
}

// The circle through 2D points (x, y) in the least-squares sense: the algebraic fit
// x^2 + y^2 + D x + E y + F = 0 (Kasa), then Gauss-Newton steps on the geometric
// distances (`steps` of them at most). Returns false where the algebraic fit has no real
// circle; points on a line may still give one of any radius, so a caller that can meet
// them checks their spread first (see local_section_radius()).
inline bool fit_circle_2d(const std::vector<std::array<double, 2>>& q, const std::vector<double>& w,
                          double& cx, double& cy, double& r, int steps = 10)
{
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for(std::size_t i = 0; i < q.size(); ++i)
  {
    const Eigen::Vector3d row(q[i][0], q[i][1], 1.);
    const double rhs = -(q[i][0] * q[i][0] + q[i][1] * q[i][1]);
    a += w[i] * row * row.transpose();
    b += w[i] * rhs * row;
  }
  const Eigen::LDLT<Eigen::Matrix3d> solver(a);
  if(solver.info() != Eigen::Success) return false;
  const Eigen::Vector3d x = solver.solve(b);
  cx = -x[0] / 2; cy = -x[1] / 2;
  const double r2 = cx * cx + cy * cy - x[2];
  if(!(r2 > 0) || !std::isfinite(r2)) return false;
  r = std::sqrt(r2);
  for(int step = 0; step < steps; ++step)
  {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for(std::size_t i = 0; i < q.size(); ++i)
    {
      const double dx = q[i][0] - cx, dy = q[i][1] - cy, d = std::sqrt(dx * dx + dy * dy);
      if(d == 0) continue;
      const Eigen::Vector3d j(-dx / d, -dy / d, -1.);
      jtj += w[i] * j * j.transpose();
      jtr += w[i] * j * (d - r);
    }
    const Eigen::Vector3d delta = jtj.ldlt().solve(-jtr);
    if(!delta.allFinite()) break;
    cx += delta[0]; cy += delta[1]; r += delta[2];
    if(delta.norm() < 1e-12 * (std::abs(r) + 1)) break;
  }
  return r > 0 && std::isfinite(r);
}

// Cylinder: its axis is the direction the face normals are orthogonal to (the eigenvector
// of the smallest eigenvalue of their area-weighted second moment), the section the circle
// fitted to the vertices projected along it.
inline Primitive_fit fit_cylinder(const Surface_samples& s)
{
  Primitive_fit f;
  f.kind = Fitted_kind::CYLINDER;
  if(s.point.size() < 5 || s.normal.size() < 2) return f;
  std::array<double, 3> values;
  std::array<Vec3, 3> vectors;
  moment_eigenvectors(s.normal, s.face_area, Vec3(), values, vectors);
  // the normals must turn about the axis: a plane's normals span one direction only
  if(!(values[1] > 1e-6 * values[2])) return f;
  f.axis = normalized(vectors[0]);
  const Vec3 u = normalized(any_orthogonal(f.axis)), v = cross(f.axis, u);
  std::vector<std::array<double, 2>> q(s.point.size());
  const Vec3 origin = weighted_mean(s.point, s.point_weight);
  for(std::size_t i = 0; i < s.point.size(); ++i) q[i] = {dot(s.point[i] - origin, u), dot(s.point[i] - origin, v)};
  double cx, cy, r;
  if(!fit_circle_2d(q, s.point_weight, cx, cy, r)) return f;
  f.point = origin + u * cx + v * cy;
  f.radius = r;
  measure_fit(s, f, [&](const Vec3& p) { return cylinder_distance(f, p); });
  return f;
}

// Cone: every face normal makes the same angle with the axis, so the axis is the
// eigenvector of the smallest eigenvalue of the normals' second moment about their mean
// (its cosine with the mean normal gives the half-angle); every tangent plane passes
// through the apex, found as the point nearest to all of them.
inline Primitive_fit fit_cone(const Surface_samples& s)
{
  Primitive_fit f;
  f.kind = Fitted_kind::CONE;
  if(s.point.size() < 6 || s.normal.size() < 3) return f;
  const Vec3 mean_normal = weighted_mean(s.normal, s.face_area);
  std::array<double, 3> values;
  std::array<Vec3, 3> vectors;
  moment_eigenvectors(s.normal, s.face_area, mean_normal, values, vectors);
  if(!(values[1] > 1e-6 * values[2])) return f;
  Vec3 axis = normalized(vectors[0]);
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for(std::size_t i = 0; i < s.normal.size(); ++i)
  {
    const Eigen::Vector3d n(s.normal[i].x, s.normal[i].y, s.normal[i].z);
    const Eigen::Vector3d c(s.face_centroid[i].x, s.face_centroid[i].y, s.face_centroid[i].z);
    a += s.face_area[i] * n * n.transpose();
    b += s.face_area[i] * n * n.dot(c);
  }
  const Eigen::Vector3d apex = a.colPivHouseholderQr().solve(b);
  if(!apex.allFinite()) return f;
  f.point = Vec3(apex[0], apex[1], apex[2]);
  // the axis points from the apex into the cone, towards the samples
  if(dot(weighted_mean(s.point, s.point_weight) - f.point, axis) < 0) axis = -axis;
  f.axis = axis;
  // half-angle: the mean angle between the axis and the apex-to-vertex directions
  double sum = 0, total = 0;
  for(std::size_t i = 0; i < s.point.size(); ++i)
  {
    const Vec3 d = s.point[i] - f.point;
    const double len = norm(d);
    if(len == 0) continue;
    sum += s.point_weight[i] * std::acos(std::clamp(dot(d, axis) / len, -1., 1.));
    total += s.point_weight[i];
  }
  if(!(total > 0)) return f;
  f.half_angle = sum / total;
  f.cos_half_angle = std::cos(f.half_angle);
  f.sin_half_angle = std::sin(f.half_angle);
  measure_fit(s, f, [&](const Vec3& p) { return cone_distance(f, p); });
  return f;
}

// Sphere: the algebraic fit |p|^2 + D.p + F = 0, then Gauss-Newton steps on the
// geometric distances.
inline Primitive_fit fit_sphere(const Surface_samples& s)
{
  Primitive_fit f;
  f.kind = Fitted_kind::SPHERE;
  if(s.point.size() < 5) return f;
  const Vec3 origin = weighted_mean(s.point, s.point_weight);
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  for(std::size_t i = 0; i < s.point.size(); ++i)
  {
    const Vec3 p = s.point[i] - origin;
    const Eigen::Vector4d row(p.x, p.y, p.z, 1.);
    a += s.point_weight[i] * row * row.transpose();
    b -= s.point_weight[i] * squared_norm(p) * row;
  }
  const Eigen::Vector4d x = a.colPivHouseholderQr().solve(b);
  if(!x.allFinite()) return f;
  Vec3 c(-x[0] / 2, -x[1] / 2, -x[2] / 2);
  const double r2 = squared_norm(c) - x[3];
  if(!(r2 > 0)) return f;
  double r = std::sqrt(r2);
  for(int step = 0; step < 10; ++step)
  {
    Eigen::Matrix4d jtj = Eigen::Matrix4d::Zero();
    Eigen::Vector4d jtr = Eigen::Vector4d::Zero();
    for(std::size_t i = 0; i < s.point.size(); ++i)
    {
      const Vec3 d = s.point[i] - origin - c;
      const double len = norm(d);
      if(len == 0) continue;
      const Eigen::Vector4d j(-d.x / len, -d.y / len, -d.z / len, -1.);
      jtj += s.point_weight[i] * j * j.transpose();
      jtr += s.point_weight[i] * j * (len - r);
    }
    const Eigen::Vector4d delta = jtj.ldlt().solve(-jtr);
    if(!delta.allFinite()) break;
    c += Vec3(delta[0], delta[1], delta[2]);
    r += delta[3];
    if(delta.norm() < 1e-12 * (std::abs(r) + 1)) break;
  }
  if(!(r > 0) || !std::isfinite(r)) return f;
  f.point = origin + c;
  f.radius = r;
  measure_fit(s, f, [&](const Vec3& p) { return sphere_distance(f, p); });
  return f;
}

// The spine of a blend of constant radius: a canal surface, the envelope of balls of
// radius r whose centres run along its spine, so that every vertex moved by r against its
// normal (convex) or along it (concave) lands on the spine. The spine of a fillet along a
// straight or circular edge is a line or a circle; r is where the moved vertices lie
// closest to one (golden-section search over r on both sides of the curvature radius
// `r0`, see fit_blend_radius()).
struct Spine
{
  double residual = std::numeric_limits<double>::infinity();
  bool circle = false;
  Vec3 centre, axis; // of the circle
  double radius = 0;
};

// `refine`: the circle refined on the geometric distances (the search compares the
// algebraic fits only).
inline Spine spine_of(const Surface_samples& s, double signed_r, bool refine = true)
{
  Spine spine;
  std::vector<Vec3> q(s.point.size());
  for(std::size_t i = 0; i < q.size(); ++i) q[i] = s.point[i] - s.point_normal[i] * signed_r;
  const Vec3 c = weighted_mean(q, s.point_weight);
  std::array<double, 3> values;
  std::array<Vec3, 3> vectors;
  moment_eigenvectors(q, s.point_weight, c, values, vectors);
  double total = 0;
  for(double w : s.point_weight) total += w;
  if(!(total > 0)) return spine;
  // a line: the spread about the principal direction
  const double line = std::sqrt(std::max(0., values[0] + values[1]) / total);
  // a circle in the plane of the two principal directions
  const Vec3 u = normalized(vectors[2]), v = normalized(vectors[1]), n = normalized(vectors[0]);
  std::vector<std::array<double, 2>> p2(q.size());
  for(std::size_t i = 0; i < q.size(); ++i) p2[i] = {dot(q[i] - c, u), dot(q[i] - c, v)};
  double cx = 0, cy = 0, r = 0;
  double circle = std::numeric_limits<double>::infinity();
  if(fit_circle_2d(p2, s.point_weight, cx, cy, r, refine ? 10 : 0))
  {
    double sum = 0;
    for(std::size_t i = 0; i < q.size(); ++i)
    {
      const double dx = p2[i][0] - cx, dy = p2[i][1] - cy;
      const double radial = std::sqrt(dx * dx + dy * dy) - r, off = dot(q[i] - c, n);
      sum += s.point_weight[i] * (radial * radial + off * off);
    }
    circle = std::sqrt(sum / total);
  }
  spine.residual = (std::min)(line, circle);
  spine.circle = circle < line;
  spine.centre = c + u * cx + v * cy;
  spine.axis = n;
  spine.radius = r;
  return spine;
}

inline double spine_residual(const Surface_samples& s, double signed_r) { return spine_of(s, signed_r, false).residual; }

// The radius of a blend of constant radius (see Spine) on the side `sign` (+1: convex, the
// normals point away from the spine; -1: concave): the signed radius, and the RMS
// distance of the moved vertices to their spine in `spread`.
inline double fit_blend_radius(const Surface_samples& s, double r0, double sign, double& spread)
{
  spread = std::numeric_limits<double>::infinity();
  if(s.point.size() < 4 || !(r0 > 0) || !std::isfinite(r0)) return 0;
  // golden-section search of log r over [r0 / 3, 3 r0], to a relative 1e-4
  const double g = (std::sqrt(5.) - 1) / 2;
  double lo = std::log(r0 / 3), hi = std::log(3 * r0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = spine_residual(s, sign * std::exp(x1)), f2 = spine_residual(s, sign * std::exp(x2));
  while(hi - lo > 1e-4)
  {
    if(f1 < f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = spine_residual(s, sign * std::exp(x1)); }
    else        { lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = spine_residual(s, sign * std::exp(x2)); }
  }
  const double r = sign * std::exp(0.5 * (lo + hi));
  spread = spine_residual(s, r);
  return r;
}

inline double distance_to(const Primitive_fit& f, const Vec3& p)
{
  switch(f.kind)
  {
    case Fitted_kind::PLANE: return plane_distance(f, p);
    case Fitted_kind::CYLINDER: return cylinder_distance(f, p);
    case Fitted_kind::CONE: return cone_distance(f, p);
    case Fitted_kind::SPHERE: return sphere_distance(f, p);
    default: return torus_distance(f, p);
  }
}

// The unit normal of the fitted surface at (or, off it, nearest to) `p`, up to its sign.
inline Vec3 normal_at(const Primitive_fit& f, const Vec3& p)
{
  const Vec3 v = p - f.point;
  switch(f.kind)
  {
    case Fitted_kind::PLANE: return f.axis;
    case Fitted_kind::SPHERE: return normalized(v);
    case Fitted_kind::CYLINDER: return normalized(tangential(v, f.axis));
    case Fitted_kind::CONE:
    {
      // across the generatrix, in the plane of the axis and p
      const Vec3 out = normalized(tangential(v, f.axis));
      return out * f.cos_half_angle - f.axis * f.sin_half_angle;
    }
    default: return normalized(v - normalized(tangential(v, f.axis)) * f.radius); // from the tube's centre
  }
}

// The RMS angle between the vertex normals of `s` and the normals of fit `f` at the
// vertices, weighted as the vertices. Positions alone can leave a fit open: the vertices
// of a cylinder or a cone meshed as one strip of triangles between its two rims lie on
// two coaxial circles, which a sphere passes through too; the normals of the faces
// between them tell the surfaces apart.
inline void measure_normals(const Surface_samples& s, Primitive_fit& f)
{
  if(!f.valid || s.point_normal.size() != s.point.size()) return;
  double sum = 0, total = 0;
  for(std::size_t i = 0; i < s.point.size(); ++i)
  {
    const double c = std::abs(dot(s.point_normal[i], normal_at(f, s.point[i])));
    if(!std::isfinite(c)) continue; // a sample with no finite normal does not count
    const double a = std::acos((std::min)(1., c));
    sum += s.point_weight[i] * a * a;
    total += s.point_weight[i];
  }
  f.normal_rms = total > 0 ? std::sqrt(sum / total) : 0;
}

// Torus: Gauss-Newton steps on the geometric distances of the vertices (7 parameters:
// centre, axis as two angles, major and minor radius; the Jacobian by central
// differences), from the circle `spine` of a blend of radius |minor|.
inline Primitive_fit fit_torus(const Surface_samples& s, const Spine& spine, double minor)
{
  Primitive_fit f;
  f.kind = Fitted_kind::TORUS;
  if(s.point.size() < 8 || !spine.circle || !(spine.radius > 0) || !(std::abs(minor) > 0)) return f;
  const Vec3 u0 = normalized(any_orthogonal(spine.axis)), v0 = cross(spine.axis, u0);
  // parameters: centre offset (3), axis tilt along u0 and v0 (2), R, r
  auto torus = [&](const Eigen::Matrix<double, 7, 1>& x) {
    Primitive_fit t;
    t.point = spine.centre + Vec3(x[0], x[1], x[2]);
    t.axis = normalized(spine.axis + u0 * x[3] + v0 * x[4]);
    t.radius = x[5];
    t.minor_radius = x[6];
    return t;
  };
  Eigen::Matrix<double, 7, 1> x;
  x << 0, 0, 0, 0, 0, spine.radius, std::abs(minor);
  const double scale = spine.radius + std::abs(minor);
  for(int step = 0; step < 20; ++step)
  {
    Eigen::Matrix<double, 7, 7> jtj = Eigen::Matrix<double, 7, 7>::Zero();
    Eigen::Matrix<double, 7, 1> jtr = Eigen::Matrix<double, 7, 1>::Zero();
    const Primitive_fit t = torus(x);
    std::array<Primitive_fit, 14> shifted;
    std::array<double, 7> eps;
    for(int k = 0; k < 7; ++k)
    {
      eps[k] = 1e-6 * (k == 3 || k == 4 ? 1. : scale);
      Eigen::Matrix<double, 7, 1> xp = x, xm = x;
      xp[k] += eps[k]; xm[k] -= eps[k];
      shifted[2 * k] = torus(xp);
      shifted[2 * k + 1] = torus(xm);
    }
    for(std::size_t i = 0; i < s.point.size(); ++i)
    {
      Eigen::Matrix<double, 7, 1> j;
      for(int k = 0; k < 7; ++k)
        j[k] = (torus_distance(shifted[2 * k], s.point[i]) - torus_distance(shifted[2 * k + 1], s.point[i])) / (2 * eps[k]);
      jtj += s.point_weight[i] * j * j.transpose();
      jtr += s.point_weight[i] * j * torus_distance(t, s.point[i]);
    }
    const Eigen::Matrix<double, 7, 1> delta = jtj.ldlt().solve(-jtr);
    if(!delta.allFinite()) break;
    x += delta;
    if(delta.norm() < 1e-10 * scale) break;
  }
  f = torus(x);
  f.kind = Fitted_kind::TORUS;
  if(!(f.radius > 0) || !(f.minor_radius > 0) || !is_finite(f.point) || !is_finite(f.axis)) return f;
  measure_fit(s, f, [&](const Vec3& p) { return torus_distance(f, p); });
  return f;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
