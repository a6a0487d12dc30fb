#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "csv_table.h"
#include "heap_angle.h"
#include "heap_config.h"
#include "repose/doe/stats_describe.h"
#include "repose/image/heap_profile.h"
#include "repose/image/photo_file.h"
#include "repose/image/synthetic_heap.h"
#include "run_command.h"

using namespace repose;

// `repose measure` end to end on synthetic photos written by the test.
namespace {

struct Scratch {
  std::filesystem::path dir;
  Scratch() {
    static int n = 0;
    dir = std::filesystem::temp_directory_path() /
          ("repose-measure-test-" + std::to_string(::getpid()) + "-" + std::to_string(n++));
    std::filesystem::create_directories(dir);
  }
  ~Scratch() { std::filesystem::remove_all(dir); }
  std::string photo(const std::string& name, double left, double right, double plate = -1) const {
    image::SyntheticHeapOptions o;
    o.width = 640, o.height = 480;
    o.leftDeg = left, o.rightDeg = right, o.plateLevel = plate;
    const auto p = dir / name;
    cv::imwrite(p.string(), image::drawSyntheticHeap(o).image);
    return p.string();
  }
  std::string path(const std::string& name) const { return (dir / name).string(); }
};

std::string q(const std::string& s) {
  return "'" + s + "'";
}

}  // namespace

TEST_CASE("measure command: JSON results and Table-5 summary of a batch") {
  Scratch s;
  const auto a = s.photo("a.png", 21, 25), b = s.photo("b.png", 30, 27, 120), c = s.photo("c.png", 33, 36);
  const auto r = runRepose("measure " + q(a) + " " + q(b) + " " + q(c) + " --json");
  REQUIRE(r.exitCode == 0);
  CHECK(r.err.empty());
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["results"].size() == 3);
  const double left[] = {21, 30, 33}, right[] = {25, 27, 36};
  std::vector<double> means;
  for (int i = 0; i < 3; ++i) {
    const auto& e = j["results"][i];
    CHECK(std::abs(e["left_deg"].get<double>() - left[i]) < 0.2);
    CHECK(std::abs(e["right_deg"].get<double>() - right[i]) < 0.2);
    CHECK(e["left"]["points"].get<int>() > 50);
    CHECK(e["left"]["r2"].get<double>() > 0.999);
    // Each side's standard error by the delta method on its slope's, and the mean's from both.
    const double k = e["left"]["slope"], seK = e["left"]["slope_se"];
    CHECK(seK > 0);
    CHECK(e["left"]["angle_se_deg"].get<double>() == doctest::Approx(seK / (1 + k * k) * 180 / M_PI));
    CHECK(e["mean_se_deg"].get<double>() ==
          doctest::Approx(
              0.5 * std::hypot(e["left"]["angle_se_deg"].get<double>(), e["right"]["angle_se_deg"].get<double>())));
    means.push_back(e["mean_deg"].get<double>());
  }
  CHECK(j["results"][1]["plate_found"] == true);
  CHECK(j["results"][0].contains("height_mm") == false);
  const auto stats = doe::describe(means);
  CHECK(j["summary"]["n"] == 3);
  CHECK(j["summary"]["failed"] == 0);
  CHECK(j["summary"]["mean_deg"]["mean"].get<double>() == doctest::Approx(stats.mean));
  CHECK(j["summary"]["mean_deg"]["sd"].get<double>() == doctest::Approx(stats.sd));
  CHECK(j["summary"]["left_deg"]["min"].get<double>() == doctest::Approx(j["results"][0]["left_deg"].get<double>()));
  CHECK(j["summary"]["right_deg"]["max"].get<double>() == doctest::Approx(j["results"][2]["right_deg"].get<double>()));
}

