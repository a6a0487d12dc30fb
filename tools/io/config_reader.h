#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace repose::cli {

/// Reads the values of a config already laid over its defaults (overlayConfig), each checked:
/// a value that is missing, of the wrong kind or outside its range is one line naming `origin`
/// (the file), the key by JSON pointer, the value and what is allowed.
class ConfigReader {
 public:
  ConfigReader(const nlohmann::json& config, std::string origin) : config_(config), origin_(std::move(origin)) {}

  /// Throws "ORIGIN: POINTER = VALUE: RULE".
  [[noreturn]] void fail(const std::string& pointer, const std::string& rule) const;

  const nlohmann::json& at(const std::string& pointer) const;
  bool isNull(const std::string& pointer) const { return at(pointer).is_null(); }

  double number(const std::string& pointer) const;  ///< finite
  double positive(const std::string& pointer) const;
  double nonNegative(const std::string& pointer) const;
  /// In [lo, hi], either end open on request; `unit` follows the interval in the message.
  double within(const std::string& pointer, double lo, double hi, bool loOpen, bool hiOpen,
                const std::string& unit = "") const;
  int integer(const std::string& pointer, int lo, int hi) const;
  bool boolean(const std::string& pointer) const;
  std::string text(const std::string& pointer) const;
  std::string oneOf(const std::string& pointer, const std::vector<std::string>& allowed) const;
  std::vector<double> numbers(const std::string& pointer) const;  ///< an array of finite numbers

 private:
  const nlohmann::json& config_;
  std::string origin_;
};

/// A number as a message shows it: six significant digits, no trailing zeros ("0.5", "1e+12").
std::string formatNumber(double x);

}  // namespace repose::cli
