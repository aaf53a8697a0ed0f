// `evovox report DIR`: figures (PNG + SVG, with their .dat data), morphology panels and a
// self-contained report.html for a results folder, written to DIR/report/; optionally a 3D replay
// of trajectory files (three.js inlined).
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "report/report.h"

namespace evovox::app {

void add_report_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto options = std::make_shared<report::ReportOptions>();
  CLI::App* cmd = app.add_subcommand("report", "Figures and a self-contained report.html for a results folder");
  cmd->add_option("DIR", *dir, "results folder written by `evovox evolve`")->required();
  cmd->add_option("--replay", options->replays,
                  "trajectory file (evovox evaluate ROBOT --env E --record FILE) to replay in 3D in report.html; repeatable");
  cmd->add_option("--three", options->three,
                  "three.module.min.js to inline for the replay (default: viewer/node_modules/three/build/, after `npm ci` in viewer/)");
  cmd->callback([dir, options] {
    const report::ReportFiles r = report::make_report(*dir, *options);
    for (const std::string& f : r.files) std::printf("wrote %s/%s\n", r.dir.c_str(), f.c_str());
    std::printf("open %s/report.html\n", r.dir.c_str());
  });
}

}  // namespace evovox::app
