// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_RADIUS_LINE_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_RADIUS_LINE_H

#include <algorithm>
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

// The radius along (a piece of) a fillet as a line r(x) = intercept + slope x, with the
// standard error of its slope and the scatter of the samples about it.
struct Radius_line
{
  double intercept = 0, slope = 0;
  double slope_error = 0;
  double scatter = 0; // the median absolute deviation of the samples from the line, as a standard deviation
  bool valid = false; // false: fewer than three samples with weight, or all at one x
  double operator()(double x) const { return intercept + slope * x; }
};

// The line through the samples by weighted least squares robust to outliers:
// iteratively reweighted with Tukey's biweight on the residuals scaled by their median
// absolute deviation, so that a few stations of another surface (where a fillet runs into
// a corner blend) do not tilt it; plain weighted least squares where the robust weights
// leave fewer than three samples. The slope's standard error is that of the weighted fit
// at the last weights, the samples counted as independent.
inline Radius_line fit_radius_line(const std::vector<Radius_sample>& samples, bool robust = true)
{
  Radius_line line;
  const std::size_t n = samples.size();
  if(n < 3) return line;
  double r_scale = 0, w_total = 0;
  for(const Radius_sample& s : samples) { r_scale += s.w * std::abs(s.r); w_total += s.w; }
  if(!(w_total > 0)) return line;
  r_scale /= w_total;
  std::vector<double> biweight(n, 1.), residual(n, 0.);
  double sw = 0, sx = 0, sxx = 0;
  for(int round = 0; round < 12; ++round)
  {
    double sr = 0, sxr = 0;
    sw = sx = sxx = 0;
    for(std::size_t i = 0; i < n; ++i)
    {
      const double w = samples[i].w * biweight[i];
      sw += w; sx += w * samples[i].x; sxx += w * samples[i].x * samples[i].x;
      sr += w * samples[i].r; sxr += w * samples[i].x * samples[i].r;
    }
    const double determinant = sw * sxx - sx * sx;
    if(!(sw > 0) || !(determinant > 1e-12 * sw * sxx)) return robust ? fit_radius_line(samples, false) : Radius_line();
    const double slope = (sw * sxr - sx * sr) / determinant, intercept = (sr - slope * sx) / sw;
    for(std::size_t i = 0; i < n; ++i) residual[i] = samples[i].r - intercept - slope * samples[i].x;
    std::vector<double> deviation(n);
    for(std::size_t i = 0; i < n; ++i) deviation[i] = std::abs(residual[i]);
    std::nth_element(deviation.begin(), deviation.begin() + long(n / 2), deviation.end());
    line.scatter = 1.4826 * deviation[n / 2];
    const bool settled = !robust || (round > 0 && std::abs(slope - line.slope) * (std::abs(sx / sw) + 1) +
                                                        std::abs(intercept - line.intercept) <= 1e-9 * r_scale);
    line.slope = slope;
    line.intercept = intercept;
    if(settled) break;
    // at least a part in ten thousand of the radius, so that exact samples do not reject every other
    const double scale = (std::max)(line.scatter, 1e-4 * r_scale);
    for(std::size_t i = 0; i < n; ++i)
    {
      const double u = residual[i] / (4.685 * scale);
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
  if(kept < 3) return robust ? fit_radius_line(samples, false) : Radius_line();
  // sigma^2 of one sample, the weights normalised to the count of the samples kept
  const double sigma2 = squares / sw * kept / (kept - 2);
  const double spread = (sxx - sx * sx / sw) / sw; // of the abscissae
  line.slope_error = std::sqrt(sigma2 / (spread * kept));
  line.valid = true;
  return line;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
