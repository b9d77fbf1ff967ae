// The geometry search's outputs: every candidate as a CSV row, the ranking and the
// renderer's visibility checks as Markdown, a figure, and metrics.json.
#pragma once

#include "tools/protocols/geometry_search.h"
#include "tools/protocols/paper_figures.h"

#include <filesystem>
#include <optional>
#include <vector>

namespace eyehand::protocols {

// How far a usable candidate is from the paper: the larger of its two joints' RMSE over
// the paper's (<= 1 meets the paper on both); +inf for an unusable one.
double paper_ratio(const GeometryResult& r);

// Indices of `results` from best to worst paper_ratio (unusable last, in order).
std::vector<int> rank_geometries(const std::vector<GeometryResult>& results);

// The renderer's check of one candidate (the command fills it in; protocols never draw).
struct VisibilityCheck {
  int index = -1;            // into the results
  int frames = 0;
  int seen = 0;              // the LED found in both eyes within tolerance_px of its projection
  double tolerance_px = 1.5;
  double max_error_px = 0;   // over the frames where it was found in both eyes
  // The LED found in at least 95 % of the frames.
  bool passed() const { return frames > 0 && seen >= 0.95 * frames; }
};

// Writes candidates.csv, summary.md, geometry.png and metrics.json into `dir`; results[0]
// is the rig's own geometry, and the chosen one is the first checked candidate other than
// it that passed (checks are in rank order). Throws std::runtime_error naming a file that cannot be written.
void write_geometry_report(const std::filesystem::path& dir, const GeometrySearchConfig& config,
                           const std::vector<GeometryResult>& results, const std::vector<VisibilityCheck>& checks);

}  // namespace eyehand::protocols
