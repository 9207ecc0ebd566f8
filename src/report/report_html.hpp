#pragma once

#include <map>
#include <string>

namespace tachopll {

/// Turns the report's Markdown (the subset report.md uses: # and ## headings, paragraphs, - and
/// 1. lists, pipe tables, **bold**, `code`, and ![alt](file.svg) images) into one self-contained
/// HTML page; each image whose file is in `svgs` is inlined, so the page needs no other file.
std::string MarkdownToHtml(const std::string& markdown, const std::map<std::string, std::string>& svgs,
                           const std::string& title);

}  // namespace tachopll
