// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The valid ranges of the named parameters that are lengths, areas and curvatures, checked
// where a public function reads them, so that a value outside its range is an
// Invalid_input naming the parameter and its range rather than a silently useless result.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_PARAMETER_CHECKS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_PARAMETER_CHECKS_H

#include <CGAL/Surface_mesh_patch_layout/exceptions.h>

#include <CGAL/Named_function_parameters.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// A mesh resolves no bend tighter than a radius of a tenth of its mean edge length `h`
// (a tighter one is a crease of the mesh): a curvature threshold above 10 / h makes every
// face flat (tau) or every free face unstable (t), whatever the part.
inline double largest_curvature_threshold(double mean_edge) { return 10. / mean_edge; }

// The curvature neighbourhood costs (radius / h)^2 diffusion steps over the whole mesh:
// beyond 50 h the curvatures describe the part's overall shape, not its faces.
inline double largest_ball_radius(double mean_edge) { return 50. * mean_edge; }

// Throws Invalid_input unless `lower < value <= upper` (`lower <= value` with `closed_below`).
inline void check_range(const std::string& where, const char* name, double value, double lower, double upper,
                        bool closed_below, const char* upper_is)
{
  const bool above_lower = closed_below ? value >= lower : value > lower;
  if(above_lower && value <= upper && std::isfinite(value)) return;
  std::ostringstream s;
  s << where << ": " << name << " must be in " << (closed_below ? "[" : "(") << lower << ", " << upper << "] ("
    << upper_is << "), not " << value;
  throw Invalid_input(s.str());
}

// The parameters of steps 2 and 3 that the caller gave, against the mesh's mean edge length.
template <class NamedParameters>
void check_region_parameters(const NamedParameters& np, double mean_edge, const std::string& where)
{
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  const double kmax = largest_curvature_threshold(mean_edge);
  if constexpr(!is_default_parameter<NamedParameters, internal_np::flatness_threshold_t>::value)
    check_range(where, "flatness_threshold", double(get_parameter(np, internal_np::flatness_threshold)), 0, kmax, false,
                "10 / the mean edge length");
  if constexpr(!is_default_parameter<NamedParameters, internal_np::stability_threshold_t>::value)
    check_range(where, "stability_threshold", double(get_parameter(np, internal_np::stability_threshold)), 0, kmax, true,
                "10 / the mean edge length");
  if constexpr(!is_default_parameter<NamedParameters, internal_np::minimum_region_area_t>::value)
    check_range(where, "minimum_region_area", double(get_parameter(np, internal_np::minimum_region_area)), 0,
                std::numeric_limits<double>::max(), true, "any finite area");
}

// Whether any parameter check_region_parameters() looks at was given (the mean edge length
// it needs is then worth a pass over the edges).
template <class NamedParameters>
constexpr bool has_region_parameters()
{
  using parameters::is_default_parameter;
  return !is_default_parameter<NamedParameters, internal_np::flatness_threshold_t>::value ||
         !is_default_parameter<NamedParameters, internal_np::stability_threshold_t>::value ||
         !is_default_parameter<NamedParameters, internal_np::minimum_region_area_t>::value;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
