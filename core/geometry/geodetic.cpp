#include "core/geometry/geodetic.h"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>

#include "core/geometry/angle.h"

// The ellipsoid maths is GeographicLib's (Karney; Debian libgeographiclib-dev): its geocentric
// conversion is exact to a few nanometres everywhere, including near the poles and the centre,
// where a hand-written iteration needs care. This file only maps the local map frame onto the
// east-north plane and fixes the conventions of geodetic.h.

namespace parkmap {

namespace {

// GeographicLib returns longitudes in [-180, 180]; geodetic.h promises (-180, 180].
double wrap_lon_deg(double lon_deg) { return lon_deg <= -180.0 ? lon_deg + 360.0 : lon_deg; }

const GeographicLib::Geocentric& wgs84() {
  // The same ellipsoid as kWgs84A_m / kWgs84F (NIMA TR8350.2); construction is cheap, but one
  // shared const instance is also thread-safe (Geocentric's methods are const).
  static const GeographicLib::Geocentric earth(kWgs84A_m, kWgs84F);
  return earth;
}

GeographicLib::LocalCartesian tangent_plane(const GeoOrigin& o) {
  return GeographicLib::LocalCartesian(o.lat_deg, o.lon_deg, 0.0, wgs84());
}

// The point of the ellipsoid below the tangent-plane point (east, north, up = 0).
LatLon from_tangent_plane(const GeographicLib::LocalCartesian& plane, const Eigen::Vector2d& en) {
  LatLon p;
  double h = 0.0;
  plane.Reverse(en.x(), en.y(), 0.0, p.lat_deg, p.lon_deg, h);
  p.lon_deg = wrap_lon_deg(p.lon_deg);
  return p;
}

}  // namespace

Eigen::Vector3d geodetic_to_ecef(const LatLon& p, double h_m) {
  Eigen::Vector3d e;
  wgs84().Forward(p.lat_deg, p.lon_deg, h_m, e.x(), e.y(), e.z());
  return e;
}

LatLon ecef_to_geodetic(const Eigen::Vector3d& e, double* h_m) {
  LatLon p;
  double h = 0.0;
  wgs84().Reverse(e.x(), e.y(), e.z(), p.lat_deg, p.lon_deg, h);
  p.lon_deg = wrap_lon_deg(p.lon_deg);
  if (h_m) *h_m = h;
  return p;
}

Eigen::Vector2d local_to_east_north(const GeoOrigin& o, const Eigen::Vector2d& l) {
  // +x points at compass heading h: (east, north) = (sin h, cos h); +y is 90 deg to its left:
  // (-cos h, sin h). The rotation is proper (det +1), so counter-clockwise stays
  // counter-clockwise.
  const double h = deg2rad(o.heading_deg), s = std::sin(h), c = std::cos(h);
  return {s * l.x() - c * l.y(), c * l.x() + s * l.y()};
}

Eigen::Vector2d east_north_to_local(const GeoOrigin& o, const Eigen::Vector2d& en) {
  const double h = deg2rad(o.heading_deg), s = std::sin(h), c = std::cos(h);
  return {s * en.x() + c * en.y(), -c * en.x() + s * en.y()};
}

LatLon local_to_wgs84(const GeoOrigin& o, const Eigen::Vector2d& local_m) {
  return from_tangent_plane(tangent_plane(o), local_to_east_north(o, local_m));
}

Eigen::Vector2d wgs84_to_local(const GeoOrigin& o, const LatLon& p) {
  const GeographicLib::LocalCartesian plane = tangent_plane(o);
  auto orthogonal = [&](const LatLon& q) -> Eigen::Vector2d {
    double e = 0.0, n = 0.0, u = 0.0;
    plane.Forward(q.lat_deg, q.lon_deg, 0.0, e, n, u);
    return {e, n};
  };
  // LocalCartesian::Forward projects orthogonally onto the tangent plane, which is not exactly
  // the inverse of the projection along the ellipsoid normal used by local_to_wgs84 (they
  // differ by ~1e-5 m at 1 km); two Newton-like corrections make the pair inverse to < 1e-9 m.
  const Eigen::Vector2d target = orthogonal(p);
  Eigen::Vector2d en = target;
  for (int k = 0; k < 3; ++k) en += target - orthogonal(from_tangent_plane(plane, en));
  return east_north_to_local(o, en);
}

}  // namespace parkmap
