// The viewer without a browser: link poses against the simulator, the HTTP API with
// cpp-httplib's client against the rig itself, playback of a recording, and a protocol's
// observer.
#include "tests/serve/viewer_rig.h"
#include "tests/temp_dir.h"

#include "model/robot_model.h"
#include "rig/ground_truth.h"
#include "rig/load.h"
#include "rig/recording.h"
#include "tools/protocols/hand_eye_loop.h"
#include "tools/serve/link_poses.h"
#include "tools/serve/rig_driver.h"
#include "tools/serve/viewer_server.h"
#include "tools/serve/watch_observer.h"

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <atomic>
#include <cmath>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iterator>
#include <thread>

namespace eyehand::serve {
namespace {

using nlohmann::json;
using rig::Status;
using rig::StatusCode;

// The served viewer of a live rig, as `eyehand serve` assembles it.
struct LiveViewer {
  LiveFeed feed;
  RigDriver driver;
  ViewerServer server;
  explicit LiveViewer(RigFactory open, DriverOptions options = {})
      : driver(std::move(open), feed, options), server(describe_scene(driver.scene()), feed, driver, free_port()) {}
  static ServerOptions free_port() {
    ServerOptions o;
    o.port = 0;
    return o;
  }
  // A value read from the rig on its own loop's thread.
  template <typename F>
  auto read(F f) {
    decltype(f(std::declval<rig::Rig&>())) value{};
    const Status s = driver.run_on_loop([&](rig::Rig& r) {
      value = f(r);
      return Status::ok();
    });
    EXPECT_TRUE(s) << s;
    return value;
  }
};

// A control for server tests that drive no rig.
class Refusing final : public ViewerControl {
 public:
  Status command_joint(const std::string&, const std::string&, double) override { return no(); }
  Status emergency_stop(const std::string&) override { return no(); }
  Status resume() override { return no(); }
  Status play(bool) override { return no(); }
  Status seek(std::uint64_t) override { return no(); }

