#pragma once
// report.html: the Markdown report as one self-contained page (tables as HTML tables, the PNGs
// inlined as data: URIs), to open in a browser or attach to a CI result.
#include <filesystem>
#include <string>

namespace overmps::compare {

/// HTML for the subset of Markdown report.md uses: #-headings, paragraphs, "- " lists, pipe
/// tables, ![alt](file) images, `code`, **bold**, [text](link). Images are read relative to
/// `base` and inlined; one that cannot be read stays a link with its alt text and a note.
std::string markdownToHtml(const std::string& markdown, const std::filesystem::path& base, const std::string& title);

/// Reads `md_file`, writes `html_file` beside it.
void writeHtmlReport(const std::filesystem::path& md_file, const std::filesystem::path& html_file);

/// Base64 (RFC 4648, with padding).
std::string base64(const std::string& bytes);

}  // namespace overmps::compare
