#include "experiment/checkpoint.h"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "base/text.h"
#include "io/atomic_file.h"
#include "base/error.h"
#include "io/json_text.h"
#include "io/text_file.h"

namespace evovox::experiment {

using Json = nlohmann::ordered_json;

namespace {

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

double number_of(const Json& j) { return j.is_null() ? std::nan("") : j.get<double>(); }

Json individual_json(const evolve::Individual& ind) {
  Json j;
  j["id"] = ind.id;
  j["origin"] = evolve::kOriginNames.name(ind.origin);
  j["parent1"] = ind.parent1;
  j["parent2"] = ind.parent2;
  j["birth"] = ind.birth;
  j["age"] = ind.age;
  j["birth_age"] = ind.birth_age;
  j["invalid_before"] = ind.invalid_before;
  j["evaluated"] = ind.evaluated;
  j["diverged"] = ind.diverged;
  j["reason"] = ind.reason;
  j["fitness"] = Json::array();
  for (const double f : ind.fitness) j["fitness"].push_back(number(f));
  j["key"] = hex64(ind.key);
  j["traits"] = ind.traits;
  j["cache_hits"] = ind.cache_hits;
  j["genes"] = ind.genes;
  return j;
}

evolve::Individual individual_of(const Json& j) {
  evolve::Individual ind;
  ind.id = j.at("id").get<std::uint64_t>();
  ind.origin = evolve::kOriginNames.parse(j.at("origin").get<std::string>(), "origin");
  ind.parent1 = j.at("parent1").get<std::int64_t>();
  ind.parent2 = j.at("parent2").get<std::int64_t>();
  ind.birth = j.at("birth").get<int>();
  ind.age = j.at("age").get<int>();
  ind.birth_age = j.at("birth_age").get<int>();
  ind.invalid_before = j.at("invalid_before").get<int>();
  ind.evaluated = j.at("evaluated").get<bool>();
  ind.diverged = j.at("diverged").get<bool>();
  ind.reason = j.at("reason").get<std::string>();
  for (const Json& f : j.at("fitness")) ind.fitness.push_back(number_of(f));
  ind.key = parse_hex64(j.at("key").get<std::string>());
  ind.traits = j.at("traits").get<std::vector<int>>();
  ind.cache_hits = j.at("cache_hits").get<int>();
  ind.genes = j.at("genes").get<std::vector<double>>();
  return ind;
}

Json body_of(const Checkpoint& c) {
  Json j;
  j["format"] = kCheckpointFormat;
  j["version"] = kCheckpointVersion;
  j["condition"] = c.condition;
  j["run"] = c.run;
  j["seed"] = hex64(c.seed);
  j["generation"] = c.generation;
  j["next_id"] = c.next_id;
  j["last_best"] = c.last_best;
  j["files"] = Json::object();
  for (const auto& [name, mark] : c.files) j["files"][name] = {{"bytes", mark.bytes}, {"hash", hex64(mark.hash)}};
  j["config"] = c.config;
  j["population"] = Json::array();
  for (const evolve::Individual& ind : c.population) j["population"].push_back(individual_json(ind));
  j["cache"] = Json::array();
  for (const auto& [key, e] : c.cache) {
    Json v = Json::array();
    for (const double x : e.values) v.push_back(number(x));
    j["cache"].push_back({{"key", hex64(key)},
                          {"values", v},
                          {"diverged", e.diverged},
                          {"reason", e.reason},
                          {"voxel_steps", e.voxel_steps}});
  }
  return j;
}

}  // namespace

std::string checkpoint_text(const Checkpoint& c) {
  Json j = body_of(c);
  const std::string canonical = j.dump();
  j["checksum"] = hex64(fnv1a(canonical));
  // One top-level key per line, and one individual or cache entry per line: readable, and about
  // half the size of an indented dump. The checksum covers the content, not the layout.
  std::string text = "{\n";
  bool first = true;
  for (const auto& [key, value] : j.items()) {
    if (!first) text += ",\n";
    first = false;
    text += Json(key).dump();
    text += ": ";
    if (value.is_array() && !value.empty() && value.front().is_object()) {
      text += "[\n";
      for (std::size_t i = 0; i < value.size(); ++i) {
        text += "  ";
        text += value[i].dump();
        text += i + 1 < value.size() ? ",\n" : "\n";
      }
      text += "]";
    } else {
      text += value.dump();
    }
  }
  text += "\n}\n";
  return text;
}

Checkpoint parse_checkpoint(const std::string& text, const std::string& path) {
  const auto corrupt = [&](const std::string& why) {
    return InputError(path + ": corrupt checkpoint (" + why +
                      "); it cannot be resumed — delete the run "
                      "folder to start the run again");
  };
  io::check_json_depth(text, path);
  Json j;
  try {
    j = Json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw corrupt(std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw corrupt("not a JSON object");
  if (!j.contains("format") || j["format"] != kCheckpointFormat) {
    throw InputError(path + ": not an evovox checkpoint (expected \"format\": \"" + std::string(kCheckpointFormat) +
                     "\")");
  }
  if (!j.contains("version") || j["version"] != kCheckpointVersion) {
    throw InputError(path + ": checkpoint version " + (j.contains("version") ? io::json_excerpt(j["version"]) : "?") +
                     ", this evovox reads version " + std::to_string(kCheckpointVersion));
  }
  if (!j.contains("checksum") || !j["checksum"].is_string()) throw corrupt("no checksum");
  const std::string checksum = j["checksum"].get<std::string>();
  j.erase("checksum");
  if (hex64(fnv1a(j.dump())) != checksum) throw corrupt("checksum mismatch: the file was changed or cut short");
  try {
    Checkpoint c;
    c.condition = j.at("condition").get<std::string>();
    c.run = j.at("run").get<int>();
    c.seed = parse_hex64(j.at("seed").get<std::string>());
    c.generation = j.at("generation").get<int>();
    c.next_id = j.at("next_id").get<std::uint64_t>();
    c.last_best = j.at("last_best").get<std::vector<std::int64_t>>();
    for (const auto& [name, m] : j.at("files").items()) {
      c.files[name] = {m.at("bytes").get<std::uint64_t>(), parse_hex64(m.at("hash").get<std::string>())};
    }
    c.config = j.at("config").get<std::string>();
    for (const Json& ind : j.at("population")) c.population.push_back(individual_of(ind));
    for (const Json& e : j.at("cache")) {
      exec::Evaluation ev;
      for (const Json& x : e.at("values")) ev.values.push_back(number_of(x));
      ev.diverged = e.at("diverged").get<bool>();
      ev.reason = e.at("reason").get<std::string>();
      ev.voxel_steps = e.at("voxel_steps").get<std::uint64_t>();
      c.cache.emplace_back(parse_hex64(e.at("key").get<std::string>()), std::move(ev));
    }
    return c;
  } catch (const nlohmann::json::exception& e) {
    throw corrupt(std::string("a field is missing or has the wrong type: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw corrupt(e.what());
  } catch (const InputError& e) {  // a name not in its table (a condition, an origin)
    throw corrupt(e.what());
  }
}

Checkpoint read_checkpoint(const std::string& path) {
  return parse_checkpoint(io::read_text_file(path, "the checkpoint"), path);
}

// Inside a run folder: a link there is refused, not followed (docs/reliability.md, "Outputs").
void write_checkpoint(const Checkpoint& c, const std::string& path) {
  io::write_file_atomic(path, checkpoint_text(c), io::Links::Refuse);
}

}  // namespace evovox::experiment
