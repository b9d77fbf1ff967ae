// Writes what the first paper's experiments produced: samples, networks, figures,
// metrics.json and report.md (our numbers beside the paper's).
#pragma once

#include "tools/protocols/hebbian_experiment.h"

#include <filesystem>
#include <string>

namespace eyehand::protocols {

// Writes under `out`: stage1/ and stage2/ (networks as eyehand-hebbian files, training
// samples as CSV raw and normalised, test samples), reach/trials.csv, figures/*.png,
// metrics.json and report.md, then the completion marker manifest.json (completion.h).
// Every file is written through a temporary name and a rename.
// Throws std::runtime_error naming the file on an I/O error.
void write_hebbian_outputs(const HebbianExperimentResult& result, const HebbianExperimentConfig& config,
                           const std::filesystem::path& out, const std::string& rig_label);

// One row per reaching test: target, stage-1 and final joints (rad), final pixel
// differences (px), stage-2 ticks and flags.
void write_reach_trials_csv(const std::filesystem::path& file, const std::vector<ReachTrial>& trials);

}  // namespace eyehand::protocols
