// Region membership and bounding boxes.
#include <gtest/gtest.h>

#include <cmath>

#include "perifrac/geometry/region.hpp"

namespace perifrac {
namespace {

RegionPtr make(auto shape) {
  auto r = std::make_shared<Region>();
  r->shape = std::move(shape);
  return r;
}

RegionPtr box2(double x0, double y0, double x1, double y1) {
  return make(BoxShape{Vec3(x0, y0, 0), Vec3(x1, y1, 0)});
}

RegionPtr disc(double cx, double cy, double radius, double inner = 0) {
  CylinderShape c;
  c.center = Vec3(cx, cy, 0);
  c.radius = radius;
  c.inner_radius = inner;
  return make(c);
}

RegionPtr polygon(std::initializer_list<std::pair<double, double>> points) {
  PolygonShape p;
  for (auto [x, y] : points) p.vertices.emplace_back(x, y, 0);
  return make(p);
}

Vec3 p2(double x, double y) { return Vec3(x, y, 0); }

TEST(Region, BoxIsInclusiveWithTolerance) {
  const RegionPtr b = box2(0, 0, 1, 2);
  EXPECT_TRUE(b->contains(p2(0.5, 1), 2));
  EXPECT_TRUE(b->contains(p2(0, 0), 2));  // corner
  EXPECT_TRUE(b->contains(p2(1, 2), 2));
  EXPECT_FALSE(b->contains(p2(1.001, 1), 2));
  EXPECT_FALSE(b->contains(p2(-1e-9, 1), 2));
  EXPECT_TRUE(b->contains(p2(-1e-9, 1), 2, 1e-6));
  EXPECT_TRUE(b->contains(Vec3(0.5, 1, 100), 2));  // z is ignored in 2D
}

TEST(Region, Box3DChecksZ) {
  const RegionPtr b = make(BoxShape{Vec3(0, 0, 0), Vec3(1, 1, 1)});
  EXPECT_TRUE(b->contains(Vec3(0.5, 0.5, 1), 3));
  EXPECT_FALSE(b->contains(Vec3(0.5, 0.5, 1.5), 3));
}

TEST(Region, DegenerateBoxSelectsALine) {
  const RegionPtr line = box2(0, 1, 1, 1);
  EXPECT_TRUE(line->contains(p2(0.3, 1), 2));
  EXPECT_FALSE(line->contains(p2(0.3, 1.01), 2));
}

TEST(Region, DiscAndAnnulus) {
  const RegionPtr d = disc(1, 1, 0.5);
  EXPECT_TRUE(d->contains(p2(1, 1), 2));
  EXPECT_TRUE(d->contains(p2(1.5, 1), 2));  // on the circle
  EXPECT_FALSE(d->contains(p2(1.36, 1.36), 2));
  const RegionPtr ring = disc(0, 0, 2, 1);
  EXPECT_FALSE(ring->contains(p2(0, 0), 2));  // the hole
  EXPECT_FALSE(ring->contains(p2(0.99, 0), 2));
  EXPECT_TRUE(ring->contains(p2(1, 0), 2));  // inner circle belongs to the ring
  EXPECT_TRUE(ring->contains(p2(0, 1.5), 2));
  EXPECT_TRUE(ring->contains(p2(0, -2), 2));
  EXPECT_FALSE(ring->contains(p2(2.01, 0), 2));
}

TEST(Region, Cylinder3DAlongAnAxis) {
  CylinderShape c;
  c.center = Vec3(1, 1, 1);
  c.axis = Vec3(1, 1, 0).normalized();
  c.radius = 0.5;
  c.axial_min = -1;
  c.axial_max = 2;
  const RegionPtr cyl = make(c);
  const Vec3 a = c.axis;
  const Vec3 side = Vec3(1, -1, 0).normalized();
  EXPECT_TRUE(cyl->contains(c.center, 3));
  EXPECT_TRUE(cyl->contains(c.center + 1.9 * a + 0.49 * side, 3));
  EXPECT_TRUE(cyl->contains(c.center + 2.0 * a, 3));  // end cap
  EXPECT_FALSE(cyl->contains(c.center + 2.01 * a, 3));
  EXPECT_FALSE(cyl->contains(c.center - 1.01 * a, 3));
  EXPECT_FALSE(cyl->contains(c.center + 0.51 * side, 3));
  EXPECT_TRUE(cyl->contains(c.center + 0.5 * Vec3::UnitZ(), 3));  // z is radial here
}

TEST(Region, Tube3D) {
  CylinderShape t;
  t.center = Vec3::Zero();
  t.axis = Vec3::UnitZ();
  t.radius = 2;
  t.inner_radius = 1;
  t.axial_min = 0;
  t.axial_max = 5;
  const RegionPtr tube = make(t);
  EXPECT_FALSE(tube->contains(Vec3(0, 0, 1), 3));
  EXPECT_FALSE(tube->contains(Vec3(0.5, 0.5, 1), 3));
  EXPECT_TRUE(tube->contains(Vec3(1.5, 0, 1), 3));
  EXPECT_TRUE(tube->contains(Vec3(0, -1, 5), 3));
  EXPECT_FALSE(tube->contains(Vec3(1.5, 0, -0.1), 3));
  EXPECT_FALSE(tube->contains(Vec3(0, 2.1, 1), 3));
}

TEST(Region, ConvexPolygon) {
  const RegionPtr tri = polygon({{0, 0}, {2, 0}, {0, 2}});
  EXPECT_TRUE(tri->contains(p2(0.5, 0.5), 2));
  EXPECT_TRUE(tri->contains(p2(1, 1), 2));  // on the hypotenuse
  EXPECT_TRUE(tri->contains(p2(0, 0), 2));  // vertex
  EXPECT_TRUE(tri->contains(p2(1, 0), 2));  // on an edge
  EXPECT_FALSE(tri->contains(p2(1.01, 1.01), 2));
  EXPECT_FALSE(tri->contains(p2(-0.1, 0.5), 2));
  EXPECT_FALSE(tri->contains(p2(3, 0), 2));  // on the line of an edge, beyond it
}

TEST(Region, ConcavePolygon) {
  // A U shape: the notch (1..2, 1..3) is outside.
  const RegionPtr u = polygon({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
  EXPECT_TRUE(u->contains(p2(0.5, 2), 2));
  EXPECT_TRUE(u->contains(p2(2.5, 2), 2));
  EXPECT_TRUE(u->contains(p2(1.5, 0.5), 2));
  EXPECT_FALSE(u->contains(p2(1.5, 2), 2));
  EXPECT_TRUE(u->contains(p2(1.5, 1), 2));  // bottom of the notch is an edge
  EXPECT_FALSE(u->contains(p2(1.5, 3), 2));
  // A ray through vertices (y = 1 and y = 3 pass through reflex/convex corners).
  EXPECT_TRUE(u->contains(p2(0.5, 1), 2));
  EXPECT_FALSE(u->contains(p2(-0.5, 1), 2));
  EXPECT_FALSE(u->contains(p2(3.5, 3), 2));
  // Clockwise order gives the same answer.
  const RegionPtr cw = polygon({{0, 3}, {1, 3}, {1, 1}, {2, 1}, {2, 3}, {3, 3}, {3, 0}, {0, 0}});
  EXPECT_FALSE(cw->contains(p2(1.5, 2), 2));
  EXPECT_TRUE(cw->contains(p2(2.5, 2), 2));
}

TEST(Region, UnionIsAny) {
  const RegionPtr u = make(UnionShape{{box2(0, 0, 1, 1), disc(3, 0, 0.5)}});
  EXPECT_TRUE(u->contains(p2(0.5, 0.5), 2));
  EXPECT_TRUE(u->contains(p2(3.2, 0), 2));
  EXPECT_FALSE(u->contains(p2(2, 0), 2));
}

TEST(Region, DifferenceRemovesBoundaryOfMinus) {
  DifferenceShape d;
  d.base = box2(0, 0, 4, 4);
  d.minus = {disc(2, 2, 1), box2(0, 0, 1, 1)};
  const RegionPtr r = make(d);
  EXPECT_TRUE(r->contains(p2(3.5, 0.5), 2));
  EXPECT_FALSE(r->contains(p2(2, 2), 2));    // in the hole
  EXPECT_FALSE(r->contains(p2(3, 2), 2));    // on the hole's circle: removed
  EXPECT_FALSE(r->contains(p2(1, 0.5), 2));  // on the cut box's edge: removed
  EXPECT_TRUE(r->contains(p2(3.01, 2), 2));
  EXPECT_FALSE(r->contains(p2(5, 5), 2));  // outside the base
}

TEST(Region, Everywhere) {
  const RegionPtr all = make(EverywhereShape{});
  EXPECT_TRUE(all->contains(Vec3(1e30, -1e30, 5), 3));
  Vec3 lo, hi;
  EXPECT_FALSE(all->bounds(lo, hi, 3));
}

TEST(Region, Bounds) {
  Vec3 lo, hi;
  ASSERT_TRUE(box2(0, -1, 2, 3)->bounds(lo, hi, 2));
  EXPECT_EQ(lo, Vec3(0, -1, 0));
  EXPECT_EQ(hi, Vec3(2, 3, 0));

  ASSERT_TRUE(disc(1, 2, 0.5, 0.2)->bounds(lo, hi, 2));
  EXPECT_EQ(lo, Vec3(0.5, 1.5, 0));
  EXPECT_EQ(hi, Vec3(1.5, 2.5, 0));

  CylinderShape c;  // along z from z = 1 to z = 4
  c.center = Vec3(0, 0, 1);
  c.radius = 2;
  c.axial_min = 0;
  c.axial_max = 3;
  ASSERT_TRUE(make(c)->bounds(lo, hi, 3));
  EXPECT_TRUE(lo.isApprox(Vec3(-2, -2, 1)));
  EXPECT_TRUE(hi.isApprox(Vec3(2, 2, 4)));

  c.axis = Vec3(1, 1, 0).normalized();  // tilted: the discs widen the box
  c.center = Vec3::Zero();
  ASSERT_TRUE(make(c)->bounds(lo, hi, 3));
  const double s = 3 / std::sqrt(2.0), e = 2 / std::sqrt(2.0);
  EXPECT_NEAR(lo.x(), -e, 1e-12);
  EXPECT_NEAR(hi.x(), s + e, 1e-12);
  EXPECT_NEAR(lo.z(), -2, 1e-12);
  EXPECT_NEAR(hi.z(), 2, 1e-12);

  ASSERT_TRUE(polygon({{0, 0}, {3, 1}, {1, 4}})->bounds(lo, hi, 2));
  EXPECT_EQ(lo, Vec3(0, 0, 0));
  EXPECT_EQ(hi, Vec3(3, 4, 0));

  ASSERT_TRUE(make(UnionShape{{box2(0, 0, 1, 1), disc(3, 0, 0.5)}})->bounds(lo, hi, 2));
  EXPECT_EQ(lo, Vec3(0, -0.5, 0));
  EXPECT_EQ(hi, Vec3(3.5, 1, 0));
  EXPECT_FALSE(make(UnionShape{{box2(0, 0, 1, 1), make(EverywhereShape{})}})->bounds(lo, hi, 2));

  DifferenceShape d;
  d.base = box2(0, 0, 4, 4);
  d.minus = {make(EverywhereShape{})};
  ASSERT_TRUE(make(d)->bounds(lo, hi, 2));  // the base bounds it
  EXPECT_EQ(hi, Vec3(4, 4, 0));
}

}  // namespace
}  // namespace perifrac
