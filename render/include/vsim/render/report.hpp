// `vsim report`: one self-contained HTML page for a run and its compare runs. Everything is
// embedded (plots as PNG data URIs, the video as an MP4 data URI, the scenario text, the
// parameter table), so the page opens from a file with no server and no neighbouring files,
// and can be mailed or archived on its own (docs/rendering.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace vsim::render {

struct ReportOptions {
  std::filesystem::path run_dir;
  std::filesystem::path output;  ///< empty: RUN_DIR/report.html
};

struct ReportResult {
  std::filesystem::path file;
  std::vector<std::string> runs;              ///< labels, main run first
  std::vector<std::filesystem::path> images;  ///< the embedded plots
  std::filesystem::path video;                ///< the embedded video, empty if none
  bool plots_made = false;  ///< true: the run had no plots, the report drew one (gnuplot)
};

/// Writes the page (as FILE.partial, renamed when complete). Errors name the file and what
/// was expected; a missing summary.json is an error, a missing scenario or model file is noted
/// on the page.
ReportResult write_report(const ReportOptions& options);

/// Standard base64 (RFC 4648, with padding), for data URIs.
std::string base64(const std::string& bytes);
/// HTML text escaping of & < > " '.
std::string html_escape(const std::string& text);

}  // namespace vsim::render
