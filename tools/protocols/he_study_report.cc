// The he-study's report.md, metrics.json and figure (he_study.h).
#include "tools/protocols/he_study.h"
#include "tools/protocols/plot.h"
#include "model/core/units.h"

#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

namespace eyehand::protocols {
namespace fs = std::filesystem;

namespace {

std::string he_fixed(double v, int digits = 2) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

// "+0.12 [-0.03, +0.25]", in degrees; bold when the interval excludes zero.
std::string he_difference_cell(const PairedDifference& d, int joint) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%+.2f [%+.2f, %+.2f]", d.observed[joint] * kDegPerRad, d.lo[joint] * kDegPerRad,
                d.hi[joint] * kDegPerRad);
  return d.significant(joint) ? std::string("**") + buffer + "**" : buffer;
}

std::string he_relative_cell(const HeStudyCondition& c, int joint) {
  return he_fixed(100.0 * (c.he_rmse[joint] / c.uniform_rmse[joint] - 1.0), 0) + " %";
}

const std::map<std::string, std::string>& he_factor_titles() {
  static const std::map<std::string, std::string> titles{
      {"rig", "Rig (each samples folder as collected)"},
      {"skew", "Skewed training distribution (test set as collected)"},
      {"neurons", "Neurons per dimension N"},
      {"lag", "Fixation lag: training on the head as read"},
      {"quantisation", "PTU quantisation of pan and tilt (training and test)"}};
  return titles;
}

void he_table(std::ostream& md, const std::vector<const HeStudyCondition*>& rows) {
  md << "| condition | samples | train / test | HE j0 | uniform j0 | HE - uniform j0 [95 %] | rel. j0 | HE j1 | uniform j1 | "
        "HE - uniform j1 [95 %] | rel. j1 |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const HeStudyCondition* c : rows) {
    md << "| " << c->level << " | " << c->samples << " | " << c->train_samples << " / " << c->test_samples;
    for (int j = 0; j < 2; ++j)
      md << " | " << he_fixed(c->he_rmse[j] * kDegPerRad) << " | " << he_fixed(c->uniform_rmse[j] * kDegPerRad) << " | "
         << he_difference_cell(c->difference, j) << " | " << he_relative_cell(*c, j);
    md << " |\n";
  }
  md << "\n";
}

// The skew conditions with their test-weighted scores in place of the plain ones.
std::vector<HeStudyCondition> he_weighted_copies(const std::vector<const HeStudyCondition*>& rows) {
  std::vector<HeStudyCondition> out;
  for (const HeStudyCondition* c : rows) {
    if (!c->weighted) continue;
    HeStudyCondition w = *c;
    w.he_rmse = c->he_rmse_weighted;
    w.uniform_rmse = c->uniform_rmse_weighted;
    w.difference = c->difference_weighted;
    out.push_back(std::move(w));
  }
  return out;
}

std::vector<const HeStudyCondition*> he_pointers(const std::vector<HeStudyCondition>& v) {
  std::vector<const HeStudyCondition*> out;
  for (const HeStudyCondition& c : v) out.push_back(&c);
  return out;
}

std::string he_report_text(const HeStudyResult& result, const HeStudyConfig& config) {
  std::ostringstream md;
  md << "# When histogram equalisation helps: stage 1, HE against uniform neurons\n\n";
  md << "Offline over stage-1 samples collected by `eyehand reproduce`. Every condition trains both networks "
        "on its training samples with the experiment's sweep of sigma, eta and C (cross-validated on the training "
        "samples only, "
     << config.sweep_options.folds << " folds of contiguous blocks of " << config.sweep_options.block_length
     << " samples; the test samples are never seen) and scores them on the test samples. RMSE in degrees per joint; "
        "HE - uniform with a 95 % paired bootstrap interval over test samples ("
     << config.bootstrap_resamples << " resamples, seed " << config.seed
     << "); bold: the interval excludes zero. rel.: HE / uniform - 1 (the paper: -30 % and -19 %). "
        "The motor scaler is fitted on the training samples' joint range.\n\n";
  md << "Skew family: training sample i is drawn with weight exp(k z_i), z the min-max normalised "
     << (config.skew_column == 0 ? "pan" : "sensory column " + std::to_string(config.skew_column))
     << " over the collected training set; as many draws as collected samples, with replacement, kept in the trajectory's "
        "order. The densest end is exp(k) times the sparsest; k = 0 is a plain bootstrap of the training set. "
        "Neurons: the sigma grid is scaled by 10 / N, so it spans the same widths in neuron spacings. "
        "Quantisation: pan and tilt rounded to multiples of the PTU-D46's step, 185.1428 arc-seconds "
        "(vergence, which comes from the two cameras, is left as read).\n\n";
  std::map<std::string, std::vector<const HeStudyCondition*>> by_factor;
  for (const HeStudyCondition& c : result.conditions) by_factor[c.factor].push_back(&c);
  for (const char* factor : {"rig", "skew", "neurons", "lag", "quantisation"}) {
    const auto it = by_factor.find(factor);
    if (it == by_factor.end()) continue;
    md << "## " << he_factor_titles().at(factor) << "\n\n";
    if (std::string(factor) == "lag" && !by_factor["rig"].empty()) {
      std::vector<const HeStudyCondition*> rows{by_factor["rig"].front()};
      rows.insert(rows.end(), it->second.begin(), it->second.end());
      he_table(md, rows);
    } else {
      he_table(md, it->second);
    }
    const std::vector<HeStudyCondition> weighted = he_weighted_copies(it->second);
    if (!weighted.empty()) {
      md << "The same networks scored with each test pose weighted by the same exp(k z) (z over the collected training "
            "pan range): the error on test poses distributed as the skewed training set, the case HE is meant for. "
            "The bootstrap resamples test poses evenly and weights them the same way.\n\n";
      he_table(md, he_pointers(weighted));
    }
  }
  md << "## Chosen hyper-parameters\n\n| factor | condition | HE sigma / eta / C | uniform sigma / eta / C |\n|---|---|---|---|\n";
  for (const HeStudyCondition& c : result.conditions)
    md << "| " << c.factor << " | " << c.level << " | " << c.he_params.sigma << " / " << c.he_params.eta << " / "
       << c.he_params.training_weight << " | " << c.uniform_params.sigma << " / " << c.uniform_params.eta << " / "
       << c.uniform_params.training_weight << " |\n";
  md << "\n![HE - uniform per factor](figures/he_minus_uniform.png)\n\n";
  md << "Wall time: " << he_fixed(result.wall_s, 0) << " s.\n";
  return md.str();
}

