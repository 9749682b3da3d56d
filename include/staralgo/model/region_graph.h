// RegionGraph: the map as the abstract game sees it — regions, the chokepoints between them,
// ground adjacency, and ground and air distances between region centres.
//
// Built once per map (through `Builder`, from a bot's BWEM/BWTA areas, or by map analysis),
// then immutable and shared by every search thread. Ground distance between two regions is the
// shortest path centre -> chokepoint centre -> centre ... through the chokepoint graph (infinite
// across land components); air distance is the straight line. Flyers move between "air
// neighbours": the ground neighbours plus every region whose centre lies within
// `air_neighbour_radius_px`, at most `kMaxAirNeighbours` nearest.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "staralgo/core/types.h"

namespace staralgo::model {

inline constexpr float kUnreachable = std::numeric_limits<float>::infinity();
inline constexpr int kMaxAirNeighbours = 8;

/// A base location (resource cluster or start location) inside a region.
struct Base {
  Position position;      ///< px, centre of the town-hall spot
  bool is_start = false;  ///< a start location
  friend bool operator==(const Base&, const Base&) = default;
};

struct Region {
  RegionId id = 0;
  Position center;          ///< px
  float size_px2 = 0.0f;    ///< walkable area in px^2 (0 when unknown)
  int component = 0;        ///< land component (regions joined by chokepoints share one)
  std::vector<Base> bases;
};

struct Chokepoint {
  ChokeId id = 0;
  RegionId a = 0, b = 0;     ///< the two regions it joins
  Position center;           ///< px
  Position end1, end2;       ///< the two ends of the passage, px
  float width_px = 0.0f;
};

class RegionGraph {
 public:
  /// Assembles a graph and validates it. Region ids are assigned 0, 1, ... in call order.
  class Builder {
   public:
    Builder& set_map(std::string name, int width_px, int height_px);
    RegionId add_region(Position center, float size_px2 = 0.0f, std::vector<Base> bases = {});
    ChokeId add_chokepoint(RegionId a, RegionId b, Position center, float width_px,
                           Position end1 = {}, Position end2 = {});
    Builder& set_air_neighbour_radius(float px);
    /// Validates and computes components and distances. Throws InvalidArgument naming the
    /// element (dangling region id, self-loop, negative or NaN width or position) or
    /// CapacityError (more than kMaxRegions regions).
    RegionGraph build() &&;

   private:
    std::string map_name_;
    int width_px_ = 0, height_px_ = 0;
    float air_radius_ = 1200.0f;
    std::vector<Region> regions_;
    std::vector<Chokepoint> chokes_;
  };

  RegionGraph();
  RegionGraph(const RegionGraph&);
  RegionGraph& operator=(const RegionGraph&);
  RegionGraph(RegionGraph&&) noexcept;
  RegionGraph& operator=(RegionGraph&&) noexcept;
  ~RegionGraph();

  int size() const noexcept { return static_cast<int>(regions_.size()); }
  const Region& region(RegionId r) const noexcept { return regions_[r]; }
  const std::vector<Region>& regions() const noexcept { return regions_; }
  const std::vector<Chokepoint>& chokepoints() const noexcept { return chokes_; }
  int components() const noexcept { return components_; }
  const std::string& map_name() const noexcept { return map_name_; }
  int map_width_px() const noexcept { return width_px_; }
  int map_height_px() const noexcept { return height_px_; }
  float air_neighbour_radius_px() const noexcept { return air_radius_; }

  /// Distinct regions joined to `r` by a chokepoint, ascending.
  std::span<const RegionId> neighbours(RegionId r) const noexcept {
    return {adj_.data() + adj_start_[r], adj_.data() + adj_start_[r + 1]};
  }
  /// Regions a flyer may move to directly from `r` (see the class comment), ascending.
  std::span<const RegionId> air_neighbours(RegionId r) const noexcept {
    return {air_adj_.data() + air_start_[r], air_adj_.data() + air_start_[r + 1]};
  }
  /// Shortest ground path in px between region centres; kUnreachable across components.
  float ground_distance(RegionId a, RegionId b) const noexcept { return ground_[a * size() + b]; }
  /// Straight-line px between region centres.
  float air_distance(RegionId a, RegionId b) const noexcept { return air_[a * size() + b]; }
  /// Row `a` of the ground (or air) distances: row[b] is ground_distance(a, b) (air_distance).
  /// For loops that measure from one region to many.
  const float* distances_from(bool air, RegionId a) const noexcept {
    return (air ? air_.data() : ground_.data()) + static_cast<std::size_t>(a) * size();
  }
  /// The region whose centre is nearest to `p` (a bot without a tile->region map can use this;
  /// map analysis provides the exact cell map).
  RegionId nearest_region(Position p) const noexcept;
  /// The chokepoint joining a and b with the widest passage, or nullptr.
  const Chokepoint* chokepoint_between(RegionId a, RegionId b) const noexcept;

  /// JSON document (schema in docs/formats.md).
  std::string to_json() const;
  /// Parses and validates a JSON graph; ParseError / InvalidArgument name the bad element.
  static RegionGraph from_json(const std::string& text, const std::string& source = "<json>");
  void save(const std::string& path) const;
  static RegionGraph load(const std::string& path);

 private:
  friend class Builder;
  std::string map_name_;
  int width_px_ = 0, height_px_ = 0;
  float air_radius_ = 1200.0f;
  std::vector<Region> regions_;
  std::vector<Chokepoint> chokes_;
  std::vector<std::uint32_t> adj_start_, air_start_;
  std::vector<RegionId> adj_, air_adj_;
  std::vector<float> ground_, air_;
  int components_ = 0;
};

}  // namespace staralgo::model
