// Synthetic camera frames for the vision tests and benchmark: a lit, textured scene (wall
// gradient, checker ground, table, grey arm, dull coloured objects that are not LEDs) and
// LED disks whose pixels get their exact area coverage (drawn at 8x and averaged down), so
// the true sub-pixel centre is known. The coloured objects are all above v = 150 (tests
// put LEDs meant to be measured precisely below that line). Pixel convention: the
// top-left pixel's centre is (0, 0).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

namespace eyehand::vision::testing {

inline const cv::Vec3f kRedLed(20, 30, 250);   // BGR, emissive red as rendered
inline const cv::Vec3f kBlueLed(250, 45, 20);  // BGR, emissive blue

struct Disk {
  Eigen::Vector2d centre;  // (u, v) px
  double radius_px = 5.0;
  cv::Vec3f colour = kRedLed;
};

// The scene without LEDs.
inline cv::Mat make_background(int width = 640, int height = 480) {
  cv::Mat image(height, width, CV_8UC3);
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      const double wall = 90.0 + 60.0 * r / height + 20.0 * c / width;
      const bool ground = r > height * 0.6;
      const bool checker = ((c / 40) + (r / 40)) % 2 == 0;
      const double g = ground ? (checker ? 170.0 : 70.0) : wall;
      image.at<cv::Vec3b>(r, c) = cv::Vec3b(cv::saturate_cast<uchar>(g), cv::saturate_cast<uchar>(g),
                                            cv::saturate_cast<uchar>(g + 10));
    }
  }
  const int w = width, h = height;
  cv::rectangle(image, cv::Rect(w / 8, h / 2, w * 3 / 4, h / 10), cv::Scalar(95, 108, 122), cv::FILLED);  // wooden table, low chroma
  cv::line(image, {w / 2, h}, {w * 5 / 8, h / 3}, cv::Scalar(150, 150, 150), h / 16);                 // arm
  cv::line(image, {w * 5 / 8, h / 3}, {w * 3 / 4, h / 4}, cv::Scalar(120, 120, 125), h / 24);
  cv::rectangle(image, cv::Rect(w / 16, h / 6, w / 10, h / 10), cv::Scalar(60, 60, 140), cv::FILLED);  // dull red box
  cv::circle(image, {w * 7 / 8, h / 5}, h / 20, cv::Scalar(150, 110, 90), cv::FILLED);                  // bluish cup
  cv::circle(image, {w * 3 / 8, h / 6}, h / 30, cv::Scalar(235, 235, 235), cv::FILLED);                 // highlight
  return image;
}

// Area coverage of the disk on the pixel grid around it: coverage(r, c) in [0, 1] for
// pixels [x0, x0 + cols) x [y0, y0 + rows).
struct Coverage {
  int x0 = 0, y0 = 0;
  cv::Mat fine;    // CV_32F at `scale` x resolution, 0 or 1 per fine pixel
  cv::Mat coarse;  // CV_32F per image pixel
  int scale = 8;
};

inline Coverage disk_coverage(const Disk& disk, int scale = 8) {
  Coverage cov;
  cov.scale = scale;
  const int margin = 3;
  cov.x0 = static_cast<int>(std::floor(disk.centre.x() - disk.radius_px)) - margin;
  cov.y0 = static_cast<int>(std::floor(disk.centre.y() - disk.radius_px)) - margin;
  const int size = static_cast<int>(std::ceil(2.0 * disk.radius_px)) + 2 * margin + 1;
  cov.fine = cv::Mat::zeros(size * scale, size * scale, CV_32F);
  // Image pixel p spans [p - 0.5, p + 0.5]; fine pixel k's centre is at (k + 0.5) / s - 0.5.
  constexpr int kShift = 8;
  const double fx = ((disk.centre.x() - cov.x0) + 0.5) * scale - 0.5;
  const double fy = ((disk.centre.y() - cov.y0) + 0.5) * scale - 0.5;
  cv::circle(cov.fine, cv::Point(static_cast<int>(std::lround(fx * 256)), static_cast<int>(std::lround(fy * 256))),
             static_cast<int>(std::lround(disk.radius_px * scale * 256)), cv::Scalar(1.0), cv::FILLED, cv::LINE_8,
             kShift);
  cv::resize(cov.fine, cov.coarse, cv::Size(size, size), 0, 0, cv::INTER_AREA);
  return cov;
}

// Blends the disk into the image by its coverage (pixels outside the image are dropped).
inline void draw_disk(cv::Mat& image, const Disk& disk) {
  const Coverage cov = disk_coverage(disk);
  for (int r = 0; r < cov.coarse.rows; ++r) {
    for (int c = 0; c < cov.coarse.cols; ++c) {
      const int u = cov.x0 + c, v = cov.y0 + r;
      if (u < 0 || v < 0 || u >= image.cols || v >= image.rows) continue;
      const float a = cov.coarse.at<float>(r, c);
      cv::Vec3b& px = image.at<cv::Vec3b>(v, u);
      for (int k = 0; k < 3; ++k) px[k] = cv::saturate_cast<uchar>(a * disk.colour[k] + (1.0f - a) * px[k]);
    }
  }
}

// Centroid (px) of the part of the disk inside `visible` (image pixels), from the fine
// coverage; NaN if nothing is visible. Also returns the visible area (px^2).
inline Eigen::Vector2d visible_centroid(const Disk& disk, const cv::Rect& visible, double* area = nullptr) {
  const Coverage cov = disk_coverage(disk);
  const int s = cov.scale;
  double sum = 0, su = 0, sv = 0;
  for (int r = 0; r < cov.fine.rows; ++r) {
    for (int c = 0; c < cov.fine.cols; ++c) {
      if (cov.fine.at<float>(r, c) <= 0.5f) continue;
      const int u = cov.x0 + c / s, v = cov.y0 + r / s;
      if (!visible.contains(cv::Point(u, v))) continue;
      sum += 1;
      su += (c + 0.5) / s - 0.5 + cov.x0;
      sv += (r + 0.5) / s - 0.5 + cov.y0;
    }
  }
  if (area) *area = sum / (s * s);
  if (sum == 0) return Eigen::Vector2d::Constant(std::nan(""));
  return {su / sum, sv / sum};
}

// Camera-like finishing: a slight optical blur and seeded sensor noise (sigma in grey levels).
inline cv::Mat finish(const cv::Mat& image, std::uint64_t seed, double noise_sigma = 1.5) {
  cv::Mat out;
  cv::GaussianBlur(image, out, cv::Size(3, 3), 0.6);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_sigma);
  for (auto it = out.begin<cv::Vec3b>(); it != out.end<cv::Vec3b>(); ++it) {
    for (int k = 0; k < 3; ++k) (*it)[k] = cv::saturate_cast<uchar>((*it)[k] + noise(rng));
  }
  return out;
}

// A finished frame with the given disks.
inline cv::Mat frame_with(std::initializer_list<Disk> disks, std::uint64_t seed, int width = 640, int height = 480) {
  cv::Mat image = make_background(width, height);
  for (const Disk& d : disks) draw_disk(image, d);
  return finish(image, seed);
}

}  // namespace eyehand::vision::testing
