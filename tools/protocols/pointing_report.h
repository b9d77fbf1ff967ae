// The pointing experiment's outputs: report.md (the paper's Table 1 and Table 2 with our
// numbers beside the paper's, and which of its conclusions hold, as verdicts.h decides), metrics.json and the
// figures (reconstructed against true depth, as the paper's Fig. 2; error against distance).
#pragma once

#include "tools/protocols/pointing_data.h"
#include "tools/protocols/pointing_experiment.h"
#include "tools/protocols/pointing_teacher.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace eyehand::protocols {

// Writes out/report.md, out/metrics.json (results.metrics plus `run`), and
// out/figures/depth_reconstruction.png and out/figures/error_vs_distance.png. `run` says
// how the run was made (command, rig, restarts, wall times) and is copied into both files.
// A figure that gnuplot cannot draw is reported in report.md instead of failing the run.
// Throws std::runtime_error naming the file on an I/O error.
void write_pointing_report(const std::filesystem::path& out, const PointingDataset& data,
                           const PointingTeacher& teacher, const PointingResults& results,
                           const nlohmann::ordered_json& run);

}  // namespace eyehand::protocols
