// VXA reading: load the XML, apply VXD overlays on the DOM, interpret it into a SceneDef, and
// report the elements that were not understood. docs/vxa.md lists what each element means.
#include "io/vxa_read.h"

#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <optional>
#include <pugixml.hpp>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

#include "base/nesting.h"
#include "io/base64.h"
#include "io/text_file.h"

namespace evovox::io {
namespace {

using physics::Material;
using physics::SceneDef;
using physics::Settings;

// Fluid density assumed for evosoro's FluidEnvironment flag, which has no density of its own.
constexpr double kEvosoroFluidDensity = 1000.0;

// ---------------------------------------------------------------------------------------------
// Text

std::string_view trim(std::string_view s) {
  constexpr std::string_view kSpace = " \t\n\r\f\v";
  const auto begin = s.find_first_not_of(kSpace);
  if (begin == std::string_view::npos) return {};
  const auto end = s.find_last_not_of(kSpace);
  return s.substr(begin, end - begin + 1);
}

// A whole string as a finite number ("1e+06", "-9.81", "+2").
template <typename T>
std::optional<T> parse_number(std::string_view s) {
  s = trim(s);
  if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);  // from_chars takes no '+'
  T value{};
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) return std::nullopt;
  }
  return value;
}

// For messages: the value in quotes, shortened if long.
std::string in_quotes(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string out = "'" + std::string(s.substr(0, kMax));
  if (s.size() > kMax) out += "...";
  return out + "'";
}

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// All text of an element (PCDATA and CDATA children joined; VoxCAD puts layers in CDATA).
std::string element_text(pugi::xml_node node) {
  std::string text;
  for (pugi::xml_node child : node.children()) {
    if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) text += child.value();
  }
  return text;
}

std::vector<pugi::xml_node> element_children(pugi::xml_node node, const char* name = nullptr) {
  std::vector<pugi::xml_node> out;
  for (pugi::xml_node child : node.children()) {
    if (child.type() != pugi::node_element) continue;
    if (name == nullptr || std::strcmp(child.name(), name) == 0) out.push_back(child);
  }
  return out;
}

// "VXA/VXC/Structure/Data/Layer[3]": indexed (1-based, as in XPath) where siblings share a name.
std::string element_path(pugi::xml_node node, bool with_indices = true) {
  std::vector<std::string> parts;
  for (; node && node.type() == pugi::node_element; node = node.parent()) {
    std::string part = node.name();
    if (with_indices) {
      int index = 0, count = 0;
      for (pugi::xml_node sibling : node.parent().children(node.name())) {
        ++count;
        if (sibling == node) index = count;
      }
      if (count > 1) part += "[" + std::to_string(index) + "]";
    }
    parts.push_back(std::move(part));
  }
  std::string path;
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) path += (path.empty() ? "" : "/") + *it;
  return path;
}

bool is_ancestor_or_self(pugi::xml_node ancestor, pugi::xml_node node) {
  for (; node; node = node.parent())
    if (node == ancestor) return true;
  return false;
}

// ---------------------------------------------------------------------------------------------
// Messages and values

enum class Range { Any, Positive, NonNegative };

// Knows which file each element came from (the VXA or a VXD overlay), formats errors and
// warnings as "file: element/path: what", and reads typed values from elements.
class Reader {
 public:
  Reader(std::string vxa_name, std::vector<std::string>* warnings)
      : vxa_name_(std::move(vxa_name)), warnings_(warnings) {}

  // Provenance of overlaid subtrees. Entries inside a subtree that is about to be removed are
  // forgotten first, so that no stale node handle is ever compared.
  void note_overlay(pugi::xml_node subtree, const std::string& file) { overlays_.emplace_back(subtree, file); }
  void forget_overlays_within(pugi::xml_node subtree) {
    std::erase_if(overlays_, [&](const auto& entry) { return is_ancestor_or_self(subtree, entry.first); });
  }

  const std::string& file_of(pugi::xml_node node) const {
    for (; node; node = node.parent())
      for (const auto& [subtree, file] : overlays_)
        if (subtree == node) return file;
    return vxa_name_;
  }

  [[noreturn]] void fail(pugi::xml_node at, std::string_view what) const {
    throw InputError(file_of(at) + ": " + element_path(at) + ": " + std::string(what));
  }
  [[noreturn]] void fail_missing(pugi::xml_node parent, std::string_view child) const {
    throw InputError(file_of(parent) + ": " + element_path(parent) + "/" + std::string(child) + ": missing");
  }

  // One warning per file and element path (without indices).
  void warn(pugi::xml_node at, std::string_view what) { warn_in(file_of(at), at, what); }
  void warn_in(const std::string& file, pugi::xml_node at, std::string_view what) {
    const std::string where = file + ": " + element_path(at, false);
    if (!warned_.insert(where).second || warnings_ == nullptr) return;
    warnings_->push_back(where + ": " + std::string(what));
  }

