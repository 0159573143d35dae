// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_LARGE_ARRAYS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_LARGE_ARRAYS_H

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// Arrays with one entry per face, vertex or halfedge of a large mesh. Kept for speed:
// each stage allocates such arrays afresh, and the allocator maps arrays of more than a
// few megabytes from the system and unmaps them when they are freed, so every stage pays
// for a page fault per 4 KiB it touches again (on a 2M-triangle mesh, hundreds of
// thousands per run of the pipeline; under a hypervisor each costs microseconds). The
// arrays are then read at random, where 4 KiB pages also miss the TLB on almost every
// access. Where the system offers transparent huge pages on request (Linux, `madvise`
// mode), the storage is asked to be backed by 2 MiB pages before it is first touched;
// elsewhere, or below the size where that pays, this is a plain `reserve()`.
template <class T, class Allocator>
void reserve_large(std::vector<T, Allocator>& v, std::size_t n)
{
  const bool untouched = v.capacity() < n; // the storage reserve() allocates is not written yet
  v.reserve(n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = std::uintptr_t(1) << 21;
  const std::size_t bytes = n * sizeof(T);
  if(!untouched || bytes < 4 * huge) return;
  const std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(v.data()), end = begin + bytes;
  const std::uintptr_t first = (begin + huge - 1) & ~(huge - 1), last = end & ~(huge - 1);
  if(first < last)
    madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE); // advice only: ignored where unsupported
#endif
}

// A vector of `n` copies of `value` in storage as reserve_large() gives it.
template <class T>
std::vector<T> large_array(std::size_t n, const T& value = T())
{
  std::vector<T> v;
  reserve_large(v, n);
  v.assign(n, value);
  return v;
}

// `v` resized to `n` copies of `value`, its storage as reserve_large() gives it.
template <class T, class Allocator>
void assign_large(std::vector<T, Allocator>& v, std::size_t n, const T& value = T())
{
  if(v.capacity() < n) std::vector<T, Allocator>().swap(v);
  reserve_large(v, n);
  v.assign(n, value);
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
