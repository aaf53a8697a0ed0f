// Bad VXA input: each case fails with one InputError naming the file and the element.
#include <gtest/gtest.h>

#include "io/vxa_read.h"
#include "vxa_test_helpers.h"

namespace evovox::io {
namespace {

using testing::input_error;
using testing::vxa_data;

// The message of reading tests/data/vxa/<name>.
std::string error_reading(const std::string& name) {
  return input_error([&] { read_vxa(vxa_data(name)); });
}

// The message starts with the file, then names the element.
void expect_error(const std::string& name, const std::string& element_and_what) {
  EXPECT_EQ(error_reading(name), vxa_data(name) + ": " + element_and_what);
}

TEST(VxaErrors, MissingStructure) { expect_error("bad_missing_structure.vxa", "VXA/VXC/Structure: missing"); }

TEST(VxaErrors, MissingData) { expect_error("bad_missing_data.vxa", "VXA/VXC/Structure/Data: missing"); }

TEST(VxaErrors, MissingLayer) {
  expect_error("bad_missing_layer.vxa", "VXA/VXC/Structure/Data: expected 2 Layer elements (Z_Voxels), got 1");
}

TEST(VxaErrors, ExtraLayer) {
  expect_error("bad_extra_layer.vxa", "VXA/VXC/Structure/Data: expected 2 Layer elements (Z_Voxels), got 3");
}

TEST(VxaErrors, WrongLayerLength) {
  expect_error("bad_layer_length.vxa", "VXA/VXC/Structure/Data/Layer[2]: expected 6 values (X_Voxels*Y_Voxels), got 5");
}

TEST(VxaErrors, CharacterBelowZero) {
  expect_error("bad_layer_character.vxa", "VXA/VXC/Structure/Data/Layer[2]: invalid character '-' at position 5");
}

TEST(VxaErrors, MaterialBeyondThePalette) {
  expect_error("bad_material_index.vxa",
               "VXA/VXC/Structure/Data/Layer[2]: material 3 at cell (2,1,1) but the palette has 2 "
               "materials");
}

TEST(VxaErrors, UnsupportedMaterialModel) {
  expect_error("bad_matmodel.vxa",
               "VXA/VXC/Palette/Material[2]/Mechanical/MatModel: material model 1 is not "
               "supported (only 0, linear elastic)");
}

TEST(VxaErrors, NonZeroPoissonRatio) {
  expect_error("bad_poisson.vxa",
               "VXA/VXC/Palette/Material[2]/Mechanical/Poissons_Ratio: Poisson's ratio 0.35 is not "
               "supported: it must be 0 (volume effects are not modelled)");
}

TEST(VxaErrors, NotANumber) {
  expect_error("bad_number.vxa", "VXA/Simulator/Integration/DtFrac: expected a number, got 'fast'");
}

TEST(VxaErrors, NegativeVoxelSize) {
  expect_error("bad_negative.vxa", "VXA/VXC/Lattice/Lattice_Dim: must be > 0, got -0.01");
}

TEST(VxaErrors, BadBase64) { expect_error("bad_base64.vxa", "VXA/VXC/Structure/Data/Layer[2]: invalid base64 data"); }

TEST(VxaErrors, BadZlib) {
  const std::string message = error_reading("bad_zlib.vxa");
  EXPECT_PRED2(testing::contains, message,
               (vxa_data("bad_zlib.vxa") + ": VXA/VXC/Structure/Data/Layer[2]: invalid zlib data: "));
}

TEST(VxaErrors, ZlibLayerOfTheWrongLength) {
  expect_error("bad_zlib_length.vxa", "VXA/VXC/Structure/Data/Layer[2]: expected 6 values (X_Voxels*Y_Voxels), got 3");
}

TEST(VxaErrors, UnknownCompression) {
  expect_error("bad_compression.vxa",
               "VXA/VXC/Structure: Compression='RAW' is not supported (ASCII_READABLE, BASE64 or "
               "ZLIB)");
}

TEST(VxaErrors, ZeroDimension) {
  expect_error("bad_dimension.vxa", "VXA/VXC/Structure/Y_Voxels: must be between 1 and 16777216, got 0");
}

TEST(VxaErrors, HugeLatticeIsRefused) {
  const std::string xml = R"(<VXA><VXC><Structure><X_Voxels>16777216</X_Voxels>
    <Y_Voxels>16777216</Y_Voxels><Z_Voxels>16777216</Z_Voxels></Structure></VXC></VXA>)";
  EXPECT_EQ(input_error([&] { read_vxa_string(xml, "huge.vxa"); }),
            "huge.vxa: VXA/VXC/Structure: X_Voxels*Y_Voxels*Z_Voxels is more than 16777216 cells");
}

TEST(VxaErrors, PhaseOffsetLayerOfTheWrongLength) {
  expect_error("bad_phase_count.vxa",
               "VXA/VXC/Structure/PhaseOffset/Layer[2]: expected 6 values (X_Voxels*Y_Voxels), got 5");
}

TEST(VxaErrors, PhaseOffsetNotANumber) {
  expect_error("bad_phase_value.vxa", "VXA/VXC/Structure/PhaseOffset/Layer[2]: value 3: expected a number, got 'x'");
}

TEST(VxaErrors, UnsupportedStopFormula) {
  expect_error("bad_stop_formula.vxa",
               "VXA/Simulator/StopCondition/StopConditionFormula: only the formula "
               "<mtSUB><mtVAR>t</mtVAR><mtCONST>c</mtCONST></mtSUB> (stop at t = c) is supported");
}

TEST(VxaErrors, UnsupportedStopType) {
  expect_error("bad_stop_type.vxa",
               "VXA/Simulator/StopCondition/StopConditionType: stop condition type 5 is not "
               "supported (2 = simulated time in seconds, 0 = none)");
}

TEST(VxaErrors, UnknownDragMode) {
  expect_error("bad_drag_mode.vxa",
               "VXA/Environment/Fluid/DragMode: expected two-sided or one-sided (or 0 or 1), got "
               "'sideways'");
}

TEST(VxaErrors, WrongRoot) { expect_error("bad_root.vxa", "root element is <VXD>, expected <VXA>"); }

TEST(VxaErrors, MalformedXml) {
  const std::string message = error_reading("malformed.vxa");
  EXPECT_PRED2(testing::contains, message, (vxa_data("malformed.vxa") + ": malformed XML at offset "));
  EXPECT_PRED2(testing::contains, message, ("(line 5, column "));
  EXPECT_PRED2(testing::contains, message, ("Start-end tags mismatch"));
}

TEST(VxaErrors, UnreadableFile) {
  const std::string path = vxa_data("no_such_scene.vxa");
  EXPECT_EQ(input_error([&] { read_vxa(path); }), path + ": cannot read the scene file: No such file or directory");
}

TEST(VxaErrors, DirectoryIsUnreadable) {
  const std::string path = vxa_data("");
  EXPECT_PRED2(testing::contains, input_error([&] { read_vxa(path); }), (path + ": "));
}

TEST(VxaErrors, EmptyInput) {
  EXPECT_PRED2(testing::contains, input_error([&] { read_vxa_string("", "empty.vxa"); }), ("empty.vxa: "));
}

}  // namespace
}  // namespace evovox::io
