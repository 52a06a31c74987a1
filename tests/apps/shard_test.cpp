// Sweeps split for job arrays (docs/cluster.md): `sweep --shard I/K` and `merge OUT SHARD_DIR...`
// give the bytes one process writes, and every bad shard or merge is one line and exit 2; a
// program without MPI refuses --mpi and mpirun and says how to get it.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cli.hpp"
#include "support/cli_fixture.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;

using Result = swarmbuild::testing::CommandResult;
using swarmbuild::testing::read_file;

constexpr const char* kGrid =
    "runs = 3\nseed = 5\n[target]\nsquare = 7\n[params]\nstall_steps = 2000\n[grid]\nalgorithm = [\"inert\", "
    "\"communicative\"]\nrobots = [1, 4]\n";

class Shards : public swarmbuild::testing::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    write("grid.toml", kGrid);
    ASSERT_EQ(run("sweep grid.toml --out whole --quiet").status, 0);
  }
  void shard(int i, int k, const std::string& extra = "") {
    const Result r = run("sweep grid.toml --quiet --shard " + std::to_string(i) + "/" + std::to_string(k) + " --out s" +
                         std::to_string(i) + "of" + std::to_string(k) + " " + extra);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  void expect_error(const std::string& args, const std::string& needle) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0U) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << ": " << r.err;
  }
};

TEST_F(Shards, ThreeShardsMergeToTheBytesOfOneProcess) {
  for (int i = 1; i <= 3; ++i) shard(i, 3);
  // every run is in exactly one shard, and the merge is the whole sweep byte for byte
  std::size_t rows = 0;
  for (int i = 1; i <= 3; ++i) {
    const std::string csv = read_file(dir_ / ("s" + std::to_string(i) + "of3") / "results.csv");
    rows += static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')) - 1;
  }
  EXPECT_EQ(rows, 12U);
  const Result r = run("merge merged s2of3 s3of3 s1of3");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_file(dir_ / "merged" / "results.csv"), read_file(dir_ / "whole" / "results.csv"));
  EXPECT_EQ(read_file(dir_ / "merged" / "sweep.json"), read_file(dir_ / "whole" / "sweep.json"));
  // a merged folder is not merged over without --force
  expect_error("merge merged s1of3 s2of3 s3of3", "already holds");
  EXPECT_EQ(run("merge merged s1of3 s2of3 s3of3 --force").status, 0);
}

TEST_F(Shards, AKilledShardResumesAndOnlyWithItsOwnSlice) {
  shard(2, 3);
  const fs::path csv = dir_ / "s2of3" / "results.csv";
  const std::string full = read_file(csv);
  // killed in the middle of its third row
  const std::size_t cut = full.find('\n', full.find('\n', full.find('\n') + 1) + 1) + 20;
  { std::ofstream(csv, std::ios::trunc) << full.substr(0, cut); }
  expect_error("sweep grid.toml --out s2of3 --shard 3/3 --resume --quiet", "holds shard 2/3, not shard 3/3");
  expect_error("sweep grid.toml --out s2of3 --resume --quiet", "holds shard 2/3, not the whole sweep");
  shard(2, 3, "--resume");
  EXPECT_EQ(read_file(csv), full);
}