  // Typed values of an element's text. Each fails with the element's path when the text is not
  // what is expected.
  double number_at(pugi::xml_node node, Range range = Range::Any) const {
    const std::string text = element_text(node);
    const auto value = parse_number<double>(text);
    if (!value) fail(node, "expected a number, got " + in_quotes(trim(text)));
    if (range == Range::Positive && !(*value > 0)) fail(node, "must be > 0, got " + std::string(trim(text)));
    if (range == Range::NonNegative && !(*value >= 0)) fail(node, "must be >= 0, got " + std::string(trim(text)));
    return *value;
  }
  float float_at(pugi::xml_node node) const {
    const std::string text = element_text(node);
    const auto value = parse_number<float>(text);
    if (!value) fail(node, "expected a number, got " + in_quotes(trim(text)));
    return *value;
  }
  long long integer_at(pugi::xml_node node) const {
    const std::string text = element_text(node);
    const auto value = parse_number<long long>(text);
    if (!value) fail(node, "expected an integer, got " + in_quotes(trim(text)));
    return *value;
  }
  // VoxCAD writes 0/1; "true"/"false" are accepted too. Any non-zero number is true.
  bool flag_at(pugi::xml_node node) const {
    const std::string text = element_text(node);
    const std::string_view word = trim(text);
    if (word == "true") return true;
    if (word == "false") return false;
    const auto value = parse_number<double>(word);
    if (!value) fail(node, "expected 0 or 1, got " + in_quotes(word));
    return *value != 0;
  }

  // The same for an optional child of `parent` (which may itself be absent).
  std::optional<double> number(pugi::xml_node parent, const char* name, Range range = Range::Any) const {
    if (pugi::xml_node node = parent.child(name)) return number_at(node, range);
    return std::nullopt;
  }
  double number_or(pugi::xml_node parent, const char* name, double fallback, Range range = Range::Any) const {
    return number(parent, name, range).value_or(fallback);
  }
  float float_or(pugi::xml_node parent, const char* name, float fallback) const {
    if (pugi::xml_node node = parent.child(name)) return float_at(node);
    return fallback;
  }
  bool flag_or(pugi::xml_node parent, const char* name, bool fallback) const {
    if (pugi::xml_node node = parent.child(name)) return flag_at(node);
    return fallback;
  }

 private:
  std::string vxa_name_;
  std::vector<std::pair<pugi::xml_node, std::string>> overlays_;
  std::vector<std::string>* warnings_;
  std::set<std::string> warned_;
};

// ---------------------------------------------------------------------------------------------
// Documents

std::string read_file(const std::string& path) { return read_text_file(path, "the scene file"); }

// pugixml parses without recursion, but the overlays and the check of unknown elements walk
// the tree recursively: a document is refused past kMaxNesting elements deep (base/nesting.h).
void check_xml_depth(const pugi::xml_document& doc, const std::string& name) {
  std::vector<std::pair<pugi::xml_node, int>> todo{{doc.document_element(), 1}};
  while (!todo.empty()) {
    const auto [node, depth] = todo.back();
    todo.pop_back();
    if (depth > kMaxNesting)
      fail_nesting(name, "byte " + std::to_string(node.offset_debug()) + ", <" + node.name() + ">");
    for (pugi::xml_node child : node.children())
      if (child.type() == pugi::node_element) todo.emplace_back(child, depth + 1);
  }
}

void parse_xml(pugi::xml_document& doc, const std::string& text, const std::string& name, const char* expected_root) {
  const pugi::xml_parse_result result = doc.load_buffer(text.data(), text.size());
  if (!result) {
    const auto offset = static_cast<std::size_t>(std::max<std::ptrdiff_t>(result.offset, 0));
    const std::string_view before(text.data(), std::min(offset, text.size()));
    const auto line = std::count(before.begin(), before.end(), '\n') + 1;
    const auto line_start = before.rfind('\n');
    const auto column = offset - (line_start == std::string_view::npos ? 0 : line_start + 1) + 1;
    throw InputError(name + ": malformed XML at offset " + std::to_string(offset) + " (line " + std::to_string(line) +
                     ", column " + std::to_string(column) + "): " + result.description());
  }
  check_xml_depth(doc, name);
  const pugi::xml_node root = doc.document_element();
  if (!root) throw InputError(name + ": no root element, expected <" + expected_root + ">");
  if (std::strcmp(root.name(), expected_root) != 0)
    throw InputError(name + ": root element is <" + root.name() + ">, expected <" + expected_root + ">");
}

// ---------------------------------------------------------------------------------------------
// VXD overlays: every element with replace="VXA.A.B" (voxcraft's dots, or slashes) replaces the
// element at that path, creating the path if absent.

std::vector<std::string> split_replace_path(std::string_view path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= path.size(); ++i) {
    if (i == path.size() || path[i] == '.' || path[i] == '/') {
      parts.emplace_back(trim(path.substr(start, i - start)));
      start = i + 1;
    }
  }
  return parts;
}

void apply_replacement(Reader& reader, pugi::xml_document& vxa, pugi::xml_node source, const std::string& vxd_name) {
  const std::string path = source.attribute("replace").value();
  const std::vector<std::string> parts = split_replace_path(path);
  const auto bad = [&](const std::string& why) {
    throw InputError(vxd_name + ": " + element_path(source) + ": replace=" + in_quotes(path) + ": " + why);
  };
  if (std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); }))
    bad("empty path component");
  if (parts.front() != "VXA") bad("the path must start with VXA");

  pugi::xml_node parent = vxa;  // the document node; its element child is VXA
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    pugi::xml_node next = parent.child(parts[i].c_str());
    parent = next ? next : parent.append_child(parts[i].c_str());
  }
  const std::string& name = parts.back();
  pugi::xml_node old = parent.child(name.c_str());
  pugi::xml_node copy = old ? parent.insert_copy_before(source, old) : parent.append_copy(source);
  if (old) {
    reader.forget_overlays_within(old);
    parent.remove_child(old);
  }
  copy.set_name(name.c_str());
  copy.remove_attribute("replace");
  reader.note_overlay(copy, vxd_name);
}

