// Every element that docs/vxa.md lists reaches the simulation. Each case edits one element of a
// small base scene (a 4x2x2 block of one actuated material resting on the floor), reads both
// texts, simulates both for at most 0.2 s and asserts that one measured number moves the way the
// element's meaning says. Were the element ignored, both runs would give the same number and the
// case would fail. docs/vxa.md ("Which test covers each element") maps elements to cases.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "io/base64.h"
#include "io/vxa_read.h"
#include "io/vxa_write.h"
#include "physics/measure.h"
#include "physics/model.h"
#include "physics/state.h"
#include "physics/step.h"

namespace evovox::io {
namespace {

using physics::SceneDef;
using physics::Vec3;

constexpr double kTime = 0.1;  // s simulated by each measurement

// A 4 x 2 x layers lattice.
std::string structure(const std::string& compression, const std::vector<std::string>& layers) {
  std::string xml = "<Structure Compression=\"" + compression +
                    "\"><X_Voxels>4</X_Voxels><Y_Voxels>2</Y_Voxels><Z_Voxels>" + std::to_string(layers.size()) +
                    "</Z_Voxels><Data>";
  for (const std::string& layer : layers) xml += "<Layer>" + layer + "</Layer>";
  return xml + "</Data></Structure>";
}

const std::string kBlock = structure("ASCII_READABLE", {"11111111", "11111111"});
// A 4x2 slab on the floor and, one empty layer above it, a 2x2 block that falls onto it.
const std::string kTwoBodies = structure("ASCII_READABLE", {"11111111", "00000000", "01100110"});

// The base scene: every element that later cases edit is given, with a value that is not the
// default where the cases need room on both sides.
const std::string kBase = R"(<VXA Version="1.1">
 <Simulator>
  <Integration><DtFrac>0.9</DtFrac></Integration>
  <Damping><BondDampingZ>0.1</BondDampingZ><ColDampingZ>0.2</ColDampingZ><SlowDampingZ>0</SlowDampingZ></Damping>
  <Collisions><SelfColEnabled>0</SelfColEnabled></Collisions>
  <AttachDetach><EnableCollision>0</EnableCollision></AttachDetach>
  <EnableExpansion>1</EnableExpansion>
  <StopCondition><StopConditionType>2</StopConditionType><StopConditionValue>0.1</StopConditionValue></StopCondition>
  <Evovox><MaxSpeed>100</MaxSpeed><MaxStrain>100</MaxStrain><CollisionMargin>0.5</CollisionMargin></Evovox>
 </Simulator>
 <Environment>
  <Gravity><GravEnabled>1</GravEnabled><GravAcc>-9.81</GravAcc><FloorEnabled>1</FloorEnabled></Gravity>
  <Thermal><TempEnabled>1</TempEnabled><VaryTempEnabled>1</VaryTempEnabled><TempBase>25</TempBase>
   <TempAmplitude>10</TempAmplitude><TempPeriod>0.05</TempPeriod></Thermal>
 </Environment>
 <VXC Version="0.94">
  <Lattice><Lattice_Dim>0.01</Lattice_Dim></Lattice>
  <Palette><Material ID="1"><Name>Muscle</Name>
   <Display><Red>1</Red><Green>0</Green><Blue>0</Blue><Alpha>1</Alpha></Display>
   <Mechanical><MatModel>0</MatModel><Elastic_Mod>1e6</Elastic_Mod><Density>1000</Density>
    <Poissons_Ratio>0</Poissons_Ratio><CTE>0.01</CTE><uStatic>1</uStatic><uDynamic>0.5</uDynamic>
    <Fixed>0</Fixed></Mechanical></Material></Palette>
  )" + kBlock + "\n </VXC>\n</VXA>\n";

struct Edit {
  std::string from, to;
};

// The text with every occurrence of `from` replaced; `from` must occur.
std::string edited(std::string xml, const Edit& edit) {
  std::size_t at = xml.find(edit.from);
  EXPECT_NE(at, std::string::npos) << "not in the scene: " << edit.from;
  for (; at != std::string::npos; at = xml.find(edit.from, at + edit.to.size()))
    xml.replace(at, edit.from.size(), edit.to);
  return xml;
}

std::string edited(std::string xml, const std::vector<Edit>& edits) {
  for (const Edit& edit : edits) xml = edited(std::move(xml), edit);
  return xml;
}

// ---------------------------------------------------------------------------------------------
// Simulation and measurements

struct Sim {
  physics::Model m;
  physics::State st;
  bool ok = true;  // not diverged
};

// Simulates the scene for kTime, calling each(run) after every step.
template <typename Each>
Sim simulate(const SceneDef& scene, Each each) {
  Sim r{physics::compile_model(scene), {}};
  r.st = physics::make_state(r.m);
  while (r.ok && r.st.t < kTime) {
    r.ok = physics::step(r.m, r.st);
    each(r);
  }
  return r;
}
Sim simulate(const SceneDef& scene) {
  return simulate(scene, [](const Sim&) {});
}

// The scene with every voxel starting at velocity v (VXA has no element for it).
SceneDef pushed(SceneDef scene, Vec3 v) {
  for (physics::VoxelDef& voxel : scene.voxels) voxel.velocity = {v.x, v.y, v.z};
  return scene;
}

// The scene without actuation (the friction and sag measurements want a block at rest).
SceneDef still(SceneDef scene) {
  for (physics::VoxelDef& voxel : scene.voxels) voxel.amplitude = 0;
  return scene;
}

Vec3 com(const Sim& r) { return physics::centre_of_mass(r.m, r.st); }
double com_z(const Sim& r) { return com(r).z; }

double com_velocity_z(const Sim& r) {
  double p = 0, mass = 0;
  for (int i = 0; i < r.m.n_voxels; ++i) p += r.st.lin_mom[i].z, mass += r.m.mass[i];
  return p / mass;
}

// Distance between the outermost voxel centres along x.
double length_x(const Sim& r) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (int i = 0; i < r.m.n_voxels; ++i) lo = std::min(lo, r.st.position[i].x), hi = std::max(hi, r.st.position[i].x);
  return hi - lo;
}

