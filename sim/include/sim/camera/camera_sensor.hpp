// CameraSensor — one eye camera's image formation, in the order of the real camera (the iCub's
// Point Grey Dragonfly2: a 1/3-inch Sony interline CCD, VGA, RGGB Bayer filter, 12-bit ADC):
//   1. the render is taken as sRGB and decoded to linear light; the lens darkens the image
//      towards its corners (a cos⁴-like falloff) and may blur it;
//   2. the exposure (shutter time × gain) and the white balance are the camera's own automatic
//      controls: they were decided by metering the previous frames of this eye and move toward
//      their targets frame by frame;
//   3. the light becomes electrons in the pixel behind its colour filter (RGGB mosaic), with
//      shot noise (Poisson, approximated by a Gaussian of variance = the electron count) and read
//      noise, up to the full well; the gain and the white balance scale the charge into ADC
//      levels, quantised to the ADC's bit depth; the mosaic is demosaiced (bilinear) and
//      encoded with the sRGB tone curve into 8 bits.
// A neutral, noise-free sensor with the exposure at its reference gives the render back.
// Every value and its source: docs/camera.md.
//
//   CameraSensor eye(CameraSensorParameters{}, seed, {1.0, 1.0});
//   cv::Mat light = CameraSensor::linear_from_render(render_bgr);   // CV_32FC3
//   double exposure = eye.shutter_s();      // this frame's exposure (motion blur needs it)
//   cv::Mat bgr = eye.capture(light, focal_px, 0.05);               // CV_8UC3; meters for next
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace icub::sim {

struct CameraSensorParameters {
  // Lens. Natural vignetting of an ideal lens is cos⁴(θ) of the field angle θ; the falloff here
  // is cos⁴(θ)^vignetting_strength (0: none, 1: the full cos⁴ law). Real lenses fall off less
  // than cos⁴; 0.5 keeps ~55% of the centre's light in the corners of the iCub's ~70° view.
  double vignetting_strength = 0.5;
  double lens_blur_sigma_px = 0.0;  // Gaussian point spread (px at the output size; 0: sharp)
  // Sensor: a Sony 1/3-inch VGA interline CCD (ICX424 class, 7.4 µm pixels). Full well and read
  // noise are typical of that class of sensor, not measured on the iCub's cameras.
  double full_well_electrons = 20000.0;
  double read_noise_electrons = 15.0;  // r.m.s., before the gain
  int adc_bits = 12;                   // the Dragonfly2's A/D converter
  // The lab's light: the exposure at which a white render pixel (linear 1) fills the full well
  // at 0 dB. An assumption about the lab (indoor light, a small-aperture board lens); it decides
  // where auto exposure settles: about 1.4× this for a render of mean linear value 0.13.
  double reference_exposure_s = 0.010;
  // Auto exposure: the mean signal (linear, fraction of the ADC range) it steers to; 0.18 is the
  // photographic mid grey, ~118 of 255 after the tone curve.
  double exposure_target = 0.18;
  double exposure_adaptation = 0.3;  // fraction of the (log) exposure error corrected per frame
  double min_shutter_s = 2e-5;       // the CCD's shortest electronic shutter
  // The longest shutter is the frame interval (a CCD integrates between two read-outs); past it
  // the gain rises, up to the camera's maximum.
  double max_gain_db = 24.0;
  // Auto white balance: a grey-world estimate (the mean red and blue made equal to the mean
  // green), approached by this fraction (in log) per frame, the gains kept within the limits.
  double white_balance_adaptation = 0.1;
  double white_balance_min_gain = 0.5, white_balance_max_gain = 3.0;
  void check() const;  // throws icub::Error naming the bad field
};

// The camera's automatic settings at one moment.
struct SensorSettings {
  double shutter_s = 0.0;
  double gain_db = 0.0;
  double red_gain = 1.0, blue_gain = 1.0;  // white balance (green is 1)
};

class CameraSensor {
 public:
  // `seed` seeds the noise (each eye its own); the white balance starts at the given gains
  // and auto exposure at the reference exposure until settle_exposure or capture meter a frame.
  CameraSensor(const CameraSensorParameters& parameters, std::uint64_t seed, double red_gain,
               double blue_gain);

  const CameraSensorParameters& parameters() const { return parameters_; }
  const SensorSettings& settings() const { return settings_; }
  double shutter_s() const { return settings_.shutter_s; }
  int frames() const { return frames_; }  // images captured so far

  // Auto exposure converged on `light` before the first frame (the camera was running before
  // the recording started). Changes neither the white balance nor the noise generator.
  void settle_exposure(const cv::Mat& light, double focal_px, double frame_interval_s);

  // The 8-bit BGR image of `light` (CV_32FC3, linear; what reached the sensor, averaged over
  // the exposure) with the current settings, then the metering of it moves the settings for the
  // next frame. `focal_px` (the lens's focal length in pixels) sets the vignetting's field
  // angles; `frame_interval_s` bounds the shutter. capture = develop(capture_raw).
  cv::Mat capture(const cv::Mat& light, double focal_px, double frame_interval_s);
  // The sensor's read-out alone: the white-balanced RGGB mosaic in ADC levels (CV_16U, 0 …
  // 2^adc_bits − 1), metered like capture.
  cv::Mat capture_raw(const cv::Mat& light, double focal_px, double frame_interval_s);
  // Demosaicing and the tone curve: the 8-bit BGR image of a read-out.
  cv::Mat develop(const cv::Mat& raw) const;

  // sRGB decode of a CV_8UC3 render into CV_32FC3 linear light (and back, for the tone curve).
  static cv::Mat linear_from_render(const cv::Mat& bgr);
  static double srgb_decode(double encoded);
  static double srgb_encode(double linear);

  // Relative illumination of the lens at pixel (col, row) of a width×height image centred on
  // the optical axis: cos⁴(θ)^strength.
  static double vignetting(double col, double row, int width, int height, double focal_px,
                           double strength);

 private:
  struct Metering {
    double mean = 0.0;                          // linear signal / ADC range, after gains
    double red = 0.0, green = 0.0, blue = 0.0;  // per filter colour, before white balance
  };
  void adapt(const Metering& metering, double frame_interval_s);
  void set_exposure(double exposure, double frame_interval_s);  // shutter first, then gain
  const cv::Mat& vignetting_map(cv::Size size, double focal_px);

  CameraSensorParameters parameters_;
  SensorSettings settings_;
  std::uint64_t noise_state_ = 0;
  int frames_ = 0;
  cv::Mat vignetting_;  // cached for one size and focal length
  double vignetting_focal_ = 0.0;
  std::vector<unsigned char> tone_;  // ADC level → 8-bit output
};

}  // namespace icub::sim
