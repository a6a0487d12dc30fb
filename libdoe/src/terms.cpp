#include "repose/doe/terms.h"

#include <cctype>
#include <cmath>
#include <stdexcept>

namespace repose::doe {

namespace {

Term zeroTerm(std::size_t k) {
  return Term{std::vector<int>(k, 0)};
}

Term unitTerm(std::size_t k, std::size_t i, int power = 1) {
  Term t = zeroTerm(k);
  t.powers[i] = power;
  return t;
}

bool allSingleCharacter(const std::vector<std::string>& names) {
  for (const auto& n : names)
    if (n.size() != 1) return false;
  return true;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

int factorIndex(const std::vector<std::string>& factors, const std::string& name) {
  for (std::size_t i = 0; i < factors.size(); ++i)
    if (factors[i] == name) return static_cast<int>(i);
  return -1;
}

// One factor with an optional power: "A", "A^2", "x1^3".
void addPowered(Term& t, const std::vector<std::string>& factors, const std::string& piece, const std::string& whole) {
  const auto caret = piece.find('^');
  const std::string name = trim(piece.substr(0, caret));
  int power = 1;
  if (caret != std::string::npos) {
    const std::string p = trim(piece.substr(caret + 1));
    if (p.empty() || p.find_first_not_of("0123456789") != std::string::npos)
      throw std::invalid_argument("model term '" + whole + "': bad power '" + p + "'");
    power = std::stoi(p);
  }
  const int i = factorIndex(factors, name);
  if (i < 0) {
    std::string known;
    for (const auto& f : factors) known += (known.empty() ? "" : ", ") + f;
    throw std::invalid_argument("model term '" + whole + "': unknown factor '" + name + "' (factors: " + known + ")");
  }
  t.powers[static_cast<std::size_t>(i)] += power;
}

Term parseTerm(const std::string& text, const std::vector<std::string>& factors) {
  Term t = zeroTerm(factors.size());
  if (text == "1") return t;
  if (text.find('*') != std::string::npos || !allSingleCharacter(factors)) {
    std::size_t start = 0;
    while (true) {
      const auto star = text.find('*', start);
      addPowered(t, factors, text.substr(start, star - start), text);
      if (star == std::string::npos) break;
      start = star + 1;
    }
    return t;
  }
  // Juxtaposed one-character names: "AB", "A^2B", "ABC".
  for (std::size_t i = 0; i < text.size();) {
    std::size_t j = i + 1;
    if (j < text.size() && text[j] == '^') {
      ++j;
      while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
    }
    addPowered(t, factors, text.substr(i, j - i), text);
    i = j;
  }
  return t;
}

}  // namespace

int Term::order() const {
  int s = 0;
  for (int p : powers) s += p;
  return s;
}

double Term::evaluate(const std::vector<double>& x) const {
  double v = 1;
  for (std::size_t i = 0; i < powers.size(); ++i)
    for (int p = 0; p < powers[i]; ++p) v *= x[i];
  return v;
}

ModelTerms ModelTerms::linear(const std::vector<std::string>& factors, bool intercept) {
  ModelTerms m{factors, {}};
  const auto k = factors.size();
  if (intercept) m.terms.push_back(zeroTerm(k));
  for (std::size_t i = 0; i < k; ++i) m.terms.push_back(unitTerm(k, i));
  return m;
}

ModelTerms ModelTerms::interaction(const std::vector<std::string>& factors, bool intercept) {
  ModelTerms m = linear(factors, intercept);
  const auto k = factors.size();
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = i + 1; j < k; ++j) {
      Term t = unitTerm(k, i);
      t.powers[j] = 1;
      m.terms.push_back(t);
    }
  return m;
}

ModelTerms ModelTerms::quadratic(const std::vector<std::string>& factors, bool intercept) {
  ModelTerms m = interaction(factors, intercept);
  for (std::size_t i = 0; i < factors.size(); ++i) m.terms.push_back(unitTerm(factors.size(), i, 2));
  return m;
}

ModelTerms ModelTerms::polynomial(const std::string& factor, int degree, bool intercept) {
  if (degree < 1) throw std::invalid_argument("polynomial degree must be >= 1, got " + std::to_string(degree));
  ModelTerms m{{factor}, {}};
  for (int d = intercept ? 0 : 1; d <= degree; ++d) m.terms.push_back(Term{{d}});
  return m;
}

ModelTerms ModelTerms::parse(const std::string& text, const std::vector<std::string>& factors, bool intercept) {
  if (factors.empty()) throw std::invalid_argument("model terms: no factors given");
  ModelTerms m{factors, {}};
  std::size_t start = 0;
  std::vector<Term> parsed;
  while (true) {
    const auto sep = text.find_first_of(",+", start);
    const std::string piece = trim(text.substr(start, sep - start));
    if (piece.empty()) throw std::invalid_argument("model terms '" + text + "': empty term");
    const Term t = parseTerm(piece, factors);
    for (const auto& seen : parsed)
      if (seen == t) throw std::invalid_argument("model terms '" + text + "': term '" + piece + "' listed twice");
    parsed.push_back(t);
    if (sep == std::string::npos) break;
    start = sep + 1;
  }
  bool listedIntercept = false;
  for (const auto& t : parsed) listedIntercept = listedIntercept || t.isIntercept();
  if (intercept || listedIntercept) m.terms.push_back(zeroTerm(factors.size()));
  for (const auto& t : parsed)
    if (!t.isIntercept()) m.terms.push_back(t);
  return m;
}

bool ModelTerms::hasIntercept() const {
  return !terms.empty() && terms.front().isIntercept();
}

std::string ModelTerms::name(std::size_t i) const {
  const Term& t = terms.at(i);
  if (t.isIntercept()) return "Intercept";
  const bool compact = allSingleCharacter(factors);
  std::string s;
  for (std::size_t f = 0; f < factors.size(); ++f) {
    if (t.powers[f] == 0) continue;
    if (!s.empty() && !compact) s += '*';
    s += factors[f];
    if (t.powers[f] > 1) {
      s += '^';
      s += std::to_string(t.powers[f]);
    }
  }
  return s;
}

std::vector<std::string> ModelTerms::names() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < terms.size(); ++i) out.push_back(name(i));
  return out;
}

int ModelTerms::find(const Term& t) const {
  for (std::size_t i = 0; i < terms.size(); ++i)
    if (terms[i] == t) return static_cast<int>(i);
  return -1;
}

Eigen::MatrixXd modelMatrix(const ModelTerms& m, const Matrix& x) {
  Eigen::MatrixXd X(static_cast<Eigen::Index>(x.size()), static_cast<Eigen::Index>(m.terms.size()));
  for (std::size_t r = 0; r < x.size(); ++r) {
    if (x[r].size() != m.factors.size())
      throw std::invalid_argument("run " + std::to_string(r + 1) + " has " + std::to_string(x[r].size()) +
                                  " factor values, the model has " + std::to_string(m.factors.size()) + " factors");
    for (std::size_t c = 0; c < m.terms.size(); ++c)
      X(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = m.terms[c].evaluate(x[r]);
  }
  return X;
}

}  // namespace repose::doe