 private:
  static Status no() { return {StatusCode::kUnsupported, "no rig"}; }
};

// The first server-sent event of /api/state, parsed.
json first_state(httplib::Client& client) {
  std::string received;
  json state;
  client.Get("/api/state", [&](const char* data, std::size_t n) {
    received.append(data, n);
    const auto at = received.find("data: ");
    const auto end = received.find("\n\n", at == std::string::npos ? 0 : at);
    if (at == std::string::npos || end == std::string::npos) return true;
    state = json::parse(received.substr(at + 6, end - at - 6));
    return false;  // enough: close the stream
  });
  return state;
}

// The first JPEG of an MJPEG stream, decoded.
cv::Mat first_frame(httplib::Client& client, const std::string& path) {
  std::string received;
  cv::Mat image;
  client.Get(path.c_str(), [&](const char* data, std::size_t n) {
    received.append(data, n);
    const auto length_at = received.find("Content-Length: ");
    const auto body_at = received.find("\r\n\r\n", length_at == std::string::npos ? 0 : length_at);
    if (length_at == std::string::npos || body_at == std::string::npos) return true;
    const std::size_t length = std::stoul(received.substr(length_at + 16));
    if (received.size() < body_at + 4 + length) return true;
    const std::vector<unsigned char> jpeg(received.begin() + static_cast<long>(body_at) + 4,
                                          received.begin() + static_cast<long>(body_at + 4 + length));
    image = cv::imdecode(jpeg, cv::IMREAD_COLOR);
    return false;
  });
  return image;
}

TEST(ViewerPoses, JointStatesPoseTheLinksWhereTheSimulatorHasThem) {
  auto rig = testing::viewer_rig();
  rig->activate();
  std::vector<double> q = rig->arm().last_command();
  q[1] += 0.4, q[3] -= 0.5, q[6] += 0.7;
  ASSERT_TRUE(rig->arm().write(rig::JointCommand::position(q)));
  for (int i = 0; i < 15; ++i) ASSERT_TRUE(rig->step());
  rig::Observation obs;
  ASSERT_TRUE(rig->observe(obs));
  std::vector<std::pair<std::string, rig::JointGroupSpec>> specs;
  for (const auto& name : rig->joint_group_names()) specs.emplace_back(name, rig->joint_group(name).spec());
  LinkPoser poser(rig->model(), rig->config().home);
  const auto poses = poser.from_joint_states(obs.joints, specs);
  const model::RobotModel& robot = *rig->model();
  ASSERT_EQ(poses.size(), robot.links.size());
  int compared = 0;
  for (std::size_t l = 0; l < robot.links.size(); ++l) {
    Eigen::Isometry3d truth;
    ASSERT_TRUE(rig->ground_truth()->link_pose(robot.links[l].name, truth)) << robot.links[l].name;
    EXPECT_LT((poses[l].translation() - truth.translation()).norm(), 1e-6) << robot.links[l].name;
    EXPECT_LT((poses[l].linear() - truth.linear()).norm(), 1e-6) << robot.links[l].name;
    ++compared;
  }
  EXPECT_GT(compared, 20);
}

TEST(ViewerScene, DescribesTheRobotsVisualsAndObjectsBesideIt) {
  SceneDescription d;
  d.rig_name = "objects";
  d.model = std::make_shared<const model::RobotModel>(model::load_urdf(test::kRigUrdf));
  ViewerObject box;
  box.name = "crate";
  box.visuals.resize(1);
  box.visuals[0].geometry.kind = model::Geometry::Kind::kBox;
  box.visuals[0].geometry.box_size = {0.1, 0.2, 0.3};
  box.visuals[0].material = model::Material{"crate_red", {0.8, 0.1, 0.1, 1.0}, false};
  box.pose.translation() = Eigen::Vector3d(1.0, 0.5, 0.15);
  d.objects.push_back(box);
  const ViewerScene scene = describe_scene(d);
  const json j = json::parse(scene.json);
  ASSERT_EQ(j["objects"].size(), 1u);
  const json& o = j["objects"][0];
  EXPECT_EQ(o["name"], "crate");
  EXPECT_EQ(o["pose"], json::array({1.0, 0.5, 0.15, 0.0, 0.0, 0.0, 1.0}));
  EXPECT_EQ(o["visuals"][0]["shape"], "box");
  EXPECT_EQ(o["visuals"][0]["size"], json::array({0.1, 0.2, 0.3}));
  EXPECT_EQ(o["visuals"][0]["rgba"], json::array({0.8, 0.1, 0.1, 1.0}));
  // Every link with its visuals, in model order; each mesh file's triangles once.
  ASSERT_EQ(j["links"].size(), d.model->links.size());
  std::size_t mesh_visuals = 0;
  for (std::size_t l = 0; l < d.model->links.size(); ++l) {
    EXPECT_EQ(j["links"][l]["name"], d.model->links[l].name);
    ASSERT_EQ(j["links"][l]["visuals"].size(), d.model->links[l].visuals.size());
    for (const auto& v : d.model->links[l].visuals) mesh_visuals += v.geometry.kind == model::Geometry::Kind::kMesh;
  }
  EXPECT_EQ(scene.meshes.size(), j["meshes"].size());
  EXPECT_GT(scene.meshes.size(), 10u);
  EXPECT_LE(scene.meshes.size(), mesh_visuals);
  // A bad object is named.
  box.visuals[0].geometry.box_size.y() = 0;
  d.objects = {box};
  try {
    describe_scene(d);
    FAIL() << "a box of no width was described";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("object 'crate': box size must be positive"), std::string::npos) << e.what();
  }
}

TEST(ViewerScene, ServesATexturedMeshWithItsImage) {
  eyehand::testing::TempDir dir("viewer_texture");
  SceneDescription d;
  d.objects.push_back(testing::textured_board(dir.path(), 0.5, Eigen::Isometry3d::Identity()));
  const model::TriangleMesh& mesh = *d.objects[0].visuals[0].geometry.mesh;
  ASSERT_EQ(mesh.textured.size(), 1u);
  ViewerScene scene = describe_scene(d);
  const json j = json::parse(scene.json);
  ASSERT_EQ(j["meshes"].size(), 1u);
  const json& m = j["meshes"][0];
  EXPECT_EQ(m["uvs"], true);
  ASSERT_EQ(m["textures"].size(), 1u);
  EXPECT_EQ(m["textures"][0]["first"], 0);
  EXPECT_EQ(m["textures"][0]["count"], 6);
  const std::size_t per_vertex = 12 + 12 + (m["colors"].get<bool>() ? 16 : 0) + 8;
  ASSERT_EQ(scene.meshes[0].size(), mesh.positions.size() * per_vertex + mesh.indices.size() * 4);
  // The texture coordinates sit before the indices, as the page reads them.
  float uv[2];
  std::memcpy(uv, scene.meshes[0].data() + mesh.positions.size() * (per_vertex - 8), sizeof uv);
  EXPECT_EQ(Eigen::Vector2f(uv[0], uv[1]), mesh.uvs[0]);

  // The image, as the file has it, from the server.
  std::ifstream in(dir.path() / "quadrants.png", std::ios::binary);
  const std::string png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(m["textures"][0]["url"], "/api/texture/0");
  LiveFeed feed;
  Refusing control;
  ServerOptions options;
  options.port = 0;
  ViewerServer server(std::move(scene), feed, control, options);
  httplib::Client client("127.0.0.1", server.port());
  auto res = client.Get("/api/texture/0");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(res->get_header_value("Content-Type"), "image/png");
  EXPECT_EQ(res->body, png);
  EXPECT_EQ(client.Get("/api/texture/1")->status, 404);
}

TEST(ViewerServer, ServesSceneStateAndFramesAndCarriesCommandsToTheRig) {
  LiveViewer viewer([] { return testing::viewer_rig(); });
  httplib::Client client("127.0.0.1", viewer.server.port());
  client.set_read_timeout(5, 0);

  auto scene_res = client.Get("/api/scene");
  ASSERT_TRUE(scene_res);
  ASSERT_EQ(scene_res->status, 200);
  const json scene = json::parse(scene_res->body);
  EXPECT_EQ(scene["rig"], "viewer_test");
  EXPECT_EQ(scene["mode"], "live");
  ASSERT_EQ(scene["groups"].size(), 3u);
  EXPECT_EQ(scene["groups"][0]["joints"].size(), 7u);
  ASSERT_EQ(scene["cameras"].size(), 3u);
  EXPECT_EQ(scene["cameras"][2]["name"], "scene");
  const auto model = viewer.read([](rig::Rig& r) { return r.model(); });
  ASSERT_EQ(scene["links"].size(), model->links.size());

  // The first mesh's bytes are the model's triangles: the first mesh visual in link order.
  const model::TriangleMesh* first = nullptr;
  for (const auto& link : model->links) {
    for (const auto& v : link.visuals) {
      if (!first && v.geometry.kind == model::Geometry::Kind::kMesh) first = v.geometry.mesh.get();
    }
  }
  ASSERT_NE(first, nullptr);
  auto mesh_res = client.Get("/api/mesh/0");
  ASSERT_TRUE(mesh_res);
  const std::size_t colours = scene["meshes"][0]["colors"].get<bool>() ? 16 : 0;
  EXPECT_EQ(mesh_res->body.size(), first->positions.size() * (24 + colours) + first->indices.size() * 4);
  float xyz[3];
  std::memcpy(xyz, mesh_res->body.data(), sizeof xyz);
  EXPECT_EQ(Eigen::Vector3f(xyz[0], xyz[1], xyz[2]), first->positions[0]);
  std::uint32_t last_index;
  std::memcpy(&last_index, mesh_res->body.data() + mesh_res->body.size() - 4, 4);
  EXPECT_EQ(last_index, first->indices.back());
  EXPECT_EQ(client.Get("/api/mesh/999")->status, 404);

  const json state = first_state(client);
  ASSERT_TRUE(state.is_object());
  ASSERT_EQ(state["links"].size(), model->links.size());
  EXPECT_EQ(state["groups"][0]["name"], "arm");
  EXPECT_EQ(state["groups"][0]["position"].size(), 7u);
  EXPECT_EQ(state["marks"]["left"]["fixation"], json::array({159.5, 119.5}));

  // The stream shows what the rig's camera sees (JPEG-close), every camera its own size.
  const cv::Mat streamed = first_frame(client, "/stream/left.mjpg");
  ASSERT_EQ(streamed.size(), cv::Size(320, 240));
  const cv::Mat seen = viewer.read([](rig::Rig& r) {
    rig::StereoFrame f;
    EXPECT_TRUE(r.stereo().read(f));
    return f.left.clone();
  });
  EXPECT_LT(cv::norm(streamed, seen, cv::NORM_L1) / streamed.total() / 3, 3.0) << "mean difference, levels";
  EXPECT_EQ(first_frame(client, "/stream/scene.mjpg").size(), cv::Size(320, 240));
  auto missing = client.Get("/stream/nothing.mjpg");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  EXPECT_NE(missing->body.find("nothing"), std::string::npos);

  // A command reaches the rig's joint group, the other joints keeping their targets.
  const auto before = viewer.read([](rig::Rig& r) { return r.arm().goal(); });
  auto ok = client.Post("/api/command", R"({"group": "arm", "joint": "arm_joint_2", "position": 0.25})", "application/json");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200) << ok->body;
  auto after = viewer.read([](rig::Rig& r) { return r.arm().goal(); });
  EXPECT_EQ(after[1], 0.25);
  after[1] = before[1];
  EXPECT_EQ(after, before);

