// evovox simulate SCENE.vxa: run a VXA scene, optionally recording body and voxel trajectories.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "checks.h"
#include "commands.h"
#include "exit_codes.h"
#include "io/atomic_file.h"
#include "base/error.h"
#include "io/vxa_read.h"
#include "physics/measure.h"
#include "physics/model.h"
#include "physics/step.h"
#include "stage_profile.h"

namespace evovox::app {
namespace {

struct SimulateOptions {
  std::string scene;
  std::vector<std::string> vxd;
  double duration = -1;  // < 0: the scene's stop condition
  double dt_frac = -1;   // < 0: the scene's DtFrac
  std::string record, record_voxels;
  double record_every = 0.01;
  bool stages = false;  // time each stage (stage_profile.h)
  task::WorkLimits limits;
};

// Writes the rows of --record and --record-voxels (README.md).
struct Recorders {
  std::unique_ptr<io::AtomicFile> bodies, voxels;

  void sample(const physics::Model& m, const physics::State& st) {
    if (bodies) {
      const auto com = physics::body_centres(m, st);
      for (int b = 0; b < m.n_bodies; ++b) row(*bodies, st.t, m.body_label[b], com[b].x, com[b].y, com[b].z);
    }
    if (voxels)
      for (int i = 0; i < m.n_voxels; ++i)
        row(*voxels, st.t, m.lattice_index[i], st.position[i].x, st.position[i].y, st.position[i].z);
  }
  // Through AtomicFile::write, which keeps the reason of a failed write (a full disk).
  static void row(io::AtomicFile& file, double t, int id, double x, double y, double z) {
    char line[128];
    const int n = std::snprintf(line, sizeof line, "%.9f,%d,%.9e,%.9e,%.9e\n", t, id, x, y, z);
    file.write(line, static_cast<std::size_t>(std::min<int>(n, sizeof line - 1)));
  }
};

// The scene with the command's settings; the outputs checked before any work (docs/reliability.md).
physics::SceneDef read_scene(const SimulateOptions& opt) {
  if (!opt.record.empty()) io::check_output_path(opt.record, "--record");
  if (!opt.record_voxels.empty()) io::check_output_path(opt.record_voxels, "--record-voxels");
  io::check_distinct_outputs({{"--record", opt.record}, {"--record-voxels", opt.record_voxels}});
  std::vector<std::string> warnings;
  physics::SceneDef scene = io::read_vxa(opt.scene, opt.vxd, &warnings);
  for (const auto& w : warnings) std::fprintf(stderr, "evovox: warning: %s\n", w.c_str());
  if (opt.dt_frac >= 0) scene.settings.dt_frac = opt.dt_frac;
  if (opt.duration >= 0) scene.settings.duration = opt.duration;
  return scene;
}

// The model, refused before its memory is taken and before its steps are taken (task/work_limits.h).
physics::Model compile_within_limits(const physics::SceneDef& scene, const SimulateOptions& opt) {
  task::WorkEstimate estimate;
  estimate.voxels = static_cast<double>(scene.voxels.size());
  estimate.duration = scene.settings.duration;
  task::check_memory(estimate, opt.limits, opt.scene);
  if (!opt.record.empty() || !opt.record_voxels.empty())
    task::check_samples(estimate.duration, 1.0 / opt.record_every, opt.limits, "--record-every");
  physics::Model model = physics::compile_model(scene, opt.scene);
  estimate.dt = model.dt;
  task::check_steps(estimate, opt.limits, opt.scene);
  return model;
}

int run_simulate(const SimulateOptions& opt) {
  const physics::SceneDef scene = read_scene(opt);
  const double duration = scene.settings.duration;
  const physics::Model model = compile_within_limits(scene, opt);
  physics::State st = physics::make_state(model);

  Recorders rec;
  if (!opt.record.empty()) {
    rec.bodies = std::make_unique<io::AtomicFile>(opt.record);
    rec.bodies->write("t,body,com_x,com_y,com_z\n");
  }
  if (!opt.record_voxels.empty()) {
    rec.voxels = std::make_unique<io::AtomicFile>(opt.record_voxels);
    rec.voxels->write("t,voxel,x,y,z\n");
  }
  const bool recording = rec.bodies || rec.voxels;
  if (recording) rec.sample(model, st);
  long next_sample = 1;  // rows at the first step at or after each multiple of the interval

  StageProfile profile;
  physics::StageTimes stage_ns{};
  const auto start = std::chrono::steady_clock::now();
  bool ok = true;
  while (st.t < duration) {
    if (!(ok = opt.stages ? physics::step_timed(model, st, stage_ns) : physics::step(model, st))) break;
    if (opt.stages) profile.add(stage_ns);
    if (recording && st.t >= next_sample * opt.record_every) {
      rec.sample(model, st);
      while (next_sample * opt.record_every <= st.t) ++next_sample;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (rec.bodies) rec.bodies->commit();
  if (rec.voxels) rec.voxels->commit();

  const double voxel_steps = static_cast<double>(st.step) * model.n_voxels;
  std::printf("scene        %s\n", opt.scene.c_str());
  std::printf("voxels       %d (%d links, %d bodies)\n", model.n_voxels, model.n_links(), model.n_bodies);
  std::printf("steps        %ld\n", st.step);
  std::printf("dt           %.6e s\n", model.dt);
  std::printf("simulated    %.6f s\n", st.t);
  std::printf("wall         %.3f s\n", wall);
  std::printf("throughput   %.3f M voxel-steps/s\n", voxel_steps / wall / 1e6);
  if (opt.stages) profile.print(stdout);
  if (!ok) {
    std::fprintf(stderr, "evovox: %s\n", physics::divergence_message(st.divergence).c_str());
    return kExitDiverged;
  }
  return 0;
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto opt = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "Run a VXA scene and report its throughput");
  cmd->add_option("scene", opt->scene, "The VXA scene file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--vxd", opt->vxd, "VXD files overlaid on the scene, in order")->check(CLI::ExistingFile);
  cmd->add_option("--duration", opt->duration, "Simulated seconds (default: the scene's stop condition)")
      ->check(finite_non_negative());
  cmd->add_option("--dt-frac", opt->dt_frac, "Fraction of the recommended time step (default: the scene's DtFrac)")
      ->check(finite_positive());
  cmd->add_option("--record", opt->record, "Write body centres of mass: t,body,com_x,com_y,com_z");
  cmd->add_option("--record-every", opt->record_every, "Sampling interval of the records in seconds")
      ->check(finite_positive());
  cmd->add_option("--record-voxels", opt->record_voxels, "Write voxel positions: t,voxel,x,y,z");
  cmd->add_flag("--stages", opt->stages, "Time each stage of every step and print where the time goes");
  run_simulating_command(cmd, opt, run_simulate);
}

}  // namespace evovox::app