template <typename F>
double largest(const SceneDef& scene, F f) {
  double best = -HUGE_VAL;
  simulate(scene, [&](const Sim& r) { best = std::max(best, f(r)); });
  return best;
}

template <typename F>
double mean(const SceneDef& scene, F f) {
  double sum = 0;
  const Sim r = simulate(scene, [&](const Sim& run) { sum += f(run); });
  return sum / static_cast<double>(r.st.step);
}

// The measurements: each takes the scene as read and returns one number.

// The simulation's length: the caller steps until the scene's duration (the stop condition);
// here at most 2 kTime.
double steps_to_duration(SceneDef scene) {
  const physics::Model m = physics::compile_model(scene);
  physics::State st = physics::make_state(m);
  physics::run_until(m, st, std::min(scene.settings.duration, 2 * kTime));
  return static_cast<double>(st.step);
}

double final_height(SceneDef scene) { return com_z(simulate(scene)); }
// Not actuated: the mean height, lower the more the block sags under its weight.
double sag_height(SceneDef scene) { return mean(still(scene), com_z); }
double weight(SceneDef scene) {  // gravity energy m g z, at the end
  const Sim r = simulate(scene);
  return physics::gravity_energy(r.m, r.st);
}
double com_x(SceneDef scene) { return com(simulate(scene)).x; }

// Thrown upwards at 0.2 m/s: the height at the end, and the highest point.
double rise(SceneDef scene) { return com_z(simulate(pushed(scene, {0, 0, 0.2}))); }
double peak_height(SceneDef scene) { return largest(pushed(scene, {0, 0, 0.2}), com_z); }
// Thrown at the floor at 0.3 m/s: the fastest upward speed after the impact.
double rebound(SceneDef scene) { return largest(pushed(scene, {0, 0, -0.3}), com_velocity_z); }
// Not actuated and pushed along x at 0.2 m/s: where it ends up.
double slide(SceneDef scene) { return com(simulate(pushed(still(scene), {0.2, 0, 0}))).x; }

// Not actuated, under a constant force along x of 0.3 of its weight: held by static friction
// (uStatic above 0.3) or creeping (below).
double creep(SceneDef scene) {
  for (physics::VoxelDef& v : scene.voxels) v.ext_force = {0.3 * 9.81 * 1e-3, 0, 0};
  return com(simulate(still(scene))).x;
}

