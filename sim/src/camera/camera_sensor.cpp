// One eye camera's image formation (sim/camera/camera_sensor.hpp).
#include "sim/camera/camera_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "common/error.hpp"
#include "sim/camera/bayer_mosaic.hpp"

namespace icub::sim {
namespace {

void require(bool ok, const std::string& field, const std::string& message) {
  if (!ok) throw usage_error(message, "CameraSensorParameters." + field);
}

double gain_factor(double gain_db) {
  return std::pow(10.0, gain_db / 20.0);
}

// The most a single frame's metering may move the exposure (a black or a blinding frame would
// otherwise ask for an unbounded step).
constexpr double kMaxLogStep = 2.0;

}  // namespace

void CameraSensorParameters::check() const {
  require(vignetting_strength >= 0.0 && vignetting_strength <= 2.0, "vignetting_strength",
          "must lie in [0, 2]");
  require(lens_blur_sigma_px >= 0.0 && lens_blur_sigma_px <= 10.0, "lens_blur_sigma_px",
          "must lie in [0, 10] px");
  require(full_well_electrons >= 100.0 && full_well_electrons <= 1e6, "full_well_electrons",
          "must lie in [100, 1e6] electrons");
  require(read_noise_electrons >= 0.0 && read_noise_electrons <= 1000.0, "read_noise_electrons",
          "must lie in [0, 1000] electrons");
  require(adc_bits >= 8 && adc_bits <= 16, "adc_bits", "must lie in [8, 16]");
  require(reference_exposure_s > 0.0 && reference_exposure_s <= 1.0, "reference_exposure_s",
          "must lie in (0, 1] s");
  require(exposure_target > 0.0 && exposure_target < 1.0, "exposure_target", "must lie in (0, 1)");
  require(exposure_adaptation > 0.0 && exposure_adaptation <= 1.0, "exposure_adaptation",
          "must lie in (0, 1]");
  require(min_shutter_s > 0.0 && min_shutter_s <= reference_exposure_s, "min_shutter_s",
          "must lie in (0, reference_exposure_s]");
  require(max_gain_db >= 0.0 && max_gain_db <= 48.0, "max_gain_db", "must lie in [0, 48] dB");
  require(white_balance_adaptation >= 0.0 && white_balance_adaptation <= 1.0,
          "white_balance_adaptation", "must lie in [0, 1]");
  require(white_balance_min_gain > 0.0 && white_balance_min_gain <= 1.0, "white_balance_min_gain",
          "must lie in (0, 1]");
  require(white_balance_max_gain >= 1.0 && white_balance_max_gain <= 16.0, "white_balance_max_gain",
          "must lie in [1, 16]");
}

CameraSensor::CameraSensor(const CameraSensorParameters& parameters, std::uint64_t seed,
                           double red_gain, double blue_gain)
    : parameters_(parameters), noise_state_(seed == 0 ? 0x5eed : seed) {
  parameters_.check();
  settings_.shutter_s = parameters_.reference_exposure_s;
  settings_.red_gain =
      std::clamp(red_gain, parameters_.white_balance_min_gain, parameters_.white_balance_max_gain);
  settings_.blue_gain =
      std::clamp(blue_gain, parameters_.white_balance_min_gain, parameters_.white_balance_max_gain);
  const int levels = 1 << parameters_.adc_bits;
  tone_.resize(levels);
  for (int v = 0; v < levels; ++v) {
    tone_[v] = static_cast<unsigned char>(
        std::lround(255.0 * srgb_encode(static_cast<double>(v) / (levels - 1))));
  }
}

double CameraSensor::srgb_decode(double e) {
  return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}

double CameraSensor::srgb_encode(double l) {
  l = std::clamp(l, 0.0, 1.0);
  return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
}

cv::Mat CameraSensor::linear_from_render(const cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3) throw Error("the render must be CV_8UC3").field("bgr");
  static const std::vector<float> table = [] {
    std::vector<float> t(256);
    for (int v = 0; v < 256; ++v) t[v] = static_cast<float>(srgb_decode(v / 255.0));
    return t;
  }();
  cv::Mat light(bgr.size(), CV_32FC3);
  for (int r = 0; r < bgr.rows; ++r) {
    const unsigned char* source = bgr.ptr<unsigned char>(r);
    float* target = light.ptr<float>(r);
    for (int i = 0; i < 3 * bgr.cols; ++i) target[i] = table[source[i]];
  }
  return light;
}