TEST_CASE("measure command: bad files fail one by one, the batch goes on, exit code 1") {
  Scratch s;
  const auto good = s.photo("good.png", 28, 31);
  std::ofstream(s.path("notes.png")) << "hello\n";
  std::ofstream(s.path("empty.jpg")).close();  // an empty file
  {
    std::ifstream in(good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(s.path("cut.png"), std::ios::binary) << bytes.substr(0, bytes.size() / 3);
  }
  cv::imwrite(s.path("blank.png"), cv::Mat(480, 640, CV_8UC3, cv::Scalar(220, 220, 220)));
  cv::Mat box(480, 640, CV_8UC3, cv::Scalar(220, 220, 220));
  box(cv::Rect(200, 200, 240, 184)).setTo(cv::Scalar(40, 40, 40));
  cv::imwrite(s.path("box.png"), box);
  const std::string csv = s.path("out/table.csv");
  const auto r = runRepose("measure " + q(s.path("missing.png")) + " " + q(s.path("notes.png")) + " " +
                           q(s.path("empty.jpg")) + " " + q(s.path("cut.png")) + " " + q(s.path("blank.png")) + " " +
                           q(s.path("box.png")) + " " + q(good) + " --json --csv " + q(csv));
  CHECK(r.exitCode == 1);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["results"].size() == 7);
  CHECK(j["results"][0]["error"] == s.path("missing.png") + ": no such file");
  CHECK(j["results"][1]["error"].get<std::string>().find("not an image file") != std::string::npos);
  CHECK(j["results"][2]["error"] == s.path("empty.jpg") + ": empty file");
  CHECK(j["results"][3]["error"] == s.path("cut.png") + ": truncated PNG file (no IEND chunk)");
  CHECK(j["results"][4]["error"].get<std::string>().find("no heap found") != std::string::npos);
  CHECK(j["results"][5]["error"] == s.path("box.png") +
                                        ": no heap found: the left side of the shape is vertical (a box, a wall or a "
                                        "column, not a heap's slope)");
  CHECK(std::abs(j["results"][6]["left_deg"].get<double>() - 28) < 0.2);
  CHECK(j["summary"]["n"] == 1);
  CHECK(j["summary"]["failed"] == 6);
  CHECK(j["summary"]["mean_deg"]["sd"].is_null());
  // stderr: one line per failed file, each naming it, and the count.
  std::vector<std::string> lines;
  std::istringstream err(r.err);
  for (std::string line; std::getline(err, line);) lines.push_back(line);
  REQUIRE(lines.size() == 7);
  CHECK(lines[0] == "repose: error: " + s.path("missing.png") + ": no such file");
  CHECK(lines[3].find("cut.png") != std::string::npos);
  CHECK(lines[6] == "repose: error: 6 of 7 photos could not be measured");
  // The CSV has every file, the failed ones with their error.
  const auto table = repose::cli::CsvTable::read(csv);
  REQUIRE(table.rowCount() == 7);
  CHECK(table.cell(1, table.columnIndex("error")).find("not an image file") != std::string::npos);
  CHECK(table.nonEmptyNumbers("right_deg").size() == 1);
  CHECK(std::abs(table.nonEmptyNumbers("right_deg")[0] - 31) < 0.2);
  CHECK(table.nonEmptyNumbers("right_se_deg")[0] ==
        doctest::Approx(j["results"][6]["right"]["angle_se_deg"].get<double>()).epsilon(1e-5));
  CHECK(table.nonEmptyNumbers("mean_se_deg").size() == 1);
}

TEST_CASE("measure command: directories, overlays, debug stages and millimetres") {
  Scratch s;
  std::filesystem::create_directories(s.dir / "photos");
  s.photo("photos/h1.png", 20, 24);
  s.photo("photos/h2.png", 35, 31);
  std::ofstream(s.path("photos/readme.txt")) << "not a photo\n";
  const auto r = runRepose("measure " + q(s.path("photos")) + " --overlay " + q(s.path("ov")) + " --debug-dir " +
                           q(s.path("dbg")) + " --px-per-mm 5 --json");
  REQUIRE(r.exitCode == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["results"].size() == 2);
  CHECK(j["results"][0]["file"].get<std::string>().find("h1.png") != std::string::npos);
  CHECK(j["results"][0]["height_mm"].get<double>() == doctest::Approx(j["results"][0]["height_px"].get<double>() / 5));
  for (const char* stem : {"h1", "h2"}) {
    CHECK(image::readPhoto(s.dir / "ov" / (std::string(stem) + ".overlay.png")).size() == cv::Size(640, 480));
    for (const char* stage :
         {"a-input", "b-gray", "c-binary", "d-inverted", "e-filled", "f-heap", "g-profile", "h-fit"})
      CHECK(std::filesystem::exists(s.dir / "dbg" / stem / (std::string(stage) + ".png")));
  }
  // No temporary files left behind by the atomic writes.
  for (const auto& e : std::filesystem::recursive_directory_iterator(s.dir))
    CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
}

