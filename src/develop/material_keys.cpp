#include "develop/material_keys.h"

namespace evovox::develop {

namespace {

using M = physics::Material;
using R = RobotMaterial;

std::vector<Key<M>> build_material_keys() {
  const auto field = [](double M::*f) { return [f](M& m) -> double& { return m.*f; }; };
  return {
      string_key<M>(
          "name", [](M& m) -> std::string& { return m.name; }, "the material's name"),
      num_key<M>("youngs_modulus", field(&M::youngs_modulus), positive(), "Pa"),
      num_key<M>("density", field(&M::density), positive(), "kg/m^3"),
      num_key<M>("poisson_ratio", field(&M::poisson_ratio), closed(0, 0),
                 "must be 0: volume effects are not modelled (docs/model.md §2.2)"),
      num_key<M>("cte", field(&M::cte), finite(), "1/degC, thermal expansion"),
      num_key<M>("mu_static", field(&M::mu_static), non_negative(), "static friction"),
      num_key<M>("mu_kinetic", field(&M::mu_kinetic), non_negative(), "kinetic friction"),
      numbers_key<M, std::array<float, 4>>(
          "rgba", [](M& m) -> std::array<float, 4>& { return m.rgba; }, closed(0, 1),
          "the colour, red, green, blue, alpha"),
  };
}

// A key of the engine's material as a key of a palette entry, which is one.
Key<R> as_robot_key(const Key<M>& k) {
  Key<R> r{k.name, k.type, k.range, k.doc, {}, {}, k.string_list, k.neutral};
  r.set = [set = k.set](R& m, const toml::node& n, const Site& site) { set(m, n, site); };
  r.get = [get = k.get](const R& m) { return get(m); };
  return r;
}

// A muscle's period is > 0; a passive material's is 0 (or anything >= 0) and only hashed.
// `actuated` comes before it in the table, so a record read key by key knows which it is.
Key<R> period_key() {
  Key<R> k = num_key<R>(
      "period", [](R& m) -> double& { return m.period; }, non_negative(),
      "s, actuation period (the same for every muscle)");
  k.range = ">= 0, > 0 for an actuated material";
  k.set = [plain = k.set](R& m, const toml::node& n, const Site& site) {
    plain(m, n, site);
    if (m.actuated && !(m.period > 0)) fail_key(site, "a number > 0 for an actuated material", format_double(m.period));
  };
  return k;
}

std::vector<Key<R>> build_robot_material_keys() {
  std::vector<Key<R>> k;
  for (const Key<M>& key : material_keys().keys()) k.push_back(as_robot_key(key));
  k.push_back(bool_key<R>(
      "actuated", [](R& m) -> bool& { return m.actuated; }, "a muscle: its temperature oscillates"));
  k.push_back(num_key<R>(
      "amplitude", [](R& m) -> double& { return m.amplitude; }, non_negative(), "degC, actuation amplitude"));
  k.push_back(period_key());
  return k;
}

}  // namespace

const KeyTable<physics::Material>& material_keys() {
  static const KeyTable<physics::Material> table(build_material_keys());
  return table;
}

const KeyTable<RobotMaterial>& robot_material_keys() {
  static const KeyTable<RobotMaterial> table(build_robot_material_keys());
  return table;
}

bool is_appearance_key(const std::string& name) { return name == "name" || name == "rgba"; }

}  // namespace evovox::develop
