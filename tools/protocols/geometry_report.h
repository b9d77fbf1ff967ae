// The geometry search's outputs: every candidate as a CSV row, the ranking and the
// renderer's visibility checks as Markdown, a figure, and metrics.json.
#pragma once

#include "tools/protocols/geometry_search.h"
#include "tools/protocols/paper_figures.h"

#include <filesystem>
#include <optional>
#include <vector>

namespace eyehand::protocols {

// How far a usable candidate is from the paper: on each validation seed the larger of its
// two joints' RMSE over the paper's (<= 1 meets the paper on both), and the mean of that
// over the seeds; +inf for an unusable one.
double paper_ratio(const GeometryResult& r);
// The standard deviation of that score over the validation seeds (0 for one seed), its
// standard error (sd / sqrt(seeds)), and its largest value (the worst seed); +inf unusable.
double score_sd(const GeometryResult& r);
double score_se(const GeometryResult& r);
double worst_score(const GeometryResult& r);

// Indices of `results` from best to worst paper_ratio (unusable last, in order).
std::vector<int> rank_geometries(const std::vector<GeometryResult>& results);

// The choice among candidates within the validation seeds' noise. The rule: every usable
// candidate whose mean score is within one standard error of the best mean (the best's
// own standard error over the validation seeds) is tied with it; among the tied, the one
// with the lowest worst-seed score is picked (ties on that to the lower index). The
// renderer's check then goes down `preference`: the picked one, the other tied ones by
// worst-seed score, then the rest by mean score.
struct GeometryChoice {
  int best = -1;            // lowest mean score
  double tie_limit = 0;     // mean score at or below this is tied with the best
  std::vector<int> tied;    // by worst-seed score, the pick first
  int picked = -1;          // what the rule picks (-1: no usable candidate)
  std::vector<int> preference;
};
GeometryChoice choose_geometry(const std::vector<GeometryResult>& results);
// The rule in one sentence, for the report.
extern const char* const kGeometryTieRule;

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

// The chosen candidate: the first of `choice.preference` with a passed check; -1 for none.
int chosen_geometry(const GeometryChoice& choice, const std::vector<VisibilityCheck>& checks);

// Writes candidates.csv, summary.md, geometry.png and metrics.json into `dir`; results[0]
// is the rig's own geometry, and the chosen one is the first checked candidate that passed
// (checks are in choose_geometry's preference order, the rig's own row first, counted
// only when the rule picks it). Throws std::runtime_error naming a file that cannot be written.
void write_geometry_report(const std::filesystem::path& dir, const GeometrySearchConfig& config,
                           const std::vector<GeometryResult>& results, const std::vector<VisibilityCheck>& checks);

}  // namespace eyehand::protocols
