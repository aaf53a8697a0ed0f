// `evovox report DIR`: the figures (figures.h), morphology panels (render.h) and a self-contained
// report.html (every image embedded as a data URI, and a table of the runs) in DIR/report/.
// Everything is written into a temporary folder first and moved into place only when complete,
// so a failure leaves DIR/report as it was.
#pragma once
#include <string>
#include <vector>

#include "report/figures.h"
#include "report/results_reader.h"

namespace evovox::report {

struct ReportFiles {
  std::string dir;                 // DIR/report
  std::vector<std::string> files;  // names inside it, in the order written
};

// The HTML page; `images` are (file name, PNG bytes, caption) to embed.
struct EmbeddedImage {
  std::string name, png, caption;
};
// `replay` is the replay section (replay.h), or "".
std::string report_html(const Results& results, const std::vector<EmbeddedImage>& figures,
                        const std::vector<EmbeddedImage>& morphologies, const std::string& replay = "");

struct ReportOptions {
  std::vector<std::string> replays;  // trajectory files (evovox evaluate --record) to replay in 3D
  std::string three;                 // three.module.min.js to inline; "": find_three's search
};

// Throws io::InputError for a missing folder, one without runs, a bad trajectory file or a
// missing three.js (with replays), naming the path; all before anything is written.
ReportFiles make_report(const std::string& dir, const ReportOptions& options = {});

}  // namespace evovox::report
