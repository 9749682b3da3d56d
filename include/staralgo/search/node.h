// MCTS tree nodes and the per-worker pools they live in.
//
//   NodePool (one per worker)            Node (32 bytes, hot)            NodeData (cold)
//   +-------------------+                +--------------------------+    +------------------+
//   | Arena (blocks)    |--chunks of---> | visits  vloss  value_sum |    | move_hash        |
//   | node chunk table  |  2048 nodes    | first_child next_sibling |    | bytes -> move,   |
//   | data chunk table  |                | n_children player depth  |    |          state   |
//   +-------------------+                | minimax                  |    +------------------+
//                                        +--------------------------+
//
// A node is named by a 32-bit handle: worker (6 bits) and index in that worker's pool (26 bits),
// the same size on 32- and 64-bit builds. A whole tree is released by resetting the pools.
//
// Memory-ordering contract (tree-parallel search):
//  * visits, vloss, value_sum and minimax are relaxed atomics. A reader may see a visit count and a value
//    sum from different moments (a torn pair); selection is a heuristic and tolerates it, as in
//    KataGo's and Leela Zero's nodes. Backup adds with relaxed fetch_add, so no update is lost.
//  * A child is fully written (its NodeData, state and move bytes, next_sibling, player, depth)
//    before it is published by a release compare-exchange on the parent's first_child. Readers
//    load first_child with acquire and then walk next_sibling, which never changes after
//    publication. The chunk tables of a pool are written by their owner before any node of the
//    chunk is published, so the same release/acquire pair covers them.
//  * Before publishing, an expanding worker re-scans the children and drops its child if an equal
//    move appeared meanwhile: there are no duplicate children.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

#include "staralgo/core/check.h"
#include "staralgo/core/arena.h"
#include "staralgo/core/types.h"

namespace staralgo::search {

inline constexpr std::uint32_t kNullNode = 0xFFFFFFFFu;

struct Node {
  std::atomic<std::uint32_t> visits{0};
  std::atomic<std::int32_t> vloss{0};
  std::atomic<double> value_sum{0.0};
  std::atomic<std::uint32_t> first_child{kNullNode};
  std::uint32_t next_sibling = kNullNode;
  std::atomic<std::uint16_t> n_children{0};
  Player player = Player::kNone;  ///< who decides here; kNone for a leaf (terminal or horizon)
  std::uint8_t depth = 0;
  /// Minimax backups (MctscdParams::minimax_weight): kMax's minimax of the children's values.
  std::atomic<float> minimax{0.0f};
};
static_assert(sizeof(Node) <= 32, "the hot node must stay within 32 bytes");
static_assert(std::is_trivially_destructible_v<Node>);

struct NodeData {
  std::uint64_t move_hash = 0;
  std::atomic<double> value_sq_sum{0.0};  ///< sum of squared backed-up values (spread of a choice)
  const unsigned char* bytes = nullptr;  ///< move bytes, then state bytes
  std::uint32_t state_size = 0;
  std::uint16_t move_size = 0;
  /// The node's choice summary (search/game.h, HasChoiceSummary), stored after the state:
  /// kSummaryEmpty, kSummaryWriting (one worker is writing it), kSummaryReady.
  std::atomic<std::uint8_t> summary_state{0};
  static constexpr std::uint8_t kSummaryEmpty = 0, kSummaryWriting = 1, kSummaryReady = 2;
  const unsigned char* move() const noexcept { return bytes; }
  const unsigned char* state() const noexcept { return bytes + move_size; }
  const unsigned char* summary() const noexcept { return bytes + move_size + state_size; }
};

static_assert(sizeof(NodeData) <= 32, "node data stays within 32 bytes");

class NodePool {
 public:
  static constexpr int kChunkBits = 11;                       // 2,048 nodes (64 KiB) a chunk
  static constexpr std::uint32_t kChunk = 1u << kChunkBits;
  static constexpr int kMaxChunks = 1 << (24 - kChunkBits);   // 16 M nodes a worker
  static constexpr int kWorkerShift = 26;

  static constexpr std::size_t kBlockBytes = std::size_t{256} << 10;  ///< one arena block
  explicit NodePool(int worker) : worker_(static_cast<std::uint32_t>(worker)), arena_(kBlockBytes) {}

  /// A new node with room for `payload` bytes of move and state; kNullNode when the cap is hit.
  std::uint32_t allocate(std::size_t payload, NodeData*& data) noexcept {
    if (count_ >= kChunk * static_cast<std::uint32_t>(kMaxChunks)) return kNullNode;
    const std::uint32_t chunk = count_ >> kChunkBits, slot = count_ & (kChunk - 1);
    if (slot == 0 && chunks_[chunk] == nullptr) {
      void* n = arena_.allocate(sizeof(Node) * kChunk, alignof(Node));
      void* d = n ? arena_.allocate(sizeof(NodeData) * kChunk, alignof(NodeData)) : nullptr;
      if (!n || !d) return kNullNode;
      chunks_[chunk] = static_cast<Node*>(n);
      data_[chunk] = static_cast<NodeData*>(d);
    }
    auto* bytes = static_cast<unsigned char*>(arena_.allocate(payload == 0 ? 1 : payload, 8));
    if (!bytes) return kNullNode;
    Node* node = new (&chunks_[chunk][slot]) Node();
    (void)node;
    data = new (&data_[chunk][slot]) NodeData();
    data->bytes = bytes;
    ++count_;
    return (worker_ << kWorkerShift) | (count_ - 1);
  }
  /// Extra bytes (a replacement root state) in this pool's arena.
  unsigned char* bytes(std::size_t n) noexcept { return static_cast<unsigned char*>(arena_.allocate(n, 8)); }

  Node& node(std::uint32_t index) noexcept {
    // Other workers read nodes of this pool (tree mode): check only what needs no shared state.
    STARALGO_DCHECK((index >> kChunkBits) < static_cast<std::uint32_t>(kMaxChunks) && chunks_[index >> kChunkBits] != nullptr);
    return chunks_[index >> kChunkBits][index & (kChunk - 1)];
  }
  NodeData& data(std::uint32_t index) noexcept {
    STARALGO_DCHECK((index >> kChunkBits) < static_cast<std::uint32_t>(kMaxChunks) && data_[index >> kChunkBits] != nullptr);
    return data_[index >> kChunkBits][index & (kChunk - 1)];
  }

  void reset() noexcept {
    arena_.reset();
    chunks_.fill(nullptr);
    data_.fill(nullptr);
    count_ = 0;
  }
  void set_cap(std::size_t bytes) noexcept { arena_.set_cap(bytes); }
  std::uint32_t count() const noexcept { return count_; }
  std::size_t bytes_reserved() const noexcept { return arena_.bytes_reserved(); }
  std::size_t bytes_used() const noexcept { return arena_.bytes_used(); }

 private:
  std::uint32_t worker_;
  Arena arena_;
  std::uint32_t count_ = 0;
  std::array<Node*, kMaxChunks> chunks_{};
  std::array<NodeData*, kMaxChunks> data_{};
};

}  // namespace staralgo::search
