#include "signal_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace overmps::compare {

TimeSeries clip(const TimeSeries& s, double t0, double t1) {
  TimeSeries out;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.t[i] >= t0 - 1e-12 && s.t[i] <= t1 + 1e-12) out.push(s.t[i], s.v[i]);
  return out;
}

namespace {
/// int_{t_0}^{x} p dt of the linear interpolant, with the running integral I at the samples.
double integral_to(const TimeSeries& s, const std::vector<double>& I, double x) {
  const auto it = std::upper_bound(s.t.begin(), s.t.end(), x);
  if (it == s.t.begin()) return 0.0;
  const std::size_t k = std::size_t(it - s.t.begin()) - 1;
  if (k + 1 >= s.size()) return I.back();
  const double a = (x - s.t[k]) / (s.t[k + 1] - s.t[k]);
  const double vx = s.v[k] + a * (s.v[k + 1] - s.v[k]);
  return I[k] + 0.5 * (s.v[k] + vx) * (x - s.t[k]);
}

std::vector<double> running_integral(const TimeSeries& s) {
  std::vector<double> I(s.size(), 0.0);
  for (std::size_t k = 1; k < s.size(); ++k)
    I[k] = I[k - 1] + 0.5 * (s.v[k] + s.v[k - 1]) * (s.t[k] - s.t[k - 1]);
  return I;
}

/// The box mean over [t - w/2, t + w/2] from the running integral I; NaN where the box
/// leaves the series.
double box_mean_of(const TimeSeries& s, const std::vector<double>& I, double t, double w) {
  if (s.size() < 2 || t - w / 2 < s.t_begin() - 1e-12 || t + w / 2 > s.t_end() + 1e-12) return NAN;
  return (integral_to(s, I, t + w / 2) - integral_to(s, I, t - w / 2)) / w;
}
}  // namespace

double box_mean(const TimeSeries& s, double t, double w) {
  return s.size() < 2 ? NAN : box_mean_of(s, running_integral(s), t, w);
}

PressureStats pressure_stats(const TimeSeries& p, const MetricParams& mp) {
  PressureStats st;
  if (p.empty()) return st;
  auto m = maximum(p);
  st.peak = m.value;
  st.peak_time = m.time;
  st.onset_time = first_crossing(p, mp.onset_level);
  if (p.size() >= 2 && mp.box_width > 0) {
    const auto I = running_integral(p);
    bool any = false;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double b = box_mean_of(p, I, p.t[i], mp.box_width);
      if (std::isnan(b)) continue;
      if (!any || b > st.peak_box) st.peak_box = b, st.peak_box_time = p.t[i], any = true;
    }
    if (any && st.peak_box > 0) st.raw_over_box = st.peak / st.peak_box;
  }
  return st;
}

PressureComparison compare_pressure(const TimeSeries& s, const TimeSeries& r,
                                    const MetricParams& mp) {
  PressureComparison c;
  auto ss = pressure_stats(s, mp), rs = pressure_stats(r, mp);
  c.peak_rel_error = std::abs(ss.peak - rs.peak) / std::abs(rs.peak);
  c.peak_ratio = ss.peak / rs.peak;
  c.peak_time_error = ss.peak_time - rs.peak_time;
  c.peak_box_rel_error = std::abs(ss.peak_box - rs.peak_box) / std::abs(rs.peak_box);
  c.peak_box_ratio = ss.peak_box / rs.peak_box;
  if (ss.onset_time && rs.onset_time) c.onset_time_error = *ss.onset_time - *rs.onset_time;
  if (rs.onset_time && !s.empty() && !r.empty()) {
    double w0 = std::max({*rs.onset_time - mp.window_before, s.t_begin(), r.t_begin()});
    double w1 = std::min({*rs.onset_time + mp.window_after, s.t_end(), r.t_end()});
    auto clk = make_clock(w0, w1, mp.clock_dt);
    if (!clk.empty()) {
      auto a = resample(s, clk), b = resample(r, clk);
      double sq = 0, ab = 0;
      std::size_t n = 0;
      for (std::size_t k = 0; k < clk.size(); ++k) {
        if (std::isnan(a[k]) || std::isnan(b[k])) continue;
        double d = a[k] - b[k];
        sq += d * d;
        ab += std::abs(d);
        ++n;
      }
      if (n > 0) {
        c.window_rms_error = std::sqrt(sq / n) / std::abs(rs.peak);
        c.window_mae = ab / n / std::abs(rs.peak);
        c.window_begin = w0;
        c.window_end = w1;
        c.window_samples = n;
      }
    }
  }
  return c;
}

HeightStats height_stats(const TimeSeries& h, const MetricParams& mp) {
  HeightStats st;
  if (h.empty()) return st;
  st.initial = h.v.front();
  auto m = maximum(h);
  st.max = m.value;
  st.max_time = m.time;
  st.arrival_time = first_crossing(h, st.initial + mp.arrival_rise);
  return st;
}

HeightComparison compare_height(const TimeSeries& s, const TimeSeries& r,
                                const MetricParams& mp) {
  HeightComparison c;
  if (s.empty() || r.empty()) return c;
  auto ss = height_stats(s, mp), rs = height_stats(r, mp);
  if (ss.arrival_time && rs.arrival_time) c.arrival_time_error = *ss.arrival_time - *rs.arrival_time;
  c.t_begin = std::max(s.t_begin(), r.t_begin());
  c.t_end = std::min(s.t_end(), r.t_end());
  auto clk = make_clock(c.t_begin, c.t_end, mp.clock_dt);
  auto a = resample(s, clk), b = resample(r, clk);
  double sum = 0, rmax = -1e300;
  std::size_t n = 0;
  for (std::size_t k = 0; k < clk.size(); ++k) {
    if (std::isnan(a[k]) || std::isnan(b[k])) continue;
    sum += std::abs(a[k] - b[k]);
    rmax = std::max(rmax, b[k]);
    ++n;
  }
  c.samples = n;
  if (n > 0 && rmax > 0) c.nmae = sum / n / rmax;
  auto sc = clip(s, c.t_begin, c.t_end), rc = clip(r, c.t_begin, c.t_end);
  if (!sc.empty() && !rc.empty()) {
    auto ms = maximum(sc), mr = maximum(rc);
    c.max_rel_error = std::abs(ms.value - mr.value) / std::abs(mr.value);
    c.max_time_error = ms.time - mr.time;
  }
  return c;
}

}  // namespace overmps::compare