  auto refused = client.Post("/api/command", R"({"group": "arm", "joint": "elbow", "position": 0.1})", "application/json");
  EXPECT_EQ(refused->status, 409);
  EXPECT_NE(refused->body.find("no joint 'elbow'"), std::string::npos) << refused->body;
  auto garbled = client.Post("/api/command", "{group: arm", "application/json");
  EXPECT_EQ(garbled->status, 400);
  EXPECT_NE(garbled->body.find("not JSON"), std::string::npos) << garbled->body;
  auto no_value = client.Post("/api/command", R"({"group": "arm", "joint": "arm_joint_2"})", "application/json");
  EXPECT_EQ(no_value->status, 400);
  EXPECT_NE(no_value->body.find("'position'"), std::string::npos) << no_value->body;
  auto not_a_recording = client.Post("/api/seek", R"({"tick": 3})", "application/json");
  EXPECT_EQ(not_a_recording->status, 409);

  // The stop button stops the rig within a tick and refuses commands until resumed.
  EXPECT_EQ(client.Post("/api/stop", "", "application/json")->status, 200);
  EXPECT_TRUE(viewer.read([](rig::Rig& r) { return r.emergency_stopped(); }));
  auto while_stopped = client.Post("/api/command", R"({"group": "arm", "joint": "arm_joint_2", "position": 0.3})", "application/json");
  EXPECT_EQ(while_stopped->status, 409);
  EXPECT_NE(while_stopped->body.find("emergency_stop"), std::string::npos) << while_stopped->body;
  EXPECT_EQ(client.Post("/api/resume", "", "application/json")->status, 200);
  EXPECT_FALSE(viewer.read([](rig::Rig& r) { return r.emergency_stopped(); }));
  EXPECT_EQ(client.Post("/api/command", R"({"group": "arm", "joint": "arm_joint_2", "position": 0.3})", "application/json")->status, 200);
}

