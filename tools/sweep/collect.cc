#include "tools/sweep/collect.h"

#include "model/core/atomic_file.h"
#include "tools/protocols/plot.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

namespace eyehand::sweep {
namespace {

namespace fs = std::filesystem;

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string full_precision(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string fixed(double v, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::vector<std::string> setting_names(const SweepRecords& r) {
  std::set<std::string> names;
  for (const auto& p : r.points)
    for (const auto& [k, v] : p.point.settings) names.insert(k);
  return {names.begin(), names.end()};
}

// A point's value of a swept name ("rig" or a setting); "-" when the point lacks it.
std::string value_of(const Point& p, const std::string& name) {
  if (name == "rig") return fs::path(p.rig).filename().string();
  const auto it = p.settings.find(name);
  return it == p.settings.end() ? "-" : it->second.text;
}

// The point's settings except the seed, as "k=v, ..." (the group its seeds spread over).
std::string group_of(const Point& p, bool with_rig) {
  std::string g;
  for (const auto& [k, v] : p.settings) g += (g.empty() ? "" : ", ") + k + "=" + (v.type == SettingType::path ? fs::path(v.text).filename().string() : v.text);
  if (with_rig) g += (g.empty() ? "" : ", ") + std::string("rig=") + fs::path(p.rig).filename().string();
  return g.empty() ? "(no settings)" : g;
}

bool is_error_metric(const KeyMetric& m) { return m.unit == "deg" || m.unit == "cm"; }

std::string slug(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

// Room above the data for the key, which gnuplot draws opaque at the top left.
void leave_room_for_key(protocols::Panel& panel) {
  double lo = 1e300, hi = -1e300;
  for (const auto& s : panel.series)
    for (double y : s.y) lo = std::min(lo, y), hi = std::max(hi, y);
  if (lo > hi) return;
  const double span = hi > lo ? hi - lo : std::max(1e-3, std::abs(hi));
  panel.ymin = lo - 0.05 * span;
  panel.ymax = hi + 0.6 * span;
}

protocols::Series reference_line(double value, double x0, double x1) {
  protocols::Series s{"paper", {x0, x1}, {value, value}, "lines", "#808080"};
  return s;
}

// Each key metric against one swept setting: every run as a point, the mean per value,
// the paper's number as a line. Non-numeric values are placed at 0, 1, 2, ... in order.
std::string setting_figure(const fs::path& dir, const SweepRecords& r, const std::string& name) {
  std::vector<std::string> labels;
  for (const auto& p : r.points) {
    const std::string v = value_of(p.point, name);
    if (std::find(labels.begin(), labels.end(), v) == labels.end()) labels.push_back(v);
  }
  bool numeric = true;
  for (const auto& l : labels) {
    char* end = nullptr;
    std::strtod(l.c_str(), &end);
    numeric = numeric && !l.empty() && end && *end == '\0';
  }
  auto x_of = [&](const std::string& v) {
    return numeric ? std::strtod(v.c_str(), nullptr)
                   : static_cast<double>(std::find(labels.begin(), labels.end(), v) - labels.begin());
  };
  protocols::Figure fig;
  fig.title = "key metrics against " + name + " (each point one run; the line joins the means)";
  fig.columns = 2;
  double xlo = 1e300, xhi = -1e300;
  for (const auto& l : labels) xlo = std::min(xlo, x_of(l)), xhi = std::max(xhi, x_of(l));
  for (const auto& m : r.experiment->key_metrics) {
    if (!is_error_metric(m)) continue;
    protocols::Series runs{"runs", {}, {}, "points", "#1f77b4"};
    std::map<double, std::vector<double>> by_x;
    for (const auto& p : r.points) {
      const auto it = p.metrics.find(m.column);
      if (it == p.metrics.end()) continue;
      const double x = x_of(value_of(p.point, name));
      runs.x.push_back(x);
      runs.y.push_back(it->second);
      by_x[x].push_back(it->second);
    }
    if (runs.x.empty()) continue;
    protocols::Series mean{"mean", {}, {}, "linespoints", "#d62728"};
    for (const auto& [x, ys] : by_x) mean.x.push_back(x), mean.y.push_back(mean_std(ys).mean);
    protocols::Panel panel;
    panel.title = m.column;
    panel.xlabel = numeric ? name : name + " (" + [&] {
      std::string s;
      for (std::size_t i = 0; i < labels.size(); ++i) s += (i ? ", " : "") + std::to_string(i) + "=" + labels[i];
      return s;
    }() + ")";
    panel.ylabel = m.unit;
    panel.series = {runs, mean};
    const double pad = xhi > xlo ? 0.05 * (xhi - xlo) : 0.5;
    panel.xmin = xlo - pad;
    panel.xmax = xhi + pad;
    if (m.paper) panel.series.push_back(reference_line(*m.paper, panel.xmin, panel.xmax));
    leave_room_for_key(panel);
    fig.panels.push_back(panel);
  }
  if (fig.panels.empty()) return "";
  fig.height_px = 300 * static_cast<int>((fig.panels.size() + 1) / 2) + 60;
  const std::string file = "figures/" + slug(name) + ".png";
  protocols::save_png(fig, dir / file);
  return file;
}

const KeyMetric* metric(const ExperimentSpec& e, const std::string& column) {
  for (const auto& m : e.key_metrics)
    if (m.column == column) return &m;
  return nullptr;
}

// Histogram-equalised against uniform neurons, run by run, x = seed.
std::string he_vs_uniform_figure(const fs::path& dir, const SweepRecords& r) {
  protocols::Figure fig;
  fig.title = "histogram equalisation (HE) against uniform neurons, per seed";
  fig.columns = 2;
  for (const auto& [he, uniform] : r.experiment->he_vs_uniform) {
    protocols::Series a{"HE", {}, {}, "points", "#1f77b4"}, b{"uniform", {}, {}, "points", "#ff7f0e"};
    for (const auto& p : r.points) {
      const auto ih = p.metrics.find(he), iu = p.metrics.find(uniform);
      if (ih == p.metrics.end() || iu == p.metrics.end()) continue;
      a.x.push_back(static_cast<double>(p.point.seed));
      a.y.push_back(ih->second);
      b.x.push_back(static_cast<double>(p.point.seed));
      b.y.push_back(iu->second);
    }
    if (a.x.empty()) continue;
    protocols::Panel panel;
    panel.title = he + " / " + uniform;
    panel.xlabel = "seed";
    panel.ylabel = "deg";
    panel.xmin = *std::min_element(a.x.begin(), a.x.end()) - 0.5;
    panel.xmax = *std::max_element(a.x.begin(), a.x.end()) + 0.5;
    panel.series = {a, b};
    if (const KeyMetric* m = metric(*r.experiment, he); m && m->paper) {
      auto line = reference_line(*m->paper, panel.xmin, panel.xmax);
      line.title = "paper HE";
      line.color = "#1f77b4";
      panel.series.push_back(line);
    }
    if (const KeyMetric* m = metric(*r.experiment, uniform); m && m->paper) {
      auto line = reference_line(*m->paper, panel.xmin, panel.xmax);
      line.title = "paper uniform";
      line.color = "#ff7f0e";
      panel.series.push_back(line);
    }
    leave_room_for_key(panel);
    fig.panels.push_back(panel);
  }
  if (fig.panels.empty()) return "";
  fig.height_px = 300 * static_cast<int>((fig.panels.size() + 1) / 2) + 60;
  const std::string file = "figures/he_vs_uniform.png";
  protocols::save_png(fig, dir / file);
  return file;
}

}  // namespace

int SweepRecords::count(PointState s) const {
  return static_cast<int>(std::count_if(points.begin(), points.end(), [&](const PointRecord& p) { return p.state == s; }));
}

MeanStd mean_std(const std::vector<double>& values) {
  MeanStd r;
  r.n = static_cast<int>(values.size());
  if (r.n == 0) return r;
  double sum = 0;
  for (double v : values) sum += v;
  r.mean = sum / r.n;
  if (r.n > 1) {
    double sq = 0;
    for (double v : values) sq += (v - r.mean) * (v - r.mean);
    r.std = std::sqrt(sq / (r.n - 1));
  }
  return r;
}

SweepRecords gather(const fs::path& dir) {
  const SweepManifest m = read_manifest(dir);
  SweepRecords r;
  r.experiment = find_experiment(m.experiment);
  r.plan_file = m.plan_file;
  for (const auto& p : m.points) {
    PointRecord rec;
    rec.point = p;
    rec.state = point_state(dir, p.id);
    if (rec.state == PointState::done || rec.state == PointState::failed) {
      rec.status = read_point_status(dir, p.id);
      const fs::path file = dir / "points" / p.id / "metrics.json";
      std::ifstream in(file);
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(in);
      } catch (const std::exception& e) {
        throw std::runtime_error(file.string() + ": " + e.what());
      }
      for (const auto& km : r.experiment->key_metrics) {
        const nlohmann::json::json_pointer ptr(km.json_pointer);
        if (j.contains(ptr) && j.at(ptr).is_number()) rec.metrics[km.column] = j.at(ptr).get<double>();
      }
    }
    r.points.push_back(std::move(rec));
  }
  return r;
}

std::string status_text(const SweepRecords& r) {
  std::ostringstream o;
  o << r.points.size() << " points: " << r.count(PointState::done) << " done, " << r.count(PointState::failed) << " failed, "
    << r.count(PointState::claimed) << " running, " << r.count(PointState::partial) << " half-written, "
    << r.count(PointState::pending) << " pending\n";
  for (const auto& p : r.points)
    if (p.state == PointState::failed) o << "failed " << p.point.id << " (" << group_of(p.point, true) << ", seed " << p.point.seed << "): " << p.status->error << "\n";
  return o.str();
}

void write_index(const fs::path& dir, const SweepRecords& r) {
  const auto settings = setting_names(r);
  std::ostringstream o;
  o << "id";
  for (const auto& s : settings) o << "," << csv_field(s);
  o << ",seed,rig,status,exit_status,signal,wall_s";
  for (const auto& m : r.experiment->key_metrics) o << "," << m.column;
  o << ",error\n";
  for (const auto& p : r.points) {
    o << p.point.id;
    for (const auto& s : settings) {
      const auto it = p.point.settings.find(s);
      o << "," << (it == p.point.settings.end() ? "" : csv_field(it->second.text));
    }
    o << "," << p.point.seed << "," << csv_field(p.point.rig) << "," << state_name(p.state);
    if (p.status) o << "," << p.status->exit_status << "," << p.status->signal << "," << fixed(p.status->wall_s, 3);
    else o << ",,,";
    for (const auto& m : r.experiment->key_metrics) {
      const auto it = p.metrics.find(m.column);
      o << "," << (it == p.metrics.end() ? "" : full_precision(it->second));
    }
    o << "," << (p.status ? csv_field(p.status->error) : "") << "\n";
  }
  eyehand::write_file_atomic(dir / "index.csv", o.str());
}

void write_summary(const fs::path& dir, const SweepRecords& r) {
  std::vector<Point> points;
  for (const auto& p : r.points) points.push_back(p.point);
  const auto swept = swept_settings(points);
  std::set<std::string> rigs;
  for (const auto& p : points) rigs.insert(p.rig);
  const bool with_rig = rigs.size() > 1;

  std::ostringstream o;
  o << "# Sweep: " << r.experiment->name << "\n\n";
  o << "Plan `" << r.plan_file << "`. " << status_text(r).substr(0, status_text(r).find('\n')) << ". ";
  o << "Every number comes from the points' `metrics.json`; one row per point is in `index.csv`.";
  if (rigs.size() == 1) o << " Rig: `" << *rigs.begin() << "`.";
  o << "\n\n";
  const bool any_paper = std::any_of(r.experiment->key_metrics.begin(), r.experiment->key_metrics.end(),
                                     [](const KeyMetric& m) { return m.paper.has_value(); });
  if (any_paper) o << "The paper's numbers are from its real robot; ours from the simulated rig.\n\n";

  // Groups: the points that differ only in their seed.
  std::vector<std::string> groups;
  std::map<std::string, std::vector<const PointRecord*>> members;
  for (const auto& p : r.points) {
    const std::string g = group_of(p.point, with_rig);
    if (!members.count(g)) groups.push_back(g);
    members[g].push_back(&p);
  }
  o << "## Mean and standard deviation over seeds\n\n";
  if (r.experiment->key_metrics.empty()) o << "Experiment '" << r.experiment->name << "' writes no metrics.\n\n";
  for (const auto& g : groups) {
    std::string seeds;
    for (const auto* p : members[g])
      if (p->state == PointState::done) seeds += (seeds.empty() ? "" : ", ") + std::to_string(p->point.seed);
    o << "### " << g << "\n\nSeeds done: " << (seeds.empty() ? "none" : seeds) << ".\n\n";
    if (r.experiment->key_metrics.empty() || seeds.empty()) continue;
    o << "| metric | unit | mean | std | n | paper |\n|---|---|---|---|---|---|\n";
    for (const auto& m : r.experiment->key_metrics) {
      std::vector<double> v;
      for (const auto* p : members[g])
        if (auto it = p->metrics.find(m.column); it != p->metrics.end() && p->state == PointState::done) v.push_back(it->second);
      const MeanStd ms = mean_std(v);
      const int digits = m.unit == "fraction" ? 4 : 3;
      o << "| " << m.column << " | " << m.unit << " | " << (ms.n ? fixed(ms.mean, digits) : "-") << " | "
        << (ms.n > 1 ? fixed(ms.std, digits) : "-") << " | " << ms.n << " | " << (m.paper ? fixed(*m.paper, digits + 1) : "-")
        << " |\n";
    }
    o << "\n";
  }
  fs::create_directories(dir / "figures");
  o << "## Figures\n\n";
  bool any_figure = false;
  if (r.count(PointState::done) > 0) {
    for (const auto& s : swept) {
      const std::string file = setting_figure(dir, r, s);
      if (file.empty()) continue;
      o << "Key metrics against `" << s << "` (every run a dot, the mean joined by the line, the paper's number grey):\n\n![" << s << "](" << file << ")\n\n";
      any_figure = true;
    }
    const std::string he = he_vs_uniform_figure(dir, r);
    if (!he.empty()) {
      o << "Histogram-equalised against uniform neurons, per seed (the paper's numbers as lines):\n\n![HE against uniform](" << he << ")\n\n";
      any_figure = true;
    }
  }
  if (!any_figure) o << "None: no setting varies, or no point is done yet.\n\n";
  const int failed = r.count(PointState::failed);
  if (failed) {
    o << "## Failed points\n\n";
    for (const auto& p : r.points)
      if (p.state == PointState::failed)
        o << "- `" << p.point.id << "` (" << group_of(p.point, true) << ", seed " << p.point.seed << "): " << p.status->error << "\n";
    o << "\n";
  }
  eyehand::write_file_atomic(dir / "summary.md", o.str());
}

}  // namespace eyehand::sweep
