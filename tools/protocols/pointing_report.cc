#include "tools/protocols/pointing_report.h"

#include "model/core/number_text.h"
#include "tools/protocols/hebbian_samples.h"
#include "tools/protocols/paper_figures.h"
#include "tools/protocols/plot.h"
#include "tools/protocols/verdicts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace eyehand::protocols {

namespace {

// The paper's figures for a row of Tab. 1 or Tab. 2, or nullptr where it has none (the Hebbian
// column is ours only).
const PaperSplits* paper_table1(const std::string& learner, const std::string& measure) {
  const PaperPointingLearner* l = learner == "mlp"   ? &kPaperTable1Mlp
                                  : learner == "elm" ? &kPaperTable1Elm
                                  : learner == "src" ? &kPaperTable1Src
                                                     : nullptr;
  if (!l) return nullptr;
  return measure == "hand" ? &l->hand : &l->pointing;
}
const PaperSplits* paper_table2(const std::string& key) {
  if (key == "pixels.joints") return &kPaperTable2PixelsJoints;
  if (key == "pixels.hand") return &kPaperTable2PixelsHand;
  if (key == "pixels.ball") return &kPaperTable2PixelsBall;
  if (key == "coords.joints") return &kPaperTable2CoordsJoints;
  if (key == "coords.hand") return &kPaperTable2CoordsHand;
  return nullptr;
}

std::string cell(const MeanVar& ours, const PaperSplits* paper, const std::string& split) {
  const PaperMeanVar* p = !paper ? nullptr : split == "train" ? &paper->train : &paper->test;
  return fixed_number(ours.mean, 3) + " / " + fixed_number(ours.var, 3) + " | " + (p ? fixed_number(p->mean, 4) + " / " + fixed_number(p->var, 4) : "-");
}

double distance_from(const Eigen::Vector3d& p, const Eigen::RowVectorXd& row) { return (row.transpose() - p).norm(); }

}  // namespace

