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

// Value below which the area-weighted share `q` of `values` lies: a quickselect that
// keeps the side holding the share (linear on average, no sort).
inline double weighted_quantile(std::vector<std::pair<double, double>> value_weight, double q)
{
  if(value_weight.empty()) return 0;
  double total = 0;
  for(const auto& vw : value_weight) total += vw.second;
  double target = q * total; // weight still to pass, within [first, last)
  auto first = value_weight.begin(), last = value_weight.end();
  while(last - first > 1)
  {
    auto middle = first + (last - first) / 2;
    std::nth_element(first, middle, last);
    double below = 0;
    for(auto it = first; it != middle; ++it) below += it->second;
    if(below >= target && middle != first) last = middle; // in the lower part
    else { target -= below; first = middle; if(target <= first->second) return first->first; target -= first->second; ++first; }
  }
  return first != value_weight.end() ? first->first : value_weight.back().first;
}

// The separation() below which a mesh counts as noisy: on a clean CAD mesh the flat and
// the curved faces are orders of magnitude apart; below about 5, vertex noise splits the
// faces of a part into extra regions.
constexpr double noise_free_separation = 6;
// The separation() after a single diffusion step above which a mesh counts as free of
// noise, as the tessellation of a CAD model is (such a tessellation gives a hundred or
// more there; vertex noise of 1/170 of the edge length gives about 30, of 1/30 about 8):
// the curvature is then taken at that finest scale.
constexpr double clean_mesh_separation = 50;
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
// sharpest curvature (the 99th area percentile), so exact zeros do not dominate. The
// distribution is binned finely (a few thousandths of a factor e per bin), so the split
// costs two passes over the faces instead of a sort.
// (`float` or `double` values: the curvature estimation keeps its per-face data in float)
template <class K, class A>
Curvature_classes split_curvature_classes(const std::vector<K>& abs_k, const std::vector<A>& area, double mean_edge)
{
  Curvature_classes out;
  const std::size_t bins = 4096;
  double largest = 0, total = 0;
  for(std::size_t i = 0; i < abs_k.size(); ++i) { largest = std::max(largest, double(abs_k[i])); total += area[i]; }
  if(!(largest > 1e-6 / mean_edge) || !(total > 0)) { out.flat_everywhere = true; return out; }
  // the sharpest curvature: the 99th area percentile, from a histogram over 12 decades
  const double top = std::log(largest), span = 12 * std::log(10.);
  auto bin_of = [&](double log_k, double low, double width) {
    const double x = (log_k - low) / width;
    return x <= 0 ? std::size_t(0) : std::min(bins - 1, std::size_t(x));
  };
  std::vector<double> weight(bins, 0.);
  for(std::size_t i = 0; i < abs_k.size(); ++i)
    if(abs_k[i] > 0) weight[bin_of(std::log(abs_k[i]), top - span, span / bins)] += area[i];
    else weight[0] += area[i];
  double acc = 0, sharpest = largest;
  for(std::size_t b = 0; b < bins; ++b)
  {
    acc += weight[b];
    if(acc >= 0.99 * total) { sharpest = std::exp(top - span + span * double(b + 1) / bins); break; }
  }
  // flat everywhere: no curvature above what one edge length in a million would give
  if(!(sharpest > 1e-6 / mean_edge)) { out.flat_everywhere = true; return out; }

  // the floored logarithms, binned with their weighted sums, then Otsu over the bins
  const double low = std::log(1e-3 * sharpest), width = std::max(top - low, 1e-12) / bins;
  std::vector<double> sum(bins, 0.);
  std::fill(weight.begin(), weight.end(), 0.);
  double s_total = 0;
  for(std::size_t i = 0; i < abs_k.size(); ++i)
  {
    const double v = std::max(low, abs_k[i] > 0 ? std::log(abs_k[i]) : low);
    const std::size_t b = bin_of(v, low, width);
    weight[b] += area[i];
    sum[b] += area[i] * v;
    s_total += area[i] * v;
  }
  double w0 = 0, s0 = 0, best = 0;
  std::size_t split_after = bins;
  for(std::size_t b = 0; b + 1 < bins; ++b)
  {
    w0 += weight[b];
    s0 += sum[b];
    if(weight[b + 1] == 0 && b + 2 < bins) continue; // the same split as at the next filled bin
    const double w1 = total - w0;
    if(w0 <= 0 || w1 <= 0) continue;
    const double m0 = s0 / w0, m1 = (s_total - s0) / w1;
    const double between = w0 * w1 * (m0 - m1) * (m0 - m1);
    if(between > best) { best = between; split_after = b; }
  }
  if(!(best > 0) || split_after == bins) return out;
  double wa = 0, sa = 0;
  for(std::size_t b = 0; b <= split_after; ++b) { wa += weight[b]; sa += sum[b]; }
  const double wb = total - wa, sb = s_total - sa;
  if(wa <= 0 || wb <= 0) return out;
  out.split = true;
  out.threshold = std::exp(low + width * double(split_after + 1));
  out.flat_mean = std::exp(sa / wa);
  out.curved_mean = std::exp(sb / wb);
  return out;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
