// The render options of `swarmbuild run` and the `replay` command, through the real binary:
// snapshots every K steps and at the end, a panel, a replay page, a trace that replays to the
// same pictures, video through ffmpeg, and bad input refused with one "error:" line, exit 2
// and no file left behind.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "swarmbuild/render/outputs.hpp"
#include "swarmbuild/render/trace.hpp"
#include "swarmbuild/render/video.hpp"

#include "support/test_support.hpp"

namespace swarmbuild {
namespace {

namespace fs = std::filesystem;

using Result = testing::CommandResult;

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("swarmbuild-render-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  /// Runs the binary with `args` (shell words), optionally with another PATH.
  Result cli(const std::string& args, const std::string& path_env = "") {
    std::string cmd = path_env.empty() ? "" : "env PATH='" + path_env + "' ";
    cmd += std::string("'") + SWARMBUILD_BINARY + "' " + args;
    return testing::run_shell(cmd, dir_);
  }
  [[nodiscard]] std::string at(const std::string& name) const { return (dir_ / name).string(); }
  /// Every file left in the test folder.
  [[nodiscard]] std::vector<std::string> files() const {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir_))
      out.push_back(e.path().lexically_relative(dir_).string());
    std::sort(out.begin(), out.end());
    return out;
  }
  fs::path dir_;
};

TEST_F(RenderCli, SnapshotsComeEveryKStepsAndAtTheEndAsPngAndSvg) {
  const Result r = cli("run --square 9 --robots 12 --seed 3 --quiet --json " + at("s.json") + " --snapshots " +
                       at("snaps") + " --every 25 --svg");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = nlohmann::json::parse(testing::read_file(at("s.json")));
  const std::int64_t steps = summary["steps"];
  std::vector<std::string> want;
  for (const std::int64_t s : render::snapshot_steps(steps, 25))
    for (const char* ext : {"png", "svg"}) want.push_back("snaps/" + render::snapshot_name(s, steps, ext));
  std::vector<std::string> got;
  for (const auto& f : files())
    if (f.rfind("snaps/", 0) == 0) got.push_back(f);
  std::sort(want.begin(), want.end());
  EXPECT_EQ(got, want);
  EXPECT_EQ(want.front(), "snaps/step-000000.png");
  EXPECT_EQ(want[2], "snaps/step-000025.png");
  // every PNG is a PNG
  for (const auto& f : want) {
    if (f.ends_with(".png")) {
      EXPECT_EQ(testing::read_file(at(f)).substr(1, 3), "PNG") << f;
    }
  }
}

TEST_F(RenderCli, TraceReplaysToTheSamePanelAndThePageEmbedsTheTrace) {
  const Result r = cli("run --square 11 --robots 20 --seed 4 --quiet --json " + at("s.json") + " --panel " +
                       at("run.png") + " --trace " + at("t.swbtrace") + " --html " + at("run.html") + " --side-states");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "") << "--quiet prints nothing";
  const std::string trace = testing::read_file(at("t.swbtrace"));
  const render::Trace t = render::decode_trace(trace);
  const auto summary = nlohmann::json::parse(testing::read_file(at("s.json")));
  EXPECT_EQ(t.last_step(), summary["steps"]);
  EXPECT_EQ(static_cast<std::int64_t>(t.blocks.size()), summary["structure_blocks"]);
  EXPECT_EQ(t.info["summary"]["structure_blocks"], summary["structure_blocks"]);
  EXPECT_EQ(t.info["name"], "square 11");
  // the page is self-contained: the trace inside, no address to fetch anything from
  const std::string html = testing::read_file(at("run.html"));
  EXPECT_NE(html.find("<script id=\"swarmbuild-trace\""), std::string::npos);
  EXPECT_EQ(html.find("__SWARMBUILD_TRACE__"), std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_NE(html.find("{\"side_states\":true}"), std::string::npos);
  // replaying the trace draws the very same panel
  const Result again =
      cli("replay " + at("t.swbtrace") + " --panel " + at("replay.png") + " --side-states --html " + at("replay.html"));
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find("replayed square 11"), std::string::npos) << again.out;
  EXPECT_EQ(testing::read_file(at("run.png")), testing::read_file(at("replay.png")));
  EXPECT_EQ(testing::read_file(at("run.html")), testing::read_file(at("replay.html")));
}

