// Stand-in for BWAPI's header, for testing staralgo's adapter without BWAPI: it declares only the
// members the adapter calls, with the shapes BWAPI 4 documents (written for this test; no BWAPI
// code). A real bot includes the real <BWAPI.h>.
#pragma once

#include <string>
#include <vector>

namespace BWAPI {

// BWAPI's Point<T, Scale>: x, y in units of Scale pixels; converts between scales.
template <int Scale>
struct Point {
  int x = 0, y = 0;
  Point() = default;
  Point(int x_, int y_) : x(x_), y(y_) {}
  template <int From>
  explicit Point(const Point<From>& o) : x(o.x * From / Scale), y(o.y * From / Scale) {}
};
using Position = Point<1>;
using WalkPosition = Point<8>;
using TilePosition = Point<32>;

class UnitType {
 public:
  UnitType(int id = 0, bool worker = false) : id_(id), worker_(worker) {}
  int getID() const { return id_; }
  bool isWorker() const { return worker_; }

 private:
  int id_;
  bool worker_;
};

class UpgradeType {
 public:
  explicit UpgradeType(std::string name) : name_(std::move(name)) {}
  const std::string& getName() const { return name_; }

 private:
  std::string name_;
};

namespace UpgradeTypes {
const std::vector<UpgradeType>& allUpgradeTypes();
}

class PlayerInterface {
 public:
  virtual ~PlayerInterface() = default;
  virtual int getUpgradeLevel(UpgradeType t) const = 0;
};
using Player = PlayerInterface*;

class UnitInterface {
 public:
  virtual ~UnitInterface() = default;
  virtual UnitType getType() const = 0;
  virtual int getHitPoints() const = 0;
  virtual int getShields() const = 0;
  virtual Position getPosition() const = 0;
};
using Unit = UnitInterface*;

}  // namespace BWAPI
