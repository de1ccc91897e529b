// Known answers for the body frame: a 1.0 m wide, 0.7 m deep, 1.7 m tall box standing on the
// floor 4 m ahead of the reference camera (optical frame: x right, y down, z forward; the floor
// 1 m below the camera at y = 1), seen from one face, then from two.
#include "mmvo/conversion/object_origin.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace mmvo {
namespace {

const GroundPlane kFloor{Vec3(0, -1, 0), 1.0};  // height = 1 - y
const Vec3 kCentre(0.3, 1.0 - 0.85, 4.35);      // x 0.3, height 0.85, z 4.35
constexpr double kWidth = 1.0, kDepth = 0.7, kHeight = 1.7;

// A grid of points on the near face (z = 4.0, facing the camera), 1 cm apart.
std::vector<Vec3> NearFace() {
  std::vector<Vec3> points;
  for (int i = 0; i <= 100; ++i) {
    for (int j = 0; j <= 170; ++j) {
      points.emplace_back(kCentre.x() - kWidth / 2 + kWidth * i / 100, 1.0 - kHeight * j / 170,
                          kCentre.z() - kDepth / 2);
    }
  }
  return points;
}

// The near face and the right side (x = 0.8, from z = 4.0 to 4.7).
std::vector<Vec3> TwoFaces() {
  std::vector<Vec3> points = NearFace();
  for (int i = 0; i <= 70; ++i) {
    for (int j = 0; j <= 170; ++j) {
      points.emplace_back(kCentre.x() + kWidth / 2, 1.0 - kHeight * j / 170,
                          kCentre.z() - kDepth / 2 + kDepth * i / 70);
    }
  }
  return points;
}

// Cameras behind the box, around the reference camera: they saw its near face only.
std::vector<Vec3> FrontViews() { return {Vec3(0, 0, 0), Vec3(0.1, 0, 0.5), Vec3(0.2, 0, 1)}; }

// Cameras to the right of the box (x > 0.8): they saw its right side.
std::vector<Vec3> RightViews() { return {Vec3(1.2, 0, 1), Vec3(1.4, 0, 1.5), Vec3(1.6, 0, 2)}; }

OriginOptions Exact() {
  OriginOptions o;
  o.trim_share = 0;  // the grid has no outliers: extents to the last point
  return o;
}

TEST(BoxCentre, TwoFacesGiveTheBoxCentreAndSize) {
  const ObjectShape shape = BoxCentre(TwoFaces(), RightViews(), kFloor, Exact());
  EXPECT_LT((shape.ref_from_object.translation() - kCentre).norm(), 1e-9);
  EXPECT_TRUE(shape.seen_x && shape.seen_y);
  // The box axes: up is the floor's; the footprint axes are the camera's x and z.
  EXPECT_LT((shape.ref_from_object.linear().col(2) - Vec3(0, -1, 0)).norm(), 1e-12);
  const Vec3 sorted_extent(std::max(shape.extent_m.x(), shape.extent_m.y()),
                           std::min(shape.extent_m.x(), shape.extent_m.y()), shape.extent_m.z());
  EXPECT_LT((sorted_extent - Vec3(kWidth, kDepth, kHeight)).norm(), 1e-9);
}

TEST(BoxCentre, OneFaceIsTheNearSideOfASquareBox) {
  const ObjectShape shape = BoxCentre(NearFace(), FrontViews(), kFloor, Exact());
  // The depth was never seen: assumed as wide as the face (1.0 m), behind it from the camera.
  const Vec3 assumed(kCentre.x(), kCentre.y(), kCentre.z() - kDepth / 2 + kWidth / 2);
  EXPECT_LT((shape.ref_from_object.translation() - assumed).norm(), 1e-9);
  EXPECT_NE(shape.seen_x, shape.seen_y);
  EXPECT_NEAR(shape.extent_m.x(), kWidth, 1e-9);
  EXPECT_NEAR(shape.extent_m.y(), kWidth, 1e-9);
}

TEST(BoxCentre, ADepthNoCameraCouldSeeIsAssumed) {
  // Points on the right side, but every camera stood left of it: the side cannot have been
  // seen, so those points are not trusted for the depth (they are noise of the back face).
  const ObjectShape shape = BoxCentre(TwoFaces(), FrontViews(), kFloor, Exact());
  EXPECT_NE(shape.seen_x, shape.seen_y);
  EXPECT_NEAR(shape.ref_from_object.translation().z(), kCentre.z() - kDepth / 2 + kWidth / 2, 1e-9);
}

TEST(BoxCentre, AFaceSeenFromBeyondPutsTheBoxOnThisSide) {
  // The cameras looked at the face from z = 9.
  const std::vector<Vec3> beyond = {Vec3(0.3, 0, 9), Vec3(0.2, 0, 9.5), Vec3(0.4, 0, 10)};
  const ObjectShape shape = BoxCentre(NearFace(), beyond, kFloor, Exact());
  EXPECT_NEAR(shape.ref_from_object.translation().z(), kCentre.z() - kDepth / 2 - kWidth / 2, 1e-9);
}

TEST(BoxCentre, ATurnedBoxIsFoundWithinTheHeadingStep) {
  // The two faces turned 30 deg about the vertical through the box centre.
  const Mat3 turn = AxisAngle(Vec3(0, -1, 0), 30 * M_PI / 180);
  std::vector<Vec3> points, views;
  for (const Vec3& p : TwoFaces()) points.push_back(kCentre + turn * (p - kCentre));
  for (const Vec3& v : RightViews()) views.push_back(kCentre + turn * (v - kCentre));
  const ObjectShape shape = BoxCentre(points, views, kFloor, Exact());
  // A 1 deg heading step: the centre within a few mm, the extents within 2 cm.
  EXPECT_LT((shape.ref_from_object.translation() - kCentre).norm(), 0.01);
  EXPECT_NEAR(std::max(shape.extent_m.x(), shape.extent_m.y()), kWidth, 0.02);
  EXPECT_NEAR(std::min(shape.extent_m.x(), shape.extent_m.y()), kDepth, 0.02);
}

TEST(BoxCentre, FloorPointsAndOutliersAreLeftOut) {
  std::vector<Vec3> points = TwoFaces();
  for (int i = 0; i < 40; ++i) points.emplace_back(-1.0 + 0.05 * i, 1.0, 3.0);  // floor points
  for (int i = 0; i < 600; ++i) {
    points.emplace_back(3.0 + 0.001 * i, -0.5, 9.0);  // mislabelled background, far off (2 %)
  }
  OriginOptions options;  // the default trim: 1 % at each end
  const ObjectShape shape = BoxCentre(points, RightViews(), kFloor, options);
  // The strays are left out of the core; the trim shortens the extents by 2 % of the points'
  // span, about as much on both sides.
  EXPECT_LT((shape.ref_from_object.translation() - kCentre).norm(), 0.04);
}

// The near face with depth noise (sigma 6 cm, as at 4 m), and the right side seen from afar:
// one point in 10 of its grid, 7 % of all points.
std::vector<Vec3> NoisyFaceAndSparseSide() {
  std::mt19937 random(7);
  std::normal_distribution<double> depth_noise(0, 0.06);
  std::vector<Vec3> points;
  for (Vec3 p : NearFace()) {
    p.z() += depth_noise(random);
    points.push_back(p);
  }
  for (int i = 0; i <= 70; ++i) {
    for (int j = 0; j <= 170; j += 10) {
      points.emplace_back(kCentre.x() + kWidth / 2, 1.0 - kHeight * j / 170,
                          kCentre.z() - kDepth / 2 + kDepth * i / 70);
    }
  }
  return points;
}

TEST(BoxCentre, ANoisyFaceSeenFromTheFrontIsThePilesMedian) {
  const ObjectShape shape = BoxCentre(NoisyFaceAndSparseSide(), RightViews(), kFloor, {});
  EXPECT_TRUE(shape.seen_x && shape.seen_y);
  EXPECT_LT((shape.ref_from_object.translation() - kCentre).norm(), 0.02);
  EXPECT_NEAR(std::min(shape.extent_m.x(), shape.extent_m.y()), kDepth, 0.03);
  // Without the pile (every axis trimmed at its ends), the noise in front of the face and the
  // trim of the sparse side put the centre more than 5 cm short.
  OriginOptions no_faces;
  no_faces.face_share = 1;
  const ObjectShape trimmed = BoxCentre(NoisyFaceAndSparseSide(), RightViews(), kFloor, no_faces);
  EXPECT_GT((trimmed.ref_from_object.translation() - kCentre).norm(), 0.05);
}

TEST(BoxCentre, StraysBeyondAGapAreLeftOut) {
  std::vector<Vec3> points = TwoFaces();
  for (int i = 0; i < 400; ++i) {  // mislabelled points 0.3-0.7 m behind the box (1.4 %)
    points.emplace_back(kCentre.x() + 0.001 * i, 0.5, kCentre.z() + kDepth / 2 + 0.3 + 0.001 * i);
  }
  const ObjectShape shape = BoxCentre(points, RightViews(), kFloor, Exact());
  // Within a millimetre: the strays tip the interpolated heading by a few thousandths of a degree.
  EXPECT_LT((shape.ref_from_object.translation() - kCentre).norm(), 1e-3);
  OriginOptions no_gap = Exact();
  no_gap.surface_gap_m = 10;
  const ObjectShape with_strays = BoxCentre(points, RightViews(), kFloor, no_gap);
  EXPECT_GT(with_strays.ref_from_object.translation().z() - kCentre.z(), 0.3);
}

TEST(BoxCentre, StraysReachingFartherThanTheBodyDoNotTakeItsSide) {
  // Mislabelled points in front of the near face, without a gap, reaching 0.75 m from it
  // (farther than the box is deep): the body lies on the side with more points, behind it.
  std::vector<Vec3> points = TwoFaces();
  for (int i = 0; i < 300; ++i) {
    points.emplace_back(kCentre.x(), 1.0 - 0.005 * i, kCentre.z() - kDepth / 2 - 0.0025 * (i + 1));
  }
  const ObjectShape shape = BoxCentre(points, RightViews(), kFloor, Exact());
  // Within a few millimetres: the strays tip the interpolated heading a little.
  EXPECT_LT((shape.ref_from_object.translation() - kCentre).norm(), 5e-3);
  EXPECT_NEAR(std::min(shape.extent_m.x(), shape.extent_m.y()), kDepth, 5e-3);
}

TEST(BoxCentre, ASparseBodysGapsAreNotStrays) {
  // The near face, and the right side seen in columns 0.175 m apart (wider than the gap rule's
  // 0.1 m): most of the side's points lie beyond each gap, so they are the body's.
  std::vector<Vec3> points = NearFace();
  for (int i = 0; i <= 4; ++i) {
    for (int j = 0; j <= 170; ++j) {
      points.emplace_back(kCentre.x() + kWidth / 2, 1.0 - kHeight * j / 170,
                          kCentre.z() - kDepth / 2 + kDepth * i / 4);
    }
  }
  const ObjectShape shape = BoxCentre(points, RightViews(), kFloor, Exact());
  EXPECT_NEAR(std::min(shape.extent_m.x(), shape.extent_m.y()), kDepth, 1e-9);
  OriginOptions every_gap = Exact();
  every_gap.stray_share = 1;  // any gap ends the body
  const ObjectShape cut = BoxCentre(points, RightViews(), kFloor, every_gap);
  EXPECT_NE(cut.seen_x, cut.seen_y) << "the depth cut to one column: not seen, taken as square";
}

TEST(BoxCentre, ADenseBandIsNoTopButATopSeenFromAboveIs) {
  // 20000 more points on the near face at heights 1.1-1.3 m (a densely textured band, 47 % of
  // all): the points above it are the body's, so the top stays at 1.7 m.
  std::vector<Vec3> points = TwoFaces();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 20000; ++i) {
    points.emplace_back(kCentre.x() - kWidth / 2 + kWidth * u(rng), 1.0 - (1.1 + 0.2 * u(rng)),
                        kCentre.z() - kDepth / 2);
  }
  const ObjectShape banded = BoxCentre(points, RightViews(), kFloor, Exact());
  EXPECT_NEAR(banded.extent_m.z(), kHeight, 1e-3);
  // The top face seen from above, its heights noisy by 3 cm: it is a pile with only its noise
  // above it, so the top is its median, not the highest noisy point.
  points = TwoFaces();
  std::normal_distribution<double> noise(0, 0.03);
  for (int i = 0; i <= 200; ++i) {
    for (int j = 0; j <= 140; ++j) {
      points.emplace_back(kCentre.x() - kWidth / 2 + kWidth * i / 200, 1.0 - kHeight + noise(rng),
                          kCentre.z() - kDepth / 2 + kDepth * j / 140);
    }
  }
  const ObjectShape topped = BoxCentre(points, RightViews(), kFloor, Exact());
  EXPECT_NEAR(topped.extent_m.z(), kHeight, 0.01);
}

