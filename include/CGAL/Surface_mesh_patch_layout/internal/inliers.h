// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The rejection step of the robust fits of lines and curves to the points where rays
// enter a flat part: a ray near a node can run along the next blend, and one such point
// tilts a least-squares fit by degrees.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_INLIERS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_INLIERS_H

#include <algorithm>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// Marks as inliers the points whose residual (distance to the fit) is at most three
// times the median residual, or `tolerance` if that is more; true if any mark changed.
inline bool mark_inliers(const std::vector<double>& residual, double tolerance, std::vector<char>& inlier)
{
  if(residual.empty()) return false;
  std::vector<double> sorted = residual;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double keep = std::max(tolerance, 3 * sorted[sorted.size() / 2]);
  bool changed = false;
  for(std::size_t i = 0; i < residual.size(); ++i)
  {
    const char in = residual[i] <= keep;
    changed = changed || in != inlier[i];
    inlier[i] = in;
  }
  return changed;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_INLIERS_H
