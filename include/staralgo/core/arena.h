// Arena: a bump allocator that hands out memory from large blocks and frees it all at once.
//
// Ownership: the arena owns its blocks; objects placed in it must be trivially destructible (the
// search stores nodes and game states here). `reset()` drops the contents but keeps the blocks
// (standard-size ones as spares, reused before new ones are requested; oversized ones are freed),
// so a warm arena reused frame after frame allocates nothing; `release()` returns them. A byte cap bounds the total block
// bytes: `allocate` returns nullptr instead of exceeding it (the caller degrades, e.g. the search
// stops expanding). Blocks come from a private mimalloc heap when the library is built with
// STARALGO_WITH_MIMALLOC, else from operator new. Not thread-safe: one arena per worker.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>

namespace staralgo {

class Arena {
 public:
  /// `block_bytes`: size of each block; `cap_bytes`: upper bound on all block bytes (0 = none).
  explicit Arena(std::size_t block_bytes = 1u << 20, std::size_t cap_bytes = 0);
  ~Arena();
  Arena(const Arena&) = delete;
  Arena& operator=(const Arena&) = delete;

  /// Aligned storage of `bytes`, or nullptr when the cap would be exceeded. Never throws.
  void* allocate(std::size_t bytes, std::size_t align = alignof(std::max_align_t)) noexcept {
    std::uintptr_t p = (reinterpret_cast<std::uintptr_t>(cur_) + (align - 1)) & ~(std::uintptr_t(align) - 1);
    if (cur_ != nullptr && p + bytes <= reinterpret_cast<std::uintptr_t>(end_)) {
      cur_ = reinterpret_cast<std::byte*>(p + bytes);
      used_ += bytes;
      return reinterpret_cast<void*>(p);
    }
    return allocate_slow(bytes, align);
  }

  /// Constructs a T (trivially destructible) in the arena; nullptr when full.
  template <class T, class... Args>
  T* make(Args&&... args) noexcept {
    static_assert(std::is_trivially_destructible_v<T>, "arena objects are never destroyed");
    void* p = allocate(sizeof(T), alignof(T));
    return p ? new (p) T(static_cast<Args&&>(args)...) : nullptr;
  }

  /// Drops everything allocated but keeps the blocks (standard-size ones) for reuse, so a search
  /// that restarts its tree neither frees nor page-faults fresh memory inside a frame budget.
  /// O(number of blocks).
  void reset() noexcept;
  /// Drops everything and returns every block but the first to the allocator.
  void release() noexcept;

  /// Sets the byte cap (0 = none). Takes effect for later block requests.
  void set_cap(std::size_t cap_bytes) noexcept { cap_ = cap_bytes; }

  std::size_t bytes_used() const noexcept { return used_; }       ///< bytes handed out
  std::size_t bytes_reserved() const noexcept { return reserved_; } ///< bytes in blocks
  std::size_t block_count() const noexcept { return blocks_; }   ///< blocks held (in use or spare)
  std::size_t spare_blocks() const noexcept { return spares_; }  ///< kept by reset(), unused
  std::size_t cap() const noexcept { return cap_; }

 private:
  struct Block;
  void* allocate_slow(std::size_t bytes, std::size_t align) noexcept;
  Block* new_block(std::size_t bytes) noexcept;
  void free_block(Block* b) noexcept;

  std::byte* cur_ = nullptr;
  std::byte* end_ = nullptr;
  Block* head_ = nullptr;   // newest block first
  Block* first_ = nullptr;  // oldest block, kept by reset() and release()
  Block* spare_ = nullptr;  // standard-size blocks kept by reset(), reused before new ones
  std::size_t spares_ = 0;
  std::size_t block_bytes_;
  std::size_t cap_;
  std::size_t used_ = 0;
  std::size_t reserved_ = 0;
  std::size_t blocks_ = 0;
  void* heap_ = nullptr;  // mi_heap_t* when built with mimalloc
};

}  // namespace staralgo
