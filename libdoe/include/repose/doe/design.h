#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "repose/doe/coding.h"

// Experimental designs in coded units (−1 low, 0 centre, +1 high), one row per run in standard
// order, one column per factor. decode() turns them into actual settings.
namespace repose::doe {

/// The most runs, and the most values (runs × factors), that a design function below makes: a
/// larger request throws DesignTooLarge before anything is allocated.
inline constexpr std::size_t kMaxDesignRuns = 1'000'000;
inline constexpr std::size_t kMaxDesignValues = 10'000'000;

/// A design beyond kMaxDesignRuns or kMaxDesignValues; the message names the design and its size.
struct DesignTooLarge : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// Full factorial with `levels` = 2 (±1) or 3 (−1, 0, +1) per factor, k >= 1, in standard
/// (Yates) order: the first factor changes fastest.
Matrix fullFactorial(std::size_t k, int levels = 2);

/// Two-level fractional factorial 2^(k−p): the base factors are the first k − p letters A, B, ...;
/// each generator defines the next factor as a product of base factors, written "D=ABC",
/// "E=-AB" or just "ABC". Throws std::invalid_argument for an unreadable or repeated generator.
Matrix fractionalFactorial(std::size_t k, const std::vector<std::string>& generators);

/// Plackett & Burman (1946) design with N = 8, 12, 16, 20 or 24 runs from the published first
/// rows: rows 2..N−1 are cyclic right shifts of row 1, row N is all −1. Returns the first
/// `factors` (1..N−1) columns; the remaining columns are the dummies (pass N − 1 to get them).
Matrix plackettBurman(std::size_t runs, std::size_t factors);

/// The published Box & Behnken (1960) design for k = 3..7 factors, without centre points: for
/// each block of factors (pairs for k <= 5, triples for k = 6, 7) a 2^m factorial with the
/// other factors at 0, blocks in the order of R rsm's bbd().
Matrix boxBehnken(std::size_t k);

enum class CcdType {
  circumscribed,  ///< axial points at ±α outside the cube (CCC)
  inscribed,      ///< the CCC scaled so the axial points are at ±1 (CCI)
  faceCentred,    ///< α = 1 (CCF)
};

enum class CcdAlpha {
  rotatable,  ///< α = (2^k)^(1/4): prediction variance depends on the distance only
  /// α = √(k (1 + n0a/(2k)) / (1 + n0c/2^k)): the cube and the axial block, each with its centre
  /// points, are orthogonal blocks (Box & Hunter 1957), what R rsm and pyDOE3 call "orthogonal"
  orthogonalBlocking,
  /// α = (F (√(F + 2k + n0) − √F)² / 4)^(1/4), F = 2^k, n0 all centre points: the centred square
  /// columns are uncorrelated (Myers, Montgomery & Anderson-Cook), what dexpy calls "orthogonal"
  orthogonalQuadratic,
  value,  ///< the given α
};

struct CcdOptions {
  CcdType type = CcdType::circumscribed;
  CcdAlpha alpha = CcdAlpha::rotatable;
  double alphaValue = 1;         ///< α for CcdAlpha::value, > 0
  std::size_t cubeCentres = 0;   ///< centre points after the cube block
  std::size_t axialCentres = 0;  ///< centre points after the axial block
};

/// Axial distance α of a central composite design with k factors (before any inscribing).
double ccdAlpha(std::size_t k, const CcdOptions& options);

/// Central composite design, k >= 2: the 2^k cube, its centre points, the 2k axial points
/// (−α, +α for each factor in turn) and their centre points, as R rsm's ccd() lays them out.
Matrix centralComposite(std::size_t k, const CcdOptions& options = {});

/// Latin hypercube of `runs` points in [−1, 1]^k: each factor's range cut into `runs` equal
/// strata, one point per stratum per factor, uniform within the stratum; reproducible from `seed`.
Matrix latinHypercube(std::size_t runs, std::size_t k, std::uint64_t seed);

/// `count` centre points (all factors 0) appended to a design.
Matrix withCentrePoints(Matrix design, std::size_t count);

/// A random run order: a permutation of 0..runs−1 from `seed` (Fisher–Yates on mt19937_64, the
/// same on every platform).
std::vector<std::size_t> randomRunOrder(std::size_t runs, std::uint64_t seed);

/// A path of `steps` points start, start + step, start + 2·step, ... (any units), as the paper's
/// steepest-ascent Table 10 from user step sizes.
Matrix stepPath(const std::vector<double>& start, const std::vector<double>& step, std::size_t steps);

}  // namespace repose::doe
