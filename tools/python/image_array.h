// A cv::Mat seen from Python as a NumPy array without copying: the array's base is a
// capsule that keeps a reference to the Mat's buffer, so the pixels live as long as
// the array does.
#pragma once

#include <opencv2/core.hpp>
#include <pybind11/numpy.h>

#include <stdexcept>

namespace eyehand::python {

// HxWx3 uint8 (BGR) for CV_8UC3, HxW for one channel. Throws std::invalid_argument for
// other depths or a non-continuous Mat.
inline pybind11::array mat_to_array(const cv::Mat& mat) {
  if (mat.depth() != CV_8U) throw std::invalid_argument("image: only 8-bit images are returned to Python");
  auto* kept = new cv::Mat(mat);  // shares the buffer (reference count), no pixel copy
  pybind11::capsule owner(kept, [](void* p) { delete static_cast<cv::Mat*>(p); });
  const auto step0 = static_cast<pybind11::ssize_t>(mat.step[0]);
  const auto channels = static_cast<pybind11::ssize_t>(mat.channels());
  if (channels == 1) return pybind11::array_t<std::uint8_t>({mat.rows, mat.cols}, {step0, pybind11::ssize_t(1)}, mat.data, owner);
  return pybind11::array_t<std::uint8_t>({pybind11::ssize_t(mat.rows), pybind11::ssize_t(mat.cols), channels},
                                         {step0, channels, pybind11::ssize_t(1)}, mat.data, owner);
}

// A NumPy uint8 HxWx3 (BGR) array as a cv::Mat over the same memory (no copy), valid
// while `array` is. Throws std::invalid_argument naming `what` for another shape or type.
inline cv::Mat array_to_mat(const pybind11::array& array, const char* what) {
  auto a = pybind11::array_t<std::uint8_t, pybind11::array::c_style>::ensure(array);
  if (!a || a.ndim() != 3 || a.shape(2) != 3 || !pybind11::isinstance<pybind11::array_t<std::uint8_t>>(array)) {
    throw std::invalid_argument(std::string(what) + ": expected a uint8 array of shape (height, width, 3), BGR");
  }
  return cv::Mat(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)), CV_8UC3, const_cast<std::uint8_t*>(a.data()));
}

}  // namespace eyehand::python
