// `evovox report DIR`: figures (PNG + SVG, with their .dat data), morphology panels, recordings of
// the final best robots (paths, frame renders, 3D replay) and a self-contained report.html for a
// results folder, written to DIR/report/; optionally a replay of further trajectory files.
#include <cstdio>
#include <memory>
#include <string>

#include "checks.h"
#include "commands.h"
#include "report/report.h"

namespace evovox::app {

void add_report_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto options = std::make_shared<report::ReportOptions>();
  auto no_replays = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("report", "Figures and a self-contained report.html for a results folder");
  cmd->add_option("DIR", *dir, "results folder written by `evovox evolve`")->required();
  cmd->add_option("--replay", options->replays,
                  "trajectory file (evovox evaluate ROBOT --env E --record FILE) to replay in 3D in report.html as "
                  "well; repeatable");
  cmd->add_option("--three", options->three,
                  "three.module.min.js to inline for the replay (default: viewer/node_modules/three/build/, after `npm "
                  "ci` in viewer/)");
  cmd->add_flag("--no-replays", *no_replays,
                "do not record the final best robots (no trajectories, path figures, frame renders or their replays)");
  cmd->add_option("--multi-target-duration", options->multi_target_duration,
                  "simulated seconds of the multi-target test, its schedule scaled to fit (default: 90 s x the run's "
                  "task.duration / 10 s; 0: no test)")
      ->check(finite_non_negative());
  cmd->add_option("--up-to", options->up_to,
                  "report the results as they stood at this generation: later generations are left out (e.g. a "
                  "100-generation verdict of an experiment extended to 200)")
      ->check(non_negative_integer());
  cmd->callback([dir, options, no_replays] {
    options->record = !*no_replays;
    const report::ReportFiles r = report::make_report(*dir, *options);
    for (const std::string& f : r.files) std::printf("wrote %s/%s\n", r.dir.c_str(), f.c_str());
    for (const std::string& m : r.missing) std::printf("missing: %s\n", m.c_str());
    for (const std::string& w : r.warnings) std::fprintf(stderr, "evovox: warning: %s\n", w.c_str());
    std::printf("open %s/report.html\n", r.dir.c_str());
  });
}

}  // namespace evovox::app