TEST(BoxCentre, WithoutAFloorTheBoxSpansThePointsHeights) {
  std::vector<Vec3> points;
  for (const Vec3& p : TwoFaces()) {
    if (1.0 - p.y() >= 0.5) points.push_back(p);  // the lower 0.5 m hidden
  }
  const ObjectShape on_floor = BoxCentre(points, RightViews(), kFloor, Exact());
  EXPECT_NEAR(on_floor.ref_from_object.translation().y(), kCentre.y(), 1e-9);
  const ObjectShape floating = BoxCentre(points, RightViews(), std::nullopt, Exact());
  EXPECT_NEAR(floating.ref_from_object.translation().y(), 1.0 - (0.5 + kHeight) / 2, 1e-9);
}

TEST(SurfaceCentroid, IsTheCentreOfTheSurfaceSeen) {
  OriginOptions options;
  options.voxel_m = 0.05;
  const ObjectShape one = SurfaceCentroid(NearFace(), kFloor, options);
  // The near face's centre, to within half a voxel (the cells cover the face and up to one
  // cell more at its edges).
  const Vec3 face_centre(kCentre.x(), kCentre.y(), kCentre.z() - kDepth / 2);
  EXPECT_LT((one.ref_from_object.translation() - face_centre).cwiseAbs().maxCoeff(), 0.025 + 1e-9);
  EXPECT_TRUE(one.ref_from_object.linear().isIdentity());
  // Two faces: the centroid lies between them, off the box centre towards the camera and the
  // side seen (the bias box_centre removes).
  const ObjectShape two = SurfaceCentroid(TwoFaces(), kFloor, options);
  EXPECT_LT(two.ref_from_object.translation().z(), kCentre.z() - 0.1);
  EXPECT_GT(two.ref_from_object.translation().x(), kCentre.x() + 0.05);
}

TEST(ObjectOrigin, BadInputIsRejected) {
  EXPECT_THROW(SurfaceCentroid({}, kFloor, OriginOptions{}), std::invalid_argument);
  EXPECT_THROW(BoxCentre({}, {}, kFloor, OriginOptions{}), std::invalid_argument);
  EXPECT_THROW(ParseOriginMethod("centre"), std::invalid_argument);
  EXPECT_EQ(ParseOriginMethod(OriginMethodName(OriginMethod::kSurfaceCentroid)),
            OriginMethod::kSurfaceCentroid);
  OriginOptions o;
  o.trim_share = 0.5;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.voxel_m = 0;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.yaw_step_deg = 0;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.face_share = 0;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.surface_gap_m = 0;
  EXPECT_NE(o.Check(), "");
  EXPECT_EQ(OriginOptions{}.Check(), "");
}

}  // namespace
}  // namespace mmvo
