#pragma once
// Local map frame <-> WGS84 (latitude, longitude) for georeferenced exports (GeoJSON).
// The local frame is the map's world frame (metres, x forward and y left of the first scan's
// pose, DESIGN.md). It is placed on the WGS84 ellipsoid by an origin: the latitude/longitude of
// the local (0, 0) and the compass heading of the local +x axis. The local plane is the tangent
// plane of the ellipsoid at the origin (east-north-up); a local point is mapped to the
// ellipsoid along its normal (its height above the ellipsoid is dropped). Over a car park
// (< 2 km) this differs from a geodesic projection by well under a millimetre.
// Pure functions, thread-safe.
#include <Eigen/Core>

namespace parkmap {

// WGS84 ellipsoid (NIMA TR8350.2).
inline constexpr double kWgs84A_m = 6378137.0;
inline constexpr double kWgs84F = 1.0 / 298.257223563;

struct LatLon {
  double lat_deg = 0.0;  // geodetic latitude, degrees north, [-90, 90]
  double lon_deg = 0.0;  // longitude, degrees east, (-180, 180]
};

struct GeoOrigin {
  double lat_deg = 0.0;      // latitude of the local (0, 0)
  double lon_deg = 0.0;      // longitude of the local (0, 0)
  double heading_deg = 0.0;  // direction of the local +x axis, clockwise from true north
                             // (0 = x points north, 90 = x points east); local +y is 90 deg
                             // counter-clockwise from +x (to its left)
};

// Earth-centred, earth-fixed coordinates (metres) of a geodetic point at height h_m.
Eigen::Vector3d geodetic_to_ecef(const LatLon& p, double h_m = 0.0);
// Geodetic latitude/longitude of an ECEF point (and its height if h_m is given). Iterative,
// converges to < 1e-12 rad for any point farther than 1 km from the Earth's centre.
LatLon ecef_to_geodetic(const Eigen::Vector3d& ecef_m, double* h_m = nullptr);

// Local (x, y) in metres -> east, north in metres of the tangent plane at the origin.
Eigen::Vector2d local_to_east_north(const GeoOrigin& origin, const Eigen::Vector2d& local_m);
Eigen::Vector2d east_north_to_local(const GeoOrigin& origin, const Eigen::Vector2d& en_m);

// Local (x, y) in metres -> WGS84 latitude/longitude.
LatLon local_to_wgs84(const GeoOrigin& origin, const Eigen::Vector2d& local_m);
// WGS84 latitude/longitude (on the ellipsoid) -> local (x, y) in metres; inverse of the above.
Eigen::Vector2d wgs84_to_local(const GeoOrigin& origin, const LatLon& p);

}  // namespace parkmap
