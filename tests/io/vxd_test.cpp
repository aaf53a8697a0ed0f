// VXD overlays: replace= paths applied to the VXA before it is interpreted.
#include <gtest/gtest.h>

#include "io/vxa_read.h"
#include "vxa_test_helpers.h"

namespace evovox::io {
namespace {

using testing::input_error;
using testing::vxa_data;

TEST(Vxd, ReplacesAndCreatesPaths) {
  std::vector<std::string> warnings;
  const auto scene = read_vxa(vxa_data("ascii.vxa"), {vxa_data("overlay_settings.vxd")}, &warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(scene.settings.dt_frac, 0.25);       // dotted path, replaced
  EXPECT_EQ(scene.settings.gravity_acc, -1.62);  // slashed path, replaced
  EXPECT_TRUE(scene.settings.fluid.enabled);     // Environment/Fluid created
  EXPECT_EQ(scene.settings.fluid.density, 1.2);
  EXPECT_EQ(scene.settings.duration, 3.0);  // StopCondition replaced as a whole (renamed)
  EXPECT_EQ(scene.voxels.size(), 6u);       // the rest is the VXA's
}

TEST(Vxd, OverlaysApplyInOrder) {
  const auto a = read_vxa(vxa_data("ascii.vxa"), {vxa_data("overlay_settings.vxd"), vxa_data("overlay_dtfrac.vxd")});
  EXPECT_EQ(a.settings.dt_frac, 0.125);
  const auto b = read_vxa(vxa_data("ascii.vxa"), {vxa_data("overlay_dtfrac.vxd"), vxa_data("overlay_settings.vxd")});
  EXPECT_EQ(b.settings.dt_frac, 0.25);
}

TEST(Vxd, NestedReplaceIsFoundAndElementsWithoutOneWarn) {
  std::vector<std::string> warnings;
  const auto scene = read_vxa(vxa_data("ascii.vxa"), {vxa_data("overlay_dtfrac.vxd")}, &warnings);
  EXPECT_EQ(scene.settings.dt_frac, 0.125);
  const std::vector<std::string> expected = {vxa_data("overlay_dtfrac.vxd") +
                                             ": VXD/NoReplace: no replace= attribute, ignored"};
  EXPECT_EQ(warnings, expected);
}

TEST(Vxd, ReplacesTheStructure) {
  const auto scene = read_vxa(vxa_data("ascii.vxa"), {vxa_data("overlay_structure.vxd")});
  EXPECT_EQ(scene.lattice, (std::array<int, 3>{2, 1, 1}));
  ASSERT_EQ(scene.voxels.size(), 2u);
  EXPECT_EQ(scene.voxels[0].material, 1);
  EXPECT_EQ(scene.voxels[1].material, 0);
  EXPECT_EQ(scene.voxels[0].phase, 0.0);  // the VXA's PhaseOffset went with its Structure
}

TEST(Vxd, ErrorsInOverlaidElementsNameTheVxd) {
  const std::string message = input_error([] { read_vxa(vxa_data("ascii.vxa"), {vxa_data("overlay_bad_layer.vxd")}); });
  EXPECT_EQ(message, vxa_data("overlay_bad_layer.vxd") +
                         ": VXA/VXC/Structure/Data/Layer[1]: expected 6 values "
                         "(X_Voxels*Y_Voxels), got 5");
}

TEST(Vxd, ErrorsOutsideOverlaysNameTheVxa) {
  const std::string message =
      input_error([] { read_vxa(vxa_data("bad_poisson.vxa"), {vxa_data("overlay_settings.vxd")}); });
  EXPECT_EQ(message.rfind(vxa_data("bad_poisson.vxa") + ": VXA/VXC/Palette/Material[2]", 0), 0u) << message;
}

TEST(Vxd, PathMustStartAtVxa) {
  EXPECT_EQ(input_error([] { read_vxa(vxa_data("ascii.vxa"), {vxa_data("overlay_bad_path.vxd")}); }),
            vxa_data("overlay_bad_path.vxd") +
                ": VXD/DtFrac: replace='Simulator.Integration.DtFrac': the path must start with VXA");
}

TEST(Vxd, RootMustBeVxd) {
  EXPECT_EQ(input_error([] { read_vxa(vxa_data("ascii.vxa"), {vxa_data("overlay_bad_root.vxd")}); }),
            vxa_data("overlay_bad_root.vxd") + ": root element is <VXA>, expected <VXD>");
}

TEST(Vxd, UnreadableVxd) {
  const std::string path = vxa_data("no_such_overlay.vxd");
  EXPECT_EQ(input_error([&] { read_vxa(vxa_data("ascii.vxa"), {path}); }),
            path + ": cannot read the VXD file: No such file or directory");
}

TEST(Vxd, MalformedVxd) {
  const std::string message = input_error([] { read_vxa_string("<VXA/>", "a.vxa", {{"b.vxd", "<VXD><x></VXD>"}}); });
  EXPECT_EQ(message.rfind("b.vxd: malformed XML at offset ", 0), 0u) << message;
}

TEST(Vxd, EmptyPathComponent) {
  EXPECT_EQ(input_error([] {
              read_vxa_string("<VXA/>", "a.vxa", {{"b.vxd", R"(<VXD><x replace="VXA..x"/></VXD>)"}});
            }),
            "b.vxd: VXD/x: replace='VXA..x': empty path component");
}

TEST(Vxd, LaterOverlayReplacesAnEarlierOne) {
  // The first overlay's Structure is replaced by the second's: errors then name the second.
  const auto overlay = [](const char* layer) {
    return std::string(R"(<VXD><Structure replace="VXA.VXC.Structure"><X_Voxels>1</X_Voxels>)"
                       "<Y_Voxels>1</Y_Voxels><Z_Voxels>1</Z_Voxels><Data><Layer>") +
           layer + "</Layer></Data></Structure></VXD>";
  };
  const std::string good = overlay("0"), bad = overlay("00");
  EXPECT_EQ(input_error([&] {
              read_vxa_string("<VXA/>", "a.vxa", {{"good.vxd", good}, {"bad.vxd", bad}});
            }),
            "bad.vxd: VXA/VXC/Structure/Data/Layer: expected 1 values (X_Voxels*Y_Voxels), got 2");
}

}  // namespace
}  // namespace evovox::io
