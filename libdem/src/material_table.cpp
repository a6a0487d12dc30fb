#include "material_table.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "contact/damping.h"

namespace repose::dem {

MaterialId MaterialTable::add(const MaterialDef& m) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("addMaterial: " + what); };
  if (!(m.shearModulus > 0)) fail("shear modulus must be > 0 Pa, got " + std::to_string(m.shearModulus));
  if (!(m.poisson > -1 && m.poisson < 0.5))
    fail("Poisson ratio must be in (-1, 0.5), got " + std::to_string(m.poisson));
  if (!(m.density > 0)) fail("density must be > 0 kg/m³, got " + std::to_string(m.density));
  const std::size_t n = materials_.size();
  std::vector<PairDef> defs((n + 1) * (n + 1));
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) defs[a * (n + 1) + b] = defs_[a * n + b];
  materials_.push_back(m);
  defs_ = std::move(defs);
  rebuild();
  return static_cast<MaterialId>(n);
}

void MaterialTable::setPair(MaterialId a, MaterialId b, const PairDef& p) {
  const std::size_t n = materials_.size();
  if (a >= n || b >= n)
    throw std::invalid_argument("setPairProperties: unknown material id " + std::to_string(a >= n ? a : b));
  auto fail = [](const std::string& what) { throw std::invalid_argument("setPairProperties: " + what); };
  if (!(p.restitution > 0 && p.restitution <= 1))
    fail("restitution must be in (0, 1], got " + std::to_string(p.restitution));
  if (!(p.staticFriction >= 0)) fail("static friction must be >= 0, got " + std::to_string(p.staticFriction));
  if (!(p.rollingFriction >= 0)) fail("rolling friction must be >= 0, got " + std::to_string(p.rollingFriction));
  defs_[a * n + b] = defs_[b * n + a] = p;
  rebuild();
}

void MaterialTable::rebuild() {
  const std::size_t n = materials_.size();
  table_.assign(n * n, {});
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) {
      const MaterialDef &i = materials_[a], &j = materials_[b];
      const double ei = 2 * i.shearModulus * (1 + i.poisson), ej = 2 * j.shearModulus * (1 + j.poisson);
      PairConstants& c = table_[a * n + b];
      c.eStar = 1 / ((1 - i.poisson * i.poisson) / ei + (1 - j.poisson * j.poisson) / ej);
      c.gStar = 1 / ((2 - i.poisson) / i.shearModulus + (2 - j.poisson) / j.shearModulus);
      c.sqrt2EStar = std::sqrt(2 * c.eStar);
      c.sqrt8GStar = std::sqrt(8 * c.gStar);
      const PairDef& d = defs_[a * n + b];
      c.beta = contact::dampingBeta(d.restitution);
      c.muStatic = d.staticFriction;
      c.muRolling = d.rollingFriction;
    }
}

}  // namespace repose::dem
