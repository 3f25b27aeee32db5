// Unit test of features.range_filter with the SDK's test kit (<rslam/testing.hpp>): the plugin
// class driven directly — its schema's defaults plus overrides, a recording Context and Emitter.
#include <gtest/gtest.h>
#include <rslam/testing.hpp>

#include "range_filter.hpp"

namespace rt = rslam::testing;

TEST(RangeFilter, KeepsThePointsInsideTheBoundsAndCountsTheRest) {
  example::RangeFilter filter;
  rt::TestContext context;
  filter.configure(rt::defaultParams<example::RangeFilter>({{"max_range_m", 5.0}}), context);
  rslam::RadarCloud cloud;
  cloud.stamp_ns = 42;
  cloud.push_back(Eigen::Vector3f(0.5f, 0.0f, 0.0f), 0.0f, 10.0f);  // too close (min_range_m 1 m)
  cloud.push_back(Eigen::Vector3f(3.0f, 0.0f, 0.0f), 0.5f, 10.0f);  // kept
  cloud.push_back(Eigen::Vector3f(9.0f, 0.0f, 0.0f), 0.0f, 10.0f);  // too far
  rt::RecordingEmitter out;
  filter.process(0, rslam::makeMessage(cloud.stamp_ns, cloud), out);
  ASSERT_EQ(out.by_port[0].size(), 1u);
  const auto* kept = out.by_port[0][0].get<rslam::RadarCloud>();
  ASSERT_NE(kept, nullptr);
  ASSERT_EQ(kept->size(), 1u);
  EXPECT_FLOAT_EQ(kept->doppler_mps[0], 0.5f);
  EXPECT_EQ(context.counter("points_in"), 3.0);
  EXPECT_EQ(context.counter("points_dropped"), 2.0);
}

TEST(RangeFilter, RefusesBoundsThatKeepNothing) {
  example::RangeFilter filter;
  rt::TestContext context;
  EXPECT_THROW(filter.configure(rt::defaultParams<example::RangeFilter>({{"max_range_m", 0.5}}), context),
               std::invalid_argument);
}
