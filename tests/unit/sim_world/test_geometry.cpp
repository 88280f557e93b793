#include <gtest/gtest.h>

#include <cmath>

#include "sim_hal/world/geometry.hpp"

using namespace dvlc::sim;

TEST(Geometry, PointSegmentDistance) {
  EXPECT_NEAR(point_segment_distance({1, 1}, {0, 0}, {2, 0}), 1.0, 1e-12);
  EXPECT_NEAR(point_segment_distance({3, 0}, {0, 0}, {2, 0}), 1.0, 1e-12);
  EXPECT_NEAR(point_segment_distance({0, 0}, {1, 1}, {1, 1}), std::sqrt(2.0), 1e-12);
}

TEST(Geometry, SegmentIntersectionAndDistance) {
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  auto p = segment_intersection({0, 0}, {2, 2}, {0, 2}, {2, 0});
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, 1, 1e-12);
  EXPECT_NEAR(p->y, 1, 1e-12);
  EXPECT_FALSE(segments_intersect({0, 0}, {1, 0}, {0, 1}, {1, 1}));
  EXPECT_NEAR(segment_segment_distance({0, 0}, {1, 0}, {0, 1}, {1, 1}), 1.0, 1e-12);
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));  // collinear overlap
  EXPECT_NEAR(segment_segment_distance({0, 0}, {1, 0}, {2, 1}, {3, 1}), std::sqrt(2.0), 1e-12);
}

TEST(Geometry, RayHitsSegment) {
  auto t = ray_segment_hit({0, 0}, {1, 0}, {3, -1}, {3, 1});
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 3, 1e-12);
  EXPECT_FALSE(ray_segment_hit({0, 0}, {-1, 0}, {3, -1}, {3, 1}));
}

TEST(Geometry, Polygons) {
  const std::vector<Vec2> sq{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_TRUE(point_in_polygon({1, 1}, sq));
  EXPECT_FALSE(point_in_polygon({3, 1}, sq));
  EXPECT_NEAR(polygon_area(sq), 4, 1e-12);
  EXPECT_GT(polygon_signed_area(sq), 0);
  const Vec2 c = polygon_centroid(sq);
  EXPECT_NEAR(c.x, 1, 1e-12);
  EXPECT_NEAR(c.y, 1, 1e-12);
  EXPECT_EQ(point_polygon_distance({1, 1}, sq), 0);
  EXPECT_NEAR(point_polygon_distance({3, 1}, sq), 1, 1e-12);
  EXPECT_NEAR(segment_polygon_distance({3, -1}, {3, 3}, sq), 1, 1e-12);
  EXPECT_EQ(segment_polygon_distance({-1, 1}, {3, 1}, sq), 0);
  const std::vector<Vec2> far{{5, 0}, {6, 0}, {6, 1}};
  EXPECT_NEAR(polygon_polygon_distance(sq, far), 3, 1e-12);
}

TEST(Geometry, RotatedFootprint) {
  Object o;
  o.position = {1, 1};
  o.size = {2, 1};
  o.yaw = M_PI / 2;
  const auto fp = object_footprint(o);
  const Box b = bounds_of(fp);
  EXPECT_NEAR(b.lo.x, 0.5, 1e-12);
  EXPECT_NEAR(b.hi.x, 1.5, 1e-12);
  EXPECT_NEAR(b.lo.y, 0, 1e-12);
  EXPECT_NEAR(b.hi.y, 2, 1e-12);
  EXPECT_NEAR(polygon_area(fp), 2, 1e-12);
}
