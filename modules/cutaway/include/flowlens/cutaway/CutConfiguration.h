#pragma once
// The configuration space of automatic cutaways (thesis 3.1.3 and 3.1.5): each primitive is the
// shape inscribed in an axis-aligned box whose faces lie on a grid of n cells per axis over the
// data's bounding box, and a move shifts one face of one primitive by one cell.

#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

#include "flowlens/core/CutShape.h"

namespace flowlens::cutaway {

// The data's bounding box (LPS mm) cut into `cells` per axis (the thesis' n).
struct CutGrid {
  Eigen::Vector3d lowLps = Eigen::Vector3d::Zero();
  Eigen::Vector3d highLps = Eigen::Vector3d::Ones();
  int cells = 10;
  Eigen::Vector3d cellMm() const { return (highLps - lowLps) / cells; }
};

// A cuboid, a sphere (the ball inscribed in its box) or a cylinder (along S, inscribed in its
// box), with its box's faces in cells: 0 <= low < high <= cells on each axis.
struct GridPrimitive {
  CutShape shape = CutShape::Cuboid;
  std::array<int, 3> low{0, 0, 0}, high{1, 1, 1};
  bool operator==(const GridPrimitive&) const = default;
};
using CutConfiguration = std::vector<GridPrimitive>;

// "cuboid [2,3)x[0,4)x[1,5)"-like text for messages and logs.
std::string describe(const CutConfiguration& configuration);

// Every configuration one move away: each face of each primitive one cell out or in while its
// box keeps positive volume and stays on the grid (12 per primitive away from the edges).
std::vector<CutConfiguration> neighbours(const CutConfiguration& configuration,
                                         const CutGrid& grid);

// Every box of the grid as one primitive of `shape`: the exhaustive search's configurations
// ((n (n + 1) / 2)^3 of them).
std::vector<GridPrimitive> everyBox(CutShape shape, const CutGrid& grid);

// The same boxes on a grid `factor` times finer (for hill climbing after a camera or time
// change, 3.3).
CutGrid refined(const CutGrid& grid, int factor);
CutConfiguration refined(const CutConfiguration& configuration, int factor);

// Where a primitive lies in the patient: centre (LPS mm) and half sizes along L, P, S (mm).
// A sphere's radius is halfSizeMm.x; a cylinder's radius is halfSizeMm.x and its half length
// halfSizeMm.z (its axis along S).
struct PlacedPrimitive {
  CutShape shape = CutShape::Cuboid;
  Eigen::Vector3d centreLps = Eigen::Vector3d::Zero();
  Eigen::Vector3d halfSizeMm = Eigen::Vector3d::Ones();
};
PlacedPrimitive place(const GridPrimitive& primitive, const CutGrid& grid);

// What the cuts open, in words a reader follows: "a box 24 x 12 x 36 mm (L x P x S) about
// L 3, P -20, S 41 mm", "a ball of 10 mm radius about ...", "a cylinder along S of 8 mm radius
// and 30 mm long about ...", joined by "and".
std::string describeInWords(const CutConfiguration& configuration, const CutGrid& grid);

// The placed primitive's own volume, mm^3 (a sphere's and a cylinder's are less than their
// box's).
double volumeMm3(const GridPrimitive& primitive, const CutGrid& grid);

}  // namespace flowlens::cutaway
