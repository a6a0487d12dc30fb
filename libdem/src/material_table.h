#pragma once

#include <vector>

#include "repose/dem/types.h"

namespace repose::dem {

/// Pre-mixed constants of one material pair (DESIGN.md mixing rules), read by the contact loop.
struct PairConstants {
  double eStar = 0;       ///< 1/E* = (1 − ν_i²)/E_i + (1 − ν_j²)/E_j [Pa]
  double gStar = 0;       ///< 1/G* = (2 − ν_i)/G_i + (2 − ν_j)/G_j [Pa]
  double beta = 0;        ///< ln e / √(ln² e + π²)
  double sqrt2EStar = 0;  ///< √(2 E*): S_n = 2E*√(R*δ) factored for the damping
  double sqrt8GStar = 0;  ///< √(8 G*): S_t = 8G*√(R*δ) factored for the damping
  double muStatic = 0;    ///< Coulomb coefficient
  double muRolling = 0;   ///< rolling friction coefficient
};

/// Materials and the N × N pair table; pair(a, b) reads pairs[a * n + b].
class MaterialTable {
 public:
  MaterialId add(const MaterialDef& m);
  void setPair(MaterialId a, MaterialId b, const PairDef& p);
  const PairConstants& pair(MaterialId a, MaterialId b) const { return table_[a * materials_.size() + b]; }
  const MaterialDef& material(MaterialId a) const { return materials_.at(a); }
  std::size_t size() const { return materials_.size(); }
  const PairDef& pairDef(MaterialId a, MaterialId b) const { return defs_[a * materials_.size() + b]; }

 private:
  void rebuild();
  std::vector<MaterialDef> materials_;
  std::vector<PairDef> defs_;
  std::vector<PairConstants> table_;
};

}  // namespace repose::dem