// Applies the replacements found in `node`'s subtree; returns how many.
int apply_replacements_in(Reader& reader, pugi::xml_document& vxa, pugi::xml_node node, const std::string& vxd_name) {
  if (node.attribute("replace")) {
    apply_replacement(reader, vxa, node, vxd_name);
    return 1;
  }
  int count = 0;
  for (pugi::xml_node child : element_children(node)) count += apply_replacements_in(reader, vxa, child, vxd_name);
  return count;
}

void apply_vxd(Reader& reader, pugi::xml_document& vxa, const XmlText& vxd) {
  pugi::xml_document doc;
  parse_xml(doc, vxd.text, vxd.name, "VXD");
  for (pugi::xml_node child : element_children(doc.document_element())) {
    if (apply_replacements_in(reader, vxa, child, vxd.name) == 0)
      reader.warn_in(vxd.name, child, "no replace= attribute, ignored");
  }
}

// ---------------------------------------------------------------------------------------------
// Simulator

// voxcraft's formula for "stop at t = c": <mtSUB><mtVAR>t</mtVAR><mtCONST>c</mtCONST></mtSUB>.
std::optional<double> formula_stop_time(pugi::xml_node formula) {
  const auto top = element_children(formula);
  if (top.size() != 1 || std::strcmp(top[0].name(), "mtSUB") != 0) return std::nullopt;
  const auto terms = element_children(top[0]);
  if (terms.size() != 2 || std::strcmp(terms[0].name(), "mtVAR") != 0 || std::strcmp(terms[1].name(), "mtCONST") != 0 ||
      trim(element_text(terms[0])) != "t")
    return std::nullopt;
  return parse_number<double>(element_text(terms[1]));
}

double read_stop_condition(Reader& reader, pugi::xml_node stop, double fallback) {
  std::optional<double> duration;
  if (pugi::xml_node type = stop.child("StopConditionType")) {
    const long long kind = reader.integer_at(type);
    if (kind == 2) {
      if (!stop.child("StopConditionValue")) reader.fail_missing(stop, "StopConditionValue");
      duration = reader.number(stop, "StopConditionValue", Range::Positive);
    } else if (kind != 0) {
      reader.fail(type, "stop condition type " + std::to_string(kind) +
                            " is not supported (2 = simulated time in seconds, 0 = none)");
    }
  }
  if (pugi::xml_node formula = stop.child("StopConditionFormula")) {
    const std::optional<double> stop_time = formula_stop_time(formula);
    if (!stop_time && !duration)
      reader.fail(formula,
                  "only the formula <mtSUB><mtVAR>t</mtVAR><mtCONST>c</mtCONST></mtSUB> "
                  "(stop at t = c) is supported");
    if (!stop_time) {
      reader.warn(formula, "formula not understood, using StopConditionValue");
    } else if (duration && *stop_time != *duration) {
      reader.warn(formula, "stops at t = " + format_number(*stop_time) + " but StopConditionValue says " +
                               format_number(*duration) + "; using StopConditionValue");
    } else if (!duration) {
      if (!(*stop_time > 0)) reader.fail(formula, "the stop time must be > 0");
      duration = stop_time;
    }
  }
  return duration.value_or(fallback);
}

void read_simulator(Reader& reader, pugi::xml_node sim, Settings& settings) {
  const pugi::xml_node integration = sim.child("Integration");
  settings.dt_frac = reader.number_or(integration, "DtFrac", settings.dt_frac, Range::Positive);

  const pugi::xml_node damping = sim.child("Damping");
  settings.bond_damping = reader.number_or(damping, "BondDampingZ", settings.bond_damping, Range::NonNegative);
  settings.collision_damping = reader.number_or(damping, "ColDampingZ", settings.collision_damping, Range::NonNegative);
  settings.global_damping = reader.number_or(damping, "SlowDampingZ", settings.global_damping, Range::NonNegative);

  // VoxCAD says Collisions/SelfColEnabled, voxcraft AttachDetach/EnableCollision.
  const bool voxcraft_collisions = reader.flag_or(sim.child("AttachDetach"), "EnableCollision", false);
  const bool voxcad_collisions = reader.flag_or(sim.child("Collisions"), "SelfColEnabled", false);
  settings.collisions = voxcraft_collisions || voxcad_collisions;

  settings.expansion = reader.flag_or(sim, "EnableExpansion", true);
  settings.duration = read_stop_condition(reader, sim.child("StopCondition"), settings.duration);

  // evovox's own settings that VXA has no element for.
  const pugi::xml_node own = sim.child("Evovox");
  settings.max_speed = reader.number_or(own, "MaxSpeed", settings.max_speed, Range::Positive);
  settings.max_strain = reader.number_or(own, "MaxStrain", settings.max_strain, Range::Positive);
  settings.collision_margin = reader.number_or(own, "CollisionMargin", settings.collision_margin, Range::Positive);
}

// ---------------------------------------------------------------------------------------------
// Environment

// The waveform every voxel gets, unless Structure/Amplitude gives one per voxel.
struct Actuation {
  bool varying = false;
  double amplitude = 0.0;
};

