#include "config_reader.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace repose::cli {

std::string formatNumber(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

void ConfigReader::fail(const std::string& pointer, const std::string& rule) const {
  throw std::runtime_error(origin_ + ": " + pointer + " = " + at(pointer).dump() + ": " + rule);
}

const nlohmann::json& ConfigReader::at(const std::string& pointer) const {
  const nlohmann::json::json_pointer p(pointer);
  // Only a key the defaults lack can be missing: a mistake in the code, said in the config's words.
  if (!config_.contains(p)) throw std::runtime_error(origin_ + ": " + pointer + " is missing");
  return config_.at(p);
}

double ConfigReader::number(const std::string& pointer) const {
  const auto& v = at(pointer);
  if (!v.is_number()) fail(pointer, "must be a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(pointer, "must be finite");
  return x;
}

double ConfigReader::positive(const std::string& pointer) const {
  const double x = number(pointer);
  if (!(x > 0)) fail(pointer, "must be > 0");
  return x;
}

double ConfigReader::nonNegative(const std::string& pointer) const {
  const double x = number(pointer);
  if (x < 0) fail(pointer, "must be >= 0");
  return x;
}

double ConfigReader::within(const std::string& pointer, double lo, double hi, bool loOpen, bool hiOpen,
                            const std::string& unit) const {
  const double x = number(pointer);
  const bool ok = (loOpen ? x > lo : x >= lo) && (hiOpen ? x < hi : x <= hi);
  if (!ok)
    fail(pointer, std::string("must be in ") + (loOpen ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
                      (hiOpen ? ")" : "]") + (unit.empty() ? "" : " " + unit));
  return x;
}

int ConfigReader::integer(const std::string& pointer, int lo, int hi) const {
  const auto& v = at(pointer);
  if (!v.is_number_integer()) fail(pointer, "must be a whole number");
  // An unsigned value above the signed range reads as negative through get<long long>.
  if (v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(hi))
    fail(pointer, "must be from " + std::to_string(lo) + " to " + std::to_string(hi));
  const auto x = v.get<long long>();
  if (x < lo || x > hi) fail(pointer, "must be from " + std::to_string(lo) + " to " + std::to_string(hi));
  return static_cast<int>(x);
}

bool ConfigReader::boolean(const std::string& pointer) const {
  const auto& v = at(pointer);
  if (!v.is_boolean()) fail(pointer, "must be true or false");
  return v.get<bool>();
}

std::string ConfigReader::text(const std::string& pointer) const {
  const auto& v = at(pointer);
  if (!v.is_string()) fail(pointer, "must be a string");
  return v.get<std::string>();
}

std::string ConfigReader::oneOf(const std::string& pointer, const std::vector<std::string>& allowed) const {
  const auto& v = at(pointer);
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  if (v.is_string())
    for (const auto& a : allowed)
      if (v.get<std::string>() == a) return a;
  fail(pointer, "must be one of " + list);
}

std::vector<double> ConfigReader::numbers(const std::string& pointer) const {
  if (!at(pointer).is_array()) fail(pointer, "must be an array of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < at(pointer).size(); ++i) out.push_back(number(pointer + "/" + std::to_string(i)));
  return out;
}

}  // namespace repose::cli
