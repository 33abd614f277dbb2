#include "core/geometry/geodetic.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/geometry/angle.h"

namespace parkmap {

namespace {

constexpr double kE2 = kWgs84F * (2.0 - kWgs84F);  // first eccentricity squared

// Prime vertical radius of curvature at latitude phi.
double prime_vertical_radius(double phi_rad) {
  const double s = std::sin(phi_rad);
  return kWgs84A_m / std::sqrt(1.0 - kE2 * s * s);
}

// Rows: the east, north and up unit vectors at the origin, in ECEF.
Eigen::Matrix3d ecef_to_enu_rotation(const LatLon& origin) {
  const double phi = deg2rad(origin.lat_deg), lam = deg2rad(origin.lon_deg);
  const double sp = std::sin(phi), cp = std::cos(phi), sl = std::sin(lam), cl = std::cos(lam);
  Eigen::Matrix3d r;
  r << -sl, cl, 0.0,           //
      -sp * cl, -sp * sl, cp,  //
      cp * cl, cp * sl, sp;
  return r;
}

}  // namespace

Eigen::Vector3d geodetic_to_ecef(const LatLon& p, double h_m) {
  const double phi = deg2rad(p.lat_deg), lam = deg2rad(p.lon_deg);
  const double n = prime_vertical_radius(phi);
  return {(n + h_m) * std::cos(phi) * std::cos(lam), (n + h_m) * std::cos(phi) * std::sin(lam),
          (n * (1.0 - kE2) + h_m) * std::sin(phi)};
}

LatLon ecef_to_geodetic(const Eigen::Vector3d& e, double* h_m) {
  const double p = std::hypot(e.x(), e.y());
  const double lam = std::atan2(e.y(), e.x());
  // Fixed-point iteration on latitude (Heiskanen & Moritz, Physical Geodesy, 5-36): it converges
  // quadratically near the surface; a few steps reach machine precision.
  double phi = std::atan2(e.z(), p * (1.0 - kE2));
  double h = 0.0;
  for (int k = 0; k < 10; ++k) {
    const double n = prime_vertical_radius(phi);
    const double sp = std::sin(phi), cp = std::cos(phi);
    h = cp > 0.5 ? p / cp - n : e.z() / sp - n * (1.0 - kE2);
    const double next = std::atan2(e.z(), p * (1.0 - kE2 * n / (n + h)));
    const bool done = std::abs(next - phi) < 1e-14;
    phi = next;
    if (done) break;
  }
  if (h_m) *h_m = h;
  return {rad2deg(phi), rad2deg(normalize_angle(lam))};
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
  const LatLon origin{o.lat_deg, o.lon_deg};
  const Eigen::Vector2d en = local_to_east_north(o, local_m);
  const Eigen::Vector3d ecef = geodetic_to_ecef(origin) + ecef_to_enu_rotation(origin).transpose() *
                                                              Eigen::Vector3d(en.x(), en.y(), 0.0);
  return ecef_to_geodetic(ecef);
}

Eigen::Vector2d wgs84_to_local(const GeoOrigin& o, const LatLon& p) {
  const LatLon origin{o.lat_deg, o.lon_deg};
  const Eigen::Matrix3d r = ecef_to_enu_rotation(origin);
  const Eigen::Vector3d o_ecef = geodetic_to_ecef(origin);
  auto orthogonal = [&](const LatLon& q) -> Eigen::Vector2d {
    return east_north_to_local(o, (r * (geodetic_to_ecef(q) - o_ecef)).head<2>());
  };
  // The orthogonal projection onto the tangent plane is not exactly the inverse of the
  // projection along the ellipsoid normal used by local_to_wgs84 (they differ by ~1e-5 m at
  // 1 km); two Newton-like corrections make the pair inverse to < 1e-9 m.
  const Eigen::Vector2d target = orthogonal(p);
  Eigen::Vector2d l = target;
  for (int k = 0; k < 3; ++k) l += target - orthogonal(local_to_wgs84(o, l));
  return l;
}

}  // namespace parkmap
