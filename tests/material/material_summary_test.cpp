#include <doctest/doctest.h>

#include "material_summary.h"

using namespace repose::cli;

TEST_CASE("material: box-plot outliers are removed from the density sample") {
  // Sorted 460, 461, 462, 463, 490: Tukey's hinges 461 and 463, IQR 2, upper fence 466.
  MaterialTests t;
  t.densityFile = "density.csv";
  const double mass[] = {11.50, 11.525, 11.55, 11.575, 12.25};  // over 25 cm³: 460 … 490 kg/m³
  for (std::size_t i = 0; i < 5; ++i) t.immersions.push_back({i + 2, mass[i], 25.0});
  const auto m = summarizeMaterial(t);
  REQUIRE(m.densityKgM3);
  CHECK(m.densityKgM3->removedRows == std::vector<std::size_t>{6});
  CHECK(m.densityKgM3->summary.n == 4);
  CHECK(m.densityKgM3->summary.mean == doctest::Approx(461.5));
  CHECK(m.densityKgM3->summary.max == doctest::Approx(463));
}

TEST_CASE("material: a heap off the left-right correlation is a Mahalanobis outlier") {
  // 19 heaps whose right angle follows the left one within ±0.3°, and one (row 21) whose sides
  // are each within the others' range but far off that line: no box plot would flag it.
  MaterialTests t;
  t.reposeFile = "repose.csv";
  for (std::size_t i = 0; i < 19; ++i) {
    const double left = 18 + 0.25 * static_cast<double>(i);
    const double wobble = (i % 3 == 0 ? 0.3 : (i % 3 == 1 ? -0.3 : 0.0));
    t.heaps.push_back({i + 2, left, left + 0.4 + wobble, std::nullopt, true});
  }
  t.heaps.push_back({21, 18.5, 22.0, std::nullopt, true});
  const auto m = summarizeMaterial(t);
  REQUIRE(m.reposeMeanDeg);
  CHECK(m.reposeMeanDeg->removedRows == std::vector<std::size_t>{21});
  CHECK(m.reposeLeftDeg->summary.n == 19);
  CHECK(m.reposeLeftDeg->summary.mean == doctest::Approx(18 + 0.25 * 9));
  // Without the outlier the five-heap case (n ≤ 3 + 2) never flags anything: D² ≤ (n − 1)²/n.
  MaterialTests few;
  few.reposeFile = "repose.csv";
  for (std::size_t i = 0; i < 5; ++i)
    few.heaps.push_back(
        {i + 2, 18.0 + static_cast<double>(i), 25.0 - 1.3 * static_cast<double>(i * i % 4), std::nullopt, true});
  CHECK(summarizeMaterial(few).reposeMeanDeg->removedRows.empty());
}

TEST_CASE("material: a physics error in a row names the file and row") {
  MaterialTests t;
  t.sizeFile = "size.csv";
  t.sizes.push_back({2, 1.0, 9.0, 9.0});  // W·T = 81 > 4 L²: eq. 1's denominator is negative
  CHECK_THROWS_WITH_AS(summarizeMaterial(t),
                       "size.csv: row 2: width × thickness (larger than 4 L²) out of range: 81",
                       std::runtime_error);
}
