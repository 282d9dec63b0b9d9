#include "mapping/forest.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/check.h"
#include "mapping/world_model.h"

namespace volohm::mapping {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(ForestOptions, DefaultIsValid) {
  EXPECT_NO_THROW(ForestOptions{}.Validate());
}

TEST(ForestOptions, RejectsBadValuesNamingThem) {
  ForestOptions o;
  o.density = 0;
  EXPECT_THAT([&] { o.Validate(); },
              ThrowsMessage<core::InputError>(HasSubstr(
                  "forest density = 0 trunks/m^2 is invalid; expected (0, "
                  "1]")));
  o = {};
  o.min_radius = 0.4;
  EXPECT_THAT([&] { o.Validate(); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("trunk radii [0.4, 0.3] m are invalid")));
  o = {};
  o.clearings = {{{0, 0}, 100}};  // the whole floor
  core::Rng rng(1);
  EXPECT_THAT([&] { ForestTrunks(o, rng); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("the clearings leave no room for 45 trunks")));
}

// The forest: 15 m x 15 m at 0.05-0.5 trunks a square metre.
TEST(ForestTrunks, PlacesDensityTimesAreaTrunksOutsideTheClearings) {
  for (const double density : {0.05, 0.2, 0.5}) {
    ForestOptions o;
    o.density = density;
    o.clearings = {{{1, 7.5}, 1.0}, {{14, 7.5}, 1.5}};
    core::Rng rng(9);
    const std::vector<Cylinder> trunks = ForestTrunks(o, rng);
    EXPECT_EQ(static_cast<long>(trunks.size()), std::lround(density * 15 * 15));
    for (const Cylinder& t : trunks) {
      EXPECT_TRUE((t.centre.array() >= 0).all() &&
                  (t.centre.array() <= 15).all())
          << t.centre.transpose();
      EXPECT_GE(t.radius, 0.1);
      EXPECT_LE(t.radius, 0.3);
      EXPECT_EQ(t.z_min, 0);
      EXPECT_EQ(t.z_max, 5);
      for (const Clearing& c : o.clearings) {
        EXPECT_GE((t.centre - c.centre).norm(), c.radius + t.radius);
      }
    }
  }
}

TEST(ForestTrunks, TheSeedDecidesTheForest) {
  const ForestOptions o;
  core::Rng a(4), b(4), c(5);
  const std::vector<Cylinder> first = ForestTrunks(o, a);
  const std::vector<Cylinder> again = ForestTrunks(o, b);
  const std::vector<Cylinder> other = ForestTrunks(o, c);
  ASSERT_EQ(first.size(), again.size());
  for (size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].centre, again[i].centre);
    EXPECT_EQ(first[i].radius, again[i].radius);
  }
  EXPECT_NE(first[0].centre, other[0].centre);
}

// FillCylinders sets exactly the voxels whose centres lie in a trunk; a
// sphere collides with the filled forest exactly when a voxel cube it touches
// is one of them (brute force over every voxel near the sphere).
TEST(ForestTrunks, FilledTrunksAndSphereCollisionsAgreeWithBruteForce) {
  ForestOptions o;
  o.max = {4, 4};
  o.height = 1.0;
  o.density = 0.5;
  core::Rng rng(2);
  const std::vector<Cylinder> trunks = ForestTrunks(o, rng);
  auto octree = std::make_shared<WorldModel>();
  octree->FillCylinders(trunks, WorldModel::Fill::kOccupied);
  const double res = octree->resolution();
  const auto in_trunk = [&](const Eigen::Vector3d& v) {
    for (const Cylinder& t : trunks) {
      if ((v.head<2>() - t.centre).norm() <= t.radius && v.z() >= t.z_min &&
          v.z() <= t.z_max) {
        return true;
      }
    }
    return false;
  };
  for (int i = -5; i < 45; ++i) {
    for (int j = -5; j < 45; ++j) {
      for (int k = -2; k < 12; ++k) {
        const Eigen::Vector3d v((i + 0.5) * res, (j + 0.5) * res,
                                (k + 0.5) * res);
        ASSERT_EQ(octree->At(v) == Occupancy::kOccupied, in_trunk(v))
            << v.transpose();
      }
    }
  }
  GroundTruthWorld world;
  world.SetStaticOctree(octree);
  core::Rng probe(3);
  int collisions = 0;
  for (int n = 0; n < 300; ++n) {
    const Eigen::Vector3d c(probe.Uniform(0, 4), probe.Uniform(0, 4),
                            probe.Uniform(0.2, 1.2));
    const double r = probe.Uniform(0.05, 0.4);
    bool brute = false;
    for (int i = -5; i < 45 && !brute; ++i) {
      for (int j = -5; j < 45 && !brute; ++j) {
        for (int k = -2; k < 12 && !brute; ++k) {
          const Eigen::Vector3d lo(i * res, j * res, k * res);
          const Eigen::Vector3d hi = lo + Eigen::Vector3d::Constant(res);
          const double d = (lo - c)
                               .cwiseMax(c - hi)
                               .cwiseMax(Eigen::Vector3d::Zero())
                               .norm();
          brute = d < r && in_trunk((lo + hi) / 2);
        }
      }
    }
    EXPECT_EQ(world.CollidesSphere(c, r), brute) << c.transpose() << " " << r;
    collisions += brute;
  }
  EXPECT_GT(collisions, 30);
  EXPECT_LT(collisions, 270);
}

}  // namespace
}  // namespace volohm::mapping