TEST_F(RenderCli, VideoIsEncodedByFfmpegFromPipedFrames) {
  ASSERT_FALSE(render::find_program("ffmpeg").empty())
      << "ffmpeg is not installed: scripts/install-deps.sh installs it (scripts/apt-packages.txt)";
  const Result r = cli("run --square 7 --robots 8 --seed 2 --quiet --json " + at("s.json") + " --video " +
                       at("run.mp4") + " --video-fps 10");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::int64_t steps = nlohmann::json::parse(testing::read_file(at("s.json")))["steps"];
  const std::string mp4 = testing::read_file(at("run.mp4"));
  ASSERT_GT(mp4.size(), 1000U);
  EXPECT_EQ(mp4.substr(4, 4), "ftyp");
  // one frame per step (short run), the start, and the end held a second
  ASSERT_FALSE(render::find_program("ffprobe").empty());
  const std::string cmd =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,width,height "
      "-of csv=p=0 '" +
      at("run.mp4") + "' > '" + at("probe.txt") + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string probed = testing::read_file(at("probe.txt"));
  int w = 0, h = 0;
  long long n = 0;
  ASSERT_EQ(std::sscanf(probed.c_str(), "%d,%d,%lld", &w, &h, &n), 3) << probed;
  EXPECT_EQ(n, steps + 1 + 10) << probed;
  EXPECT_EQ(w % 2, 0);
  EXPECT_GT(w, 100);
  // no hidden temporary left beside it
  for (const auto& f : files()) EXPECT_EQ(f.find(".tmp-"), std::string::npos) << f;
}

TEST_F(RenderCli, VideoWithoutFfmpegFailsBeforeRunningAndNamesTheProgram) {
  // a PATH with no ffmpeg on it
  fs::create_directories(dir_ / "empty-bin");
  const Result r =
      cli("run --square 7 --video " + at("v.mp4") + " --json " + at("s.json"), (dir_ / "empty-bin").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: --video needs ffmpeg, which is not installed\n");
  EXPECT_FALSE(fs::exists(at("v.mp4")));
  EXPECT_FALSE(fs::exists(at("s.json"))) << "the run must not start";
}

TEST_F(RenderCli, BadRenderOptionsGiveOneErrorLineNamingTheOptionAndExitTwo) {
  struct Case {
    std::string args;
    std::string starts;
  };
  const std::vector<Case> cases = {
      {"run --square 5 --every 3", "error: --every: needs --snapshots DIR or --panel FILE"},
      {"run --square 5 --svg", "error: --svg: needs --snapshots"},
      {"run --square 5 --panel-columns 2 --html " + at("x.html"), "error: --panel-columns: needs --panel FILE"},
      {"run --square 5 --cell-px 8 --html " + at("x.html"), "error: --cell-px: needs"},
      {"run --square 5 --video-fps 12", "error: --video-fps: needs --video FILE"},
      {"run --square 5 --side-states", "error: --side-states: needs"},
      {"run --square 5 --algorithm inert --side-states --panel " + at("p.png"),
       "error: --side-states: this algorithm's blocks keep no side states"},
      {"run --square 5 --panel " + at("p.jpg"), "error: --panel: "},
      {"run --square 5 --video " + at("v.avi"), "error: --video: "},
      {"run --square 5 --html " + at("no/such/folder/x.html"), "error: --html: "},
      {"run --square 5 --trace " + at("no/such/t.swbtrace"), "error: --trace: "},
      {"run --square 5 --snapshots " + at("no/such/dir"), "error: --snapshots: "},
      {"run --square 5 --html " + at("same") + " --trace " + at("same"), "error: --trace: "},
      {"run --square 5 --every 0 --snapshots " + at("d"), "error: --every"},
      {"run --square 5 --cell-px 999 --panel " + at("p.png"), "error: --cell-px"},
      {"replay " + at("missing.swbtrace") + " --html " + at("x.html"), "error: TRACE: "},
      {"replay " + at("missing.swbtrace"), "error: replay: give at least one of"},
  };
  for (const Case& c : cases) {
    const Result r = cli(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind(c.starts, 0), 0U) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << "\n" << r.err;
    EXPECT_TRUE(files().empty()) << c.args << " left " << files().front();
  }
}

TEST_F(RenderCli, ReplayRefusesACorruptTraceAndWritesNothing) {
  ASSERT_EQ(cli("run --square 5 --robots 3 --quiet --trace " + at("t.swbtrace")).status, 0);
  std::string bytes = testing::read_file(at("t.swbtrace"));
  bytes.resize(bytes.size() - 7);
  std::ofstream(at("cut.swbtrace"), std::ios::binary) << bytes;
  const Result r = cli("replay " + at("cut.swbtrace") + " --html " + at("x.html") + " --panel " + at("p.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("error: TRACE: " + at("cut.swbtrace") + ": not a valid swarmbuild trace", 0), 0U) << r.err;
  EXPECT_FALSE(fs::exists(at("x.html")));
  EXPECT_FALSE(fs::exists(at("p.png")));
}

TEST_F(RenderCli, ManySnapshotsAreThinnedOnThePanelWithANote) {
  const Result r = cli("run --square 9 --robots 5 --seed 1 --json " + at("s.json") + " --panel " + at("p.png") +
                       " --every 1 --panel-max 6 --cell-px 4");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("note: --panel: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("showing 6 evenly spaced"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(at("p.png")));
}

}  // namespace
}  // namespace swarmbuild
