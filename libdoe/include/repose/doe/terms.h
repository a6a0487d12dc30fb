#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "repose/doe/coding.h"

namespace repose::doe {

/// One model term: a monomial in the factors, e.g. A·B or A². The intercept is the term whose
/// powers are all zero.
struct Term {
  /// Exponent of each factor, one entry per factor of the model (same order), >= 0.
  std::vector<int> powers;

  /// Sum of the powers: 0 intercept, 1 main effect, 2 interaction or square, ...
  int order() const;
  bool isIntercept() const { return order() == 0; }
  /// Value of the monomial at one point (one value per factor).
  double evaluate(const std::vector<double>& x) const;
  bool operator==(const Term&) const = default;
};

/// The terms of a polynomial model over named factors (R rsm's FO, TWI, PQ, SO).
struct ModelTerms {
  /// Factor names, e.g. {"A", "B"}; a term's powers follow this order.
  std::vector<std::string> factors;
  /// Model terms in column order; at most one intercept, and if present it comes first.
  std::vector<Term> terms;

  /// Intercept plus A, B, ... (first order).
  static ModelTerms linear(const std::vector<std::string>& factors, bool intercept = true);
  /// Linear plus every two-factor interaction AB, AC, ... (rsm FO + TWI).
  static ModelTerms interaction(const std::vector<std::string>& factors, bool intercept = true);
  /// Interaction plus the pure quadratics A², B², ... (rsm SO), in Design-Expert's order:
  /// intercept, A, B, AB, A², B².
  static ModelTerms quadratic(const std::vector<std::string>& factors, bool intercept = true);
  /// Polynomial of one factor: intercept (optional), x, x², ..., x^degree (NIST StRD Filip, Wampler).
  static ModelTerms polynomial(const std::string& factor, int degree, bool intercept = true);
  /// A custom list, e.g. "A + B + A*B + A^2" or "A,B,AB,A^2" (juxtaposed names work when every
  /// factor name is one character). "1" is the intercept; `intercept` adds it when not listed.
  /// Throws std::invalid_argument naming the term that cannot be read.
  static ModelTerms parse(const std::string& text, const std::vector<std::string>& factors, bool intercept = true);

  bool hasIntercept() const;
  /// Name of term i: Design-Expert style "AB", "A^2" when every factor name is one character,
  /// otherwise "x1*x2", "x1^2"; the intercept is "Intercept".
  std::string name(std::size_t i) const;
  std::vector<std::string> names() const;
  /// Index of a term with the given powers, or -1.
  int find(const Term& t) const;
};

/// The model matrix: one row per run, one column per term. `x` holds one value per factor per run.
Eigen::MatrixXd modelMatrix(const ModelTerms& terms, const Matrix& x);

}  // namespace repose::doe
