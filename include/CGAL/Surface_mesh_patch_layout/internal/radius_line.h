// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_RADIUS_LINE_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_RADIUS_LINE_H

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// A radius measured at one place along a fillet: its distance x along the fillet, the
// radius r and the weight w of the measurement (the area it comes from).
struct Radius_sample
{
  double x = 0, r = 0, w = 0;
};

// The radius along (a piece of) a fillet as a polynomial of degree D (1: a line, 2: a
// parabola) r(x) = c[0] + c[1] x + c[2] x^2, with the standard errors of its coefficients
// and the scatter of the samples about it.
template <int D>
struct Radius_polynomial
{
  std::array<double, D + 1> c{};
  std::array<double, D + 1> error{}; // the standard error of each coefficient
  double scatter = 0; // the median absolute deviation of the samples from the polynomial, as a standard deviation
  bool valid = false; // false: fewer than D + 2 samples with weight, or too few distinct x
  double operator()(double x) const
  {
    double value = 0;
    for(int k = D; k >= 0; --k) value = value * x + c[std::size_t(k)];
    return value;
  }
  double slope() const { return c[1]; }
  double slope_error() const { return error[1]; }
};

typedef Radius_polynomial<1> Radius_line;

// The polynomial of degree D through the samples by weighted least squares robust to
// outliers: iteratively reweighted with Tukey's biweight on the residuals scaled by their
// median absolute deviation, so that a few stations of another surface (where a fillet
// runs into a corner blend) do not bend it; plain weighted least squares where the robust
// weights leave too few samples. The standard errors are those of the weighted fit at the
// last weights, the samples counted as independent.
template <int D>
Radius_polynomial<D> fit_radius_polynomial(const std::vector<Radius_sample>& samples, bool robust = true)
{
  typedef Eigen::Matrix<double, D + 1, D + 1> Matrix;
  typedef Eigen::Matrix<double, D + 1, 1> Vector;
  Radius_polynomial<D> fit;
  const std::size_t n = samples.size();
  if(n < std::size_t(D + 2)) return fit;
  double r_scale = 0, w_total = 0;
  for(const Radius_sample& s : samples) { r_scale += s.w * std::abs(s.r); w_total += s.w; }
  if(!(w_total > 0)) return fit;
  r_scale /= w_total;
  auto powers = [](double x) {
    Vector p;
    p[0] = 1;
    for(int k = 1; k <= D; ++k) p[k] = p[k - 1] * x;
    return p;
  };
  std::vector<double> biweight(n, 1.), residual(n, 0.);
  Matrix normal;
  double sw = 0;
  for(int round = 0; round < 12; ++round)
  {
    normal.setZero();
    Vector rhs = Vector::Zero();
    sw = 0;
    double sx = 0;
    for(std::size_t i = 0; i < n; ++i)
    {
      const double w = samples[i].w * biweight[i];
      const Vector p = powers(samples[i].x);
      normal += w * p * p.transpose();
      rhs += w * samples[i].r * p;
      sw += w;
      sx += w * samples[i].x;
    }
    // the x too close together for the degree: the determinant a tiny part of the product of the diagonal
    double diagonal = 1;
    for(int k = 0; k <= D; ++k) diagonal *= normal(k, k);
    if(!(sw > 0) || !(normal.determinant() > 1e-12 * diagonal))
      return robust ? fit_radius_polynomial<D>(samples, false) : Radius_polynomial<D>();
    const Vector c = normal.ldlt().solve(rhs);
    for(std::size_t i = 0; i < n; ++i) residual[i] = samples[i].r - c.dot(powers(samples[i].x));
    std::vector<double> deviation(n);
    for(std::size_t i = 0; i < n; ++i) deviation[i] = std::abs(residual[i]);
    std::nth_element(deviation.begin(), deviation.begin() + long(n / 2), deviation.end());
    fit.scatter = 1.4826 * deviation[n / 2];
    // the change of the polynomial over the samples' reach from their mean x
    const double x_scale = std::abs(sx / sw) + 1;
    double change = 0, scale = 1;
    for(int k = 0; k <= D; ++k, scale *= x_scale) change += std::abs(c[k] - fit.c[std::size_t(k)]) * scale;
    const bool settled = !robust || (round > 0 && change <= 1e-9 * r_scale);
    for(int k = 0; k <= D; ++k) fit.c[std::size_t(k)] = c[k];
    if(settled) break;
    // at least a part in ten thousand of the radius, so that exact samples do not reject every other
    const double spread = (std::max)(fit.scatter, 1e-4 * r_scale);
    for(std::size_t i = 0; i < n; ++i)
    {
      const double u = residual[i] / (4.685 * spread);
      biweight[i] = std::abs(u) < 1 ? (1 - u * u) * (1 - u * u) : 0.;
    }
  }
  double kept = 0, squares = 0;
  for(std::size_t i = 0; i < n; ++i)
  {
    const double w = samples[i].w * biweight[i];
    if(w > 0) kept += 1;
    squares += w * residual[i] * residual[i];
  }
  if(kept < D + 2) return robust ? fit_radius_polynomial<D>(samples, false) : Radius_polynomial<D>();
  // sigma^2 of one sample, the weights normalised to the count of the samples kept
  const double sigma2 = squares / sw * kept / (kept - (D + 1));
  const Matrix covariance = sigma2 * (normal * (kept / sw)).inverse();
  for(int k = 0; k <= D; ++k) fit.error[std::size_t(k)] = std::sqrt((std::max)(0., covariance(k, k)));
  fit.valid = true;
  return fit;
}

inline Radius_line fit_radius_line(const std::vector<Radius_sample>& samples)
{
  return fit_radius_polynomial<1>(samples);
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
