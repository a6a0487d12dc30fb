#pragma once

#include <filesystem>
#include <string>

namespace repose::cli {

/// gnuplot's PNG terminal here: "pngcairo" when this gnuplot has it (Debian's gnuplot-nox
/// does), else "png"; empty when gnuplot is not installed.
const std::string& gnuplotPngTerminal();

/// `text` as a gnuplot string literal that is never code: single-quoted (gnuplot expands
/// backquotes and escapes only in double quotes), a quote doubled, line breaks as spaces (a
/// line break would end the command and start another).
std::string gnuplotQuote(const std::string& text);

/// Runs gnuplot on `script` (which must not set the terminal or output) and writes `png`
/// (width × height pixels). Returns false, with the reason in `error`, when gnuplot fails.
/// gnuplot is started directly (no shell) on a script file beside `png`, which is kept.
bool renderGnuplot(const std::string& script, const std::filesystem::path& png, std::string& error, int width = 800,
                   int height = 520);

}  // namespace repose::cli
