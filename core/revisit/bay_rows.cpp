#include "core/revisit/bay_rows.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <tuple>

#include <Eigen/Eigenvalues>

#include "core/geometry/angle.h"

namespace parkmap {
namespace {

double axis_gap(double a, double b) { return std::abs(normalize_axis(a - b)); }

// The mean of long axes (angles modulo pi): the half angle of the mean doubled angle.
double mean_axis(const std::vector<Pose2>& places, const std::vector<int>& members) {
  double s = 0.0, c = 0.0;
  for (int i : members) {
    s += std::sin(2.0 * places[static_cast<size_t>(i)].theta);
    c += std::cos(2.0 * places[static_cast<size_t>(i)].theta);
  }
  return normalize_axis(0.5 * std::atan2(s, c));
}

// |sin| of the angle between the row direction and the axis: >= 0.5 perpendicular or angled
// (30 deg or more), <= sin 15 deg parallel, between: no row style.
enum class Style { kAcross, kParallel, kNone };
Style style_of(double axis_rad, const Eigen::Vector2d& dir) {
  const double s = std::abs(std::cos(axis_rad) * dir.y() - std::sin(axis_rad) * dir.x());
  if (s >= 0.5) return Style::kAcross;
  if (s <= std::sin(deg2rad(15.0))) return Style::kParallel;
  return Style::kNone;
}

struct Line {
  Eigen::Vector2d centroid, dir;
};

// Least-squares line through the members' centres, direction signed like `hint`.
Line fit_line(const std::vector<Pose2>& places, const std::vector<int>& members,
              const Eigen::Vector2d& hint) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (int i : members) c += places[static_cast<size_t>(i)].translation();
  c /= static_cast<double>(members.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int i : members) {
    const Eigen::Vector2d d = places[static_cast<size_t>(i)].translation() - c;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  Eigen::Vector2d dir = eig.eigenvectors().col(1);
  if (dir.dot(hint) < 0.0) dir = -dir;
  return {c, dir};
}

// Pitch bounds of a row with this axis and direction (BayOptions).
std::pair<double, double> pitch_bounds(double axis_rad, const Eigen::Vector2d& dir, bool parallel,
                                       const BayOptions& o) {
  if (parallel) return {o.parallel_pitch_min_m, o.parallel_pitch_max_m};
  const double s = std::abs(std::cos(axis_rad) * dir.y() - std::sin(axis_rad) * dir.x());
  return {o.bay_width_min_m / s, o.bay_width_max_m / s};
}

using Along = std::vector<std::pair<double, int>>;  // (position along the line, place)

// The pitch that best lines the places up with whole bays: the peak of the periodogram
// |mean of exp(2 pi i s / p)| over the pitch's bounds (no harmonic of a pitch lies within
// them), a little in favour of the nominal pitch where several fit equally (two places).
double periodogram_pitch(const Along& along, double lo, double hi, double nominal) {
  double pitch = nominal, best = -1.0;
  for (double p = lo; p <= hi; p += 0.002) {
    std::complex<double> sum(0.0, 0.0);
    for (const auto& a : along) sum += std::polar(1.0, 2.0 * kPi * a.first / p);
    const double score =
        std::abs(sum) / static_cast<double>(along.size()) - 0.02 * std::abs(p - nominal) / nominal;
    if (score > best) {
      best = score;
      pitch = p;
    }
  }
  return pitch;
}

// Bay indices of the members of one segment (sorted along the line) rounded at `pitch` from
// the first member, then pitch and phase refitted by least squares to them.
BayRowFit fit_segment(const Along& along, double pitch, const Line& line, const BayRowFit& proto) {
  BayRowFit row = proto;
  double phase = along.front().first;
  for (int iteration = 0; iteration < 3; ++iteration) {
    row.bay_of.clear();
    for (const auto& a : along) {
      row.bay_of.push_back(static_cast<int>(std::lround((a.first - phase) / pitch)));
    }
    const int first = row.bay_of.front();
    for (int& k : row.bay_of) k -= first;
    if (row.bay_of.back() == 0) break;
    double sk = 0, ss = 0, skk = 0, sks = 0;
    const double n = static_cast<double>(along.size());
    for (size_t m = 0; m < along.size(); ++m) {
      const double k = row.bay_of[m], s = along[m].first;
      sk += k;
      ss += s;
      skk += k * k;
      sks += k * s;
    }
    pitch = (n * sks - sk * ss) / (n * skk - sk * sk);
    phase = (ss - pitch * sk) / n;
  }
  row.members.clear();
  for (const auto& a : along) row.members.push_back(a.second);
  row.pitch_m = pitch;
  row.direction = line.dir;
  row.origin = line.centroid + phase * line.dir;
  return row;
}

// The rows of a grown line of members: the line's pitch, then one row per run of members
// whose gaps are whole pitches (within gap_tolerance, at most max_gap_bays missing): a gap of
// no whole pitch is a break in the row (a walkway, a pillar), and the bays on either side of it
// need not share a phase.
std::vector<BayRowFit> split_rows(const std::vector<Pose2>& places, const Line& line,
                                  const BayRowFit& proto, const BayOptions& o) {
  Along along;
  for (int i : proto.members) {
    along.emplace_back(line.dir.dot(places[static_cast<size_t>(i)].translation() - line.centroid),
                       i);
  }
  std::sort(along.begin(), along.end());
  const auto [lo, hi] = pitch_bounds(proto.axis_rad, line.dir, proto.parallel, o);
  const double nominal = std::clamp(
      proto.parallel ? o.nominal_parallel_pitch_m : o.nominal_bay_width_m * lo / o.bay_width_min_m,
      lo, hi);
  const double pitch = periodogram_pitch(along, lo, hi, nominal);
  std::vector<BayRowFit> rows;
  Along segment;
  auto flush = [&]() {
    if (!segment.empty()) rows.push_back(fit_segment(segment, pitch, line, proto));
    segment.clear();
  };
  for (size_t k = 0; k < along.size(); ++k) {
    if (k > 0) {
      const double gap = along[k].first - along[k - 1].first;
      const double bays = std::round(gap / pitch);
      if (std::abs(gap - bays * pitch) > o.gap_tolerance * pitch || bays - 1 > o.max_gap_bays) {
        flush();
      }
    }
    segment.push_back(along[k]);
  }
  flush();
  // A member alone in its segment keeps the line's pitch (its bay's width).
  for (auto& r : rows) {
    if (r.members.size() == 1) r.pitch_m = pitch;
  }
  return rows;
}

}  // namespace

std::vector<BayRowFit> fit_rows(const std::vector<Pose2>& places, const BayOptions& o) {
  const size_t n = places.size();
  const double seed_max_m = std::max(o.parallel_pitch_max_m, 2.0 * o.bay_width_max_m);
  std::vector<std::tuple<double, int, int>> seeds;
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      const double d = (places[i].translation() - places[j].translation()).norm();
      if (d <= seed_max_m && d > 0.0 &&
          axis_gap(places[i].theta, places[j].theta) <= o.aligned_angle_rad) {
        seeds.emplace_back(d, static_cast<int>(i), static_cast<int>(j));
      }
    }
  }
  std::sort(seeds.begin(), seeds.end());
  std::vector<char> taken(n, 0);
  std::vector<BayRowFit> rows;
  for (const auto& [d, i, j] : seeds) {
    if (taken[static_cast<size_t>(i)] || taken[static_cast<size_t>(j)]) continue;
    BayRowFit row;
    row.members = {i, j};
    const Eigen::Vector2d hint = (places[static_cast<size_t>(j)].translation() -
                                  places[static_cast<size_t>(i)].translation()) /
                                 d;
    row.axis_rad = mean_axis(places, row.members);
    const Style style = style_of(row.axis_rad, hint);
    if (style == Style::kNone) continue;
    row.parallel = style == Style::kParallel;
    Line line = fit_line(places, row.members, hint);
    const double reach =
        (o.max_gap_bays + 1) * pitch_bounds(row.axis_rad, line.dir, row.parallel, o).second;
    for (;;) {
      // The aligned place on the line nearest (along it) to a member, within the reach.
      int best = -1;
      double best_gap = reach;
      for (size_t k = 0; k < n; ++k) {
        if (taken[k] || std::find(row.members.begin(), row.members.end(), static_cast<int>(k)) !=
                            row.members.end()) {
          continue;
        }
        if (axis_gap(places[k].theta, row.axis_rad) > o.aligned_angle_rad) continue;
        const Eigen::Vector2d off = places[k].translation() - line.centroid;
        if (std::abs(line.dir.x() * off.y() - line.dir.y() * off.x()) > o.row_lateral_m) continue;
        const double s = line.dir.dot(off);
        for (int m : row.members) {
          const double gap = std::abs(
              s - line.dir.dot(places[static_cast<size_t>(m)].translation() - line.centroid));
          if (gap < best_gap) {
            best_gap = gap;
            best = static_cast<int>(k);
          }
        }
      }
      if (best < 0) break;
      row.members.push_back(best);
      row.axis_rad = mean_axis(places, row.members);
      line = fit_line(places, row.members, line.dir);
    }
    for (int m : row.members) taken[static_cast<size_t>(m)] = 1;
    for (auto& r : split_rows(places, line, row, o)) rows.push_back(std::move(r));
  }
  for (size_t i = 0; i < n; ++i) {
    if (taken[i]) continue;
    BayRowFit row;
    row.members = {static_cast<int>(i)};
    row.bay_of = {0};
    row.origin = places[i].translation();
    row.axis_rad = normalize_axis(places[i].theta);
    row.direction = Eigen::Vector2d(-std::sin(row.axis_rad), std::cos(row.axis_rad));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace parkmap
