// Metrics on synthetic signals with known answers.
#include <cmath>

#include <gtest/gtest.h>

#include "signal_metrics.hpp"

using namespace overmps::compare;

namespace {
/// A Gaussian pulse of height a at t0 (width w) sampled unevenly (alternating 0.7/1.3 ms).
TimeSeries pulse(double a, double t0, double w, double t1 = 1.0) {
  TimeSeries s;
  double t = 0;
  for (int k = 0; t <= t1; ++k) {
    s.push(t, a * std::exp(-0.5 * std::pow((t - t0) / w, 2)));
    t += (k % 2 ? 1.3e-3 : 0.7e-3);
  }
  return s;
}
TimeSeries constant(double v, double t0, double t1, double dt) {
  TimeSeries s;
  for (double t = t0; t <= t1 + 1e-12; t += dt) s.push(t, v);
  return s;
}
}  // namespace

TEST(TimeSeries, ClockIsOnMultiplesOfDt) {
  auto c = makeClock(0.0105, 0.0141, 1e-3);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_NEAR(c.front(), 0.011, 1e-15);
  EXPECT_NEAR(c.back(), 0.014, 1e-15);
  TimeSeries s;
  s.push(0, 0);
  s.push(1, 10);
  EXPECT_DOUBLE_EQ(s.at(0.25), 2.5);
  EXPECT_TRUE(std::isnan(s.at(1.5)));
}

TEST(PressureMetrics, PeakValueTimeAndOnset) {
  auto p = pulse(10000.0, 0.42, 0.01);
  auto st = pressureStats(p);
  EXPECT_NEAR(st.peak, 10000.0, 5.0);
  EXPECT_NEAR(st.peak_time, 0.42, 1.3e-3);
  // onset: 10000 exp(-x^2/2) = 1000 -> x = sqrt(2 ln 10) = 2.1460 widths before the peak
  ASSERT_TRUE(st.onset_time.has_value());
  EXPECT_NEAR(*st.onset_time, 0.42 - 0.01 * std::sqrt(2 * std::log(10.0)), 2e-5);
}

// The 1 ms box mean: a resolved load keeps its peak (ratio near 1), a spike of one 0.1 ms
// sample loses most of it (ratio about 10), and a constant is its own mean.
TEST(PressureMetrics, BoxMeanKeepsAResolvedPeakAndExposesASpike) {
  auto wide = pulse(10000.0, 0.42, 0.01);
  auto st = pressureStats(wide);
  EXPECT_NEAR(st.peak_box, 10000.0 * (1 - std::pow(0.5e-3 / 0.01, 2) / 6), 10.0);
  ASSERT_TRUE(st.raw_over_box.has_value());
  EXPECT_NEAR(*st.raw_over_box, 1.0, 2e-3);
  TimeSeries spike = constant(0.0, 0.0, 0.5, 1e-4);
  spike.v[2000] = 30000.0;  // one sample of 0.1 ms at t = 0.2 s: the triangle holds 3 Pa s
  auto sp = pressureStats(spike);
  EXPECT_NEAR(sp.peak, 30000.0, 1e-9);
  EXPECT_NEAR(sp.peak_box, 30000.0 * 1e-4 / 1e-3, 1e-6);
  EXPECT_NEAR(*sp.raw_over_box, 10.0, 1e-6);
  EXPECT_NEAR(boxMean(constant(5.0, 0.0, 1.0, 1e-3), 0.5, 1e-3), 5.0, 1e-12);
  EXPECT_TRUE(std::isnan(boxMean(constant(5.0, 0.0, 1.0, 1e-3), 0.0, 1e-3)));
}

// The impulse over 50 ms from the signal's own onset: a held load gives p x 50 ms wherever it
// starts (a lag does not change it), a spike of the same peak almost nothing, and a run that
// ends inside the window none.
TEST(PressureMetrics, ImpulseMeasuresTheHeldLoadFromItsOwnOnset) {
  auto step = [](double t0, double end) {
    TimeSeries s;
    for (int k = 0; k * 1e-4 <= end + 1e-12; ++k) s.push(k * 1e-4, k * 1e-4 >= t0 - 1e-12 ? 8000.0 : 0.0);
    return s;
  };
  const auto held = pressureStats(step(0.40, 1.0));
  ASSERT_TRUE(held.impulse.has_value());
  // the ramp from the sample before t0 puts the 1 kPa crossing 7/8 of a sample before t0; the
  // window's first 7/8 sample holds the ramp's mean 4500 Pa instead of 8000
  EXPECT_NEAR(*held.impulse, 8000.0 * 0.05 - (8000.0 - 4500.0) * 0.875e-4, 1e-6);
  const auto late = comparePressure(step(0.43, 1.0), step(0.40, 1.0));
  ASSERT_TRUE(late.impulse_ratio.has_value());
  EXPECT_NEAR(*late.impulse_ratio, 1.0, 1e-9);
  EXPECT_NEAR(*late.onset_time_error, 0.03, 1e-9);
  TimeSeries spike = constant(0.0, 0.0, 1.0, 1e-4);
  spike.v[4000] = 8000.0;  // one sample at 0.4 s: same peak, a triangle of 0.8 Pa s
  const auto sp = comparePressure(spike, step(0.40, 1.0));
  ASSERT_TRUE(sp.impulse_ratio.has_value());
  EXPECT_LT(*sp.impulse_ratio, 0.01);
  EXPECT_NEAR(sp.peak_ratio, 1.0, 1e-12);
  EXPECT_FALSE(pressureStats(step(0.40, 0.44)).impulse.has_value());
  EXPECT_FALSE(pressureStats(constant(500.0, 0.0, 1.0, 1e-3)).impulse.has_value());
}

