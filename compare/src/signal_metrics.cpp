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
double integralTo(const TimeSeries& s, const std::vector<double>& I, double x) {
  const auto it = std::upper_bound(s.t.begin(), s.t.end(), x);
  if (it == s.t.begin()) return 0.0;
  const std::size_t k = std::size_t(it - s.t.begin()) - 1;
  if (k + 1 >= s.size()) return I.back();
  const double a = (x - s.t[k]) / (s.t[k + 1] - s.t[k]);
  const double vx = s.v[k] + a * (s.v[k + 1] - s.v[k]);
  return I[k] + 0.5 * (s.v[k] + vx) * (x - s.t[k]);
}

std::vector<double> runningIntegral(const TimeSeries& s) {
  std::vector<double> I(s.size(), 0.0);
  for (std::size_t k = 1; k < s.size(); ++k) I[k] = I[k - 1] + 0.5 * (s.v[k] + s.v[k - 1]) * (s.t[k] - s.t[k - 1]);
  return I;
}

/// The box mean over [t - w/2, t + w/2] from the running integral I; NaN where the box
/// leaves the series.
double boxMeanOf(const TimeSeries& s, const std::vector<double>& I, double t, double w) {
  if (s.size() < 2 || t - w / 2 < s.tBegin() - 1e-12 || t + w / 2 > s.tEnd() + 1e-12) return NAN;
  return (integralTo(s, I, t + w / 2) - integralTo(s, I, t - w / 2)) / w;
}
}  // namespace

double boxMean(const TimeSeries& s, double t, double w) {
  return s.size() < 2 ? NAN : boxMeanOf(s, runningIntegral(s), t, w);
}

PressureStats pressureStats(const TimeSeries& p, const MetricParams& mp) {
  PressureStats st;
  if (p.empty()) return st;
  auto m = maximum(p);
  st.peak = m.value;
  st.peak_time = m.time;
  st.onset_time = firstCrossing(p, mp.onset_level);
  if (p.size() < 2) return st;
  const auto I = runningIntegral(p);
  if (mp.box_width > 0) {
    bool any = false;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double b = boxMeanOf(p, I, p.t[i], mp.box_width);
      if (std::isnan(b)) continue;
      if (!any || b > st.peak_box) st.peak_box = b, st.peak_box_time = p.t[i], any = true;
    }
    if (any && st.peak_box > 0) st.raw_over_box = st.peak / st.peak_box;
  }
  if (st.onset_time && mp.impulse_window > 0 && *st.onset_time + mp.impulse_window <= p.tEnd() + 1e-12)
    st.impulse = integralTo(p, I, *st.onset_time + mp.impulse_window) - integralTo(p, I, *st.onset_time);
  return st;
}

PressureComparison comparePressure(const TimeSeries& s, const TimeSeries& r, const MetricParams& mp) {
  PressureComparison c;
  auto ss = pressureStats(s, mp), rs = pressureStats(r, mp);
  c.peak_rel_error = std::abs(ss.peak - rs.peak) / std::abs(rs.peak);
  c.peak_ratio = ss.peak / rs.peak;
  c.peak_time_error = ss.peak_time - rs.peak_time;
  c.peak_box_rel_error = std::abs(ss.peak_box - rs.peak_box) / std::abs(rs.peak_box);
  c.peak_box_ratio = ss.peak_box / rs.peak_box;
  if (ss.onset_time && rs.onset_time) c.onset_time_error = *ss.onset_time - *rs.onset_time;
  if (ss.impulse && rs.impulse && *rs.impulse != 0) c.impulse_ratio = *ss.impulse / *rs.impulse;
  if (rs.onset_time && !s.empty() && !r.empty()) {
    double w0 = std::max({*rs.onset_time - mp.window_before, s.tBegin(), r.tBegin()});
    double w1 = std::min({*rs.onset_time + mp.window_after, s.tEnd(), r.tEnd()});
    auto clk = makeClock(w0, w1, mp.clock_dt);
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

HeightStats heightStats(const TimeSeries& h, const MetricParams& mp) {
  HeightStats st;
  if (h.empty()) return st;
  st.initial = h.v.front();
  auto m = maximum(h);
  st.max = m.value;
  st.max_time = m.time;
  st.arrival_time = firstCrossing(h, st.initial + mp.arrival_rise);
  return st;
}

HeightComparison compareHeight(const TimeSeries& s, const TimeSeries& r, const MetricParams& mp) {
  HeightComparison c;
  if (s.empty() || r.empty()) return c;
  auto ss = heightStats(s, mp), rs = heightStats(r, mp);
  if (ss.arrival_time && rs.arrival_time) c.arrival_time_error = *ss.arrival_time - *rs.arrival_time;
  c.t_begin = std::max(s.tBegin(), r.tBegin());
  c.t_end = std::min(s.tEnd(), r.tEnd());
  auto clk = makeClock(c.t_begin, c.t_end, mp.clock_dt);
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
