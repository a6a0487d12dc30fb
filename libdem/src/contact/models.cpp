#include "contact/models.h"

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace repose::dem::contact {

namespace {

template <typename E, std::size_t N>
E pick(const char* field, const std::string& name, const std::array<std::pair<std::string_view, E>, N>& options) {
  std::string valid;
  for (const auto& [key, value] : options) {
    if (name == key) return value;
    valid += (valid.empty() ? "" : ", ") + std::string("\"") + std::string(key) + "\"";
  }
  throw std::invalid_argument("contact model: unknown " + std::string(field) + " model \"" + name +
                              "\"; valid: " + valid);
}

}  // namespace

Model parseModel(const ContactModelDef& def) {
  Model m;
  m.normal = pick("normal", def.normal, std::array{std::pair{std::string_view("hertz"), Normal::hertz}});
  m.damping = pick("damping", def.damping,
                   std::array{std::pair{std::string_view("restitution"), Damping::restitution},
                              std::pair{std::string_view("none"), Damping::none}});
  m.tangential = pick("tangential", def.tangential,
                      std::array{std::pair{std::string_view("mindlin"), Tangential::mindlin},
                                 std::pair{std::string_view("mindlin_projected"), Tangential::mindlinProjected},
                                 std::pair{std::string_view("none"), Tangential::none}});
  m.rolling = pick("rolling", def.rolling,
                   std::array{std::pair{std::string_view("none"), Rolling::none},
                              std::pair{std::string_view("type_a"), Rolling::typeA},
                              std::pair{std::string_view("type_c"), Rolling::typeC}});
  if (!(def.rollingDampingRatio >= 0 && def.rollingDampingRatio <= 1))
    throw std::invalid_argument("contact model: rollingDampingRatio must be in [0, 1], got " +
                                std::to_string(def.rollingDampingRatio));
  m.rollingDampingRatio = def.rollingDampingRatio;
  return m;
}

}  // namespace repose::dem::contact
