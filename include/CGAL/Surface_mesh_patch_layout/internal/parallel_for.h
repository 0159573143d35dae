// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_PARALLEL_FOR_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_PARALLEL_FOR_H

#include <CGAL/tags.h>
#include <CGAL/assertions.h>

#include <cstddef>
#include <type_traits>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// Calls `body(i)` for every i in [0, n), in parallel with TBB when `ConcurrencyTag`
// is `CGAL::Parallel_tag` (what `CGAL::Parallel_if_available_tag` is where TBB is
// linked). Iterations must be independent: each writes only its own outputs.
// For loops over the vertices, whose bodies are a few dozen flops: CGAL::for_each (used
// for the coarser loops, per feature edge) calls its body through a std::function per
// element, which on a diffusion row (a vertex's six neighbours, ten floats each) takes a
// quarter more time than this inlined loop (measured sequentially, 2M rows, GCC -O3).
template <class ConcurrencyTag, class Body>
void parallel_for(std::size_t n, const Body& body)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n),
                      [&](const tbb::blocked_range<std::size_t>& r)
                      {
                        for(std::size_t i = r.begin(); i != r.end(); ++i)
                          body(i);
                      });
    return;
  }
#else
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "CGAL::Parallel_tag requested but TBB is not linked");
#endif
  for(std::size_t i = 0; i < n; ++i)
    body(i);
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
