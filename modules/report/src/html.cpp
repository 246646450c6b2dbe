// The two report pages: Markdown with linked figures, HTML5 with the figures embedded.
#include <mrpt/system/string_utils.h>

#include <sstream>

#include "report_data.h"

namespace spinpdr::report::detail {
namespace {

std::string base64(const std::string& bytes) {
  std::string out;
  mrpt::system::encodeBase64(std::vector<std::uint8_t>(bytes.begin(), bytes.end()), out);
  std::string compact;  // MRPT wraps its output in lines; a data URI is one line
  compact.reserve(out.size());
  for (char c : out)
    if (c != '\n' && c != '\r') compact.push_back(c);
  return compact;
}

std::string md_cell(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '|' ? std::string("\\|") : std::string(1, c);
  return o;
}

void md_table(std::ostringstream& o, const Table& t) {
  if (t.header.empty()) return;
  o << '|';
  for (const auto& h : t.header) o << ' ' << md_cell(h) << " |";
  o << "\n|";
  for (std::size_t i = 0; i < t.header.size(); ++i) o << (i == 0 ? " --- |" : " ---: |");
  o << '\n';
  for (const auto& r : t.rows) {
    o << '|';
    for (const auto& c : r) o << ' ' << md_cell(c) << " |";
    o << '\n';
  }
  o << '\n';
  for (const auto& n : t.notes) o << "- " << n << '\n';
  if (!t.notes.empty()) o << '\n';
}

// A wide table scrolls in its own box, so that the page itself never scrolls sideways.
void html_table(std::ostringstream& o, const Table& t) {
  if (t.header.empty()) return;
  // The caption stays outside the scrolling box: a caption inside is as wide as the table.
  o << "<figure class=\"table\">\n<figcaption>" << html_escape(t.caption)
    << "</figcaption>\n<div class=\"wide\">\n<table>\n<thead><tr>";
  for (const auto& h : t.header) o << "<th scope=\"col\">" << html_escape(h) << "</th>";
  o << "</tr></thead>\n<tbody>\n";
  for (const auto& r : t.rows) {
    o << "<tr>";
    for (std::size_t i = 0; i < r.size(); ++i)
      o << (i == 0 ? "<th scope=\"row\">" : "<td>") << html_escape(r[i])
        << (i == 0 ? "</th>" : "</td>");
    o << "</tr>\n";
  }
  o << "</tbody>\n</table>\n</div>\n";
  if (!t.notes.empty()) {
    o << "<ul class=\"notes\">\n";
    for (const auto& n : t.notes) o << "<li>" << html_escape(n) << "</li>\n";
    o << "</ul>\n";
  }
  o << "</figure>\n";
}

std::string batch_line(const Batch& b) {
  std::ostringstream o;
  std::size_t ok = 0;
  for (const auto& r : b.runs) ok += r.status == "ok";
  o << b.runs.size() << " run(s), " << ok << " ok, " << b.runs.size() - ok << " failed";
  if (b.info.is_object()) {
    if (b.info.contains("config") && b.info["config"].is_string())
      o << "; configuration " << b.info["config"].get<std::string>();
    if (b.info.value("interrupted", false)) o << "; the batch was interrupted";
    if (b.info.contains("shard") && b.info["shard"].is_string())
      o << "; shard " << b.info["shard"].get<std::string>();
  }
  return o.str();
}

}  // namespace

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      case '\'':
        o += "&#39;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

// What the run itself said (metrics.json warnings) and why an algorithm gave no track: the
// lines a reader needs before any figure of it.
std::vector<std::string> run_messages(const RunEntry& r) {
  std::vector<std::string> out;
  if (!r.metrics) return out;
  for (const auto& w : r.metrics->warnings) out.push_back(w);
  for (const auto& [name, a] : r.metrics->algorithms)
    if (!a.ok) out.push_back(name + " gave no track: " + a.error.value_or("no reason recorded"));
  return out;
}

std::string markdown_page(const Batch& b, const Tables& tables) {
  std::ostringstream o;
  o << "# " << b.title << "\n\n" << batch_line(b) << ".\n\n";
  for (const Table* t : tables.batch()) {
    o << "## " << t->caption << "\n\n";
    md_table(o, *t);
  }
  o << "## Runs\n\n";
  for (std::size_t i = 0; i < b.runs.size(); ++i) {
    const auto& r = b.runs[i];
    o << "### " << r.name << "\n\n";
    if (r.status != "ok") o << "**error:** " << r.error << "\n\n";
    md_table(o, tables.runs[i]);
    const auto messages = run_messages(r);
    for (const auto& m : messages) o << "- " << m << "\n";
    for (const auto& n : r.notes) o << "- warning: " << n << "\n";
    if (!r.notes.empty() || !messages.empty()) o << '\n';
    for (const auto& f : r.figures)
      o << "![" << f.alt << "](" << f.file << ")\n\n" << f.caption << "\n\n";
  }
  return o.str();
}

std::string html_page(const Batch& b, const Tables& tables) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>"
    << html_escape(b.title)
    << "</title>\n<style>\n"
       "body{font-family:sans-serif;max-width:1250px;margin:1em auto;padding:0 1em;color:#111;"
       "overflow-wrap:anywhere}\n"
       ".wide{max-width:100%;overflow-x:auto}\n"
       "table{border-collapse:collapse}figure.table>figcaption{font-weight:bold;"
       "padding:.3em 0}\nth,td{border:1px solid #bbb;padding:.25em "
       ".6em;overflow-wrap:normal}td{text-align:right;white-space:nowrap}\n"
       "figure{margin:1em 0}img{max-width:100%;height:auto;border:1px solid #ddd}\n"
       ".error{color:#a00}\n</style>\n</head>\n<body>\n<main>\n<h1>"
    << html_escape(b.title) << "</h1>\n<p>" << html_escape(batch_line(b)) << ".</p>\n";
  for (const Table* t : tables.batch()) html_table(o, *t);
  o << "<h2>Runs</h2>\n";
  for (std::size_t i = 0; i < b.runs.size(); ++i) {
    const auto& r = b.runs[i];
    o << "<section id=\"run-" << html_escape(r.name) << "\">\n<h3>" << html_escape(r.name)
      << "</h3>\n";
    if (r.status != "ok") o << "<p class=\"error\">error: " << html_escape(r.error) << "</p>\n";
    html_table(o, tables.runs[i]);
    const auto messages = run_messages(r);
    if (!r.notes.empty() || !messages.empty()) {
      o << "<ul>\n";
      for (const auto& m : messages) o << "<li>" << html_escape(m) << "</li>\n";
      for (const auto& n : r.notes) o << "<li>warning: " << html_escape(n) << "</li>\n";
      o << "</ul>\n";
    }
    for (const auto& f : r.figures)
      o << "<figure>\n<img src=\"data:image/png;base64," << base64(f.png) << "\" alt=\""
        << html_escape(f.alt) << "\" width=\"" << f.width_px << "\" height=\"" << f.height_px
        << "\">\n<figcaption>" << html_escape(f.caption) << "</figcaption>\n</figure>\n";
    o << "</section>\n";
  }
  o << "</main>\n</body>\n</html>\n";
  return o.str();
}

}  // namespace spinpdr::report::detail