Actuation read_thermal(Reader& reader, pugi::xml_node thermal, Settings& settings) {
  if (auto period = reader.number(thermal, "TempPeriod", Range::Positive)) settings.temp_period = *period;
  const double base = reader.number_or(thermal, "TempBase", kVoxcadTempBase);
  const double extra_offset = reader.number_or(thermal, "TempOffset", 0.0);  // evovox's own
  double amplitude = 0.0;
  if (auto value = reader.number(thermal, "TempAmplitude")) {
    amplitude = *value;
  } else if (auto legacy = reader.number(thermal, "TempAmp")) {
    amplitude = *legacy - base;  // old files give the peak temperature, TempBase + amplitude
  }
  const bool enabled = reader.flag_or(thermal, "TempEnabled", false);
  const bool varying = reader.flag_or(thermal, "VaryTempEnabled", false);
  Actuation actuation;
  if (!enabled) return actuation;  // temperatures stay 0: nothing heats
  if (varying) {
    actuation = {true, amplitude};
    settings.temp_offset = extra_offset;
  } else {
    settings.temp_offset = amplitude + extra_offset;  // constant temperature
  }
  return actuation;
}

physics::DragMode read_drag_mode(Reader& reader, pugi::xml_node node) {
  std::string word(trim(element_text(node)));
  std::transform(word.begin(), word.end(), word.begin(), [](unsigned char c) { return std::tolower(c); });
  const std::vector<std::string> names = physics::kDragModeNames.list();
  for (std::size_t i = 0; i < names.size(); ++i)  // a name, or its number
    if (word == names[i] || word == std::to_string(i)) return static_cast<physics::DragMode>(i);
  reader.fail(node, "expected two-sided or one-sided (or 0 or 1), got " + in_quotes(word));
}

void read_fluid_fields(Reader& reader, pugi::xml_node node, double default_density, physics::Fluid& fluid) {
  fluid.enabled = reader.flag_or(node, "Enabled", true);
  fluid.density = default_density;
  if (auto density = reader.number(node, "Density", Range::NonNegative)) fluid.density = *density;
  if (auto density = reader.number(node, "FluidDensity", Range::NonNegative)) fluid.density = *density;
  fluid.drag_coefficient = reader.number_or(node, "DragCoefficient", fluid.drag_coefficient, Range::NonNegative);
  if (pugi::xml_node mode = node.child("DragMode")) fluid.drag_mode = read_drag_mode(reader, mode);
}

// Ours: Environment/Fluid/{Enabled, Density, DragCoefficient, DragMode}. evosoro's:
// Environment/FluidEnvironment, a 0/1 flag (or, accepted too, a container of the same fields).
physics::Fluid read_fluid(Reader& reader, pugi::xml_node env) {
  physics::Fluid fluid;
  const pugi::xml_node ours = env.child("Fluid");
  const pugi::xml_node evosoro = env.child("FluidEnvironment");
  if (ours) {
    read_fluid_fields(reader, ours, fluid.density, fluid);
    if (evosoro) reader.warn(evosoro, "ignored: Environment/Fluid is given too");
  } else if (evosoro && !element_children(evosoro).empty()) {
    read_fluid_fields(reader, evosoro, kEvosoroFluidDensity, fluid);
  } else if (evosoro) {
    fluid.enabled = reader.flag_at(evosoro);
    fluid.density = kEvosoroFluidDensity;
  }
  return fluid;
}

Actuation read_environment(Reader& reader, pugi::xml_node env, Settings& settings) {
  const pugi::xml_node gravity = env.child("Gravity");
  settings.gravity = reader.flag_or(gravity, "GravEnabled", settings.gravity);
  settings.gravity_acc = reader.number_or(gravity, "GravAcc", settings.gravity_acc);
  settings.floor = reader.flag_or(gravity, "FloorEnabled", settings.floor);
  // Degrees, uphill along +x (compile_model checks < 90).
  settings.floor_slope = reader.number_or(gravity, "FloorSlope", settings.floor_slope, Range::NonNegative);
  settings.fluid = read_fluid(reader, env);
  return read_thermal(reader, env.child("Thermal"), settings);
}

// ---------------------------------------------------------------------------------------------
// Palette

Material read_material(Reader& reader, pugi::xml_node node) {
  Material m;
  if (pugi::xml_node name = node.child("Name")) m.name = std::string(trim(element_text(name)));

  const pugi::xml_node display = node.child("Display");
  m.rgba[0] = reader.float_or(display, "Red", m.rgba[0]);
  m.rgba[1] = reader.float_or(display, "Green", m.rgba[1]);
  m.rgba[2] = reader.float_or(display, "Blue", m.rgba[2]);
  m.rgba[3] = reader.float_or(display, "Alpha", m.rgba[3]);

  const pugi::xml_node mech = node.child("Mechanical");
  if (pugi::xml_node model = mech.child("MatModel")) {
    const long long kind = reader.integer_at(model);
    if (kind != 0)
      reader.fail(model, "material model " + std::to_string(kind) + " is not supported (only 0, linear elastic)");
  }
  m.youngs_modulus = reader.number_or(mech, "Elastic_Mod", m.youngs_modulus, Range::Positive);
  m.density = reader.number_or(mech, "Density", m.density, Range::Positive);
  if (pugi::xml_node poisson = mech.child("Poissons_Ratio")) {
    const double nu = reader.number_at(poisson);
    if (nu != 0)
      reader.fail(poisson, "Poisson's ratio " + std::string(trim(element_text(poisson))) +
                               " is not supported: it must be 0 (volume effects are not modelled)");
    m.poisson_ratio = nu;
  }
  m.cte = reader.number_or(mech, "CTE", m.cte);
  m.mu_static = reader.number_or(mech, "uStatic", m.mu_static, Range::NonNegative);
  m.mu_kinetic = reader.number_or(mech, "uDynamic", m.mu_kinetic, Range::NonNegative);
  m.fixed = reader.flag_or(mech, "Fixed", m.fixed);
  return m;
}