// The two halves (x < 2, x >= 2) pushed apart at 0.1 m/s: the internal kinetic energy over time.
double internal_motion(SceneDef scene) {
  for (physics::VoxelDef& v : scene.voxels) v.velocity = {v.cell[0] < 2 ? -0.1 : 0.1, 0, 0};
  double sum = 0;
  simulate(scene, [&](const Sim& r) { sum += physics::kinetic_energy(r.m, r.st) * r.m.dt; });
  return sum;
}

// How far the voxels have moved from where they started, in all.
double displacement(SceneDef scene) {
  const Sim r = simulate(scene);
  double sum = 0;
  for (int i = 0; i < r.m.n_voxels; ++i) {
    const Vec3 d = r.st.position[i] - r.m.initial_position[i];
    sum += std::sqrt(dot(d, d));
  }
  return sum;
}

// The block's length along x: its range over the run, its largest and its mean value.
double swing(SceneDef scene) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  simulate(scene, [&](const Sim& r) { lo = std::min(lo, length_x(r)), hi = std::max(hi, length_x(r)); });
  return hi - lo;
}
double max_length(SceneDef scene) { return largest(scene, length_x); }
double mean_length(SceneDef scene) { return mean(scene, length_x); }

// When the block first grows by 5 % (half its peak expansion in the base scene).
double growth_time(SceneDef scene) {
  const double rest = (scene.lattice[0] - 1) * scene.settings.voxel_size;
  double when = kTime;
  simulate(scene, [&](const Sim& r) {
    if (when == kTime && length_x(r) > 1.05 * rest) when = r.st.t;
  });
  return when;
}

// The height of the last body (the falling block of kTwoBodies) at the end.
double top_height(const Sim& r) { return physics::body_centres(r.m, r.st).back().z; }
double top_body_height(SceneDef scene) { return top_height(simulate(scene)); }

double diverges(SceneDef scene) { return simulate(scene).ok ? 0.0 : 1.0; }

// ---------------------------------------------------------------------------------------------
// The cases

enum Expect { kLess = -1, kSame = 0, kMore = 1 };  // the changed scene's number against the base's

struct FieldCase {
  const char* element;  // the test's name: the element (docs/vxa.md) and what is shown
  Edit change;          // applied to the base scene
  double (*measure)(SceneDef);
  Expect expect;
  std::vector<Edit> setup = {};  // applied to both scenes first
};

void PrintTo(const FieldCase& c, std::ostream* os) { *os << c.element; }

// Per-voxel number layers (PhaseOffset, PhaseRadians, Amplitude): the same layer twice.
std::string number_layers(const std::string& name, const std::string& layer) {
  return "<" + name + "><Layer>" + layer + "</Layer><Layer>" + layer + "</Layer></" + name + ">";
}
Edit add_to_structure(const std::string& element) { return {"</Structure>", element + "</Structure>"}; }
Edit add_to_environment(const std::string& element) { return {"</Environment>", element + "</Environment>"}; }

const std::string kAntiphaseCycles = number_layers("PhaseOffset", "0,0,0.5,0.5,0,0,0.5,0.5");
const Edit kAntiphase = add_to_structure(kAntiphaseCycles);
const Edit kTwoBodyScene = {kBlock, kTwoBodies};
const Edit kLightBody = {"<Density>1000<", "<Density>500<"};
const Edit kFluid = add_to_environment(
    "<Fluid><Density>2000</Density><DragCoefficient>1</DragCoefficient><DragMode>two-sided</DragMode></Fluid>");
const Edit kFluidEnvironment = add_to_environment("<FluidEnvironment>1</FluidEnvironment>");
const Edit kLegacyAmplitude = {"<TempAmplitude>10</TempAmplitude>", "<TempAmp>35</TempAmp>"};
const Edit kSecondMaterial = {
    "</Palette>", R"(<Material><Name>Passive</Name><Mechanical><CTE>0</CTE></Mechanical></Material></Palette>)"};
const std::string kPi = "3.141592653589793";

