#pragma once
// The small part of Markdown the harness's tables use, turned into HTML: headings, pipe tables
// (first row the header, the |---| row dropped), bullet lists, paragraphs, `code` and **bold**.
// Everything else is text, escaped.
#include <string>

namespace bathbench::report {

std::string markdown_to_html(const std::string& markdown);

std::string escape_html(const std::string& text);

}  // namespace bathbench::report
