#include "staralgo/core/arena.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace staralgo {
namespace {

struct Pod {
  std::uint32_t a;
  double b;
};

TEST(Arena, AlignsAndCountsBytes) {
  Arena arena(4096);
  for (int i = 0; i < 1000; ++i) {
    Pod* p = arena.make<Pod>(Pod{static_cast<std::uint32_t>(i), i * 0.5});
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % alignof(Pod), 0u);
    EXPECT_EQ(p->a, static_cast<std::uint32_t>(i));
  }
  EXPECT_GE(arena.bytes_used(), 1000 * sizeof(Pod));
  EXPECT_GE(arena.block_count(), 2u);
}

TEST(Arena, CapIsNeverExceeded) {
  Arena arena(4096, 3 * 4096);
  std::size_t got = 0;
  while (arena.allocate(512) != nullptr) got += 512;
  EXPECT_LE(arena.bytes_reserved(), arena.cap());
  EXPECT_GT(got, 4096u);
  EXPECT_EQ(arena.allocate(4096), nullptr);  // a small request may still fit the last block
}

TEST(Arena, ResetKeepsBlocksForReuseAndReleaseFreesThem) {
  Arena arena(4096);
  void* first = arena.allocate(64);
  for (int i = 0; i < 200; ++i) arena.allocate(256);
  const std::size_t blocks = arena.block_count(), reserved = arena.bytes_reserved();
  ASSERT_GE(blocks, 2u);
  arena.reset();
  EXPECT_EQ(arena.bytes_used(), 0u);
  EXPECT_EQ(arena.block_count(), blocks);  // kept: the next tree needs no allocation
  EXPECT_EQ(arena.spare_blocks(), blocks - 1);
  EXPECT_EQ(arena.allocate(64), first);
  for (int i = 0; i < 200; ++i) arena.allocate(256);
  EXPECT_EQ(arena.block_count(), blocks);  // refilled from the spares, nothing new
  EXPECT_EQ(arena.bytes_reserved(), reserved);
  arena.release();
  EXPECT_EQ(arena.block_count(), 1u);
  EXPECT_EQ(arena.spare_blocks(), 0u);
  EXPECT_EQ(arena.allocate(64), first);
}

TEST(Arena, LargeRequestGetsItsOwnBlock) {
  Arena arena(4096);
  void* p = arena.allocate(100000);
  ASSERT_NE(p, nullptr);
  EXPECT_GE(arena.bytes_reserved(), 100000u);
}

}  // namespace
}  // namespace staralgo