const FieldCase kCases[] = {
    // Simulator
    {"DtFrac", {"<DtFrac>0.9<", "<DtFrac>0.5<"}, steps_to_duration, kMore},
    {"BondDampingZ", {"<BondDampingZ>0.1<", "<BondDampingZ>1<"}, internal_motion, kLess},
    {"ColDampingZ", {"<ColDampingZ>0.2<", "<ColDampingZ>1<"}, rebound, kLess},
    {"SlowDampingZ", {"<SlowDampingZ>0<", "<SlowDampingZ>0.01<"}, peak_height, kLess},
    {"EnableCollision", {"<EnableCollision>0<", "<EnableCollision>1<"}, top_body_height, kMore, {kTwoBodyScene}},
    {"SelfColEnabled", {"<SelfColEnabled>0<", "<SelfColEnabled>1<"}, top_body_height, kMore, {kTwoBodyScene}},
    {"EnableExpansion", {"<EnableExpansion>1<", "<EnableExpansion>0<"}, max_length, kLess},
    // The stop condition says where the caller stops (it runs to settings.duration): what it changes
    // in the simulation is the number of steps run.
    {"StopConditionValue", {"<StopConditionValue>0.1<", "<StopConditionValue>0.05<"}, steps_to_duration, kLess},
    {"StopConditionTypeNone", {"<StopConditionType>2<", "<StopConditionType>0<"}, steps_to_duration, kMore},
    {"StopConditionFormula",
     {"<StopConditionType>2</StopConditionType><StopConditionValue>0.1</StopConditionValue>",
      "<StopConditionFormula><mtSUB><mtVAR>t</mtVAR><mtCONST>0.05</mtCONST></mtSUB></StopConditionFormula>"},
     steps_to_duration,
     kLess},
    {"MaxSpeed", {"<MaxSpeed>100<", "<MaxSpeed>0.01<"}, diverges, kMore},
    {"MaxStrain", {"<MaxStrain>100<", "<MaxStrain>1e-6<"}, diverges, kMore},
    // Gravity
    {"GravEnabled", {"<GravEnabled>1<", "<GravEnabled>0<"}, rise, kMore},
    {"GravAcc", {"<GravAcc>-9.81<", "<GravAcc>-20<"}, peak_height, kLess},
    {"FloorEnabled", {"<FloorEnabled>1<", "<FloorEnabled>0<"}, final_height, kLess},
    // Degrees, uphill along +x: at 60 deg (tan 1.7 above uStatic 1) the block slides down, to -x.
    {"FloorSlope", {"<FloorEnabled>1<", "<FloorSlope>60</FloorSlope><FloorEnabled>1<"}, com_x, kLess},
    // Temperature
    {"TempEnabled", {"<TempEnabled>1<", "<TempEnabled>0<"}, swing, kLess},
    {"VaryTempEnabledOffExpands", {"<VaryTempEnabled>1<", "<VaryTempEnabled>0<"}, mean_length, kMore},
    {"VaryTempEnabledOffIsSteady", {"<VaryTempEnabled>1<", "<VaryTempEnabled>0<"}, swing, kLess},
    {"TempAmplitude", {"<TempAmplitude>10<", "<TempAmplitude>20<"}, swing, kMore},
    {"TempPeriod", {"<TempPeriod>0.05<", "<TempPeriod>0.025<"}, growth_time, kLess},
    // TempAmp 35 is TempBase 25 + amplitude 10: exactly the base scene's actuation.
    {"TempAmpIsTempBasePlusAmplitude", kLegacyAmplitude, swing, kSame},
    {"TempBaseOffsetsTempAmp", {"<TempBase>25<", "<TempBase>15<"}, swing, kMore, {kLegacyAmplitude}},
    // Not that TempBase is read (the case above is), but that it heats nothing by itself.
    {"TempBaseHeatsNothing", {"<TempBase>25<", "<TempBase>100<"}, swing, kSame},
    {"TempOffset", {"</Thermal>", "<TempOffset>5</TempOffset></Thermal>"}, mean_length, kMore},
    // Fluid: 2000 kg/m^3 lifts the 1000 kg/m^3 block (buoyancy); drag slows its rise. One-sided
    // drag, only the top faces of a rising block resist: half the drag.
    {"Fluid", kFluid, final_height, kMore},
    {"FluidEnabled", {"<Fluid>", "<Fluid><Enabled>0</Enabled>"}, final_height, kLess, {kFluid}},
    {"FluidDensity", {"<Density>2000<", "<Density>3000<"}, final_height, kMore, {kFluid}},
    {"FluidDragCoefficient", {"<DragCoefficient>1<", "<DragCoefficient>3<"}, final_height, kLess, {kFluid}},
    {"FluidDragMode", {"two-sided", "one-sided"}, final_height, kMore, {kFluid}},
    // evosoro's flag: fresh water lifts a 500 kg/m^3 block.
    {"FluidEnvironment", kFluidEnvironment, final_height, kMore, {kLightBody}},
    {"FluidEnvironmentFluidDensity",
     {"<FluidEnvironment>1<", "<FluidEnvironment><FluidDensity>2000</FluidDensity><"},
     final_height,
     kMore,
     {kLightBody, kFluidEnvironment}},
    {"FluidWinsOverFluidEnvironment",
     add_to_environment("<Fluid><Enabled>0</Enabled></Fluid>"),
     final_height,
     kLess,
     {kLightBody, kFluidEnvironment}},
    // Lattice and materials
    {"LatticeDim", {"<Lattice_Dim>0.01<", "<Lattice_Dim>0.02<"}, com_x, kMore},
    {"ElasticModDt", {"<Elastic_Mod>1e6<", "<Elastic_Mod>1e7<"}, steps_to_duration, kMore},
    {"ElasticModSag", {"<Elastic_Mod>1e6<", "<Elastic_Mod>1e7<"}, sag_height, kMore},
    {"Density", {"<Density>1000<", "<Density>2000<"}, weight, kMore},
    {"CTE", {"<CTE>0.01<", "<CTE>0<"}, swing, kLess},
    {"uStatic", {"<uStatic>1<", "<uStatic>0.1<"}, creep, kMore},
    {"uDynamic", {"<uDynamic>0.5<", "<uDynamic>1<"}, slide, kLess},
    {"Fixed", {"<Fixed>0<", "<Fixed>1<"}, displacement, kLess},
    {"PaletteOrder", {"11111111", "22222222"}, swing, kLess, {kSecondMaterial}},
    // Structure: the same 8 values per layer as 8 x 1 instead of 4 x 2; four layers instead of two
    {"XYVoxels", {"<X_Voxels>4</X_Voxels><Y_Voxels>2<", "<X_Voxels>8</X_Voxels><Y_Voxels>1<"}, com_x, kMore},
    {"ZVoxels",
     {kBlock, structure("ASCII_READABLE", {"11111111", "11111111", "11111111", "11111111"})},
     final_height,
     kMore},
    {"DataEmptyCells", {"11111111", "11110000"}, weight, kLess},
    {"PhaseOffset", kAntiphase, swing, kLess},
    {"PhaseOffsetIsInCycles",  // 0.5 cycles is pi radians exactly
     {kAntiphaseCycles, number_layers("PhaseRadians", "0,0," + kPi + "," + kPi + ",0,0," + kPi + "," + kPi)},
     swing,
     kSame,
     {kAntiphase}},
    {"PhaseRadians", add_to_structure(number_layers("PhaseRadians", "0,0,3,3,0,0,3,3")), swing, kLess},
    {"PhaseRadiansOverPhaseOffset",
     add_to_structure(number_layers("PhaseRadians", "0,0,0,0,0,0,0,0")),
     swing,
     kMore,
     {kAntiphase}},
    {"Amplitude", add_to_structure(number_layers("Amplitude", "20,20,20,20,20,20,20,20")), swing, kMore},
};

