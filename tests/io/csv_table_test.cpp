#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include <doctest/doctest.h>

#include "atomic_file.h"
#include "csv_table.h"
#include "read_whole.h"

using repose::cli::CsvTable;

TEST_CASE("CSV table reads columns, quoted cells and ragged columns") {
  const auto t = CsvTable::parse("run, A ,B,label\n1,0.2,0.01,\"x, y\"\n2,0.6,,z\n", "t.csv");
  CHECK(t.columns() == std::vector<std::string>{"run", "A", "B", "label"});
  CHECK(t.rowCount() == 2);
  CHECK(t.cell(0, 3) == "x, y");
  CHECK(t.numbers("A") == std::vector<double>{0.2, 0.6});
  CHECK(t.nonEmptyNumbers("B") == std::vector<double>{0.01});
}

TEST_CASE("CSV table errors name the file, row and column") {
  const auto t = CsvTable::parse("A,B\n1,2\n3,abc\n4,\n", "data.csv");
  CHECK_THROWS_WITH_AS(t.numbers("B"), "data.csv: row 3, column 'B': not a number: 'abc'", std::runtime_error);
  CHECK_THROWS_WITH_AS(t.numbers("C"), "data.csv: no column 'C' (columns: A, B)", std::runtime_error);
  const auto u = CsvTable::parse("A,B\n1,2\n3,\n", "u.csv");
  CHECK_THROWS_WITH_AS(u.numbers("B"), "u.csv: row 3, column 'B': empty cell", std::runtime_error);
  CHECK_THROWS_WITH_AS(CsvTable::parse("A\n1,2\n", "w.csv"), "w.csv: row 2 has 2 cells, the header has 1",
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(CsvTable::read("/nonexistent/x.csv"), "/nonexistent/x.csv: cannot open for reading",
                       std::runtime_error);
}

TEST_CASE("atomic file write replaces the whole file and leaves no temporary") {
  const auto dir = std::filesystem::temp_directory_path() / ("repose-atomic-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto f = dir / "sub" / "out.txt";
  repose::cli::writeFileAtomically(f, "first");
  repose::cli::writeFileAtomically(f, "second");
  CHECK(readWhole(f) == "second");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir / "sub")) ++entries;
  CHECK(entries == 1);
  std::filesystem::remove_all(dir);
}

TEST_CASE("CSV table skips the UTF-8 byte-order mark of Excel's \"CSV UTF-8\" and refuses infinite cells") {
  const auto t = CsvTable::parse("\xEF\xBB\xBFstd,run,A\n1,1,0.2\n2,2,-inf\n", "excel.csv");
  CHECK(t.columns() == std::vector<std::string>{"std", "run", "A"});
  CHECK(t.hasColumn("std"));
  CHECK_THROWS_WITH_AS(t.numbers("A"), "excel.csv: row 3, column 'A': '-inf' is not a finite value",
                       std::runtime_error);
  const auto inf = CsvTable::parse("y\n1\ninf\n", "inf.csv");
  CHECK_THROWS_WITH_AS(inf.numbers("y"), "inf.csv: row 3, column 'y': 'inf' is not a finite value", std::runtime_error);
  // A mark inside the text is data, not a byte-order mark.
  CHECK(CsvTable::parse("A,\xEF\xBB\xBF"
                        "B\n1,2\n",
                        "mid.csv")
            .columns()[1] ==
        "\xEF\xBB\xBF"
        "B");
}
