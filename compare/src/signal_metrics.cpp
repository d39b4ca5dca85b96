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

PressureStats pressure_stats(const TimeSeries& p, const MetricParams& mp) {
  PressureStats st;
  if (p.empty()) return st;
  auto m = maximum(p);
  st.peak = m.value;
  st.peak_time = m.time;
  st.onset_time = first_crossing(p, mp.onset_level);
  return st;
}

PressureComparison compare_pressure(const TimeSeries& s, const TimeSeries& r,
                                    const MetricParams& mp) {
  PressureComparison c;
  auto ss = pressure_stats(s, mp), rs = pressure_stats(r, mp);
  c.peak_rel_error = std::abs(ss.peak - rs.peak) / std::abs(rs.peak);
  c.peak_ratio = ss.peak / rs.peak;
  c.peak_time_error = ss.peak_time - rs.peak_time;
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
