#include "staralgo/core/arena.h"

#include <cstdlib>
#include <initializer_list>

#if defined(STARALGO_WITH_MIMALLOC)
#include <mimalloc.h>
#endif

namespace staralgo {

// Block header sits at the start of each block; payload follows.
struct Arena::Block {
  Block* next;
  std::size_t bytes;  // payload bytes
};

Arena::Arena(std::size_t block_bytes, std::size_t cap_bytes)
    : block_bytes_(block_bytes < 4096 ? 4096 : block_bytes), cap_(cap_bytes) {
#if defined(STARALGO_WITH_MIMALLOC)
  heap_ = mi_heap_new();
#endif
}

Arena::~Arena() {
  for (Block* list : {head_, spare_}) {
    Block* b = list;
    while (b) {
      Block* n = b->next;
      free_block(b);
      b = n;
    }
  }
#if defined(STARALGO_WITH_MIMALLOC)
  if (heap_) mi_heap_delete(static_cast<mi_heap_t*>(heap_));
#endif
}

Arena::Block* Arena::new_block(std::size_t bytes) noexcept {
  const std::size_t total = sizeof(Block) + bytes;
  if (cap_ != 0 && reserved_ + total > cap_) return nullptr;
  void* raw = nullptr;
#if defined(STARALGO_WITH_MIMALLOC)
  raw = heap_ ? mi_heap_malloc_aligned(static_cast<mi_heap_t*>(heap_), total, alignof(std::max_align_t)) : nullptr;
#else
  raw = ::operator new(total, std::nothrow);
#endif
  if (!raw) return nullptr;
  reserved_ += total;
  ++blocks_;
  return new (raw) Block{nullptr, bytes};
}

void Arena::free_block(Block* b) noexcept {
  reserved_ -= sizeof(Block) + b->bytes;
  --blocks_;
#if defined(STARALGO_WITH_MIMALLOC)
  mi_free(b);
#else
  ::operator delete(b);
#endif
}

void* Arena::allocate_slow(std::size_t bytes, std::size_t align) noexcept {
  // Whole blocks (header included) are block_bytes_, so caps that are multiples of it fill up.
  const std::size_t need = bytes + align;
  const std::size_t standard = block_bytes_ - sizeof(Block);
  const std::size_t payload = need > standard ? need : standard;
  Block* b = nullptr;
  if (payload == standard && spare_) {
    b = spare_;  // a block kept by reset(): no allocation, no fresh pages
    spare_ = b->next;
    --spares_;
  } else {
    b = new_block(payload);
  }
  if (!b) return nullptr;
  b->next = head_;
  head_ = b;
  if (!first_) first_ = b;
  cur_ = reinterpret_cast<std::byte*>(b + 1);
  end_ = cur_ + payload;
  return allocate(bytes, align);
}

void Arena::reset() noexcept {
  const std::size_t standard = block_bytes_ - sizeof(Block);
  Block* b = head_;
  while (b && b != first_) {
    Block* n = b->next;
    if (b->bytes == standard) {
      b->next = spare_;
      spare_ = b;
      ++spares_;
    } else {
      free_block(b);  // oversized blocks are not worth keeping
    }
    b = n;
  }
  head_ = first_;
  used_ = 0;
  if (first_) {
    first_->next = nullptr;
    cur_ = reinterpret_cast<std::byte*>(first_ + 1);
    end_ = cur_ + first_->bytes;
  } else {
    cur_ = end_ = nullptr;
  }
}

void Arena::release() noexcept {
  reset();
  while (spare_) {
    Block* n = spare_->next;
    free_block(spare_);
    spare_ = n;
  }
  spares_ = 0;
}

}  // namespace staralgo