double CameraSensor::vignetting(double col, double row, int width, int height, double focal_px,
                                double strength) {
  const double dx = col + 0.5 - width / 2.0, dy = row + 0.5 - height / 2.0;
  const double cos_squared = focal_px * focal_px / (focal_px * focal_px + dx * dx + dy * dy);
  return std::pow(cos_squared, 2.0 * strength);  // cos⁴(θ)^strength
}

const cv::Mat& CameraSensor::vignetting_map(cv::Size size, double focal_px) {
  if (vignetting_.size() != size || vignetting_focal_ != focal_px) {
    vignetting_.create(size, CV_32F);
    for (int r = 0; r < size.height; ++r) {
      float* row = vignetting_.ptr<float>(r);
      for (int c = 0; c < size.width; ++c)
        row[c] = static_cast<float>(
            vignetting(c, r, size.width, size.height, focal_px, parameters_.vignetting_strength));
    }
    vignetting_focal_ = focal_px;
  }
  return vignetting_;
}

void CameraSensor::set_exposure(double exposure, double frame_interval_s) {
  const double max_shutter = std::max(parameters_.min_shutter_s, frame_interval_s);
  settings_.shutter_s = std::clamp(exposure, parameters_.min_shutter_s, max_shutter);
  const double gain = std::max(1.0, exposure / settings_.shutter_s);
  settings_.gain_db = std::clamp(20.0 * std::log10(gain), 0.0, parameters_.max_gain_db);
}

void CameraSensor::adapt(const Metering& metering, double frame_interval_s) {
  const CameraSensorParameters& p = parameters_;
  const double error = std::log(p.exposure_target / std::max(metering.mean, 1e-6));
  const double step = std::clamp(p.exposure_adaptation * error, -kMaxLogStep, kMaxLogStep);
  set_exposure(settings_.shutter_s * gain_factor(settings_.gain_db) * std::exp(step),
               frame_interval_s);
  // Grey world: the gains that would make the mean red and blue equal to the mean green.
  if (metering.red > 1e-6 && metering.blue > 1e-6 && metering.green > 1e-6) {
    auto approach = [&](double gain, double target) {
      const double moved =
          std::exp(std::log(gain) + p.white_balance_adaptation * std::log(target / gain));
      return std::clamp(moved, p.white_balance_min_gain, p.white_balance_max_gain);
    };
    settings_.red_gain = approach(settings_.red_gain, metering.green / metering.red);
    settings_.blue_gain = approach(settings_.blue_gain, metering.green / metering.blue);
  }
}

void CameraSensor::settle_exposure(const cv::Mat& light, double focal_px, double frame_interval_s) {
  if (light.type() != CV_32FC3) throw Error("the light must be CV_32FC3").field("light");
  if (!(focal_px > 0.0)) throw Error("must be positive").field("focal_px");
  if (!(frame_interval_s > 0.0)) throw Error("must be positive").field("frame_interval_s");
  const cv::Mat& falloff = vignetting_map(light.size(), focal_px);
  const double white_balance[3] = {settings_.blue_gain, 1.0, settings_.red_gain};
  // The metering of capture without the noise, a few exposure steps in full.
  for (int iteration = 0; iteration < 8; ++iteration) {
    const double well = settings_.shutter_s / parameters_.reference_exposure_s;
    const double gain = gain_factor(settings_.gain_db);
    double sum = 0.0;
    for (int r = 0; r < light.rows; ++r) {
      const float* row = light.ptr<float>(r);
      const float* fall = falloff.ptr<float>(r);
      for (int c = 0; c < light.cols; ++c) {
        const int ch = rggb_channel(r, c);
        const double filled = std::min(1.0, double(row[3 * c + ch]) * fall[c] * well);
        sum += std::min(1.0, filled * gain * white_balance[ch]);
      }
    }
    const double mean = sum / double(light.total());
    const double error = std::log(parameters_.exposure_target / std::max(mean, 1e-6));
    set_exposure(settings_.shutter_s * gain_factor(settings_.gain_db) *
                     std::exp(std::clamp(error, -kMaxLogStep, kMaxLogStep)),
                 frame_interval_s);
  }
}

