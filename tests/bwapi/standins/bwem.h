// Stand-in for BWEM's header, for testing staralgo's adapter without BWEM: only the members the
// adapter calls, with BWEM 1.4's documented shapes (written for this test; no BWEM code).
#pragma once

#include <map>
#include <vector>

#include "BWAPI.h"

namespace BWEM {

class Area;

class Base {
 public:
  Base(BWAPI::Position center, bool starting) : center_(center), starting_(starting) {}
  const BWAPI::Position& Center() const { return center_; }
  bool Starting() const { return starting_; }

 private:
  BWAPI::Position center_;
  bool starting_;
};

class ChokePoint {
 public:
  enum node { end1, middle, end2, node_count };
  ChokePoint(BWAPI::WalkPosition e1, BWAPI::WalkPosition mid, BWAPI::WalkPosition e2, bool blocked)
      : nodes_{e1, mid, e2}, blocked_(blocked) {}
  const BWAPI::WalkPosition& Center() const { return Pos(middle); }
  const BWAPI::WalkPosition& Pos(node n) const { return nodes_[n]; }
  bool Blocked() const { return blocked_; }

 private:
  BWAPI::WalkPosition nodes_[node_count];
  bool blocked_;
};

class Area {
 public:
  using id = short;
  Area(id i, BWAPI::WalkPosition top, int minitiles) : id_(i), top_(top), minitiles_(minitiles) {}
  id Id() const { return id_; }
  const BWAPI::WalkPosition& Top() const { return top_; }
  int MiniTiles() const { return minitiles_; }
  const std::vector<Base>& Bases() const { return bases_; }
  const std::map<const Area*, const std::vector<ChokePoint>*>& ChokePointsByArea() const { return by_area_; }
  // (stand-in only) building the fake map
  std::vector<Base> bases_;
  std::map<const Area*, const std::vector<ChokePoint>*> by_area_;

 private:
  id id_;
  BWAPI::WalkPosition top_;
  int minitiles_;
};

class Map {
 public:
  virtual ~Map() = default;
  virtual const std::vector<Area>& Areas() const = 0;
  virtual const Area* GetNearestArea(BWAPI::WalkPosition w) const = 0;
};

}  // namespace BWEM
