// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tool's global operator new: blocks of 4 MB and more (the arrays of a large mesh and
// of every stage) are mapped on their own, aligned to 2 MB and marked for transparent
// huge pages (madvise(MADV_HUGEPAGE)) before their first use, and unmapped when freed.
// Why: each stage allocates and frees arrays of the mesh's size, and each first touch of
// a fresh 4 KB page is a page fault; on a 2M-triangle part those faults took a fifth of
// the tool's time (perf, on a virtual machine), and huge pages make them 512 times fewer.
// Where transparent huge pages are off the advice does nothing. Smaller blocks come from
// malloc() as usual. Linux with glibc only; not in sanitized builds, which replace
// operator new themselves. Include in one translation unit of the program only.

#ifndef SMPL_TOOL_LARGE_PAGE_ALLOCATION_H
#define SMPL_TOOL_LARGE_PAGE_ALLOCATION_H

#include <cstdlib> // defines __GLIBC__ where it is glibc

#if defined(__linux__) && defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(SMPL_NO_LARGE_PAGES)

#include <sys/mman.h>

#include <cstdint>
#include <mutex>
#include <new>

namespace tool {
namespace internal {

constexpr std::size_t huge_page = std::size_t(2) << 20;
constexpr std::size_t large_block = std::size_t(4) << 20;

// The large blocks mapped and their lengths, in a table that allocates nothing (operator
// new and delete use it); when it is full, large blocks come from malloc() too.
class Large_blocks
{
public:
  static Large_blocks& get()
  {
    static Large_blocks blocks; // trivially destructible: usable until the program ends
    return blocks;
  }
  bool add(void* p, std::size_t length)
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    for(Block& b : m_blocks)
      if(b.start == nullptr) { b.start = p; b.length = length; return true; }
    return false;
  }
  // the length of the block starting at p, removed from the table; 0 if p is none
  std::size_t remove(void* p)
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    for(Block& b : m_blocks)
      if(b.start == p) { b.start = nullptr; return b.length; }
    return 0;
  }

private:
  struct Block { void* start; std::size_t length; };
  std::mutex m_mutex;
  Block m_blocks[4096] = {};
};

// A mapping of at least n bytes aligned to a huge page, or nullptr.
inline void* map_large_block(std::size_t n)
{
  const std::size_t length = (n + huge_page - 1) / huge_page * huge_page;
  // one huge page more than needed, so that an aligned start exists; the rest unmapped
  void* raw = mmap(nullptr, length + huge_page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if(raw == MAP_FAILED) return nullptr;
  const std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (begin + huge_page - 1) / huge_page * huge_page;
  if(aligned > begin) munmap(raw, aligned - begin);
  const std::uintptr_t end = begin + length + huge_page;
  if(end > aligned + length) munmap(reinterpret_cast<void*>(aligned + length), end - (aligned + length));
  void* p = reinterpret_cast<void*>(aligned);
  if(!Large_blocks::get().add(p, length))
  {
    munmap(p, length);
    return nullptr;
  }
  madvise(p, length, MADV_HUGEPAGE); // advice only: if refused, the block has normal pages
  return p;
}

inline void* allocate(std::size_t n)
{
  void* p = n >= large_block ? map_large_block(n) : nullptr;
  if(p == nullptr) p = std::malloc(n == 0 ? 1 : n);
  if(p == nullptr) throw std::bad_alloc();
  return p;
}

inline void deallocate(void* p) noexcept
{
  if(p == nullptr) return;
  // a large block starts on a huge page; a block of malloc() rarely does
  if(reinterpret_cast<std::uintptr_t>(p) % huge_page == 0)
    if(const std::size_t length = Large_blocks::get().remove(p))
    {
      munmap(p, length);
      return;
    }
  std::free(p);
}

} // namespace internal
} // namespace tool

void* operator new(std::size_t n) { return tool::internal::allocate(n); }
void* operator new[](std::size_t n) { return tool::internal::allocate(n); }
void operator delete(void* p) noexcept { tool::internal::deallocate(p); }
void operator delete[](void* p) noexcept { tool::internal::deallocate(p); }
void operator delete(void* p, std::size_t) noexcept { tool::internal::deallocate(p); }
void operator delete[](void* p, std::size_t) noexcept { tool::internal::deallocate(p); }

#endif

#endif