// Palette/Material in order; the k-th is material k in Data layers (0 is empty).
std::vector<Material> read_palette(Reader& reader, pugi::xml_node vxc) {
  std::vector<Material> materials;
  for (pugi::xml_node node : element_children(vxc.child("Palette"), "Material"))
    materials.push_back(read_material(reader, node));
  return materials;
}

// ---------------------------------------------------------------------------------------------
// Structure

struct Lattice {
  std::array<int, 3> size = {1, 1, 1};
  std::vector<int> materials;         // per cell (global index): 0 = empty, k = Material k
  std::vector<double> phase_cycles;   // per cell; empty without PhaseOffset
  std::vector<double> phase_radians;  // per cell; empty without PhaseRadians (evovox's own)
  std::vector<double> amplitudes;     // per cell; empty without Amplitude (evovox's own)

  std::size_t layer_cells() const { return static_cast<std::size_t>(size[0]) * size[1]; }
};

enum class Compression { Ascii, Base64, Zlib };

Compression read_compression(Reader& reader, pugi::xml_node structure) {
  const pugi::xml_attribute attribute = structure.attribute("Compression");
  if (!attribute) return Compression::Ascii;  // VoxCAD's own default
  const std::string_view value = trim(attribute.value());
  if (value == "ASCII_READABLE") return Compression::Ascii;
  if (value == "BASE64") return Compression::Base64;
  if (value == "ZLIB") return Compression::Zlib;
  reader.fail(structure, "Compression=" + in_quotes(value) + " is not supported (ASCII_READABLE, BASE64 or ZLIB)");
}

int read_dimension(Reader& reader, pugi::xml_node structure, const char* name) {
  const pugi::xml_node node = structure.child(name);
  if (!node) reader.fail_missing(structure, name);
  const long long value = reader.integer_at(node);
  if (value < 1 || value > kMaxLatticeCells)
    reader.fail(node, "must be between 1 and " + std::to_string(kMaxLatticeCells) + ", got " + std::to_string(value));
  return static_cast<int>(value);
}

std::string wrong_count(std::size_t expected, const std::string& what, std::size_t got) {
  return "expected " + std::to_string(expected) + " values (" + what + "), got " + std::to_string(got);
}

// Inflates at most `limit` + 1 bytes (one more than a layer holds, to detect a too-long layer).
// Returns an error description, or nothing on success.
std::optional<std::string> inflate_layer(const std::vector<unsigned char>& in, std::size_t limit,
                                         std::vector<unsigned char>& out) {
  z_stream stream{};
  if (inflateInit(&stream) != Z_OK) return std::string("zlib initialisation failed");
  out.assign(limit + 1, 0);
  stream.next_in = const_cast<Bytef*>(in.data());
  stream.avail_in = static_cast<uInt>(in.size());
  stream.next_out = out.data();
  stream.avail_out = static_cast<uInt>(out.size());
  const int rc = inflate(&stream, Z_FINISH);
  const std::string message = stream.msg != nullptr ? stream.msg : "truncated data";
  out.resize(out.size() - stream.avail_out);
  inflateEnd(&stream);
  if (rc == Z_STREAM_END || stream.avail_out == 0) return std::nullopt;
  return message;
}

// The material values of one Data/Layer, X*Y of them.
std::vector<int> decode_layer(Reader& reader, pugi::xml_node layer, Compression compression, std::size_t cells) {
  const std::string text = element_text(layer);
  const std::string count_what = "X_Voxels*Y_Voxels";
  std::vector<int> values;
  if (compression == Compression::Ascii) {
    // One character per voxel: '0'-'9', and beyond '9' for more materials (value = c - '0').
    const std::string_view chars = trim(text);
    if (chars.size() != cells) reader.fail(layer, wrong_count(cells, count_what, chars.size()));
    values.reserve(cells);
    for (std::size_t i = 0; i < chars.size(); ++i) {
      const int value = static_cast<unsigned char>(chars[i]) - '0';
      if (value < 0)
        reader.fail(layer,
                    "invalid character " + in_quotes(chars.substr(i, 1)) + " at position " + std::to_string(i + 1));
      values.push_back(value);
    }
    return values;
  }
  const auto decoded = base64_decode(text);
  if (!decoded) reader.fail(layer, "invalid base64 data");
  std::vector<unsigned char> bytes;
  if (compression == Compression::Zlib) {
    if (auto error = inflate_layer(*decoded, cells, bytes)) reader.fail(layer, "invalid zlib data: " + *error);
    if (bytes.size() > cells)
      reader.fail(layer, "expected " + std::to_string(cells) + " values (" + count_what + "), got more");
  } else {
    bytes = *decoded;
  }
  if (bytes.size() != cells) reader.fail(layer, wrong_count(cells, count_what, bytes.size()));
  return {bytes.begin(), bytes.end()};
}

// Comma-separated numbers; a trailing comma is allowed (evosoro writes one).
std::vector<double> parse_number_list(Reader& reader, pugi::xml_node layer) {
  const std::string text = element_text(layer);
  std::vector<double> values;
  if (trim(text).empty()) return values;
  std::string_view rest = text;
  for (std::size_t field = 1;; ++field) {
    const auto comma = rest.find(',');
    const std::string_view item = trim(rest.substr(0, comma));
    const bool last = comma == std::string_view::npos;
    if (item.empty() && last && field > 1) break;  // trailing comma
    const auto value = parse_number<double>(item);
    if (!value) reader.fail(layer, "value " + std::to_string(field) + ": expected a number, got " + in_quotes(item));
    values.push_back(*value);
    if (last) break;
    rest.remove_prefix(comma + 1);
  }
  return values;
}

