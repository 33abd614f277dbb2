#include "core/io/tune_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "core/io/png_export.h"

namespace parkmap {
namespace {

constexpr int kWidth = 900, kHeight = 520;
constexpr int kLeft = 80, kRight = 30, kTop = 50, kBottom = 60;

const cv::Scalar kInk(40, 40, 40), kGridInk(225, 225, 225), kTrial(150, 150, 150),
    kBest(180, 90, 20), kStart(60, 60, 200);

std::string label(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

void dashed_line(cv::Mat& img, cv::Point a, cv::Point b, const cv::Scalar& c) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  for (double s = 0.0; s < len; s += 12.0) {
    const double e = std::min(len, s + 6.0);
    const cv::Point p(a.x + static_cast<int>((b.x - a.x) * s / len),
                      a.y + static_cast<int>((b.y - a.y) * s / len));
    const cv::Point q(a.x + static_cast<int>((b.x - a.x) * e / len),
                      a.y + static_cast<int>((b.y - a.y) * e / len));
    cv::line(img, p, q, c, 1, cv::LINE_AA);
  }
}

}  // namespace

cv::Mat render_tune_plot(const TunePlotSeries& series) {
  cv::Mat img(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto& v = series.values;
  double lo = 0.0, hi = 1.0;
  bool any = false;
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    lo = any ? std::min(lo, x) : x;
    hi = any ? std::max(hi, x) : x;
    any = true;
  }
  // What matters is near the top (the start and the best); trials far below them (a step out of
  // the good region) would squash it, so the axis stops 0.15 below the lower of the two and
  // those trials are drawn on its bottom edge as open marks.
  const double floor_at = std::min(hi, any && std::isfinite(v.front()) ? v.front() : hi) - 0.15;
  lo = std::max(lo, floor_at);
  if (hi - lo < 1e-3) lo -= 0.005, hi += 0.005;
  const double pad = 0.05 * (hi - lo);
  lo -= pad, hi += pad;
  const int n = std::max<int>(2, static_cast<int>(v.size()));
  const int pw = kWidth - kLeft - kRight, ph = kHeight - kTop - kBottom;
  auto px = [&](int i, double y) {
    return cv::Point(kLeft + static_cast<int>(std::lround(double(i) / (n - 1) * pw)),
                     kTop + static_cast<int>(std::lround((hi - y) / (hi - lo) * ph)));
  };
  // Grid and tick labels: five levels of the objective, trials in tenths.
  for (int k = 0; k <= 4; ++k) {
    const double y = lo + (hi - lo) * k / 4.0;
    const cv::Point a = px(0, y), b = px(n - 1, y);
    cv::line(img, a, b, kGridInk, 1);
    cv::putText(img, label(y), {8, a.y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kInk, 1, cv::LINE_AA);
  }
  for (int k = 0; k <= 10; ++k) {
    const int i = (n - 1) * k / 10;
    const cv::Point p = px(i, lo);
    cv::line(img, {p.x, p.y}, {p.x, p.y + 5}, kInk, 1);
    cv::putText(img, std::to_string(i), {p.x - 8, p.y + 22}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kInk,
                1, cv::LINE_AA);
  }
  cv::rectangle(img, px(0, hi), px(n - 1, lo), kInk, 1);
  cv::putText(img, series.title, {kLeft, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.65, kInk, 1, cv::LINE_AA);
  cv::putText(img, "trial", {kLeft + pw - 40, kHeight - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.5, kInk, 1,
              cv::LINE_AA);
  cv::putText(img, series.y_label, {kWidth - kRight - 260, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.5, kInk,
              1, cv::LINE_AA);
  if (!any) return img;

  if (std::isfinite(v.front())) dashed_line(img, px(0, v.front()), px(n - 1, v.front()), kStart);
  double best = -INFINITY;
  cv::Point last_best;
  bool have_best = false;
  for (size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) continue;
    if (v[i] < lo)
      cv::circle(img, px(static_cast<int>(i), lo), 3, kTrial, 1, cv::LINE_AA);
    else
      cv::circle(img, px(static_cast<int>(i), v[i]), 3, kTrial, cv::FILLED, cv::LINE_AA);
    if (v[i] > best) {
      const cv::Point now = px(static_cast<int>(i), v[i]);
      if (have_best) {
        cv::line(img, last_best, {now.x, last_best.y}, kBest, 2, cv::LINE_AA);
        cv::line(img, {now.x, last_best.y}, now, kBest, 2, cv::LINE_AA);
      }
      best = v[i], last_best = now, have_best = true;
    }
  }
  cv::line(img, last_best, {px(n - 1, best).x, last_best.y}, kBest, 2, cv::LINE_AA);
  // The legend under the plot, clear of the lines.
  const int ly = kHeight - 15;
  cv::line(img, {kLeft, ly - 4}, {kLeft + 25, ly - 4}, kBest, 2, cv::LINE_AA);
  cv::putText(img, "best so far", {kLeft + 30, ly}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kBest, 1,
              cv::LINE_AA);
  dashed_line(img, {kLeft + 130, ly - 4}, {kLeft + 155, ly - 4}, kStart);
  cv::putText(img, "start", {kLeft + 160, ly}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kStart, 1,
              cv::LINE_AA);
  cv::circle(img, {kLeft + 220, ly - 4}, 3, kTrial, 1, cv::LINE_AA);
  cv::putText(img, "below the axis", {kLeft + 230, ly}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kTrial, 1,
              cv::LINE_AA);
  return img;
}

void save_tune_plot(const std::string& path, const TunePlotSeries& series) {
  save_png_image(path, render_tune_plot(series));
}

}  // namespace parkmap
