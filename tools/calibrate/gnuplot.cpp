#include "gnuplot.h"

#include <unistd.h>

#include <system_error>

#include "atomic_file.h"
#include "process.h"

namespace repose::cli {

namespace fs = std::filesystem;

const std::string& gnuplotPngTerminal() {
  static const std::string terminal = [] {
    const auto list = runProcess({"gnuplot", "-e", "set terminal"});
    if (!list.started || list.exitCode != 0 || list.output.find("png") == std::string::npos) return std::string();
    return std::string(list.output.find("pngcairo") != std::string::npos ? "pngcairo" : "png");
  }();
  return terminal;
}

std::string gnuplotQuote(const std::string& text) {
  std::string q = "'";
  for (const char c : text)
    q += c == '\'' ? std::string("''") : c == '\n' || c == '\r' ? std::string(" ") : std::string(1, c);
  return q + "'";
}

bool renderGnuplot(const std::string& script, const fs::path& png, std::string& error, int width, int height) {
  const std::string& terminal = gnuplotPngTerminal();
  if (terminal.empty()) {
    error = "gnuplot with a PNG terminal is not installed (Debian: gnuplot-nox)";
    return false;
  }
  // Into a temporary name, renamed when gnuplot succeeded: no half-written image is left.
  // The temporary is unique per process, as the atomic writer's, so two reports written into one
  // folder at once do not meet.
  const fs::path tmp = png.string() + ".tmp-" + std::to_string(::getpid()) + ".png", scriptFile = png.string() + ".gp";
  const std::string full = "set terminal " + terminal + " size " + std::to_string(width) + "," +
                           std::to_string(height) + (terminal == "pngcairo" ? " font 'Sans,10'" : "") +
                           "\nset output " + gnuplotQuote(tmp.string()) + "\n" + script + "\nset output\n";
  writeFileAtomically(scriptFile, full);
  const auto run = runProcess({"gnuplot", fs::absolute(scriptFile).string()});
  if (!run.started || run.exitCode != 0 || !fs::exists(tmp)) {
    error = "gnuplot failed on " + scriptFile.string() + ": " + run.output.substr(0, 300);
    return false;
  }
  std::error_code ec;
  fs::rename(tmp, png, ec);
  if (ec) {
    error = "cannot rename " + tmp.string() + " to " + png.string() + ": " + ec.message();
    fs::remove(tmp, ec);
    return false;
  }
  return true;
}

}  // namespace repose::cli