void check_layer_count(Reader& reader, pugi::xml_node parent, const std::vector<pugi::xml_node>& layers, int expected) {
  if (static_cast<int>(layers.size()) != expected)
    reader.fail(parent, "expected " + std::to_string(expected) + " Layer elements (Z_Voxels), got " +
                            std::to_string(layers.size()));
}

// PhaseOffset and Amplitude: Z layers of X*Y comma-separated numbers.
std::vector<double> read_number_layers(Reader& reader, pugi::xml_node parent, const Lattice& lattice) {
  const auto layers = element_children(parent, "Layer");
  check_layer_count(reader, parent, layers, lattice.size[2]);
  std::vector<double> all;
  all.reserve(lattice.materials.size());
  for (pugi::xml_node layer : layers) {
    const std::vector<double> values = parse_number_list(reader, layer);
    if (values.size() != lattice.layer_cells())
      reader.fail(layer, wrong_count(lattice.layer_cells(), "X_Voxels*Y_Voxels", values.size()));
    all.insert(all.end(), values.begin(), values.end());
  }
  return all;
}

Lattice read_structure(Reader& reader, pugi::xml_node vxa, std::size_t palette_size) {
  const pugi::xml_node vxc = vxa.child("VXC");
  if (!vxc) reader.fail_missing(vxa, "VXC");
  const pugi::xml_node structure = vxc.child("Structure");
  if (!structure) reader.fail_missing(vxc, "Structure");

  Lattice lattice;
  lattice.size = {read_dimension(reader, structure, "X_Voxels"), read_dimension(reader, structure, "Y_Voxels"),
                  read_dimension(reader, structure, "Z_Voxels")};
  // Each factor is at most kMaxLatticeCells, so checking after each product cannot overflow.
  const long long layer_cells = 1LL * lattice.size[0] * lattice.size[1];
  const long long cells = std::min(layer_cells, kMaxLatticeCells + 1) * lattice.size[2];
  if (cells > kMaxLatticeCells)
    reader.fail(structure, "X_Voxels*Y_Voxels*Z_Voxels is more than " + std::to_string(kMaxLatticeCells) + " cells");
  const Compression compression = read_compression(reader, structure);

  const pugi::xml_node data = structure.child("Data");
  if (!data) reader.fail_missing(structure, "Data");
  const auto layers = element_children(data, "Layer");
  check_layer_count(reader, data, layers, lattice.size[2]);
  lattice.materials.reserve(static_cast<std::size_t>(cells));
  for (std::size_t z = 0; z < layers.size(); ++z) {
    const std::vector<int> values = decode_layer(reader, layers[z], compression, lattice.layer_cells());
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (static_cast<std::size_t>(values[i]) > palette_size)
        reader.fail(layers[z], "material " + std::to_string(values[i]) + " at cell (" +
                                   std::to_string(i % lattice.size[0]) + "," + std::to_string(i / lattice.size[0]) +
                                   "," + std::to_string(z) + ") but the palette has " + std::to_string(palette_size) +
                                   " materials");
    }
    lattice.materials.insert(lattice.materials.end(), values.begin(), values.end());
  }
  if (pugi::xml_node phase = structure.child("PhaseOffset"))
    lattice.phase_cycles = read_number_layers(reader, phase, lattice);
  if (pugi::xml_node phase = structure.child("PhaseRadians"))
    lattice.phase_radians = read_number_layers(reader, phase, lattice);
  if (pugi::xml_node amplitude = structure.child("Amplitude"))
    lattice.amplitudes = read_number_layers(reader, amplitude, lattice);
  return lattice;
}

// ---------------------------------------------------------------------------------------------
// Elements that are not interpreted

