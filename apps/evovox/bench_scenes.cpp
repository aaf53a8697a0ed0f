#include "bench_scenes.h"

#include "io/vxa_read.h"
#include "physics/environment.h"
#include "physics/shapes.h"

namespace evovox::app {

extern const char* const kBlob110Vxa;  // generated from bench/blob110.vxa at build time

physics::SceneDef blob110_scene() { return io::read_vxa_string(kBlob110Vxa, "bench/blob110.vxa"); }

physics::SceneDef blob110_in(const std::string& environment) {
  physics::SceneDef scene = blob110_scene();
  physics::apply_environment(physics::environment_preset(environment), scene.settings);
  return scene;
}

physics::SceneDef cube_scene(int n) {
  const physics::SceneDef blob = blob110_scene();
  physics::SceneDef cube = physics::block_scene(n, n, n, blob.materials[0], blob.settings);
  for (auto& v : cube.voxels) v.amplitude = blob.voxels[0].amplitude;
  return cube;
}

}  // namespace evovox::app
