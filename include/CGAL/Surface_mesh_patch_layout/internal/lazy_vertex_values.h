// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_LAZY_VERTEX_VALUES_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_LAZY_VERTEX_VALUES_H

#include <atomic>
#include <cstddef>
#include <memory>
#include <type_traits>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// A value per vertex index, computed the first time it is read and kept. For the fields
// that the later stages read only near the feature curves, a small part of a large mesh:
// computing them for every vertex up front cost a pass over the whole mesh and its
// memory. The values are kept in blocks of consecutive indices, allocated when one of
// theirs is first read. Reads may come from several threads at once: blocks and values
// are published atomically, and a thread that finds a value being written by another
// computes it for itself (the computation must not depend on what was read before).
template <class Value>
class Lazy_vertex_values
{
  static_assert(std::is_trivially_copyable<Value>::value, "values are copied in and out of the blocks");

public:
  explicit Lazy_vertex_values(std::size_t n)
    : block_count_(n / block_size + 1), block_(new std::atomic<Block*>[block_count_]())
  {}
  ~Lazy_vertex_values()
  {
    for(std::size_t b = 0; b < block_count_; ++b) delete block_[b].load();
  }
  Lazy_vertex_values(const Lazy_vertex_values&) = delete;
  Lazy_vertex_values& operator=(const Lazy_vertex_values&) = delete;

  // the value of index i; `compute()` gives it the first time
  template <class Compute>
  Value get(std::size_t i, const Compute& compute) const
  {
    Block& b = block_of(i);
    std::atomic<unsigned char>& state = b.state[i % block_size];
    if(state.load(std::memory_order_acquire) == READY) return b.value[i % block_size];
    const Value x = compute();
    unsigned char expected = UNSET;
    if(state.compare_exchange_strong(expected, WRITING, std::memory_order_acq_rel))
    {
      b.value[i % block_size] = x;
      state.store(READY, std::memory_order_release);
    }
    return x;
  }

private:
  enum : unsigned char { UNSET = 0, WRITING = 1, READY = 2 };
  static constexpr std::size_t block_size = 64;
  struct Block
  {
    Value value[block_size];
    std::atomic<unsigned char> state[block_size]; // UNSET, WRITING, READY
  };

  Block& block_of(std::size_t i) const
  {
    std::atomic<Block*>& slot = block_[i / block_size];
    Block* b = slot.load(std::memory_order_acquire);
    if(b) return *b;
    Block* fresh = new Block(); // zero: every value UNSET
    if(slot.compare_exchange_strong(b, fresh, std::memory_order_acq_rel)) return *fresh;
    delete fresh; // another thread was first; b is its block
    return *b;
  }

  std::size_t block_count_;
  std::unique_ptr<std::atomic<Block*>[]> block_; // null until an index of the block is read
};

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