class VxaFieldsElement : public ::testing::TestWithParam<FieldCase> {};

TEST_P(VxaFieldsElement, ChangesTheSimulation) {
  const FieldCase& c = GetParam();
  const std::string base = edited(kBase, c.setup);
  std::vector<std::string> warnings;
  const double before = c.measure(read_vxa_string(base, "base.vxa", {}, &warnings));
  const double after = c.measure(read_vxa_string(edited(base, c.change), "changed.vxa", {}, &warnings));
  for (const std::string& w : warnings) EXPECT_EQ(w.find("unknown element"), std::string::npos) << w;
  if (c.expect == kMore) {
    EXPECT_GT(after, before);
  } else if (c.expect == kLess) {
    EXPECT_LT(after, before);
  } else {
    EXPECT_EQ(after, before);
  }
}

INSTANTIATE_TEST_SUITE_P(VxaFields, VxaFieldsElement, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.element); });

// ---------------------------------------------------------------------------------------------
// Elements that need more than one number

// The final positions of every voxel, bit for bit.
std::vector<double> final_positions(const SceneDef& scene) {
  const Sim r = simulate(scene);
  std::vector<double> out;
  for (int i = 0; i < r.m.n_voxels; ++i)
    for (double c : {r.st.position[i].x, r.st.position[i].y, r.st.position[i].z}) out.push_back(c);
  return out;
}