TEST(ViewerServer, RefusesAPortInUseAndMissingFilesNamingThem) {
  LiveFeed feed;
  Refusing control;
  ServerOptions options;
  options.port = 0;
  ViewerServer first(ViewerScene{}, feed, control, options);
  options.port = first.port();
  try {
    ViewerServer second(ViewerScene{}, feed, control, options);
    FAIL() << "a second viewer listens on port " << options.port;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(options.port)), std::string::npos) << e.what();
  }
  eyehand::testing::TempDir empty("viewer_files");
  ServerOptions no_three;
  no_three.port = 0;
  no_three.three_dir = empty.path();
  try {
    ViewerServer server(ViewerScene{}, feed, control, no_three);
    FAIL() << "served without three.js";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("libjs-three"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(empty.path().string()), std::string::npos) << e.what();
  }
  ServerOptions no_page;
  no_page.port = 0;
  no_page.page_dir = empty.path();
  EXPECT_THROW(ViewerServer(ViewerScene{}, feed, control, no_page), std::runtime_error);
  ServerOptions bad_port;
  bad_port.port = 70000;
  EXPECT_THROW(ViewerServer(ViewerScene{}, feed, control, bad_port), std::invalid_argument);
}

TEST(ViewerServer, StopEndsEveryOpenStream) {
  LiveViewer viewer([] { return testing::viewer_rig(); });
  std::atomic<int> receiving{0};
  auto follow = [&](const char* path) {
    return std::thread([&, path] {
      httplib::Client client("127.0.0.1", viewer.server.port());
      client.set_read_timeout(30, 0);
      bool counted = false;
      client.Get(path, [&](const char*, std::size_t) {
        if (!counted) counted = true, ++receiving;
        return true;  // would follow the stream for ever
      });
    });
  };
  std::thread state = follow("/api/state"), left = follow("/stream/left.mjpg"), scene = follow("/stream/scene.mjpg");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (receiving < 3 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(receiving, 3);
  EXPECT_EQ(viewer.server.open_streams(), 3);
  const auto stopping = std::chrono::steady_clock::now();
  viewer.server.stop();
  state.join(), left.join(), scene.join();  // each client saw its connection end
  EXPECT_LT(std::chrono::steady_clock::now() - stopping, std::chrono::seconds(5));
  EXPECT_EQ(viewer.server.open_streams(), 0);
  httplib::Client late("127.0.0.1", viewer.server.port());
  EXPECT_FALSE(late.Get("/api/scene"));
}

TEST(RigDriver, ARigThatCannotBeOpenedIsReportedByTheConstructor) {
  LiveFeed feed;
  try {
    RigDriver driver([] { return rig::open_rig("/nonexistent/viewer.yaml"); }, feed);
    FAIL() << "a driver without a rig";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/viewer.yaml"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RigDriver([] { return std::unique_ptr<rig::Rig>(); }, feed), std::invalid_argument);
  EXPECT_TRUE(feed.state().empty());
}

TEST(ViewerPlayback, SeeksARecordingShowingItsStatesAndTakesNoCommands) {
  eyehand::testing::TempDir dir("viewer_playback");
  const auto recording = dir.path() / "recording";
  {
    auto rig = testing::viewer_rig("record: \"" + recording.string() + "\"\n");
    rig->activate();
    std::vector<double> q = rig->arm().last_command();
    q[1] += 0.3;
    ASSERT_TRUE(rig->arm().write(rig::JointCommand::position(q)));
    rig::Observation obs;
    for (int i = 0; i < 8; ++i) {
      ASSERT_TRUE(rig->step());
      ASSERT_TRUE(rig->observe(obs));
    }
    rig->deactivate();
  }
  const rig::RecordingReader reader(recording);
  ASSERT_EQ(reader.last_tick(), 8u);
  LiveFeed feed;
  DriverOptions options;
  options.recording_last_tick = reader.last_tick();
  options.play_on_start = false;
  RigDriver driver([&] { return rig::open_rig(recording.string()); }, feed, options);
  EXPECT_EQ(driver.scene().mode, ViewerMode::kPlayback);
  for (std::uint64_t tick : {5u, 2u, 8u}) {  // forward, back, to the end
    ASSERT_TRUE(driver.seek(tick));
    const json state = json::parse(feed.state());
    EXPECT_EQ(state["tick"], tick);
    EXPECT_EQ(state["playback"]["last_tick"], 8);
    EXPECT_EQ(state["playback"]["playing"], false);
    const auto& samples = reader.group("arm");
    const auto at = std::find_if(samples.begin(), samples.end(), [&](const auto& s) { return s.tick == tick; });
    ASSERT_NE(at, samples.end());
    EXPECT_EQ(state["groups"][0]["position"].get<std::vector<double>>(), at->state.position) << "tick " << tick;
    EXPECT_FALSE(state["groups"][0].contains("command")) << "the replaying rig's commands are not the recording's";
  }
  const Status past = driver.seek(9);
  EXPECT_EQ(past.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(past.message().find("tick 9"), std::string::npos) << past;
  EXPECT_EQ(driver.command_joint("arm", "arm_joint_2", 0.1).code(), StatusCode::kUnsupported);
  // Play at the end starts from the beginning.
  ASSERT_TRUE(driver.play(true));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (driver.ticks() < 3 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const json playing = json::parse(feed.state());
  EXPECT_GE(playing["tick"].get<int>(), 1);
  EXPECT_LT(playing["tick"].get<int>(), 8);
  driver.stop();
}

TEST(WatchObserver, PublishesWhatEachHandEyeTickMeasuredAndCarriesOutAStop) {
  auto rig = testing::viewer_rig();
  rig->activate();
  protocols::HandEyeLoop loop(*rig, protocols::HandEyeConfig{});
  LiveFeed feed;
  WatchObserver observer(*rig, feed, "train");
  EXPECT_EQ(observer.scene().mode, ViewerMode::kWatch);
  loop.set_observer(&observer);
  loop.follow(vision::Led::kRed);
  const protocols::TickView view = loop.tick();
  ASSERT_TRUE(view.red.left.seen) << "the hand LED should be in the left eye";
  const json state = json::parse(feed.state());
  EXPECT_EQ(state["activity"], "train");
  EXPECT_EQ(state["tick"], loop.observation().tick);
  EXPECT_EQ(state["marks"]["left"]["red"], json::array({view.red.left.pixel.x(), view.red.left.pixel.y()}));
  EXPECT_EQ(observer.command_joint("arm", "arm_joint_2", 0.1).code(), StatusCode::kUnsupported);
  ASSERT_TRUE(observer.emergency_stop("watching"));
  EXPECT_FALSE(rig->emergency_stopped());  // not from the viewer's thread: at the end of the next tick
  (void)loop.tick();
  EXPECT_TRUE(rig->emergency_stopped());
}

TEST(WatchObserver, AWatchedRunIsTheRunItWouldHaveBeen) {
  // The same ticks on two fresh rigs of one seed, one watched: every measurement is the
  // same to the bit, so watching a training run cannot change what it learns.
  auto run = [](bool watched) {
    auto rig = testing::viewer_rig();
    rig->activate();
    protocols::HandEyeLoop loop(*rig, protocols::HandEyeConfig{});
    LiveFeed feed;
    WatchObserver observer(*rig, feed, "train");
    if (watched) loop.set_observer(&observer);
    loop.follow(vision::Led::kRed);
    std::vector<double> seen;
    for (int tick = 0; tick < 6; ++tick) {
      loop.command_arm(Eigen::Vector2d(-0.05 + 0.02 * tick, 1.2 - 0.03 * tick));
      const protocols::TickView v = loop.tick();
      seen.insert(seen.end(), {v.arm.x(), v.arm.y(), v.head.x(), v.head.y(), v.red.left.pixel.x(), v.red.left.pixel.y(),
                               v.red.right.pixel.x(), v.red.right.pixel.y(), v.fixation.d_pan_rad, v.fixation.d_tilt_rad});
    }
    EXPECT_EQ(feed.state().empty(), !watched);
    return seen;
  };
  const std::vector<double> plain = run(false), watched = run(true);
  ASSERT_EQ(plain.size(), watched.size());
  for (std::size_t i = 0; i < plain.size(); ++i) {
    EXPECT_TRUE(plain[i] == watched[i] || (std::isnan(plain[i]) && std::isnan(watched[i]))) << "value " << i;
  }
}

}  // namespace
}  // namespace eyehand::serve