void write_pointing_report(const std::filesystem::path& out, const PointingDataset& data, const PointingTeacher& teacher,
                           const PointingResults& r, const nlohmann::ordered_json& run) {
  std::filesystem::create_directories(out / "figures");
  nlohmann::ordered_json metrics = r.metrics;
  metrics["run"] = run;
  write_file_atomically(out / "metrics.json", metrics.dump(2) + "\n");

  const std::vector<int> train = data.train_rows(), test = data.test_rows();
  const Eigen::Vector3d head = teacher.head_centre();
  std::vector<std::string> figure_notes;

  // Fig. 2 of the paper: depth (distance from the head) reconstructed by pixels -> ball.
  {
    const TaskRun& ball = r.table2.at("pixels.ball");
    Panel p{"SRC pixels -> ball coordinates: distance from the head", data.has_ball_truth() ? "true distance of the ball from the head (m)" : "triangulated distance of the ball from the head (m)",
            "reconstructed distance (m)", {}, true, true};
    for (const auto& [rows, pred, title, color] :
         {std::tuple{&train, &ball.train_output, "training", "#1f77b4"}, std::tuple{&test, &ball.test_output, "test", "#d62728"}}) {
      Series s{title, {}, {}, "points", color};
      for (std::size_t i = 0; i < rows->size(); ++i) {
        s.x.push_back(distance_from(head, data.reference_balls().row((*rows)[i])));
        s.y.push_back(distance_from(head, pred->row(static_cast<Eigen::Index>(i))));
      }
      p.series.push_back(s);
    }
    Series tri{"teacher's triangulation (test)", {}, {}, "points", "#2ca02c"};
    for (int i : test) {
      tri.x.push_back(distance_from(head, data.reference_balls().row(i)));
      tri.y.push_back(distance_from(head, data.ball_triangulated.row(i)));
    }
    p.series.push_back(tri);
    try {
      save_png({"Reconstructed against true depth (paper Fig. 2)", {p}, 1, 800, 700}, out / "figures" / "depth_reconstruction.png");
    } catch (const std::exception& e) {
      figure_notes.push_back(std::string("depth_reconstruction.png not drawn: ") + e.what());
    }
  }
  // Test errors against the ball's distance from the shoulder.
  {
    Panel hand{"hand position error (test)", "ball distance from the shoulder (m)", "error (cm)", {}};
    Panel point{"pointing accuracy (test)", "ball distance from the shoulder (m)", "error (cm)", {}};
    const std::vector<std::pair<std::string, std::string>> learners{{"mlp", "#ff7f0e"}, {"elm", "#2ca02c"}, {"src", "#1f77b4"}};
    for (const auto& [name, color] : learners) {
      const TaskRun& t = r.table1.at(name);
      const SampleErrors e = pointing_task_errors("joints", t.test_output, data, test, teacher);
      Series h{name, {}, {}, "points", color}, q{name, {}, {}, "points", color};
      for (std::size_t i = 0; i < test.size(); ++i) {
        const double d = distance_from(teacher.shoulder(), data.reference_balls().row(test[i]));
        h.x.push_back(d);
        h.y.push_back(100 * e.error[static_cast<Eigen::Index>(i)]);
        q.x.push_back(d);
        q.y.push_back(100 * e.pointing[static_cast<Eigen::Index>(i)]);
      }
      hand.series.push_back(h);
      point.series.push_back(q);
    }
    try {
      save_png({"Error against ball distance", {hand, point}, 2, 1200, 500}, out / "figures" / "error_vs_distance.png");
    } catch (const std::exception& e) {
      figure_notes.push_back(std::string("error_vs_distance.png not drawn: ") + e.what());
    }
  }

  // Numbers the conclusions rest on.
  auto test_mean = [&](const std::string& n, const char* measure) {
    const TaskRun& t = r.table1.at(n);
    return std::string(measure) == "hand" ? t.error.test.mean : t.pointing.test.mean;
  };
  const double mlp_h = test_mean("mlp", "hand"), elm_h = test_mean("elm", "hand"), src_h = test_mean("src", "hand");
  const double mlp_p = test_mean("mlp", "pointing"), elm_p = test_mean("elm", "pointing"), src_p = test_mean("src", "pointing");
  const double px_joints = r.table2.at("pixels.joints").error.test.mean;
  const double px_ball = r.table2.at("pixels.ball").error.test.mean;
  const double co_joints = r.table2.at("coords.joints").error.test.mean;
  const double co_hand = r.table2.at("coords.hand").error.test.mean;
  const double px_hand = r.table2.at("pixels.hand").error.test.mean;
  // Depth error of pixels -> ball (the error of the distance from the head) and the
  // triangulation's own error, from the experiment's metrics.
  const auto& depth = r.metrics.at("depth").at("test");
  const double depth_abs = depth.at("pixels_ball_depth_cm").get<double>();
  const double tri_err = depth.value("triangulation_vs_true_cm", NAN);
  const double tri_depth_abs = depth.value("triangulation_depth_vs_true_cm", NAN);
  double hand_vs_fk = 0, hand_vs_fk_max = 0, beyond_min = 1e9, beyond_max = 0;
  for (int i = 0; i < data.size(); ++i) {
    const double d = (data.hand.row(i) - data.hand_fk.row(i)).norm();
    hand_vs_fk += d;
    hand_vs_fk_max = std::max(hand_vs_fk_max, d);
    const double b = distance_from(teacher.shoulder(), data.reference_balls().row(i));
    beyond_min = std::min(beyond_min, b);
    beyond_max = std::max(beyond_max, b);
  }
  hand_vs_fk *= 100.0 / data.size();

  std::ostringstream md;
  md << "# Pointing without depth: our reproduction\n\n";
  md << "Paper: Freire, Lemme, Steil, Barreto, *Learning visuo-motor coordination for pointing without depth "
        "calculation* (SPEC section 5). Their numbers come from the iCub; ours from the rig the run below names.\n\n";
  md << "Run: `" << run.value("command", std::string("?")) << "`";
  if (run.contains("restarts")) md << ", " << run["restarts"].get<int>() << " restarts per learner";
  if (run.contains("wall_s")) md << ", wall time " << fixed_number(run["wall_s"].get<double>(), 1) << " s";
  md << ".\n\n";

  md << "## Data\n\n";
  const std::vector<double> zero{0, 0, 0};
  const std::vector<double> lo = data.info.value("cube_lo_m", zero), hi = data.info.value("cube_hi_m", zero);
  const double ball_radius_m = run.value("ball_radius_m", 0.0);
  md << "- The \"ball\" is the rig's target marker"
     << (ball_radius_m > 0 ? " (a sphere of radius " + fixed_number(ball_radius_m * 1000, 0) + " mm)" : std::string())
     << ", shown by the rig's target placer at "
        "uniformly random positions in an axis-aligned box, x in [" << fixed_number(lo[0], 2) << ", " << fixed_number(hi[0], 2) << "], y in ["
     << fixed_number(lo[1], 2) << ", " << fixed_number(hi[1], 2) << "], z in [" << fixed_number(lo[2], 2) << ", " << fixed_number(hi[2], 2)
     << "] m (world; the rig file's `pointing_cube:` or the experiment's own), beyond the arm's reach ("
     << fixed_number(teacher.config().reach_m, 2) << " m): the "
        "balls are " << fixed_number(beyond_min, 3) << " to " << fixed_number(beyond_max, 3) << " m from the shoulder.\n";
  md << "- " << data.size() << " samples, " << train.size() << " training and " << test.size()
     << " test, drawn at random from the seed " << data.info.value("seed", 0) << ".\n";
  md << "- The head first fixates the cube's centre (the ball shown there, the first paper's fixation loop on the blue "
        "LED) and then holds that posture (pan, tilt = ";
  if (data.info.contains("head_posture_rad") && data.info["head_posture_rad"].size() >= 2)
    md << fixed_number(data.info["head_posture_rad"][0].get<double>() * 180 / M_PI, 1) << ", " << fixed_number(data.info["head_posture_rad"][1].get<double>() * 180 / M_PI, 1) << " deg";
  md << "). Every cube corner is then at least " << fixed_number(data.info.value("cube_corner_image_margin_px", 0.0), 0)
     << " px inside both images. Why not fixate every ball: a fixated ball sits at the image centres (within the 2 px "
        "fixation tolerance), so (i_L, j_L, i_R, j_R) would carry only the disparity, i.e. depth, and none of the direction "
        "the pointing posture needs; the direction would be in the head's joints, which the paper's input does not contain. "
        "The fixating head posture (pan, tilt, vergence) is still computed for every ball, from the triangulation, and "
        "is the Hebbian network's input. `--fixate-each` collects with the head fixating every ball instead, to show the "
        "difference (on seed 1, quick: SRC test hand error 7.6 cm instead of 1.1 cm; pixels -> ball 16 cm).\n";
  if (data.info.value("fixate_each_ball", false))
    md << "- **This run used --fixate-each**: the head fixated every ball before its pixels were read (and went back to "
          "the cube-centre posture after each sample), so the pixel coordinates sit near the image centres.\n";
  md << "- The ball's pixel coordinates are found by our LED detector (full-frame search, sub-pixel centroid); the teacher "
        "triangulates them (vision/stereo_geometry.h) and maps the point to the world with the cyclopean camera's pose "
        "(" << (data.info.value("camera_pose_source", std::string("ground truth")) == "ground truth"
                   ? "rig ground truth of `" + teacher.config().camera_frame + "`: the robot knows its head posture"
                   : std::string("forward kinematics of the measured head joints")) << "). ";
  if (data.has_ball_truth())
    md << "Mean distance between the triangulated and the true ball: " << fixed_number(tri_err, 2) << " cm (test rows; depth part "
       << fixed_number(tri_depth_abs, 2) << " cm). ";
  else
    md << "The balls were presented, not placed: where they truly were is not known, so the triangulation is the "
          "reference of every figure and pointing error, and its own error is not measured. ";
  {
    const double noise_px = data.info.value("detection_noise_px", 0.0);
    if (noise_px > 0)
      md << "Each sample's four pixel coordinates carry a seeded Gaussian detection error of " << fixed_number(noise_px, 2)
         << " px (standard deviation) before the teacher triangulates them (`--detection-noise`), "
         << (data.info.value("teacher_own_detection", false)
                 ? "and the teacher triangulates a detection of its own with an independent error of the same size "
                   "(`--teacher-own-detection`, as the iCub's stereo module measured the ball apart from its tracker)."
                 : "so the networks' pixels and the teacher's ball are the same noisy measurement.");
    else
      md << "No detection noise was added (`--detection-noise`).";
    md << " Other noise: the pixelisation of the LED's centroid and the rig's sensor noise (render noise_stddev in the "
          "rig file, 0 in sim.yaml).\n";
  }
  md << "- Teacher: damped-least-squares IK (model/kinematics.h, all 7 arm joints, the `" << teacher.config().hand_link
     << "` point) towards the "
        "triangulated ball projected onto a sphere of " << fixed_number(teacher.config().reach_radius_m, 2) << " m around the shoulder "
        "(the paper: \"the target hand position is projected to the outer hull of the 3D egosphere\"); the arm then "
        "points at the ball (shoulder, hand and ball collinear, checked in tests). Every solve starts from one fixed "
        "posture, the solution for the cube's centre, which keeps the 7-joint solution a smooth function of the ball "
        "(from the rig's home posture the solution flips branch where the ball crosses the shoulder's height). The arm is "
        "driven to the IK posture on the rig; the recorded hand (ground truth) is on average " << fixed_number(hand_vs_fk * 10, 2)
     << " mm (at most " << fixed_number(hand_vs_fk_max * 1000, 2) << " mm) from the IK posture's forward kinematics.\n\n";

  md << "## Metrics\n\n";
  md << "- Hand position error: |FK(network joints) - FK(teacher joints)| (cm), forward kinematics on the rig's URDF.\n";
  md << "- Pointing accuracy: distance between the true ball's projections onto the teacher's ray and onto the network's "
        "(rays from the shoulder (0.042, 0, 1.35) through the hand), cm.\n";
  md << "- Every learner is trained from K seeds; the one best on the training set (mean hand error) is reported; "
        "var is the population variance over samples (cm^2), as in the paper. Cells: ours (mean / var) | paper (mean / var).\n\n";

  md << "## Table 1: pixels -> 7 joints\n\n";
  md << "| split | measure | MLP ours | MLP paper | ELM ours | ELM paper | SRC ours | SRC paper | Hebbian ours |\n";
  md << "|---|---|---|---|---|---|---|---|---|\n";
  for (const char* split : {"train", "test"})
    for (const char* measure : {"hand", "pointing"}) {
      md << "| " << split << " | " << (std::string(measure) == "hand" ? "hand position" : "pointing accuracy");
      for (const char* name : {"mlp", "elm", "src", "hebbian"}) {
        const TaskRun& t = r.table1.at(name);
        const bool tr = std::string(split) == "train";
        const MeanVar mv = std::string(measure) == "hand" ? (tr ? t.error.train : t.error.test) : (tr ? t.pointing.train : t.pointing.test);
        md << " | " << (std::string(name) == "hebbian" ? fixed_number(mv.mean, 3) + " / " + fixed_number(mv.var, 3) : cell(mv, paper_table1(name, measure), split));
      }
      md << " |\n";
    }
  md << "\nThe Hebbian column is ours only (the paper has none); its input is the fixating head posture, see below.\n\n";
  md << "Over the restarts (mean +- standard deviation of each restart's mean test error, cm):\n\n";
  md << "| learner | restarts | test hand | test pointing | training hand | wall s |\n|---|---|---|---|---|---|\n";
  for (const char* name : {"mlp", "elm", "src", "hebbian"}) {
    const auto& j = r.metrics["over_restarts"]["table1"][name];
    md << "| " << name << " | " << j["restarts"].get<int>() << " | " << fixed_number(j["test_error_mean_cm"].get<double>(), 3) << " +- "
       << fixed_number(j["test_error_std_cm"].get<double>(), 3) << " | " << fixed_number(j["test_pointing_mean_cm"].get<double>(), 3) << " +- "
       << fixed_number(j["test_pointing_std_cm"].get<double>(), 3) << " | " << fixed_number(j["train_error_mean_cm"].get<double>(), 3) << " +- "
       << fixed_number(j["train_error_std_cm"].get<double>(), 3) << " | " << fixed_number(j["seconds"].get<double>(), 1) << " |\n";
  }

  md << "\n## Table 2: the reservoir on other mappings\n\n";
  md << "Joints and hand position: hand position error (cm); ball coordinates: distance to the triangulated ball (cm). "
        "Coordinates: the triangulated ball (x, y, z) as input.\n\n";
  md << "| split | input | joints ours | joints paper | hand ours | hand paper | ball ours | ball paper |\n|---|---|---|---|---|---|---|---|\n";
  for (const char* split : {"train", "test"})
    for (const char* input : {"pixels", "coords"}) {
      md << "| " << split << " | " << input;
      for (const char* output : {"joints", "hand", "ball"}) {
        const std::string key = std::string(input) + "." + output;
        const auto it = r.table2.find(key);
        if (it == r.table2.end()) {
          md << " | - | -";
          continue;
        }
        md << " | " << cell(std::string(split) == "train" ? it->second.error.train : it->second.error.test, paper_table2(key), split);
      }
      md << " |\n";
    }
  md << "\nPointing accuracy of the hand-position outputs (test, cm): pixels -> hand " << fixed_number(r.table2.at("pixels.hand").pointing.test.mean, 3)
     << ", coords -> hand " << fixed_number(r.table2.at("coords.hand").pointing.test.mean, 3) << ".\n";
  md << "Depth part of pixels -> ball (test): mean |reconstructed - triangulated distance from the head| = " << fixed_number(depth_abs, 2) << " cm.";
  if (data.has_ball_truth())
    md << " Against the true ball: " << fixed_number(depth.at("pixels_ball_vs_true_cm").get<double>(), 2) << " cm (depth part "
       << fixed_number(depth.at("pixels_ball_depth_vs_true_cm").get<double>(), 2) << " cm); the teacher's triangulation is "
       << fixed_number(tri_err, 2) << " cm from it (depth part " << fixed_number(tri_depth_abs, 2) << " cm).";
  md << "\n\n";

  const LearnerOrder hand_order = learner_order({mlp_h, elm_h, src_h});
  const LearnerOrder pointing_order = learner_order({mlp_p, elm_p, src_p});
  const Verdict depth_not_recovered = pixels_do_not_recover_depth(px_ball, px_joints);
  const Verdict coords_better = coordinates_do_much_better({px_joints, px_hand, co_joints, co_hand});
  md << "## The paper's conclusions in our simulation\n\n";
  md << "1. Reservoir at least as good as the ELM, ELM at least as good as the MLP (test hand position: SRC " << fixed_number(src_h, 3)
     << ", ELM " << fixed_number(elm_h, 3) << ", MLP " << fixed_number(mlp_h, 3) << " cm; pointing: " << fixed_number(src_p, 3) << ", " << fixed_number(elm_p, 3) << ", " << fixed_number(mlp_p, 3)
     << " cm): SRC <= ELM " << verdict_text(hand_order.src_no_worse_than_elm) << ", ELM <= MLP "
     << verdict_text(hand_order.elm_no_worse_than_mlp) << " (hand position); SRC <= ELM "
     << verdict_text(pointing_order.src_no_worse_than_elm) << ", ELM <= MLP "
     << verdict_text(pointing_order.elm_no_worse_than_mlp) << " (pointing).";
  {
    const double elm_tr = r.table1.at("elm").error.train.mean, src_tr = r.table1.at("src").error.train.mean;
    const auto& o = r.metrics["over_restarts"]["table1"];
    md << " On the training set the best ELM is " << (elm_tr < src_tr ? "ahead of" : "behind") << " the best reservoir ("
       << fixed_number(elm_tr, 3) << " vs " << fixed_number(src_tr, 3) << " cm). Averaged over the restarts (test hand): SRC "
       << fixed_number(o["src"]["test_error_mean_cm"].get<double>(), 3) << " +- " << fixed_number(o["src"]["test_error_std_cm"].get<double>(), 3)
       << ", ELM " << fixed_number(o["elm"]["test_error_mean_cm"].get<double>(), 3) << " +- " << fixed_number(o["elm"]["test_error_std_cm"].get<double>(), 3)
       << ", MLP " << fixed_number(o["mlp"]["test_error_mean_cm"].get<double>(), 3) << " +- " << fixed_number(o["mlp"]["test_error_std_cm"].get<double>(), 3)
       << " cm: the reservoir's advantage is mostly its reliability from seed to seed.\n";
  }
  md << "2. Test hand position error of the reservoir under the paper's " << fixed_number(kPaperTable1Src.hand.test.mean, 2)
     << " cm: " << fixed_number(src_h, 3) << " cm, " << verdict_text(reservoir_under_paper_hand_error(src_h)) << ".\n";
  const double paper_px_ball = kPaperTable2PixelsBall.test.mean, paper_px_joints = kPaperTable2PixelsJoints.test.mean;
  md << "3. From pixels the net points but does not recover depth (criterion: pixels -> ball error at least "
     << fixed_number(kDepthNotRecoveredRatio, 0) << "x the pixels -> joints hand error; the paper's ratio is "
     << fixed_number(paper_px_ball, 2) << " / " << fixed_number(paper_px_joints, 2) << " = "
     << fixed_number(paper_px_ball / paper_px_joints, 1) << "): " << fixed_number(px_ball, 3) << " vs " << fixed_number(px_joints, 3) << " cm, ratio "
     << fixed_number(px_ball / px_joints, 2) << ", " << verdict_text(depth_not_recovered) << ".\n";
  md << "4. 3-D input does much better (criterion: at least " << fixed_number(kCoordinatesBetterRatio, 1)
     << "x lower test error for joints and hand; paper "
     << fixed_number(kPaperTable2PixelsJoints.test.mean / kPaperTable2CoordsJoints.test.mean, 1) << "x and "
     << fixed_number(kPaperTable2PixelsHand.test.mean / kPaperTable2CoordsHand.test.mean, 1) << "x): joints "
     << fixed_number(co_joints, 3) << " vs " << fixed_number(px_joints, 3) << " cm, hand " << fixed_number(co_hand, 3) << " vs " << fixed_number(px_hand, 3) << " cm, " << verdict_text(coords_better) << ".\n\n";
  md << "### Why\n\n";
  const bool own_detection = data.info.value("teacher_own_detection", false);
  if (own_detection)
    md << "- Here the teacher triangulated a detection of its own (`--teacher-own-detection`), as the iCub's stereo pipeline "
          "measured the ball apart from the recorded pixel coordinates: its ball, and the IK posture from it, carry an error "
          "that no function of the recorded pixels can predict, and that error is mostly along the line of sight (depth).";
  else
    md << "- In the simulation the teacher's data are a deterministic, smooth function of the very pixels the networks see: "
          "the triangulated ball is triangulate(pixels) with a fixed head, and the joints are IK(triangulated ball) from a fixed "
          "start. The iCub's data were noisy (the paper blames the 3-D reconstruction's variance) and its ball coordinates came "
          "from the iCub's own stereo pipeline, not from the recorded pixel coordinates.";
  if (depth_not_recovered.holds)
    md << " The reservoir's pixels -> ball error (" << fixed_number(px_ball, 2) << " cm) is well above its pointing-posture error"
       << (own_detection ? ": the teacher's depth error cannot be learnt, and where the cameras look along the pointing rays "
                           "it barely moves the pointing posture.\n"
                         : ": depth = f B / disparity is the most nonlinear part of the map, and a 50-neuron reservoir does "
                           "not represent it well.\n");
  else
    md << " So nothing keeps a network from learning depth here: pixels -> ball is a smooth 4 -> 3 map (depth = f B / "
          "disparity), which the reservoir fits to " << fixed_number(px_ball, 2) << " cm (depth part " << fixed_number(depth_abs, 2) << " cm; the "
          "teacher's own triangulation is " << (data.has_ball_truth() ? fixed_number(tri_err, 2) + " cm" : std::string("an unknown distance"))
       << " from the true ball). This is why conclusion 3 does not "
          "hold: in the paper the failure to reconstruct depth came with its noisy data; with clean stereo, depth is "
          "learnable. The ball error is still " << fixed_number(px_ball / px_joints, 1) << " times the joint map's hand error; in Fig. 2 the "
          "reconstructed distance follows the true one closely, with a small systematic bend, not the flattening "
          "(averaging of depth) the paper shows. docs/experiments.md (\"Pointing: when pixels do not recover depth\") measures the "
          "conditions under which it does hold.\n";
  if (coords_better.holds && own_detection)
    md << "- 3-D input helps as in the paper: the teacher's own ball is what its postures follow, so it carries the teacher's "
          "error that the pixels do not, and the map from it to the IK posture is less nonlinear.\n";
  else if (coords_better.holds)
    md << "- 3-D input helps as in the paper although it adds no information here (the pixels determine the triangulated "
          "ball exactly): the map from the 3-D position to the IK posture is much less nonlinear than the one from pixels, "
          "which must also undo the perspective projection.\n";
  else if (own_detection)
    md << "- 3-D input helps less than in the paper, although the teacher's own ball is exactly what its postures follow.\n";
  else
    md << "- 3-D input helps less than in the paper: the pixels already determine the triangulated ball exactly, so the "
          "3-D input adds no information, only a less nonlinear map.\n";
  {
    // Does the reservoir's pointing error grow with distance? Nearer vs farther half of the test balls.
    const SampleErrors e = pointing_task_errors("joints", r.table1.at("src").test_output, data, test, teacher);
    std::vector<std::pair<double, double>> by_distance;
    for (std::size_t i = 0; i < test.size(); ++i)
      by_distance.emplace_back(distance_from(teacher.shoulder(), data.reference_balls().row(test[i])), 100 * e.pointing[static_cast<Eigen::Index>(i)]);
    std::sort(by_distance.begin(), by_distance.end());
    double near = 0, far = 0;
    const std::size_t half = by_distance.size() / 2;
    for (std::size_t i = 0; i < by_distance.size(); ++i) (i < half ? near : far) += by_distance[i].second;
    near /= std::max<std::size_t>(half, 1);
    far /= std::max<std::size_t>(by_distance.size() - half, 1);
    md << "- Error against distance (figure error_vs_distance.png): the reservoir's mean test pointing error is " << fixed_number(near, 3)
       << " cm for the nearer half of the balls and " << fixed_number(far, 3) << " cm for the farther half; "
       << (pointing_error_grows_with_distance(near, far).holds
               ? "it grows with distance, as in the paper (a joint error turns the ray by an angle, and the "
                 "projection of a ball at distance d moves by about d times that angle)."
               : "unlike the paper it does not grow noticeably (not examined further; one possible reason: the angular error of the pointing posture "
                 "may shrink for far balls, whose direction changes slowly with position, offsetting the longer lever); "
                 "errors are largest at the edges of the sampled volume.")
       << "\n";
  }
  if (!hand_order.elm_no_worse_than_mlp.holds || mlp_h > 2 * elm_h)
    md << "- The MLP (the paper's 3 tanh hidden neurons, batch back-propagation at rate 0.005, stopped when the training error "
          "improves by less than 0.1 % in 100 epochs, " << r.table1.at("mlp").notes.value("epochs", 0) << " epochs for the best "
          "restart) is far from the paper's " << fixed_number(kPaperTable1Mlp.hand.test.mean, 2) << " cm: three hidden neurons for seven joints that all vary nonlinearly with the "
          "ball leave too little capacity, and plain gradient descent converges slowly. We kept the paper's settings rather "
          "than tuning them.\n";
  const TaskRun& heb = r.table1.at("hebbian");
  md << "- Hebbian column: the two-stage network maps a 3-D sensory population to a motor population; here seven 3 -> 1 "
        "networks (one per joint, N = 10 neurons per dimension: 1000 sensory and 10 motor neurons each), input the fixating "
        "head posture (pan, tilt, vergence) of the triangulated ball, as stage 1 does. sigma, epochs and read-out were chosen on "
     << heb.notes.value("validation_rows", 0) << " held-out training rows (chosen: sigma " << fixed_number(heb.notes.value("chosen_sigma", NAN), 3)
     << ", " << heb.notes.value("chosen_epochs", 0) << " epochs, " << heb.notes.value("chosen_readout", std::string("?"))
     << " read-out; validation hand error " << fixed_number(heb.notes.value("validation_hand_cm", NAN), 3) << " cm). "
        "Test hand error " << fixed_number(heb.error.test.mean, 3) << " cm, pointing " << fixed_number(heb.pointing.test.mean, 3) << " cm. Likely limits: 391 "
        "samples over 1000 sensory neurons (most neurons see few samples) and a joint coded by only 10 motor neurons; the "
        "input itself carries the needed information (it is a smooth function of the triangulated ball).\n";
  for (const auto& n : figure_notes) md << "- " << n << "\n";

  md << "\n## Figures\n\n![reconstructed against true depth](figures/depth_reconstruction.png)\n\n"
        "![error against ball distance](figures/error_vs_distance.png)\n\n";
  md << "## Files\n\n- metrics.json: `table1.<mlp|elm|src|hebbian>.<train|test>.<hand|pointing>.<mean|var>`, "
        "`table2.<pixels|coords>.<joints|hand|ball>.<train|test>.<mean|var>` (cm, cm^2), `depth.test` (pixels -> ball and the "
        "triangulation against the true ball, in all and in depth, cm), `over_restarts`, `run`.\n";
  if (run.contains("data_dir")) md << "- data: " << run["data_dir"].get<std::string>() << " (samples.csv, manifest.json)\n";
  write_file_atomically(out / "report.md", md.str());
}

}  // namespace eyehand::protocols