TEST_F(Shards, BadShardsAreRefused) {
  for (const char* bad : {"0/3", "4/3", "1/0", "x", "1/", "/3", "1/3/2", "-1/3", "1.5/3", "1/1000000", ""})
    expect_error(std::string("sweep grid.toml --out o --shard '") + bad + "'", "--shard");
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

TEST_F(Shards, BadMergesNameTheShardAtFault) {
  for (int i = 1; i <= 3; ++i) shard(i, 3);
  expect_error("merge m s1of3 s3of3", "shard 2/3 is missing");
  expect_error("merge m s1of3 s2of3 s3of3 s1of3", "are both shard 1/3");
  expect_error("merge m s1of3 s2of3 nowhere", "nowhere: not a folder");
  expect_error("merge m s1of3 s2of3 whole", "whole holds a whole sweep, not a shard");
  // a shard of another config (another seed), and one cut another way
  write("other.toml", std::string(kGrid).replace(std::string(kGrid).find("seed = 5"), 8, "seed = 6"));
  ASSERT_EQ(run("sweep other.toml --quiet --shard 3/3 --out other3").status, 0);
  expect_error("merge m s1of3 s2of3 other3", "other3 is a shard of another sweep than s1of3");
  shard(2, 4);
  expect_error("merge m s1of3 s2of4 s3of3", "s2of4 is shard 2/4 but s1of3 is shard 1/3");
  // an unfinished shard, and an unreadable one
  const std::string csv = read_file(dir_ / "s3of3" / "results.csv");
  {
    std::ofstream(dir_ / "s3of3" / "results.csv", std::ios::trunc)
        << csv.substr(0, csv.rfind('\n', csv.size() - 2) + 1);
  }
  expect_error("merge m s1of3 s2of3 s3of3", "s3of3 (shard 3/3) is unfinished: 3 of its 4 runs recorded");
  fs::remove(dir_ / "s3of3" / "sweep.json");
  expect_error("merge m s1of3 s2of3 s3of3", "s3of3: cannot read sweep.json");
  EXPECT_FALSE(fs::exists(dir_ / "m" / "results.csv"));
}

/// Runs the CLI in this process, with no way to start MPI (as a program built without it).
int run_in_process(std::vector<std::string> args, std::string& err) {
  swarmbuild::app::Cli cli;
  std::vector<char*> argv;
  args.insert(args.begin(), "swarmbuild");
  for (std::string& a : args) argv.push_back(a.data());
  ::testing::internal::CaptureStderr();
  std::optional<int> status = cli.parse(static_cast<int>(argv.size()), argv.data());
  if (!status) status = cli.run();
  err = ::testing::internal::GetCapturedStderr();
  return *status;
}

TEST_F(Shards, WithoutMpiBuiltInMpiAndMpirunAreRefusedWithHowToGetIt) {
  const std::string config = (dir_ / "grid.toml").string();
  const std::string out = (dir_ / "o").string();
  std::string err;
  EXPECT_EQ(run_in_process({"sweep", config, "--out", out, "--mpi"}, err), 2);
  EXPECT_EQ(err.rfind("error: --mpi: this swarmbuild was built without MPI; install OpenMPI", 0), 0U) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(run_in_process({"reproduce", "--out", out, "--mpi"}, err), 2);
  EXPECT_NE(err.find("--mpi: this swarmbuild was built without MPI"), std::string::npos) << err;
  // started by mpirun: rank 0 says it once, the others end quietly with the same status
  ::setenv("OMPI_COMM_WORLD_SIZE", "2", 1);
  ::setenv("OMPI_COMM_WORLD_RANK", "0", 1);
  EXPECT_EQ(run_in_process({"sweep", config, "--out", out}, err), 2);
  EXPECT_EQ(err.rfind("error: sweep under mpirun: this swarmbuild was built without MPI", 0), 0U) << err;
  ::setenv("OMPI_COMM_WORLD_RANK", "1", 1);
  EXPECT_EQ(run_in_process({"sweep", config, "--out", out}, err), 2);
  EXPECT_EQ(err, "");
  // another command under mpirun would run once a rank over the same files
  ::setenv("OMPI_COMM_WORLD_RANK", "0", 1);
  EXPECT_EQ(run_in_process({"run", "--square", "5", "--quiet"}, err), 2);
  EXPECT_EQ(err,
            "error: run: only sweep and reproduce run under mpirun, over its ranks (docs/cluster.md); start it without "
            "mpirun\n");
  ::setenv("OMPI_COMM_WORLD_SIZE", "1", 1);
  EXPECT_EQ(run_in_process({"algorithms"}, err), 0) << "one rank is one process";
  ::unsetenv("OMPI_COMM_WORLD_SIZE");
  ::unsetenv("OMPI_COMM_WORLD_RANK");
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

}  // namespace
