#include "report/report_html.hpp"

#include <cctype>
#include <sstream>
#include <vector>

#include "report/xml_escape.hpp"

namespace tachopll {
namespace {


// **bold** and `code` inside a line (after escaping).
std::string Inline(const std::string& raw) {
  const std::string s = XmlEscape(raw);
  std::string out;
  bool bold = false, code = false;
  for (size_t i = 0; i < s.size(); ++i) {
    if (!code && s.compare(i, 2, "**") == 0) {
      out += bold ? "</strong>" : "<strong>";
      bold = !bold;
      ++i;
    } else if (s[i] == '`') {
      out += code ? "</code>" : "<code>";
      code = !code;
    } else {
      out += s[i];
    }
  }
  if (bold) out += "</strong>";
  if (code) out += "</code>";
  return out;
}

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|') {
      const size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return cells;
}

}  // namespace

std::string MarkdownToHtml(const std::string& md, const std::map<std::string, std::string>& svgs,
                           const std::string& title) {
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + XmlEscape(title) +
      "</title>\n<style>\nbody{font-family:sans-serif;max-width:1000px;margin:2em auto;padding:0 1em;"
      "line-height:1.45;color:#222}\ntable{border-collapse:collapse;margin:1em 0;font-size:0.9em}\n"
      "th,td{border:1px solid #bbb;padding:3px 8px;text-align:left}\nth{background:#eef}\n"
      "h1{font-size:1.6em}h2{font-size:1.25em;border-bottom:1px solid #ccc;margin-top:1.6em}\n"
      "figure{margin:1em 0}svg{max-width:100%;height:auto}\n</style>\n</head>\n<body>\n";
  std::istringstream in(md);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  std::string paragraph;
  auto flush = [&]() {
    if (!paragraph.empty()) html += "<p>" + Inline(paragraph) + "</p>\n";
    paragraph.clear();
  };
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.empty()) {
      flush();
    } else if (l.rfind("# ", 0) == 0) {
      flush();
      html += "<h1>" + Inline(l.substr(2)) + "</h1>\n";
    } else if (l.rfind("## ", 0) == 0) {
      flush();
      html += "<h2>" + Inline(l.substr(3)) + "</h2>\n";
    } else if (l.rfind("![", 0) == 0) {
      flush();
      const size_t close = l.find("](");
      const std::string alt = l.substr(2, close - 2);
      const std::string file = l.substr(close + 2, l.find(')', close) - close - 2);
      const auto it = svgs.find(file);
      html += "<figure>" + (it != svgs.end() ? it->second : "<p>[missing " + XmlEscape(file) + "]</p>") +
              "<figcaption>" + Inline(alt) + "</figcaption></figure>\n";
    } else if (l.rfind("|", 0) == 0) {
      flush();
      html += "<table>\n";
      bool header = true;
      for (; i < lines.size() && lines[i].rfind("|", 0) == 0; ++i) {
        if (lines[i].find("|---") == 0) continue;
        html += "<tr>";
        for (const std::string& c : Cells(lines[i])) html += (header ? "<th>" : "<td>") + Inline(c) + (header ? "</th>" : "</td>");
        html += "</tr>\n";
        header = false;
      }
      --i;
      html += "</table>\n";
    } else if (l.rfind("- ", 0) == 0 || (l.size() > 2 && std::isdigit(static_cast<unsigned char>(l[0])) && l.compare(1, 2, ". ") == 0)) {
      flush();
      const bool ordered = l.rfind("- ", 0) != 0;
      html += ordered ? "<ol>\n" : "<ul>\n";
      for (; i < lines.size(); ++i) {
        const std::string& item = lines[i];
        const bool is_item = ordered ? (item.size() > 2 && std::isdigit(static_cast<unsigned char>(item[0])) && item.compare(1, 2, ". ") == 0)
                                     : item.rfind("- ", 0) == 0;
        if (!is_item) break;
        html += "<li>" + Inline(item.substr(ordered ? 3 : 2)) + "</li>\n";
      }
      --i;
      html += ordered ? "</ol>\n" : "</ul>\n";
    } else {
      paragraph += (paragraph.empty() ? "" : " ") + l;
    }
  }
  flush();
  html += "</body>\n</html>\n";
  return html;
}

}  // namespace tachopll
