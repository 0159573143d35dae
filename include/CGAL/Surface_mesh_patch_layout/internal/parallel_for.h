// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_PARALLEL_FOR_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_PARALLEL_FOR_H

#include <CGAL/tags.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/assertions.h>

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// The `concurrency_tag` of named parameters, `CGAL::Sequential_tag` if none is given.
template <class NamedParameters>
using Concurrency_tag_of = typename internal_np::Lookup_named_param_def<internal_np::concurrency_tag_t, NamedParameters,
                                                                        CGAL::Sequential_tag>::type;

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

// Calls `body(x)` for every element x of `range` (the faces, vertices or edges of a
// mesh), as parallel_for() does for indices. The parallel mode first lists the elements
// (a FaceListGraph's ranges need not be random access); the bodies must be independent.
template <class ConcurrencyTag, class Range, class Body>
void parallel_for_each_in(const Range& range, const Body& body)
{
  if(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value)
  {
    const std::vector<std::decay_t<decltype(*range.begin())>> all(range.begin(), range.end());
    parallel_for<ConcurrencyTag>(all.size(), [&](std::size_t i) { body(all[i]); });
  }
  else
    for(const auto x : range) body(x);
}

// The sum of `term(x)` over the elements x of `range`, added up in chunks of fixed size
// whose sums are then added in order: the same bits in the sequential and the parallel
// mode, whatever the number of threads. The sequential mode walks the range as it is;
// the parallel mode first lists it.
template <class ConcurrencyTag, class Range, class Term>
double deterministic_sum(const Range& range, const Term& term)
{
  constexpr std::size_t chunk = 4096;
  double sum = 0;
  if(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value)
  {
    const std::vector<std::decay_t<decltype(*range.begin())>> all(range.begin(), range.end());
    std::vector<double> partial((all.size() + chunk - 1) / chunk, 0.);
    parallel_for<ConcurrencyTag>(partial.size(), [&](std::size_t c) {
      double s = 0;
      for(std::size_t i = c * chunk, end = std::min(all.size(), i + chunk); i < end; ++i) s += term(all[i]);
      partial[c] = s;
    });
    for(double s : partial) sum += s;
    return sum;
  }
  double s = 0;
  std::size_t in_chunk = 0;
  for(const auto x : range)
  {
    s += term(x);
    if(++in_chunk == chunk) { sum += s; s = 0; in_chunk = 0; }
  }
  return in_chunk > 0 ? sum + s : sum;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
