#include <filesystem>
#include <iostream>

#include "atomic_file.h"
#include "commands.h"
#include "errors.h"
#include "material_output.h"
#include "material_photos.h"
#include "material_summary.h"
#include "material_tests.h"

namespace repose::cli {

namespace {

struct MaterialOptions {
  std::filesystem::path input;
  std::filesystem::path output;
  std::filesystem::path report;
  bool json = false;
};

void runMaterial(const MaterialOptions& o) {
  MaterialTests tests = readMaterialTests(o.input);
  measureHeapPhotos(tests);
  const MaterialSummary summary = summarizeMaterial(tests);
  const auto doc = materialJson(summary, tests);
  // Everything is computed before anything is written, so a bad input leaves old files alone.
  writeFileAtomically(o.output, doc.dump(2) + "\n");
  if (!o.report.empty()) writeFileAtomically(o.report, materialReportMarkdown(summary, tests));
  if (o.json)
    std::cout << doc.dump(2) << '\n';
  else
    std::cout << materialTable(summary) << "wrote " << o.output.string() << '\n';
}

}  // namespace

void addMaterialCommand(CLI::App& app) {
  auto opts = std::make_shared<MaterialOptions>();
  auto* sub = app.add_subcommand(
      "material", "Material file (density, moduli, restitution, friction, volume distribution) from physical tests");
  sub->add_option("tests", opts->input, "TESTS.json naming the test CSV files, or a directory holding them")
      ->required();
  sub->add_option("-o,--output", opts->output, "material JSON to write")->required();
  sub->add_option("--report", opts->report, "also write a Markdown report (tables like the paper's Tables 2-5)");
  sub->add_flag("--json", opts->json, "print the material JSON instead of the table");
  sub->callback([opts] { runMaterial(*opts); });
}

}  // namespace repose::cli
