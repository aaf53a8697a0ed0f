// The material record's keys, declared once (base/keys.h): every field of physics::Material and of
// a robot's palette entry (develop::RobotMaterial) is one entry here, with its name, range and
// doc. The tables drive the box's keys ([task] box.*), the palette's keys ([materials.<m>]) and the
// robot part of the evaluation cache key (task/evaluate.cpp), so a new field is one line here.
#pragma once
#include <string>
#include <vector>

#include "base/keys.h"
#include "develop/robot.h"

namespace evovox::develop {

// The engine's material: name, youngs_modulus, density, poisson_ratio, cte, mu_static, mu_kinetic, rgba.
const KeyTable<physics::Material>& material_keys();
// A palette entry: the material's keys, then actuated, amplitude, period.
const KeyTable<RobotMaterial>& robot_material_keys();

// Keys that only name or draw a material: an evaluation does not depend on them.
bool is_appearance_key(const std::string& name);

// The keys of `table` but those named in `without`, each renamed PREFIX.NAME and reached through
// `part`, `docs` replacing the docs of the keys it names (a use's own wording: "the box colour").
template <class Outer, class Record>
std::vector<Key<Outer>> record_keys(const KeyTable<Record>& table, const std::string& prefix,
                                    std::function<Record&(Outer&)> part, const std::vector<std::string>& without,
                                    const std::vector<std::pair<std::string, std::string>>& docs = {}) {
  std::vector<Key<Record>> kept;
  for (Key<Record> k : table.keys()) {
    if (std::find(without.begin(), without.end(), k.name) != without.end()) continue;
    for (const auto& [name, doc] : docs) {
      if (name == k.name) k.doc = doc;
    }
    kept.push_back(std::move(k));
  }
  return nested_keys<Outer, Record>(kept, prefix, part);
}

}  // namespace evovox::develop
