// A chessboard calibration target the renderer can draw: a textured rectangle (an OBJ
// with its image) and seeded poses before a stereo pair, for calibrating a rendered
// camera exactly as a lab calibrates its own (vision/chessboard_calibration.h).
#pragma once

#include "model/robot_model.h"
#include "sim/render/camera.h"
#include "sim/render/renderer.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <vector>

namespace eyehand::render {

struct CalibrationBoard {
  int squares_x = 10, squares_y = 7;  // squares; inner corners are one fewer each way
  double square_m = 0.03;
  int texels_per_square = 48;
};

// Writes the board's image, OBJ and MTL into `dir` (created) and returns it as a
// one-link model. The board lies in its link's x-y plane with the first inner corner at
// the origin, rows along +y, as OpenCV counts corners; a one-square white margin.
model::RobotModel calibration_board_model(const CalibrationBoard& board, const std::filesystem::path& dir);

struct RenderedPair {
  cv::Mat left, right;  // BGR
};

// `count` views of the board in poses drawn from `seed` (tilted up to 0.45 rad about x
// and y, 0.55-0.8 m deep, before the pair's midpoint) seen by a stereo pair whose left
// eye is the world frame (optical: +z forward) and whose right eye is `baseline_m`
// along +x. `renderer` must draw `board` (made from calibration_board_model) and no
// ground.
std::vector<RenderedPair> render_calibration_views(Renderer& renderer, const CalibrationBoard& board,
                                                   const PinholeCamera& camera, double baseline_m, int count,
                                                   std::uint64_t seed);

}  // namespace eyehand::render
