#include "core/geometry/geodetic.h"

#include "core/geometry/angle.h"

#include <gtest/gtest.h>
#include <GeographicLib/Constants.hpp>

namespace parkmap {
namespace {

// Reference numbers (WGS84): semi-minor axis b = a (1 - f) = 6356752.314245 m; one degree of
// longitude on the equator = a pi / 180 = 111319.4908 m; at 45 deg latitude one degree of
// latitude = 111131.777 m (meridian radius M = a (1 - e^2) / (1 - e^2 sin^2 phi)^1.5) and one
// degree of longitude = 78846.835 m (N cos phi). A sphere of radius 6371 km would give
// 111194.9 m for both latitude values, so the tolerances below catch a spherical model.
constexpr double kDegLonEquator_m = 111319.4908;
constexpr double kDegLat45_m = 111131.777;
constexpr double kDegLon45_m = 78846.835;

TEST(Geodetic, EllipsoidIsGeographicLibsWgs84) {
  // geodetic.h's public constants and the ellipsoid GeographicLib computes with are one.
  EXPECT_EQ(kWgs84A_m, GeographicLib::Constants::WGS84_a());
  EXPECT_EQ(kWgs84F, GeographicLib::Constants::WGS84_f());
}

TEST(Geodetic, LongitudeIsInTheHalfOpenRange) {
  // (-180, 180]: the antimeridian is +180, never -180.
  EXPECT_EQ(ecef_to_geodetic(geodetic_to_ecef({10.0, 180.0})).lon_deg, 180.0);
  EXPECT_EQ(ecef_to_geodetic(geodetic_to_ecef({10.0, -180.0})).lon_deg, 180.0);
}

TEST(Geodetic, EcefOfKnownPoints) {
  const Eigen::Vector3d e0 = geodetic_to_ecef({0.0, 0.0});
  EXPECT_NEAR(e0.x(), 6378137.0, 1e-6);
  EXPECT_NEAR(e0.y(), 0.0, 1e-6);
  EXPECT_NEAR(e0.z(), 0.0, 1e-6);
  const Eigen::Vector3d pole = geodetic_to_ecef({90.0, 0.0});
  EXPECT_NEAR(pole.z(), 6356752.314245, 1e-5);
  EXPECT_NEAR(std::hypot(pole.x(), pole.y()), 0.0, 1e-6);
  const Eigen::Vector3d e90 = geodetic_to_ecef({0.0, 90.0}, 100.0);
  EXPECT_NEAR(e90.x(), 0.0, 1e-6);
  EXPECT_NEAR(e90.y(), 6378237.0, 1e-6);
}

TEST(Geodetic, EcefRoundTripsWithHeight) {
  for (const LatLon& p : {LatLon{48.8583, 2.2945}, LatLon{-33.8568, 151.2153},
                          LatLon{64.1466, -21.9426}, LatLon{-89.5, 179.9}}) {
    double h = 0.0;
    const LatLon q = ecef_to_geodetic(geodetic_to_ecef(p, 123.4), &h);
    EXPECT_NEAR(q.lat_deg, p.lat_deg, 1e-11);
    EXPECT_NEAR(q.lon_deg, p.lon_deg, 1e-11);
    EXPECT_NEAR(h, 123.4, 1e-6);
  }
}

TEST(Geodetic, HeadingNinetyPutsLocalXEastOnTheEquator) {
  const GeoOrigin o{0.0, 0.0, 90.0};
  const LatLon p = local_to_wgs84(o, {1000.0, 0.0});
  EXPECT_NEAR(p.lat_deg, 0.0, 1e-12);
  // The tangent-plane point 1 km east, projected along the normal: lon = atan(1000 / a).
  EXPECT_NEAR(p.lon_deg, rad2deg(std::atan(1000.0 / kWgs84A_m)), 1e-12);
  EXPECT_NEAR(p.lon_deg, 1000.0 / kDegLonEquator_m, 1e-8);
  // +y is left of +x: north.
  const LatLon q = local_to_wgs84(o, {0.0, 100.0});
  EXPECT_GT(q.lat_deg, 0.0);
  EXPECT_NEAR(q.lon_deg, 0.0, 1e-12);
}

TEST(Geodetic, DegreeLengthsAtFortyFiveDegrees) {
  const GeoOrigin north{45.0, 7.0, 0.0};  // heading 0: +x north, +y west
  const LatLon n = local_to_wgs84(north, {100.0, 0.0});
  EXPECT_NEAR((n.lat_deg - 45.0) * kDegLat45_m, 100.0, 1e-3);
  EXPECT_NEAR(n.lon_deg, 7.0, 1e-12);
  const LatLon w = local_to_wgs84(north, {0.0, 100.0});
  EXPECT_NEAR((7.0 - w.lon_deg) * kDegLon45_m, 100.0, 1e-3);
  EXPECT_NEAR(w.lat_deg, 45.0, 1e-8);  // 100 m along the tangent: 0.8 mm of curvature
}

TEST(Geodetic, HeadingRotatesClockwiseFromNorth) {
  // Heading 30 deg: +x points 30 deg east of north.
  const GeoOrigin o{45.0, 0.0, 30.0};
  const Eigen::Vector2d en = local_to_east_north(o, {10.0, 0.0});
  EXPECT_NEAR(en.x(), 5.0, 1e-12);
  EXPECT_NEAR(en.y(), 10.0 * std::sqrt(3.0) / 2.0, 1e-12);
  const Eigen::Vector2d en_y = local_to_east_north(o, {0.0, 10.0});  // 90 deg left: heading -60
  EXPECT_NEAR(en_y.x(), -10.0 * std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(en_y.y(), 5.0, 1e-12);
  const Eigen::Vector2d back = east_north_to_local(o, en);
  EXPECT_NEAR(back.x(), 10.0, 1e-12);
  EXPECT_NEAR(back.y(), 0.0, 1e-12);
}

TEST(Geodetic, LocalRoundTripsThroughWgs84) {
  const GeoOrigin o{-37.8136, 144.9631, 213.0};
  for (const Eigen::Vector2d& l : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(123.4, -56.7),
                                   Eigen::Vector2d(-1500.0, 1800.0)}) {
    const Eigen::Vector2d back = wgs84_to_local(o, local_to_wgs84(o, l));
    EXPECT_NEAR(back.x(), l.x(), 1e-7);
    EXPECT_NEAR(back.y(), l.y(), 1e-7);
  }
}

TEST(Geodetic, LongitudeWrapsAtTheAntimeridian) {
  const GeoOrigin o{0.0, 179.9999, 90.0};
  const LatLon p = local_to_wgs84(o, {100.0, 0.0});
  EXPECT_LT(p.lon_deg, -179.99);
  EXPECT_GT(p.lon_deg, -180.0);
}

}  // namespace
}  // namespace parkmap
