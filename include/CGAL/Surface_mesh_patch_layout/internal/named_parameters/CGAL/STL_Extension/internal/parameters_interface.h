// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Extends CGAL's list of named parameters with those of Surface_mesh_patch_layout.
//
// CGAL's <CGAL/Named_function_parameters.h> includes this X-macro list three times (tags,
// chaining members, free functions). This file lives in a folder of the package's own
// (include/CGAL/Surface_mesh_patch_layout/internal/named_parameters), which must be
// searched before CGAL's include directory: it is then found first, pulls in CGAL's own
// list and appends the package's parameters, so that
// `CGAL::parameters::flatness_threshold(0.1).vertex_point_map(vpm)` works in any order and
// passes through to any CGAL function. It is never installed where it would replace
// CGAL's file.
//
// CGAL's list is pulled in with `#include_next` (GCC, Clang, ICC). A compiler without it
// (MSVC) must be told where CGAL's list is: define SMPL_CGAL_PARAMETERS_INTERFACE as its
// path in angle brackets or quotes, e.g.
// `/DSMPL_CGAL_PARAMETERS_INTERFACE="<C:/CGAL/include/CGAL/STL_Extension/internal/parameters_interface.h>"`
// (the CMake target CGAL::Surface_mesh_patch_layout defines it on MSVC).
//
// Only the names the CGAL in use lacks are declared: CGAL 6.0 added `ball_radius` (for
// PMP::interpolated_corrected_curvatures()) and `concurrency_tag`, whose meanings are the
// package's; declaring them again would be an error.
//
// No include guard: this is an X-macro list, meant to be included several times.

#ifdef SMPL_CGAL_PARAMETERS_INTERFACE
#include SMPL_CGAL_PARAMETERS_INTERFACE
#else
#include_next <CGAL/STL_Extension/internal/parameters_interface.h>
#endif

#include <CGAL/version.h>

#if CGAL_VERSION_NR < 1060000000 // before CGAL 6.0
// principal curvatures: the radius of the neighbourhood
CGAL_add_named_parameter(ball_radius_t, ball_radius, ball_radius)
// parallelism (CGAL::Sequential_tag, CGAL::Parallel_tag or CGAL::Parallel_if_available_tag)
CGAL_add_named_parameter(concurrency_tag_t, concurrency_tag, concurrency_tag)
#endif
// feature graph
CGAL_add_named_parameter(edge_is_feature_t, edge_is_feature, edge_is_feature_map)
CGAL_add_named_parameter(flatness_threshold_t, flatness_threshold, flatness_threshold)
CGAL_add_named_parameter(stability_threshold_t, stability_threshold, stability_threshold)
CGAL_add_named_parameter(minimum_region_area_t, minimum_region_area, minimum_region_area)
CGAL_add_named_parameter(detect_curved_walls_t, detect_curved_walls, detect_curved_walls)
// feature curve smoothing
CGAL_add_named_parameter(number_of_smoothing_steps_t, number_of_smoothing_steps, number_of_smoothing_steps)
CGAL_add_named_parameter(smoothing_step_size_t, smoothing_step_size, smoothing_step_size)
// patch layout
CGAL_add_named_parameter(convolution_support_t, convolution_support, convolution_support)
CGAL_add_named_parameter(node_split_angle_t, node_split_angle, node_split_angle)
// caller-provided face curvatures (face -> Principal_curvatures)
CGAL_add_named_parameter(face_curvature_map_t, face_curvature_map, face_curvature_map)
CGAL_add_named_parameter(target_edge_length_t, target_edge_length, target_edge_length)
// cell geometry
CGAL_add_named_parameter(fitting_tolerance_t, fitting_tolerance, fitting_tolerance)