// Elements read above (containers included).
constexpr std::string_view kInterpreted[] = {
    "VXA",
    "VXA/Simulator",
    "VXA/Simulator/Integration",
    "VXA/Simulator/Integration/DtFrac",
    "VXA/Simulator/Damping",
    "VXA/Simulator/Damping/BondDampingZ",
    "VXA/Simulator/Damping/ColDampingZ",
    "VXA/Simulator/Damping/SlowDampingZ",
    "VXA/Simulator/Collisions",
    "VXA/Simulator/Collisions/SelfColEnabled",
    "VXA/Simulator/AttachDetach",
    "VXA/Simulator/AttachDetach/EnableCollision",
    "VXA/Simulator/EnableExpansion",
    "VXA/Simulator/StopCondition",
    "VXA/Simulator/StopCondition/StopConditionType",
    "VXA/Simulator/StopCondition/StopConditionValue",
    "VXA/Simulator/Evovox",
    "VXA/Simulator/Evovox/MaxSpeed",
    "VXA/Simulator/Evovox/MaxStrain",
    "VXA/Simulator/Evovox/CollisionMargin",
    "VXA/Environment",
    "VXA/Environment/Gravity",
    "VXA/Environment/Gravity/GravEnabled",
    "VXA/Environment/Gravity/GravAcc",
    "VXA/Environment/Gravity/FloorEnabled",
    "VXA/Environment/Gravity/FloorSlope",
    "VXA/Environment/Thermal",
    "VXA/Environment/Thermal/TempEnabled",
    "VXA/Environment/Thermal/VaryTempEnabled",
    "VXA/Environment/Thermal/TempBase",
    "VXA/Environment/Thermal/TempAmplitude",
    "VXA/Environment/Thermal/TempAmp",
    "VXA/Environment/Thermal/TempPeriod",
    "VXA/Environment/Thermal/TempOffset",
    "VXA/Environment/Fluid",
    "VXA/Environment/Fluid/Enabled",
    "VXA/Environment/Fluid/Density",
    "VXA/Environment/Fluid/DragCoefficient",
    "VXA/Environment/Fluid/DragMode",
    "VXA/Environment/FluidEnvironment",
    "VXA/Environment/FluidEnvironment/Enabled",
    "VXA/Environment/FluidEnvironment/Density",
    "VXA/Environment/FluidEnvironment/FluidDensity",
    "VXA/Environment/FluidEnvironment/DragCoefficient",
    "VXA/Environment/FluidEnvironment/DragMode",
    "VXA/Environment/Boundary_Conditions",
    "VXA/Environment/Fixed_Regions",
    "VXA/Environment/Forced_Regions",
    "VXA/VXC",
    "VXA/VXC/Lattice",
    "VXA/VXC/Lattice/Lattice_Dim",
    "VXA/VXC/Voxel",
    "VXA/VXC/Palette",
    "VXA/VXC/Palette/Material",
    "VXA/VXC/Palette/Material/Name",
    "VXA/VXC/Palette/Material/Display",
    "VXA/VXC/Palette/Material/Display/Red",
    "VXA/VXC/Palette/Material/Display/Green",
    "VXA/VXC/Palette/Material/Display/Blue",
    "VXA/VXC/Palette/Material/Display/Alpha",
    "VXA/VXC/Palette/Material/Mechanical",
    "VXA/VXC/Palette/Material/Mechanical/MatModel",
    "VXA/VXC/Palette/Material/Mechanical/Elastic_Mod",
    "VXA/VXC/Palette/Material/Mechanical/Density",
    "VXA/VXC/Palette/Material/Mechanical/Poissons_Ratio",
    "VXA/VXC/Palette/Material/Mechanical/CTE",
    "VXA/VXC/Palette/Material/Mechanical/uStatic",
    "VXA/VXC/Palette/Material/Mechanical/uDynamic",
    "VXA/VXC/Palette/Material/Mechanical/Fixed",
    "VXA/VXC/Structure",
    "VXA/VXC/Structure/X_Voxels",
    "VXA/VXC/Structure/Y_Voxels",
    "VXA/VXC/Structure/Z_Voxels",
    "VXA/VXC/Structure/Data",
    "VXA/VXC/Structure/Data/Layer",
    "VXA/VXC/Structure/PhaseOffset",
    "VXA/VXC/Structure/PhaseOffset/Layer",
    "VXA/VXC/Structure/PhaseRadians",
    "VXA/VXC/Structure/PhaseRadians/Layer",
    "VXA/VXC/Structure/Amplitude",
    "VXA/VXC/Structure/Amplitude/Layer",
};

// VoxCAD / voxcraft / evosoro elements for features evovox does not model. Silent while they
// hold their neutral value (the feature is off); a warning otherwise.
struct Feature {
  std::string_view path;
  std::string_view neutral;
};
constexpr Feature kFeatures[] = {
    {"VXA/Simulator/EnableCilia", "0"},
    {"VXA/Simulator/EnableSignals", "0"},
    {"VXA/Simulator/AttachDetach/EnableAttach", "0"},
    {"VXA/Simulator/AttachDetach/EnableDetach", "0"},
    {"VXA/Environment/AggregateDragCoefficient", "0"},
    {"VXA/Environment/Boundary_Conditions/NumBCs", "0"},
    {"VXA/Environment/Fixed_Regions/NumFixed", "0"},
    {"VXA/Environment/Forced_Regions/NumForced", "0"},
    {"VXA/VXC/Lattice/X_Dim_Adj", "1"},
    {"VXA/VXC/Lattice/Y_Dim_Adj", "1"},
    {"VXA/VXC/Lattice/Z_Dim_Adj", "1"},
    {"VXA/VXC/Lattice/X_Line_Offset", "0"},
    {"VXA/VXC/Lattice/Y_Line_Offset", "0"},
    {"VXA/VXC/Lattice/X_Layer_Offset", "0"},
    {"VXA/VXC/Lattice/Y_Layer_Offset", "0"},
    {"VXA/VXC/Voxel/Vox_Name", "BOX"},
    {"VXA/VXC/Voxel/X_Squeeze", "1"},
    {"VXA/VXC/Voxel/Y_Squeeze", "1"},
    {"VXA/VXC/Voxel/Z_Squeeze", "1"},
    {"VXA/VXC/Palette/Material/MatType", "0"},
    {"VXA/VXC/Palette/Material/Mechanical/FailModel", "0"},
    {"VXA/VXC/Palette/Material/Mechanical/Sticky", "0"},
    {"VXA/VXC/Palette/Material/Mechanical/Cilia", "0"},
    {"VXA/VXC/Palette/Material/Mechanical/isPaceMaker", "0"},
    {"VXA/VXC/Palette/Material/Mechanical/MaterialTempPhase", "0"},
};

