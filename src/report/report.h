// `evovox report DIR`: the figures (figures.h), morphology panels (render.h), the recordings of
// the final best robots (recordings.h) with their top-view path figures (paths.h), frame renders
// (frame_render.h) and 3D replay (replay.h), and a self-contained report.html (every image
// embedded as a data URI, and a table of the runs) in DIR/report/. Everything is written into a
// temporary folder first and moved into place only when complete, so a failure leaves DIR/report
// as it was.
#pragma once
#include <string>
#include <vector>

#include "report/figures.h"
#include "report/results_reader.h"

namespace evovox::report {

struct ReportFiles {
  std::string dir;                    // DIR/report
  std::vector<std::string> files;     // names inside it, in the order written
  std::vector<std::string> warnings;  // what was left out and why (e.g. no three.js for the replay)
  std::vector<std::string> missing;   // what the results do not hold yet (report/missing.h)
};

// An image to embed: file name, PNG bytes, caption.
struct EmbeddedImage {
  std::string name, png, caption;
};

// What the page shows besides the run table; empty parts are left out.
struct PageSections {
  std::vector<EmbeddedImage> figures;       // Figs. 4–7 (with .svg and .dat next to them)
  std::vector<EmbeddedImage> morphologies;  // Figs. 8–9
  std::string recordings;                   // the table of recorded robots (HTML)
  std::vector<EmbeddedImage> paths;         // Figs. 10–12 (with .svg and .dat)
  std::vector<EmbeddedImage> frames;        // the last frame of each recording
  std::string replay;                       // the replay section (replay.h)
  std::vector<std::string> missing;         // report/missing.h
  std::string experiment;                   // what the experiment was, its settings against the paper's (HTML)
  std::string comparison;                   // the paper's claims against the runs (HTML)
};
std::string report_html(const Results& results, const PageSections& sections);

struct ReportOptions {
  std::vector<std::string> replays;   // trajectory files (evovox evaluate --record) to replay in 3D as well
  std::string three;                  // three.module.min.js to inline; "": find_three's search
  bool record = true;                 // record the final best robots (false: --no-replays)
  double multi_target_duration = -1;  // s of the multi-target test; < 0: the default; 0: none
  int threads = 0;                    // for the recordings; 0: the hardware's
  int up_to = -1;                     // the last generation reported (--up-to); < 0: every one
};

// Throws InputError for a missing folder, one without runs, a bad robot, config or trajectory
// file, or a missing three.js (when --replay or --three is given), naming the path. With up_to,
// every figure, table and recording is of the results as they stood at that generation. Without
// three.js the recordings are still made and drawn, and the page says why it has no replay.
ReportFiles make_report(const std::string& dir, const ReportOptions& options = {});

}  // namespace evovox::report
