#include "report_writer.h"

#include <cctype>
#include <fstream>
#include <sstream>

#include "base64.h"

namespace repose::cli {

namespace {

std::string escapeHtml(const std::string& s) {
  std::string o;
  for (char c : s)
    o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
  return o;
}

// A cell of a Markdown table: a '|' would end it, a line break the row.
std::string markdownCell(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '|' ? "\\|" : c == '\n' ? " " : std::string(1, c);
  return o;
}

std::string readBinary(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string linkFor(const ReportTable& t, std::size_t row, std::size_t column) {
  const auto it = t.links.find({row, column});
  return it == t.links.end() ? std::string() : it->second;
}

void markdownTable(std::ostream& m, const ReportTable& t) {
  m << "\n**" << t.title << "**\n\n|";
  for (const auto& h : t.header) m << ' ' << markdownCell(h) << " |";
  m << "\n|";
  for (std::size_t i = 0; i < t.header.size(); ++i) m << "---|";
  m << '\n';
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    m << '|';
    for (std::size_t c = 0; c < t.rows[r].size(); ++c) {
      const std::string link = linkFor(t, r, c), cell = markdownCell(t.rows[r][c]);
      m << ' ' << (link.empty() ? cell : "[" + cell + "](" + link + ")") << " |";
    }
    m << '\n';
  }
}

std::string markdownLinks(const ReportImage& image) {
  std::string s;
  for (const auto& [text, path] : image.links) s += (s.empty() ? " — " : ", ") + ("[" + text + "](" + path + ")");
  return s;
}

void markdownImages(std::ostream& m, const ReportSection& s) {
  if (s.images.empty()) return;
  if (!s.gallery) {
    for (const auto& image : s.images)
      m << "\n![" << image.caption << "](plots/" << image.png.filename().string() << ")" << markdownLinks(image)
        << "\n";
    return;
  }
  // Two to a row, as the HTML shows them.
  m << "\n| | |\n|---|---|\n";
  for (std::size_t i = 0; i < s.images.size(); i += 2) {
    m << '|';
    for (std::size_t j = i; j < i + 2; ++j) {
      if (j < s.images.size()) {
        const auto& image = s.images[j];
        m << " ![" << markdownCell(image.caption) << "](plots/" << image.png.filename().string() << ")<br>"
          << markdownCell(image.caption) << markdownCell(markdownLinks(image));
      }
      m << " |";
    }
    m << '\n';
  }
}

// A cell that holds a number (or a range, a p-value, "–"): right-aligned, words are left-aligned.
bool numeric(const std::string& cell) {
  if (cell.empty() || cell.size() > 40) return false;
  for (std::size_t i = 0; i < cell.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(cell[i]);
    if (c >= 0x80) continue;  // −, –, ±, ° (UTF-8)
    if (!std::isdigit(c) && std::string(".+-<>% e,x").find(static_cast<char>(c)) == std::string::npos) return false;
  }
  return true;
}

void htmlTable(std::ostream& h, const ReportTable& t) {
  h << "<div class=\"scroll\"><table><caption>" << escapeHtml(t.title) << "</caption><tr>";
  for (const auto& c : t.header) h << "<th>" << escapeHtml(c) << "</th>";
  h << "</tr>\n";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    h << "<tr>";
    for (std::size_t c = 0; c < t.rows[r].size(); ++c) {
      const std::string link = linkFor(t, r, c), cell = escapeHtml(t.rows[r][c]);
      h << (numeric(t.rows[r][c]) ? "<td class=\"n\">" : "<td>")
        << (link.empty() ? cell : "<a href=\"" + escapeHtml(link) + "\">" + cell + "</a>") << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</table></div>\n";
}

void htmlImages(std::ostream& h, const ReportSection& s) {
  if (s.images.empty()) return;
  if (s.gallery) h << "<div class=\"gallery\">\n";
  for (const auto& image : s.images) {
    h << "<figure><img alt=\"" << escapeHtml(image.caption) << "\" src=\"data:image/png;base64,"
      << base64Encode(readBinary(image.png)) << "\"><figcaption>" << escapeHtml(image.caption);
    for (std::size_t i = 0; i < image.links.size(); ++i)
      h << (i == 0 ? " — " : ", ") << "<a href=\"" << escapeHtml(image.links[i].second) << "\">"
        << escapeHtml(image.links[i].first) << "</a>";
    h << "</figcaption></figure>\n";
  }
  if (s.gallery) h << "</div>\n";
}

constexpr const char* kStyle =
    "body{font-family:sans-serif;max-width:1000px;margin:2em auto;padding:0 1em;color:#222}"
    "table{border-collapse:collapse;margin:0.5em 0 1.2em}td,th{border:1px solid #bbb;padding:3px 8px;"
    "text-align:left;vertical-align:top}th{background:#eee}td.n{text-align:right;white-space:nowrap}"
    "caption{font-weight:bold;text-align:left;padding:4px 0}"
    "div.scroll{max-width:100%;overflow-x:auto}img{max-width:100%;height:auto}figure{margin:1em 0}"
    "figcaption{font-style:italic;font-size:90%}"
    "div.gallery{display:grid;grid-template-columns:repeat(2,minmax(0,1fr));gap:0.8em 1.5em}"
    "div.gallery figure{margin:0;min-width:0}div.gallery img{width:100%}"
    "p.warn{border-left:4px solid #c0392b;background:#fdecea;padding:0.4em 0.8em}"
    "nav.toc{background:#f6f6f6;padding:0.3em 1em}";

}  // namespace

std::string anchorOf(const std::string& heading) {
  std::string a;
  for (const char c : heading) {
    const bool word = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z');
    if (word)
      a += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    else if (!a.empty() && a.back() != '-')
      a += '-';
  }
  while (!a.empty() && a.back() == '-') a.pop_back();
  return a.empty() ? "section" : a;
}

std::string reportMarkdown(const std::vector<ReportSection>& sections, const std::string& intro) {
  std::ostringstream m;
  m << "# Calibration report\n\n" << intro << "\n";
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const auto& s = sections[i];
    m << "\n<a id=\"" << anchorOf(s.heading) << "\"></a>\n\n## " << s.heading << "\n";
    for (const auto& w : s.warnings) m << "\n> **Note:** " << w << "\n";
    for (const auto& p : s.lead) m << '\n' << p << '\n';
    for (const auto& t : s.tables) markdownTable(m, t);
    for (const auto& p : s.text) m << '\n' << p << '\n';
    markdownImages(m, s);
    if (i == 0 && sections.size() > 1) {
      m << "\n## Contents\n\n";
      for (std::size_t j = 1; j < sections.size(); ++j)
        m << "- [" << sections[j].heading << "](#" << anchorOf(sections[j].heading) << ")\n";
    }
  }
  return m.str();
}

std::string reportHtml(const std::vector<ReportSection>& sections, const std::string& intro) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><meta name=\"viewport\" "
       "content=\"width=device-width\"><title>Repose calibration report</title>\n<style>"
    << kStyle << "</style></head><body>\n<h1>Calibration report</h1>\n<p>" << escapeHtml(intro) << "</p>\n";
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const auto& s = sections[i];
    h << "<section id=\"" << anchorOf(s.heading) << "\"><h2>" << escapeHtml(s.heading) << "</h2>\n";
    for (const auto& w : s.warnings) h << "<p class=\"warn\">" << escapeHtml(w) << "</p>\n";
    for (const auto& p : s.lead) h << "<p>" << escapeHtml(p) << "</p>\n";
    for (const auto& t : s.tables) htmlTable(h, t);
    for (const auto& p : s.text) h << "<p>" << escapeHtml(p) << "</p>\n";
    htmlImages(h, s);
    h << "</section>\n";
    if (i == 0 && sections.size() > 1) {
      h << "<nav class=\"toc\"><h2>Contents</h2><ol>\n";
      for (std::size_t j = 1; j < sections.size(); ++j)
        h << "<li><a href=\"#" << anchorOf(sections[j].heading) << "\">" << escapeHtml(sections[j].heading)
          << "</a></li>\n";
      h << "</ol></nav>\n";
    }
  }
  h << "</body></html>\n";
  return h.str();
}

}  // namespace repose::cli