std::string zlib_base64(const std::vector<unsigned char>& bytes) {
  std::vector<unsigned char> out(compressBound(bytes.size()));
  uLongf size = out.size();
  EXPECT_EQ(compress(out.data(), &size, bytes.data(), bytes.size()), Z_OK);
  out.resize(size);
  return base64_encode(out);
}

// A block with holes (so that the values matter) in each encoding.
std::string encoded_block(const std::string& compression, std::string (*encode)(const std::vector<unsigned char>&)) {
  const std::vector<unsigned char> bottom(8, 1), top = {0, 1, 1, 0, 0, 1, 1, 0};
  return edited(kBase, Edit{kBlock, structure(compression, {encode(bottom), encode(top)})});
}

TEST(VxaFields, CompressionGivesTheSameSimulationBitForBit) {
  const auto ascii = [](const std::vector<unsigned char>& bytes) {
    std::string s;
    for (unsigned char b : bytes) s += static_cast<char>('0' + b);
    return s;
  };
  const auto base64 = [](const std::vector<unsigned char>& bytes) { return base64_encode(bytes); };
  const std::vector<double> want = final_positions(read_vxa_string(encoded_block("ASCII_READABLE", ascii), "a"));
  EXPECT_EQ(want.size(), 3u * 12u);
  EXPECT_NE(want, final_positions(read_vxa_string(kBase, "full block")));
  EXPECT_EQ(final_positions(read_vxa_string(encoded_block("BASE64", base64), "b")), want);
  EXPECT_EQ(final_positions(read_vxa_string(encoded_block("ZLIB", zlib_base64), "z")), want);
}

// The margin decides how often contacts are searched for, not what they do.
TEST(VxaFields, CollisionMarginChangesTheRebuildsNotTheResult) {
  const std::string colliding = edited(kBase, {kTwoBodyScene, {"<SelfColEnabled>0<", "<SelfColEnabled>1<"}});
  const Sim wide = simulate(read_vxa_string(colliding, "wide"));
  const Edit narrower = {"<CollisionMargin>0.5<", "<CollisionMargin>0.05<"};
  const Sim narrow = simulate(read_vxa_string(edited(colliding, narrower), "narrow"));
  EXPECT_GT(narrow.st.contact_rebuilds, wide.st.contact_rebuilds);
  EXPECT_NEAR(top_height(narrow), top_height(wide), 1e-5);  // 0.1 % of a voxel
}

TEST(VxaFields, VxdOverlayReachesTheSimulation) {
  const XmlText vxd = {"dt.vxd", R"(<VXD><DtFrac replace="VXA.Simulator.Integration.DtFrac">0.5</DtFrac></VXD>)"};
  EXPECT_GT(steps_to_duration(read_vxa_string(kBase, "base", {vxd})),
            steps_to_duration(read_vxa_string(kBase, "base")));
}

// Name and Display are appearance only: they reach the SceneDef and survive writing.
TEST(VxaFields, NameAndColourReachTheSceneAndRoundTrip) {
  const SceneDef scene = read_vxa_string(kBase, "base");
  const SceneDef back = read_vxa_string(write_vxa_string(scene), "written");
  for (const SceneDef* s : {&scene, &back}) {
    EXPECT_EQ(s->materials.at(0).name, "Muscle");
    EXPECT_EQ(s->materials.at(0).rgba, (std::array<float, 4>{1, 0, 0, 1}));
  }
}

}  // namespace
}  // namespace evovox::io