TEST_CASE("measure command: human table by default, options change the fit") {
  Scratch s;
  const auto a = s.photo("a.png", 26, 29, 100);
  auto r = runRepose("measure " + q(a));
  REQUIRE(r.exitCode == 0);
  CHECK(r.out.find("a.png") != std::string::npos);
  CHECK(r.out.find("26.0") != std::string::npos);
  // Every angle column says what it holds, and each angle comes with its standard error.
  CHECK(r.out.rfind("file", 0) == 0);
  for (const char* header : {"left deg ±SE", "right deg ±SE", "mean deg ±SE"})
    CHECK(r.out.substr(0, r.out.find('\n')).find(header) != std::string::npos);
  const auto row = r.out.substr(r.out.find('\n') + 1);
  CHECK(std::count(row.begin(), row.begin() + static_cast<long>(row.find('\n')), '\xb1') == 3);
  CHECK(r.out.find("n = 1") != std::string::npos);
  r = runRepose("measure " + q(a) + " --fit huber --threshold triangle --fit-from 0.2 --fit-to 0.5 --json");
  REQUIRE(r.exitCode == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(std::abs(j["results"][0]["left_deg"].get<double>() - 26) < 0.5);
  r = runRepose("measure " + q(a) + " --roi 10,10,600,460 --base-y 384 --json");
  REQUIRE(r.exitCode == 0);
  CHECK(nlohmann::json::parse(r.out)["results"][0]["base_y_px"] == 384);
}

TEST_CASE("measure command: usage errors exit 2 with one line") {
  Scratch s;
  const auto a = s.photo("a.png", 26, 29);
  for (const std::string args : {" --fit-from 0.7 --fit-to 0.6", " --threshold magic", " --polarity grey",
                                 " --roi 1,2,3", " --px-per-mm -1", " --fit lad"}) {
    const auto r = runRepose("measure " + q(a) + args);
    INFO(args);
    CHECK(r.exitCode == 2);
    CHECK(r.err.rfind("repose: error: ", 0) == 0);
    CHECK(r.err.find('\n') == r.err.size() - 1);
  }
  CHECK(runRepose("measure").exitCode == 2);
}

TEST_CASE("measure command: the synthetic sample photos measure to their ground truth") {
  const std::filesystem::path dir = std::filesystem::path(REPOSE_SOURCE_DIR) / "samples" / "photos";
  const auto truth = repose::cli::CsvTable::read(dir / "truth.csv");
  REQUIRE(truth.rowCount() >= 5);
  const auto r = runRepose("measure '" + dir.string() + "' --json");
  REQUIRE(r.exitCode == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["results"].size() == truth.rowCount());
  const auto left = truth.numbers("left_deg"), right = truth.numbers("right_deg");
  for (std::size_t i = 0; i < truth.rowCount(); ++i) {
    const auto& file = truth.cell(i, truth.columnIndex("file"));
    const nlohmann::json* found = nullptr;
    for (const auto& e : j["results"])
      if (std::filesystem::path(e["file"].get<std::string>()).filename() == file) found = &e;
    REQUIRE_MESSAGE(found != nullptr, file);
    INFO(file);
    CHECK(std::abs((*found)["left_deg"].get<double>() - left[i]) < 0.5);
    CHECK(std::abs((*found)["right_deg"].get<double>() - right[i]) < 0.5);
  }
}

TEST_CASE("measure command: photos, rendered heaps and the geometric angle share one default fit window") {
  const image::MeasureOptions library;
  const auto& config = repose::cli::heapConfigDefaults()["measure"];
  CHECK(config["window_low"].get<double>() == library.fitFrom);
  CHECK(config["window_high"].get<double>() == library.fitTo);
  const repose::cli::HeapAngleOptions geometric;
  CHECK(geometric.windowLow == library.fitFrom);
  CHECK(geometric.windowHigh == library.fitTo);
  // The window docs/IMAGE.md chose on synthetic photos (tests/image/photo_accuracy_test.cpp).
  CHECK(library.fitFrom == 0.15);
  CHECK(library.fitTo == 0.8);
  const auto help = runRepose("measure --help").out;
  CHECK(help.find("--fit-from FLOAT=0.15 ") != std::string::npos);
  CHECK(help.find("--fit-to FLOAT=0.8 ") != std::string::npos);
}

TEST_CASE("measure command: damaged JPEG data is a warning of the photo, stderr carries only repose lines") {
  // The review's reproduction (D13): 300 bytes zeroed at 60 % and at 70 % of a sample photo.
  Scratch s;
  std::ifstream in(std::filesystem::path(REPOSE_SOURCE_DIR) / "samples/photos/sh363-like-plate.jpg", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string files;
  for (const int percent : {60, 70}) {
    std::string damaged = bytes;
    damaged.replace(damaged.size() * percent / 100, 300, 300, '\0');
    const auto file = s.path("corrupt_" + std::to_string(percent) + ".jpg");
    std::ofstream(file, std::ios::binary) << damaged;
    // append() rather than " " + q(file): g++ 12 warns falsely (-Wrestrict) on the latter.
    files.append(" ").append(q(file));
  }
  const auto r = runRepose("measure" + files + " --json");
  CHECK(r.exitCode == 0);
  CHECK(r.err.empty());
  const auto j = nlohmann::json::parse(r.out);
  for (const auto& e : j["results"]) {
    REQUIRE(e["warnings"].size() >= 1);
    CHECK(e["warnings"][0].get<std::string>().rfind("damaged JPEG data: ", 0) == 0);
  }
  const auto table = runRepose("measure" + files);
  CHECK(table.err.empty());
  CHECK(table.out.find("    warning: damaged JPEG data: ") != std::string::npos);
}

TEST_CASE("measure command: an image above 100 MP is refused from its header, naming the file and its size") {
  // The review's bomb (D10) needs only its header: a PNG declaring 20000 x 20000 pixels.
  Scratch s;
  std::string png = "\x89PNG\r\n\x1a\n";
  png += std::string("\0\0\0\x0dIHDR", 8) + std::string("\0\0\x4e\x20\0\0\x4e\x20\x08\0\0\0\0", 13);
  png += std::string(4, '\0') + std::string("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  const auto file = s.path("huge.png");
  std::ofstream(file, std::ios::binary) << png;
  const auto r = runRepose("measure " + q(file));
  CHECK(r.exitCode == 1);
  CHECK(r.err == "repose: error: " + file +
                     ": the image is 20000 x 20000 px (400 MP), more than the 100 MP a photo may have (refused before "
                     "decoding)\nrepose: error: 1 of 1 photos could not be measured\n");
}

TEST_CASE("measure command: damaged PNG, BMP and PNM files fail with our own one-line errors only") {
  Scratch s;
  const auto good = s.photo("good.png", 28, 31);
  std::ifstream in(good, std::ios::binary);
  std::string png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  png[png.find("IDAT") + 200] ^= 0x55;  // the pixel data's checksum no longer matches
  std::ofstream(s.path("crc.png"), std::ios::binary) << png;
  std::vector<unsigned char> bmp;
  cv::imencode(".bmp", cv::Mat(100, 200, CV_8UC3, cv::Scalar(9, 9, 9)), bmp);
  std::ofstream(s.path("cut.bmp"), std::ios::binary).write(reinterpret_cast<const char*>(bmp.data()), 1000);
  std::ofstream(s.path("cut.pgm"), std::ios::binary) << "P5\n200 100\n255\n" << std::string(50, '\x80');
  const auto r = runRepose("measure " + q(s.path("crc.png")) + " " + q(s.path("cut.bmp")) + " " + q(s.path("cut.pgm")) +
                           " --json");
  CHECK(r.exitCode == 1);
  std::istringstream err(r.err);
  int lines = 0;
  for (std::string line; std::getline(err, line); ++lines) CHECK(line.rfind("repose: error: ", 0) == 0);
  CHECK(lines == 4);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["results"][0]["error"] ==
        s.path("crc.png") + ": cannot decode the PNG data: it is damaged or uses a feature the decoder lacks");
  CHECK(j["results"][1]["error"] ==
        s.path("cut.bmp") + ": truncated BMP file (1000 of " + std::to_string(bmp.size()) + " bytes)");
  CHECK(j["results"][2]["error"] == s.path("cut.pgm") + ": truncated PNM file (65 of 20015 bytes)");
}

TEST_CASE("measure command: a CSV file that cannot be written still leaves the report printed") {
  Scratch s;
  const auto a = s.photo("a.png", 26, 29);
  std::filesystem::create_directories(s.path("adir"));
  const auto r = runRepose("measure " + q(a) + " --csv " + q(s.path("adir")));
  CHECK(r.exitCode == 1);
  CHECK(r.out.find("a.png") != std::string::npos);
  CHECK(r.out.find("n = 1") != std::string::npos);
  CHECK(r.err.rfind("repose: error: " + s.path("adir"), 0) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}
