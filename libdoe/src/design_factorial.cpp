#include <cmath>
#include <stdexcept>

#include "design_size.h"
#include "repose/doe/design.h"

namespace repose::doe {

Matrix fullFactorial(std::size_t k, int levels) {
  if (k == 0) throw std::invalid_argument("a factorial design needs at least one factor");
  if (levels != 2 && levels != 3)
    throw std::invalid_argument("factorial levels must be 2 or 3, got " + std::to_string(levels));
  const auto L = static_cast<std::size_t>(levels);
  detail::requireDesignSize(
      std::pow(static_cast<double>(L), static_cast<double>(k)), static_cast<double>(k),
      "a " + std::to_string(levels) + "-level full factorial of " + std::to_string(k) + " factors");
  std::size_t runs = 1;
  for (std::size_t f = 0; f < k; ++f) runs *= L;
  Matrix m(runs, std::vector<double>(k));
  for (std::size_t r = 0; r < runs; ++r) {
    std::size_t rest = r;
    for (std::size_t f = 0; f < k; ++f) {
      const std::size_t level = rest % L;  // first factor fastest (Yates order)
      rest /= L;
      m[r][f] = levels == 2 ? (level == 0 ? -1.0 : 1.0) : static_cast<double>(level) - 1.0;
    }
  }
  return m;
}

Matrix fractionalFactorial(std::size_t k, const std::vector<std::string>& generators) {
  const std::size_t p = generators.size();
  if (k > 26) throw std::invalid_argument("fractional factorial: at most 26 factors (A..Z)");
  if (p >= k)
    throw std::invalid_argument("fractional factorial: " + std::to_string(p) + " generators for " + std::to_string(k) +
                                " factors leave no base factor");
  const std::size_t base = k - p;
  detail::requireDesignSize(std::pow(2.0, static_cast<double>(base)), static_cast<double>(k),
                            "a 2^(" + std::to_string(k) + "-" + std::to_string(p) + ") fractional factorial");
  Matrix m = fullFactorial(base, 2);
  std::vector<std::vector<std::size_t>> words;
  std::vector<double> signs;
  for (std::size_t g = 0; g < p; ++g) {
    std::string text = generators[g];
    const char defined = static_cast<char>('A' + base + g);
    if (const auto eq = text.find('='); eq != std::string::npos) {
      if (eq != 1 || text[0] != defined)
        throw std::invalid_argument("generator '" + generators[g] + "' must define factor " + std::string(1, defined));
      text = text.substr(2);
    }
    double sign = 1;
    if (!text.empty() && (text[0] == '-' || text[0] == '+')) {
      sign = text[0] == '-' ? -1 : 1;
      text = text.substr(1);
    }
    std::vector<std::size_t> word;
    for (char c : text) {
      if (c < 'A' || static_cast<std::size_t>(c - 'A') >= base)
        throw std::invalid_argument("generator '" + generators[g] + "': '" + std::string(1, c) +
                                    "' is not a base factor (A.." + std::string(1, static_cast<char>('A' + base - 1)) +
                                    ")");
      for (auto seen : word)
        if (seen == static_cast<std::size_t>(c - 'A'))
          throw std::invalid_argument("generator '" + generators[g] + "' repeats " + std::string(1, c));
      word.push_back(static_cast<std::size_t>(c - 'A'));
    }
    if (word.size() < 2)
      throw std::invalid_argument("generator '" + generators[g] + "' must be a product of at least two base factors");
    for (std::size_t h = 0; h < words.size(); ++h)
      if (words[h] == word) throw std::invalid_argument("generator '" + generators[g] + "' repeats an earlier one");
    words.push_back(word);
    signs.push_back(sign);
  }
  for (auto& run : m)
    for (std::size_t g = 0; g < p; ++g) {
      double v = signs[g];
      for (auto f : words[g]) v *= run[f];
      run.push_back(v);
    }
  return m;
}

}  // namespace repose::doe
