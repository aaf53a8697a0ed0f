// Vec3Columns, QuatColumns: per-voxel 3-vectors and quaternions as columns, with element access
// that reads and writes like std::vector<Vec3>.
#include <gtest/gtest.h>

#include <vector>

#include "physics/vec3_columns.h"

namespace evovox::test {
namespace {

using physics::Quat;
using physics::QuatColumns;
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
  c[0] -= Vec3{1, 1, 1};
  c[0].y = -1;
  c[2] = c[1];  // assigns the value, not the reference
  c[1].x = 0;
  EXPECT_EQ(c.values(), (std::vector<double>{6, 0, 11, -1, 22, 22, 8, 33, 33}));  // x, y, z columns
  const Vec3Columns& read = c;
  const Vec3 v = read[2];
  EXPECT_EQ(v.x, 11.0);
  EXPECT_EQ(v.y, 22.0);
  EXPECT_EQ(v.z, 33.0);
  c.fill(Vec3{});
  EXPECT_EQ(c.values(), std::vector<double>(9, 0.0));
}

TEST(QuatColumns, StoresEveryWThenXThenYThenZAndElementsReadAndWriteThrough) {
  QuatColumns c;
  c.assign(2, Quat{});
  c[1] = Quat{0.5, -0.5, 0.25, 1};
  c[0].z = 3;
  EXPECT_EQ(c.values(), (std::vector<double>{1, 0.5, 0, -0.5, 0, 0.25, 3, 1}));  // w, x, y, z columns
  const QuatColumns& read = c;
  const Quat q = read[1];
  EXPECT_EQ(q.w, 0.5);
  EXPECT_EQ(q.x, -0.5);
  EXPECT_EQ(q.y, 0.25);
  EXPECT_EQ(q.z, 1.0);
  EXPECT_EQ(c.pointers()[0].z, 3.0);
  c.fill(Quat{});
  EXPECT_EQ(c.values(), (std::vector<double>{1, 1, 0, 0, 0, 0, 0, 0}));
}

}  // namespace
}  // namespace evovox::test