cv::Mat CameraSensor::capture_raw(const cv::Mat& light_in, double focal_px,
                                  double frame_interval_s) {
  if (light_in.type() != CV_32FC3) throw Error("the light must be CV_32FC3").field("light");
  if (light_in.rows < 2 || light_in.cols < 2)
    throw Error("the image is smaller than 2x2").field("light");
  if (!(focal_px > 0.0)) throw Error("must be positive").field("focal_px");
  if (!(frame_interval_s > 0.0)) throw Error("must be positive").field("frame_interval_s");
  const CameraSensorParameters& p = parameters_;
  set_exposure(settings_.shutter_s * gain_factor(settings_.gain_db), frame_interval_s);
  cv::Mat light = light_in;
  if (p.lens_blur_sigma_px > 0.0)
    cv::GaussianBlur(light_in, light, cv::Size(), p.lens_blur_sigma_px);
  const cv::Mat& falloff = vignetting_map(light.size(), focal_px);

  // Standard normal numbers for the noise, one per pixel, from this eye's generator.
  cv::Mat normal(light.size(), CV_32F);
  cv::RNG rng(noise_state_);
  rng.fill(normal, cv::RNG::NORMAL, 0.0, 1.0);
  noise_state_ = rng.state;

  const int max_level = (1 << p.adc_bits) - 1;
  const double electrons_per_unit = p.full_well_electrons * settings_.shutter_s /
                                    p.reference_exposure_s;  // per unit of linear light
  const double levels_per_electron =
      gain_factor(settings_.gain_db) * max_level / p.full_well_electrons;
  const double read_variance = p.read_noise_electrons * p.read_noise_electrons;
  const double white_balance[3] = {settings_.blue_gain, 1.0, settings_.red_gain};
  double sums[3] = {0.0, 0.0, 0.0}, balanced_sum = 0.0;
  long counts[3] = {0, 0, 0};
  cv::Mat raw(light.size(), CV_16U);
  for (int r = 0; r < light.rows; ++r) {
    const float* in = light.ptr<float>(r);
    const float* fall = falloff.ptr<float>(r);
    const float* n = normal.ptr<float>(r);
    unsigned short* out = raw.ptr<unsigned short>(r);
    for (int c = 0; c < light.cols; ++c) {
      const int ch = rggb_channel(r, c);
      double electrons =
          std::min(p.full_well_electrons,
                   std::max(0.0, double(in[3 * c + ch]) * fall[c]) * electrons_per_unit);
      electrons += std::sqrt(electrons + read_variance) * n[c];  // shot + read noise
      const double level = electrons * levels_per_electron;
      const double balanced = level * white_balance[ch];
      sums[ch] += level;
      ++counts[ch];
      balanced_sum += std::min(balanced, double(max_level));
      out[c] = static_cast<unsigned short>(std::clamp<long>(std::lround(balanced), 0, max_level));
    }
  }
  Metering metering;
  metering.mean = balanced_sum / (double(light.total()) * max_level);
  metering.blue = sums[0] / (std::max<long>(counts[0], 1) * double(max_level));
  metering.green = sums[1] / (std::max<long>(counts[1], 1) * double(max_level));
  metering.red = sums[2] / (std::max<long>(counts[2], 1) * double(max_level));
  adapt(metering, frame_interval_s);
  ++frames_;
  return raw;
}

cv::Mat CameraSensor::develop(const cv::Mat& raw) const {
  if (raw.type() != CV_16U) throw Error("the read-out must be CV_16U").field("raw");
  const cv::Mat bgr16 = demosaic_rggb(raw);
  const int max_level = static_cast<int>(tone_.size()) - 1;
  cv::Mat bgr(bgr16.size(), CV_8UC3);
  for (int r = 0; r < bgr16.rows; ++r) {
    const unsigned short* in = bgr16.ptr<unsigned short>(r);
    unsigned char* out = bgr.ptr<unsigned char>(r);
    for (int i = 0; i < 3 * bgr16.cols; ++i) out[i] = tone_[std::min<int>(in[i], max_level)];
  }
  return bgr;
}

cv::Mat CameraSensor::capture(const cv::Mat& light, double focal_px, double frame_interval_s) {
  return develop(capture_raw(light, focal_px, frame_interval_s));
}

}  // namespace icub::sim
