// Vec3Columns: per-voxel 3-vectors as three columns, with element access that reads and writes
// like std::vector<Vec3>.
#include <gtest/gtest.h>

#include <vector>

#include "physics/vec3_columns.h"

namespace evovox::test {
namespace {

using physics::Vec3;
using physics::Vec3Columns;

TEST(Vec3Columns, StoresEveryXThenEveryYThenEveryZ) {
  const Vec3Columns c(std::vector<Vec3>{{1, 2, 3}, {4, 5, 6}});
  ASSERT_EQ(c.size(), 2);
  EXPECT_EQ(c.values(), (std::vector<double>{1, 4, 2, 5, 3, 6}));
  EXPECT_EQ(c.x()[1], 4.0);
  EXPECT_EQ(c.y()[0], 2.0);
  EXPECT_EQ(c.z()[1], 6.0);
}

TEST(Vec3Columns, ElementsReadAndWriteThrough) {
  Vec3Columns c;
  c.assign(3, Vec3{7, 8, 9});
  c[1] = Vec3{1, 2, 3};
  c[1] += Vec3{10, 20, 30};
  c[2] -= Vec3{7, 8, 9};
  c[0].y = -1;
  c[2] = c[1];  // assigns the value, not the reference
  c[1].x = 0;
  const Vec3Columns& read = c;
  const Vec3 a = read[0], b = read[1], d = read[2];
  EXPECT_EQ(a.x, 7.0);
  EXPECT_EQ(a.y, -1.0);
  EXPECT_EQ(a.z, 9.0);
  EXPECT_EQ(b.x, 0.0);
  EXPECT_EQ(b.y, 22.0);
  EXPECT_EQ(b.z, 33.0);
  EXPECT_EQ(d.x, 11.0);
  EXPECT_EQ(d.y, 22.0);
  EXPECT_EQ(d.z, 33.0);
  c.fill(Vec3{});
  EXPECT_EQ(c.values(), std::vector<double>(9, 0.0));
}

}  // namespace
}  // namespace evovox::test