// Elements (with everything inside them) that are read as a whole above, or that only matter to
// other programs (GPU memory, recording, fitness, GUI state) or to switched-off features.
constexpr std::string_view kSubtreesNotScanned[] = {
    "VXA/GPU",
    "VXA/Simulator/Integration/Integrator",
    "VXA/Simulator/Collisions/ColSystem",
    "VXA/Simulator/Collisions/CollisionHorizon",
    "VXA/Simulator/AttachDetach/watchDistance",
    "VXA/Simulator/AttachDetach/boundingRadius",
    "VXA/Simulator/AttachDetach/SafetyGuard",
    "VXA/Simulator/AttachDetach/AttachCondition",
    "VXA/Simulator/Features",
    "VXA/Simulator/StopCondition/StopConditionFormula",
    "VXA/Simulator/StopCondition/InitCmTime",
    "VXA/Simulator/FitnessFunction",
    "VXA/Simulator/RecordHistory",
    "VXA/Simulator/SavePositionOfAllVoxels",
    "VXA/Simulator/MaxDistInVoxelLengthsToCountAsPair",
    "VXA/Simulator/GA",
    "VXA/Simulator/SurfMesh",
    "VXA/Environment/Boundary_Conditions/FRegion",
    "VXA/Environment/Fixed_Regions/FRegion",
    "VXA/Environment/Forced_Regions/FRegion",
    "VXA/VXC/Palette/Material/Mechanical/isMeasured",
    "VXA/VXC/Palette/Material/Mechanical/isTarget",
    "VXA/VXC/Palette/Material/Mechanical/Plastic_Mod",
    "VXA/VXC/Palette/Material/Mechanical/Yield_Stress",
    "VXA/VXC/Palette/Material/Mechanical/Fail_Stress",
    "VXA/VXC/Palette/Material/Mechanical/Fail_Strain",
    "VXA/VXC/Palette/Material/Mechanical/PaceMakerPeriod",
    "VXA/VXC/Palette/Material/Mechanical/signalValueDecay",
    "VXA/VXC/Palette/Material/Mechanical/signalTimeDelay",
    "VXA/VXC/Palette/Material/Mechanical/inactivePeriod",
};

template <typename Table>
bool contains(const Table& table, std::string_view path) {
  return std::find(std::begin(table), std::end(table), path) != std::end(table);
}

bool is_neutral(std::string_view value, std::string_view neutral) {
  const auto number = parse_number<double>(value);
  const auto neutral_number = parse_number<double>(neutral);
  if (number && neutral_number) return *number == *neutral_number;
  return trim(value) == neutral;
}

void warn_unrecognised(Reader& reader, pugi::xml_node node, const std::string& path) {
  for (const Feature& feature : kFeatures) {
    if (feature.path != path) continue;
    const std::string value = element_text(node);
    if (!is_neutral(value, feature.neutral))
      reader.warn(node, "not modelled, ignored (value " + in_quotes(trim(value)) + "; only " +
                            std::string(feature.neutral) + " has no effect)");
    return;
  }
  if (contains(kSubtreesNotScanned, path)) return;
  if (!contains(kInterpreted, path)) {
    reader.warn(node, "unknown element, ignored");
    return;
  }
  for (pugi::xml_node child : element_children(node)) warn_unrecognised(reader, child, path + "/" + child.name());
}

// ---------------------------------------------------------------------------------------------
// The scene

SceneDef interpret(Reader& reader, pugi::xml_node vxa) {
  SceneDef scene;
  Settings& settings = scene.settings;
  read_simulator(reader, vxa.child("Simulator"), settings);
  const Actuation actuation = read_environment(reader, vxa.child("Environment"), settings);
  const pugi::xml_node vxc = vxa.child("VXC");
  settings.voxel_size = reader.number_or(vxc.child("Lattice"), "Lattice_Dim", settings.voxel_size, Range::Positive);
  scene.materials = read_palette(reader, vxc);

  const Lattice lattice = read_structure(reader, vxa, scene.materials.size());
  if (!lattice.amplitudes.empty() && !actuation.varying)
    reader.warn(vxc.child("Structure").child("Amplitude"),
                "ignored: the temperature does not vary (TempEnabled and VaryTempEnabled are not both 1)");
  scene.lattice = lattice.size;
  const int nx = lattice.size[0], ny = lattice.size[1];
  for (std::size_t index = 0; index < lattice.materials.size(); ++index) {
    if (lattice.materials[index] == 0) continue;
    physics::VoxelDef voxel;
    const int i = static_cast<int>(index);
    voxel.cell = {i % nx, (i / nx) % ny, i / (nx * ny)};
    voxel.material = lattice.materials[index] - 1;
    if (actuation.varying)
      voxel.amplitude = lattice.amplitudes.empty() ? actuation.amplitude : lattice.amplitudes[index];
    if (!lattice.phase_radians.empty()) voxel.phase = lattice.phase_radians[index];
    else if (!lattice.phase_cycles.empty()) voxel.phase = kTwoPi * lattice.phase_cycles[index];
    scene.voxels.push_back(voxel);
  }
  warn_unrecognised(reader, vxa, "VXA");
  return scene;
}

}  // namespace

SceneDef read_vxa_string(const std::string& xml, const std::string& name_for_messages, const std::vector<XmlText>& vxds,
                         std::vector<std::string>* warnings) {
  Reader reader(name_for_messages, warnings);
  pugi::xml_document doc;
  parse_xml(doc, xml, name_for_messages, "VXA");
  for (const XmlText& vxd : vxds) apply_vxd(reader, doc, vxd);
  return interpret(reader, doc.document_element());
}

SceneDef read_vxa(const std::string& path, const std::vector<std::string>& vxd_paths,
                  std::vector<std::string>* warnings) {
  const std::string xml = read_file(path);
  std::vector<XmlText> vxds;
  for (const std::string& vxd_path : vxd_paths) vxds.push_back({vxd_path, read_text_file(vxd_path, "the VXD file")});
  return read_vxa_string(xml, path, vxds, warnings);
}

}  // namespace evovox::io
