// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The split of the faces of a CAD mesh into flat ones (planes: zero curvature up to
// noise) and curved ones (blends: curvature about 1/r), by Otsu's method on log |k_max|.
// Step 2 takes its flatness threshold from it; step 1 uses how far apart the two classes
// are to tell a noisy mesh, which wants a larger curvature neighbourhood.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_CURVATURE_CLASSES_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_CURVATURE_CLASSES_H

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// Value below which the area-weighted share `q` of `values` lies.
inline double weighted_quantile(std::vector<std::pair<double, double>> value_weight, double q)
{
  if(value_weight.empty()) return 0;
  std::sort(value_weight.begin(), value_weight.end());
  double total = 0;
  for(const auto& vw : value_weight) total += vw.second;
  double acc = 0;
  for(const auto& vw : value_weight)
  {
    acc += vw.second;
    if(acc >= q * total) return vw.first;
  }
  return value_weight.back().first;
}

// The separation() below which a mesh counts as noisy: on a clean CAD mesh the flat and
// the curved faces are orders of magnitude apart; the noisy boxes and brackets we measured
// split their faces into extra regions below about 5.
constexpr double noise_free_separation = 6;
// Below this, the faces form one class (a sphere, a torus), noisy or not.
constexpr double single_class_separation = 2;

struct Curvature_classes
{
  bool flat_everywhere = false; // no curvature worth the name anywhere
  bool split = false;           // two classes were found
  double threshold = 0;         // |k_max| between them
  double flat_mean = 0, curved_mean = 0; // area-weighted geometric means of |k_max| per class

  // how many times more curved the curved class is than the flat one
  double separation() const
  {
    if(flat_everywhere) return std::numeric_limits<double>::infinity();
    return split && flat_mean > 0 ? curved_mean / flat_mean : 0;
  }
};

// Otsu's two-class split of the area-weighted distribution of log |k_max| (`abs_k` and
// `area` per face). Taking the logarithm makes the split independent of the scale and
// keeps blends of very different radii in one class. Values are floored at 1e-3 of the
// sharpest curvature (the 99th area percentile), so exact zeros do not dominate.
inline Curvature_classes split_curvature_classes(const std::vector<double>& abs_k, const std::vector<double>& area,
                                                 double mean_edge)
{
  Curvature_classes out;
  std::vector<std::pair<double, double>> values;
  values.reserve(abs_k.size());
  for(std::size_t i = 0; i < abs_k.size(); ++i) values.emplace_back(abs_k[i], area[i]);
  const double sharpest = weighted_quantile(values, 0.99);
  // flat everywhere: no curvature above what one edge length in a million would give
  if(!(sharpest > 1e-6 / mean_edge)) { out.flat_everywhere = true; return out; }

  const double floor_value = 1e-3 * sharpest;
  for(auto& vw : values) vw.first = std::log(std::max(vw.first, floor_value));
  std::sort(values.begin(), values.end());
  double w_total = 0, s_total = 0;
  for(const auto& vw : values) { w_total += vw.second; s_total += vw.second * vw.first; }

  double w0 = 0, s0 = 0, best = 0, threshold = 0;
  for(std::size_t i = 0; i + 1 < values.size(); ++i)
  {
    w0 += values[i].second;
    s0 += values[i].second * values[i].first;
    if(values[i + 1].first == values[i].first) continue;
    const double w1 = w_total - w0;
    if(w0 <= 0 || w1 <= 0) continue;
    const double m0 = s0 / w0, m1 = (s_total - s0) / w1;
    const double between = w0 * w1 * (m0 - m1) * (m0 - m1);
    if(between > best) { best = between; threshold = 0.5 * (values[i].first + values[i + 1].first); }
  }
  if(!(best > 0)) return out;
  double wa = 0, sa = 0, wb = 0, sb = 0;
  for(const auto& vw : values)
    if(vw.first < threshold) { wa += vw.second; sa += vw.second * vw.first; }
    else                     { wb += vw.second; sb += vw.second * vw.first; }
  if(wa <= 0 || wb <= 0) return out;
  out.split = true;
  out.threshold = std::exp(threshold);
  out.flat_mean = std::exp(sa / wa);
  out.curved_mean = std::exp(sb / wb);
  return out;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
