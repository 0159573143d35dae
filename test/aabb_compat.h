// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The AABB tree's traits and segment primitive under the names of the CGAL in use: CGAL
// 6 renamed them (AABB_traits_3, AABB_segment_primitive_3) and warns on the old headers.

#ifndef SMPL_TEST_AABB_COMPAT_H
#define SMPL_TEST_AABB_COMPAT_H

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/version.h>

#if CGAL_VERSION_NR >= 1060000000
#include <CGAL/AABB_segment_primitive_3.h>
#include <CGAL/AABB_traits_3.h>
#else
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#endif

namespace aabb {
#if CGAL_VERSION_NR >= 1060000000
template <class K, class Primitive> using Traits = CGAL::AABB_traits_3<K, Primitive>;
template <class K, class Iterator> using Segment_primitive = CGAL::AABB_segment_primitive_3<K, Iterator>;
#else
template <class K, class Primitive> using Traits = CGAL::AABB_traits<K, Primitive>;
template <class K, class Iterator> using Segment_primitive = CGAL::AABB_segment_primitive<K, Iterator>;
#endif
} // namespace aabb

#endif
