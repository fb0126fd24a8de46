// CameraSensor: the eye camera's image formation — RGGB mosaic and OpenCV's Bayer code, shot
// noise growing with the signal, auto exposure and white balance adapting, vignetting,
// determinism and independent noise per seed.
#include "sim/camera/camera_sensor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "sim/camera/bayer_mosaic.hpp"

namespace icub::sim {
namespace {

constexpr double kFocal = 219.0;  // the iCub's calibrated eye at 320×240
constexpr double kInterval = 0.05;

cv::Mat flat_light(double b, double g, double r, cv::Size size = {160, 120}) {
  return cv::Mat(size, CV_32FC3, cv::Scalar(b, g, r));
}

CameraSensorParameters without_vignetting() {
  CameraSensorParameters p;
  p.vignetting_strength = 0.0;
  return p;
}

// Mean and variance of the green pixels of a read-out (away from the borders).
void green_statistics(const cv::Mat& raw, double& mean, double& variance) {
  double sum = 0.0, squares = 0.0;
  long n = 0;
  for (int r = 2; r < raw.rows - 2; ++r)
    for (int c = 2; c < raw.cols - 2; ++c) {
      if (rggb_channel(r, c) != 1) continue;
      const double v = raw.at<unsigned short>(r, c);
      sum += v;
      squares += v * v;
      ++n;
    }
  mean = sum / n;
  variance = squares / n - mean * mean;
}

double raw_mean(const cv::Mat& raw, int max_level) {
  return cv::mean(raw)[0] / max_level;
}

TEST(BayerMosaic, RggbCodeIsOpenCvsBayerBG) {
  // A synthetic RGGB pattern of distinct levels: R 200, G 100, B 30.
  cv::Mat raw(8, 8, CV_8U);
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 8; ++c) {
      const int channel = rggb_channel(r, c);
      raw.at<unsigned char>(r, c) = channel == 2 ? 200 : channel == 1 ? 100 : 30;
    }
  EXPECT_EQ(rggb_channel(0, 0), 2);
  EXPECT_EQ(rggb_channel(0, 1), 1);
  EXPECT_EQ(rggb_channel(1, 0), 1);
  EXPECT_EQ(rggb_channel(1, 1), 0);
  const cv::Vec3b centre = demosaic_rggb(raw).at<cv::Vec3b>(4, 4);
  EXPECT_EQ(centre, cv::Vec3b(30, 100, 200));  // BGR
  // The other three codes read the same pattern as other colours.
  for (int code : {cv::COLOR_BayerGB2BGR, cv::COLOR_BayerRG2BGR, cv::COLOR_BayerGR2BGR}) {
    cv::Mat other;
    cv::demosaicing(raw, other, code);
    EXPECT_NE(other.at<cv::Vec3b>(4, 4), cv::Vec3b(30, 100, 200)) << "code " << code;
  }
}

TEST(BayerMosaic, FlatColourRoundTrips) {
  const cv::Mat colour = flat_light(0.25, 0.5, 0.75, {32, 24});
  const cv::Mat mosaic = mosaic_rggb(colour);
  ASSERT_EQ(mosaic.type(), CV_32F);
  EXPECT_FLOAT_EQ(mosaic.at<float>(0, 0), 0.75f);  // R
  EXPECT_FLOAT_EQ(mosaic.at<float>(0, 1), 0.5f);   // G
  EXPECT_FLOAT_EQ(mosaic.at<float>(1, 1), 0.25f);  // B
  cv::Mat raw16;
  mosaic.convertTo(raw16, CV_16U, 4000.0);
  const cv::Mat back = demosaic_rggb(raw16);
  for (int r = 1; r < back.rows - 1; ++r)
    for (int c = 1; c < back.cols - 1; ++c)
      ASSERT_EQ(back.at<cv::Vec3w>(r, c), cv::Vec3w(1000, 2000, 3000)) << r << "," << c;
  EXPECT_THROW(demosaic_rggb(cv::Mat(4, 4, CV_32F)), Error);
}

TEST(CameraSensor, NoiseVarianceGrowsWithTheSignalAsShotNoise) {
  const CameraSensorParameters p = without_vignetting();
  const int max_level = (1 << p.adc_bits) - 1;
  const double levels_per_electron = max_level / p.full_well_electrons;  // at 0 dB
  for (double light : {0.05, 0.2, 0.6}) {
    CameraSensor sensor(p, 7, 1.0, 1.0);  // first frame: reference exposure, 0 dB
    ASSERT_DOUBLE_EQ(sensor.shutter_s(), p.reference_exposure_s);
    ASSERT_DOUBLE_EQ(sensor.settings().gain_db, 0.0);
    const cv::Mat raw = sensor.capture_raw(flat_light(light, light, light), kFocal, kInterval);
    double mean = 0.0, variance = 0.0;
    green_statistics(raw, mean, variance);
    const double electrons = light * p.full_well_electrons;
    EXPECT_NEAR(mean, electrons * levels_per_electron, 0.01 * mean + 0.5) << "light " << light;
    const double expected = (electrons + p.read_noise_electrons * p.read_noise_electrons) *
                                levels_per_electron * levels_per_electron +
                            1.0 / 12.0;  // quantisation
    EXPECT_NEAR(variance, expected, 0.08 * expected) << "light " << light;
  }
  // Read noise alone in the dark.
  CameraSensor dark(p, 7, 1.0, 1.0);
  double mean = 0.0, variance = 0.0;
  green_statistics(dark.capture_raw(flat_light(0.01, 0.01, 0.01), kFocal, kInterval), mean,
                   variance);
  EXPECT_NEAR(variance, (200.0 + 225.0) * levels_per_electron * levels_per_electron + 1.0 / 12.0,
              0.1 * variance);
}

TEST(CameraSensor, AutoExposureConvergesAndAdaptsWhenTheLightChanges) {
  const CameraSensorParameters p = without_vignetting();
  const int max_level = (1 << p.adc_bits) - 1;
  for (double light : {0.004, 0.9}) {
    CameraSensor sensor(p, 3, 1.0, 1.0);
    const cv::Mat input = flat_light(light, light, light);
    double first = 0.0, last = 0.0;
    for (int frame = 0; frame < 30; ++frame) {
      const double mean = raw_mean(sensor.capture_raw(input, kFocal, kInterval), max_level);
      if (frame == 0) first = mean;
      last = mean;
    }
    EXPECT_GT(std::abs(std::log(first / p.exposure_target)), 1.0) << "light " << light;
    EXPECT_NEAR(last, p.exposure_target, 0.05 * p.exposure_target) << "light " << light;
    if (light < 0.01) {  // dark: the shutter opens to the frame interval, then the gain rises
      EXPECT_NEAR(sensor.shutter_s(), kInterval, 1e-9);
      EXPECT_GT(sensor.settings().gain_db, 10.0);
      EXPECT_LE(sensor.settings().gain_db, p.max_gain_db);
    } else {  // bright: a short shutter at 0 dB
      EXPECT_LT(sensor.shutter_s(), p.reference_exposure_s);
      EXPECT_DOUBLE_EQ(sensor.settings().gain_db, 0.0);
    }
  }
  // The light quadruples: the next frame is too bright, then the exposure follows, a frame at a
  // time (not at once).
  CameraSensor sensor(p, 3, 1.0, 1.0);
  for (int frame = 0; frame < 30; ++frame)
    sensor.capture_raw(flat_light(0.05, 0.05, 0.05), kFocal, kInterval);
  const double shutter_before = sensor.shutter_s();
  std::vector<double> means;
  for (int frame = 0; frame < 30; ++frame)
    means.push_back(
        raw_mean(sensor.capture_raw(flat_light(0.2, 0.2, 0.2), kFocal, kInterval), max_level));
  EXPECT_NEAR(means[0], 4.0 * p.exposure_target, 0.1 * 4.0 * p.exposure_target);
  EXPECT_GT(means[1], 1.5 * p.exposure_target);  // one frame corrects 30% of the log error
  EXPECT_LT(means[1], means[0]);
  EXPECT_NEAR(means.back(), p.exposure_target, 0.05 * p.exposure_target);
  EXPECT_NEAR(sensor.shutter_s(), shutter_before / 4.0, 0.05 * shutter_before / 4.0);
}

TEST(CameraSensor, SettledExposureMeetsTheTargetOnTheFirstFrame) {
  const CameraSensorParameters p = without_vignetting();
  CameraSensor sensor(p, 3, 1.0, 1.0);
  const cv::Mat input = flat_light(0.03, 0.03, 0.03);
  sensor.settle_exposure(input, kFocal, kInterval);
  EXPECT_NEAR(raw_mean(sensor.capture_raw(input, kFocal, kInterval), (1 << p.adc_bits) - 1),
              p.exposure_target, 0.03 * p.exposure_target);
}

TEST(CameraSensor, WhiteBalanceNeutralisesATintedGrey) {
  // A grey card under warm light (more red, less blue), the white balance starting off neutral.
  CameraSensor sensor(without_vignetting(), 5, 1.0, 1.0);
  const cv::Mat tinted = flat_light(0.08, 0.12, 0.18);
  cv::Scalar first;
  cv::Mat image;
  for (int frame = 0; frame < 80; ++frame) {
    image = sensor.capture(tinted, kFocal, kInterval);
    if (frame == 0) first = cv::mean(image);
  }
  EXPECT_GT(first[2] - first[0], 30.0);  // red above blue at first
  const cv::Scalar last = cv::mean(image);
  EXPECT_NEAR(last[0], last[1], 2.0);
  EXPECT_NEAR(last[2], last[1], 2.0);
  EXPECT_NEAR(sensor.settings().red_gain, 0.12 / 0.18, 0.02);
  EXPECT_NEAR(sensor.settings().blue_gain, 0.12 / 0.08, 0.03);
}

TEST(CameraSensor, VignettingDarkensTheCornersByTheDocumentedRatio) {
  // The documented figure: ~55% in the corners of a 320×240 image at the iCub's focal length.
  const double corner = CameraSensor::vignetting(0, 0, 320, 240, kFocal, 0.5);
  EXPECT_NEAR(corner, 0.55, 0.01);
  EXPECT_NEAR(CameraSensor::vignetting(159.5, 119.5, 320, 240, kFocal, 0.5), 1.0, 1e-12);
  // Full cos⁴ law: cos²θ = f² / (f² + d²).
  const double d2 = 159.5 * 159.5 + 119.5 * 119.5;
  EXPECT_NEAR(CameraSensor::vignetting(0, 0, 320, 240, kFocal, 1.0),
              std::pow(kFocal * kFocal / (kFocal * kFocal + d2), 2.0), 1e-12);
  // In a read-out of a flat white: corner patches against the centre.
  CameraSensorParameters p;
  p.vignetting_strength = 0.5;
  CameraSensor sensor(p, 9, 1.0, 1.0);
  const cv::Mat raw = sensor.capture_raw(flat_light(0.6, 0.6, 0.6, {320, 240}), kFocal, kInterval);
  cv::Mat level;
  raw.convertTo(level, CV_64F);
  const double centre = cv::mean(level(cv::Rect(156, 116, 8, 8)))[0];
  const double top_left = cv::mean(level(cv::Rect(0, 0, 4, 4)))[0];
  const double bottom_right = cv::mean(level(cv::Rect(316, 236, 4, 4)))[0];
  const double expected = CameraSensor::vignetting(1.5, 1.5, 320, 240, kFocal, 0.5) /
                          CameraSensor::vignetting(159.5, 119.5, 320, 240, kFocal, 0.5);
  EXPECT_NEAR(top_left / centre, expected, 0.03);
  EXPECT_NEAR(bottom_right / centre, expected, 0.03);
}

TEST(CameraSensor, SameSeedSameBytesAndSeedsGiveIndependentNoise) {
  const cv::Mat input = flat_light(0.1, 0.12, 0.09);
  auto run = [&](std::uint64_t seed) {
    CameraSensor sensor(without_vignetting(), seed, 1.05, 0.95);  // a flat image: noise alone
    std::vector<cv::Mat> frames;
    for (int frame = 0; frame < 3; ++frame) frames.push_back(sensor.capture(input, kFocal, 0.05));
    return frames;
  };
  const auto a = run(11), b = run(11), c = run(12);
  for (int frame = 0; frame < 3; ++frame) {
    EXPECT_EQ(cv::norm(a[frame], b[frame], cv::NORM_INF), 0.0) << "frame " << frame;
  }
  EXPECT_GT(cv::norm(a[1], a[2], cv::NORM_L1), 0.0);  // another frame, other noise
  // Two seeds (the left and right eyes): their noise is uncorrelated.
  cv::Mat noise_a, noise_c;
  a[0].convertTo(noise_a, CV_64F);
  c[0].convertTo(noise_c, CV_64F);
  noise_a -= cv::mean(noise_a);
  noise_c -= cv::mean(noise_c);
  const double correlation =
      noise_a.dot(noise_c) / std::sqrt(noise_a.dot(noise_a) * noise_c.dot(noise_c));
  EXPECT_LT(std::abs(correlation), 0.05);
}

TEST(CameraSensor, NeutralSensorGivesTheRenderBack) {
  // Render → linear → sensor at the exposure that maps white to the ADC's top: about the same
  // grey levels (noise and the tone curve's rounding aside).
  CameraSensorParameters p = without_vignetting();
  p.read_noise_electrons = 0.0;
  p.exposure_adaptation = 1.0;
  cv::Mat render(60, 80, CV_8UC3, cv::Scalar(40, 120, 200));
  CameraSensor sensor(p, 1, 1.0, 1.0);
  const cv::Mat out = sensor.capture(CameraSensor::linear_from_render(render), kFocal, kInterval);
  const cv::Scalar mean = cv::mean(out(cv::Rect(2, 2, 76, 56)));
  EXPECT_NEAR(mean[0], 40.0, 2.0);
  EXPECT_NEAR(mean[1], 120.0, 2.0);
  EXPECT_NEAR(mean[2], 200.0, 2.0);
}

TEST(CameraSensor, BadParametersNameTheField) {
  CameraSensorParameters p;
  p.adc_bits = 20;
  try {
    p.check();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field().value_or(""), "CameraSensorParameters.adc_bits");
  }
  CameraSensor sensor(CameraSensorParameters{}, 1, 1.0, 1.0);
  EXPECT_THROW(sensor.capture(cv::Mat(10, 10, CV_8UC3), kFocal, kInterval), Error);
  EXPECT_THROW(sensor.capture(flat_light(0.1, 0.1, 0.1), -1.0, kInterval), Error);
}

}  // namespace
}  // namespace icub::sim
