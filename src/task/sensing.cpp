#include "task/sensing.h"

#include <algorithm>
#include <cmath>

#include "physics/scene.h"

namespace evovox::task {

using physics::Vec3;

Vec3 face_normal(int face) {
  static constexpr double kSign[2] = {1.0, -1.0};
  Vec3 n{};
  const double v = kSign[face % 2];
  switch (face / 2) {
    case 0: n.x = v; break;
    case 1: n.y = v; break;
    default: n.z = v; break;
  }
  return n;
}

namespace {

// The cosine of the phase for the best dot product: the product itself, or 1 (phase 0) when no
// face points toward the target.
double cos_of_best(double best) {
  if (!(best >= -kFacingTolerance)) return 1.0;  // also: no face (best = -inf)
  return std::clamp(best, 0.0, 1.0);
}

}  // namespace

double phase_from_normals(std::span<const Vec3> normals, Vec3 to_target) {
  const double len = physics::length(to_target);
  if (!(len > 0.0)) return 0.0;
  const Vec3 u = (1.0 / len) * to_target;
  double best = -INFINITY;
  for (const Vec3& n : normals) best = std::max(best, physics::dot(n, u));
  return std::acos(cos_of_best(best));
}

SensingFaces sensing_faces(const physics::Model& m, const std::vector<int>& part) {
  SensingFaces out;
  out.face_begin.push_back(0);
  // exposed_face_voxel is ascending (faces are listed voxel by voxel).
  size_t f = 0;
  const size_t nf = m.exposed_face_voxel.size();
  for (int i = 0; i < m.n_voxels; ++i) {
    while (f < nf && m.exposed_face_voxel[f] < i) ++f;
    if (part[i] >= 0 || m.amplitude[i] == 0.0) continue;  // only the robot's actuated voxels
    out.voxel.push_back(i);
    for (size_t g = f; g < nf && m.exposed_face_voxel[g] == i; ++g) out.face_dir.push_back(m.exposed_face_dir[g]);
    out.face_begin.push_back(static_cast<int32_t>(out.face_dir.size()));
  }
  return out;
}

namespace {

// The cosine of voxel_phase.
double voxel_phase_cos(const physics::State& st, const SensingFaces& faces, int k, Vec3 target) {
  const int i = faces.voxel[k];
  const Vec3 d = target - st.position[i];
  const double len = physics::length(d);
  if (!(len > 0.0)) return 1.0;
  const Vec3 u = (1.0 / len) * d;
  // The world normal of a body-frame face is the voxel's orientation applied to it; its dot with u
  // equals the face normal's dot with u taken back to the body frame, one rotation per voxel.
  const Vec3 ub = physics::rotate_inv(st.orientation[i], u);
  const double comp[6] = {ub.x, -ub.x, ub.y, -ub.y, ub.z, -ub.z};
  double best = -INFINITY;
  for (int f = faces.face_begin[k]; f < faces.face_begin[k + 1]; ++f) best = std::max(best, comp[faces.face_dir[f]]);
  return cos_of_best(best);
}

}  // namespace

double voxel_phase(const physics::State& st, const SensingFaces& faces, int k, Vec3 target) {
  return std::acos(voxel_phase_cos(st, faces, k, target));
}

// By the phases' cosines: the actuation needs cos and sin of the phase, not the angle (one square
// root per voxel instead of acos, cos and sin).
void update_phases(const SensingFaces& faces, const Vec3* target, physics::State& st) {
  const int n = static_cast<int>(faces.voxel.size());
  for (int k = 0; k < n; ++k)
    physics::set_phase_from_cos(st, faces.voxel[k], target ? voxel_phase_cos(st, faces, k, *target) : 1.0);
}

}  // namespace evovox::task