TEST(PressureMetrics, ShiftGivesTimeErrorEqualToShiftAndScaleGivesPeakError) {
  auto ref = pulse(10000.0, 0.40, 0.01);
  // same sampling grid shifted: build from the analytic form so both peak exactly on samples
  TimeSeries shifted, scaled;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    shifted.push(ref.t[i] + 0.025, ref.v[i]);  // 25 ms later
    scaled.push(ref.t[i], 0.8 * ref.v[i]);     // 20 % lower
  }
  auto c = comparePressure(shifted, ref);
  EXPECT_NEAR(c.peak_time_error, 0.025, 1e-12);
  ASSERT_TRUE(c.onset_time_error.has_value());
  EXPECT_NEAR(*c.onset_time_error, 0.025, 1e-12);
  EXPECT_NEAR(c.peak_rel_error, 0.0, 1e-12);
  ASSERT_TRUE(c.window_rms_error.has_value());
  EXPECT_GT(*c.window_rms_error, 0.1);
  // window [onset_ref - 0.02, onset_ref + 0.1] on the 1 kHz clock
  double on = *pressureStats(ref).onset_time;
  auto expected = static_cast<std::size_t>(std::floor((on + 0.1) / 1e-3) - std::ceil((on - 0.02) / 1e-3) + 1);
  EXPECT_EQ(c.window_samples, expected);
  auto k = comparePressure(scaled, ref);
  EXPECT_NEAR(k.peak_rel_error, 0.2, 1e-12);
  EXPECT_NEAR(k.peak_ratio, 0.8, 1e-12);
  EXPECT_NEAR(k.peak_time_error, 0.0, 1e-12);
  // identical signals: zero errors
  auto z = comparePressure(ref, ref);
  EXPECT_DOUBLE_EQ(z.peak_rel_error, 0.0);
  EXPECT_NEAR(*z.window_rms_error, 0.0, 1e-12);
}

TEST(PressureMetrics, WindowErrorOfAConstantOffset) {
  // reference: a 2 kPa step at 0.4 s; sim = reference + 200 Pa everywhere -> RMS = MAE = 0.1
  TimeSeries r, s;
  for (int k = 0; k <= 1000; ++k) {
    double t = k * 1e-3, v = t >= 0.4 ? 2000.0 : 0.0;
    r.push(t, v);
    s.push(t, v + 200.0);
  }
  auto c = comparePressure(s, r);
  EXPECT_NEAR(*c.window_rms_error, 0.1, 1e-12);
  EXPECT_NEAR(*c.window_mae, 0.1, 1e-12);
  // onset: the 1 kPa crossing between the samples 0.399 (0 Pa) and 0.400 (2 kPa)
  EXPECT_NEAR(*c.window_begin, 0.3995 - 0.02, 1e-9);
  EXPECT_NEAR(*c.window_end, 0.3995 + 0.10, 1e-9);
  EXPECT_EQ(c.window_samples, 120u);
}

TEST(PressureMetrics, NoOnsetMeansNoWindow) {
  auto r = pulse(500.0, 0.4, 0.01);
  auto c = comparePressure(r, r);
  EXPECT_FALSE(c.window_rms_error.has_value());
  EXPECT_FALSE(pressureStats(r).onset_time.has_value());
}

TEST(HeightMetrics, StepArrivalAndMaximum) {
  TimeSeries h;
  for (int k = 0; k <= 2000; ++k) {
    double t = k * 1e-3;
    h.push(t, t < 0.5 ? 0.001 : 0.001 + 0.2 * std::min(1.0, (t - 0.5) / 0.1));
  }
  auto st = heightStats(h);
  ASSERT_TRUE(st.arrival_time.has_value());
  // rises 0.01 above the initial value at 0.5 + 0.1 * 0.01 / 0.2 = 0.505
  EXPECT_NEAR(*st.arrival_time, 0.505, 1e-9);
  EXPECT_NEAR(st.max, 0.201, 1e-12);
  EXPECT_NEAR(st.max_time, 0.6, 1.5e-3);  // first sample at the plateau (rounding)
}

TEST(HeightMetrics, NmaeOfTwoConstantsKnownOffsetApart) {
  auto r = constant(0.30, 0.0, 2.0, 0.98e-3);
  auto s = constant(0.33, 0.5, 3.0, 1.7e-3);  // common range [0.5, 2.0]
  auto c = compareHeight(s, r);
  ASSERT_TRUE(c.nmae.has_value());
  EXPECT_NEAR(*c.nmae, 0.03 / 0.30, 1e-9);
  EXPECT_NEAR(c.t_begin, 0.5, 1e-12);
  EXPECT_NEAR(c.t_end, 2.0, 2e-3);
  EXPECT_NEAR(c.max_rel_error, 0.1, 1e-9);
  EXPECT_GT(c.samples, 1400u);
  EXPECT_LT(c.samples, 1502u);
}

TEST(HeightMetrics, ArrivalShiftIsArrivalError) {
  TimeSeries a, b;
  for (int k = 0; k <= 1000; ++k) {
    double t = k * 1e-3;
    a.push(t, t < 0.3 ? 0.0 : 0.1);
    b.push(t, t < 0.36 ? 0.0 : 0.1);
  }
  auto c = compareHeight(b, a);
  ASSERT_TRUE(c.arrival_time_error.has_value());
  EXPECT_NEAR(*c.arrival_time_error, 0.06, 1e-9);
}