Panel he_factor_panel(const std::vector<const HeStudyCondition*>& rows, const std::string& title, const std::string& xlabel) {
  Panel p;
  p.title = title;
  p.xlabel = xlabel;
  p.ylabel = "HE - uniform RMSE (deg)";
  const char* colors[] = {"#1f77b4", "#d62728"};
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int j = 0; j < 2; ++j) {
    Series s;
    s.title = "joint " + std::to_string(j);
    s.color = colors[j];
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const HeStudyCondition& c = *rows[i];
      // The two joints side by side, a little apart.
      const double spread = rows.size() > 1 ? std::abs(rows.back()->x - rows.front()->x) : 1.0;
      s.x.push_back(c.x + (j == 0 ? -0.01 : 0.01) * (spread > 0 ? spread : 1.0));
      s.y.push_back(c.difference.observed[j] * kDegPerRad);
      s.y_low.push_back(c.difference.lo[j] * kDegPerRad);
      s.y_high.push_back(c.difference.hi[j] * kDegPerRad);
      lo = std::min(lo, s.x.back());
      hi = std::max(hi, s.x.back());
    }
    p.series.push_back(s);
  }
  Series zero;
  zero.title = "";
  zero.color = "gray40";
  zero.x = {lo - 0.05 * (hi - lo + 1), hi + 0.05 * (hi - lo + 1)};
  zero.y = {0, 0};
  p.series.push_back(zero);
  p.xmin = zero.x.front();
  p.xmax = zero.x.back();
  return p;
}

}  // namespace

void write_he_study_outputs(const HeStudyResult& result, const HeStudyConfig& config, const fs::path& out) {
  write_file_atomically(out / "metrics.json", result.metrics.dump(2) + "\n");
  std::map<std::string, std::vector<const HeStudyCondition*>> by_factor;
  for (const HeStudyCondition& c : result.conditions) by_factor[c.factor].push_back(&c);
  Figure figure;
  figure.title = "Stage 1: HE - uniform RMSE with 95 % paired bootstrap intervals (below 0: HE better)";
  figure.columns = 2;
  figure.width_px = 1200;
  figure.height_px = 1200;
  std::string rig_names;
  for (const HeStudyCondition* c : by_factor["rig"]) rig_names += (rig_names.empty() ? "" : ", ") + he_fixed(c->x, 0) + " " + c->samples;
  const std::vector<std::tuple<std::string, std::string, std::string>> panels{
      {"rig", "rig (samples as collected)", rig_names},
      {"skew", "skewed training set, weight exp(k z)", "k"},
      {"neurons", "neurons per dimension", "N"},
      {"quantisation", "pan and tilt quantised", "step (deg)"}};
  for (const auto& [factor, title, xlabel] : panels) {
    if (by_factor[factor].empty()) continue;
    figure.panels.push_back(he_factor_panel(by_factor[factor], title, xlabel));
    const std::vector<HeStudyCondition> weighted = he_weighted_copies(by_factor[factor]);
    if (!weighted.empty())
      figure.panels.push_back(he_factor_panel(he_pointers(weighted), title + ", test weighted the same way", xlabel));
  }
  save_png(figure, out / "figures" / "he_minus_uniform.png");
  write_file_atomically(out / "report.md", he_report_text(result, config));
}

}  // namespace eyehand::protocols
