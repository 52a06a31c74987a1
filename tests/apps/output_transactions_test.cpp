// The outputs of a command are written all together or not at all, and never at the cost of a
// file the command did not write (docs/decisions/0007-output-transactions.md).

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include "support/cli_fixture.hpp"

namespace swarmbuild::testing {
namespace {

namespace fs = std::filesystem;

using OutputTransactionTest = CliTest;

/// The hidden temporaries of output/files.cpp left in `dir` (and its sub-folders).
int temporaries_in(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().rfind(".swarmbuild-", 0) == 0) ++n;
  return n;
}

TEST_F(OutputTransactionTest, ALaterOutputThatFailsLeavesTheEarlierFilesAsTheyWere) {
  write("out.json", "the user's old summary\n");
  write("final.txt", "the user's old grid\n");
  fs::create_symlink("/dev/full", dir_ / "series.csv");
  const CommandResult r = run("run --square 5 --robots 3 --json out.json --final final.txt --series series.csv");
  expect_one_line_error(r, "series.csv: cannot write: No space left on device");
  EXPECT_EQ(read_file(dir_ / "out.json"), "the user's old summary\n");
  EXPECT_EQ(read_file(dir_ / "final.txt"), "the user's old grid\n");
  EXPECT_EQ(temporaries_in(dir_), 0);
}

TEST_F(OutputTransactionTest, AFailedRunCreatesNoneOfItsNewFiles) {
  fs::create_symlink("/dev/full", dir_ / "series.csv");
  const CommandResult r = run("run --square 5 --robots 3 --json out.json --trace t.sbt --series series.csv");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out.json"));
  EXPECT_FALSE(fs::exists(dir_ / "t.sbt"));
  EXPECT_EQ(temporaries_in(dir_), 0);
}

TEST_F(OutputTransactionTest, AFailedRunLeavesNoSnapshotFolderItMade) {
  fs::create_symlink("/dev/full", dir_ / "series.csv");
  const CommandResult r = run("run --square 5 --robots 3 --snapshots snaps --series series.csv");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "snaps"));
  // a folder that was there before stays, with what it held
  fs::create_directories(dir_ / "keep");
  write("keep/mine.txt", "mine\n");
  EXPECT_EQ(run("run --square 5 --robots 3 --snapshots keep --series series.csv").status, 2);
  EXPECT_EQ(read_file(dir_ / "keep" / "mine.txt"), "mine\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "keep"), fs::directory_iterator()), 1);
}

TEST_F(OutputTransactionTest, ARewrittenFileKeepsItsOwnerGroupAndMode) {
  if (::geteuid() != 0) GTEST_SKIP() << "only root can give a file to another user";
  const fs::path json = write("out.json", "old\n");
  ASSERT_EQ(::chown(json.c_str(), 65534, 65534), 0);
  ASSERT_EQ(::chmod(json.c_str(), 0640), 0);
  const CommandResult r = run("run --square 4 --robots 2 --quiet --json out.json");
  ASSERT_EQ(r.status, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(::stat(json.c_str(), &st), 0);
  EXPECT_EQ(st.st_uid, 65534U);
  EXPECT_EQ(st.st_gid, 65534U);
  EXPECT_EQ(st.st_mode & 07777, 0640U);
  EXPECT_NE(read_file(json), "old\n");
}

/// Starts `swarmbuild ARGS...` in `dir` with the test hook that pauses before the commit (its
/// stderr into err.txt), sends `signo` once the outputs are staged, and returns the wait status.
int signal_while_staged(const fs::path& dir, const std::vector<std::string>& args, int signo) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    // the signal's default action, whatever the test runner ignores
    ::signal(signo, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    const int err = ::open("err.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(err, STDERR_FILENO);
    ::setenv("SWARMBUILD_TEST_PAUSE_BEFORE_COMMIT", "30", 1);
    std::vector<std::string> all = {SWARMBUILD_BINARY};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  for (int i = 0; i < 400 && read_file(dir / "err.txt").find("staged") == std::string::npos; ++i) ::usleep(50'000);
  ::kill(pid, signo);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

TEST_F(OutputTransactionTest, ASignalBeforeTheCommitRemovesTheTemporariesAndKeepsTheOldOutputs) {
  for (const int signo : {SIGTERM, SIGINT, SIGHUP}) {
    write("out.json", "old summary\n");
    write("final.txt", "old grid\n");
    const int status = signal_while_staged(
        dir_,
        {"run", "--square", "5", "--robots", "3", "--json", "out.json", "--final", "final.txt", "--trace", "t.sbt"},
        signo);
    // killed by the signal, as without the cleanup (a shell reports 128 + signo)
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signo) << signo << ": status " << status;
    EXPECT_NE(read_file(dir_ / "err.txt").find("staged"), std::string::npos) << read_file(dir_ / "err.txt");
    EXPECT_EQ(read_file(dir_ / "out.json"), "old summary\n") << signo;
    EXPECT_EQ(read_file(dir_ / "final.txt"), "old grid\n") << signo;
    EXPECT_FALSE(fs::exists(dir_ / "t.sbt")) << signo;
    EXPECT_EQ(temporaries_in(dir_), 0) << signo;
  }
}

TEST_F(OutputTransactionTest, ASignalDuringTheCommitWaitsForTheWholeGroup) {
  // a long run signalled at random moments: every time, all the outputs are old or all are new
  for (int delay_ms : {5, 20, 40, 80}) {
    write("out.json", "old\n");
    write("final.txt", "old\n");
    const CommandResult r =
        run_shell("cd '" + dir_.string() + "' && set -m; " + std::string(SWARMBUILD_BINARY) +
                      " run --square 40 --robots 8 --json out.json --final final.txt --series s.csv & pid=$!; sleep " +
                      std::to_string(delay_ms / 1000.0) + "; kill -TERM $pid; wait $pid; echo status=$?",
                  dir_);
    const bool json_new = read_file(dir_ / "out.json") != "old\n";
    const bool final_new = read_file(dir_ / "final.txt") != "old\n";
    EXPECT_EQ(json_new, final_new) << delay_ms << " ms: " << r.out;
    EXPECT_EQ(json_new, fs::exists(dir_ / "s.csv")) << delay_ms << " ms";
    EXPECT_EQ(temporaries_in(dir_), 0) << delay_ms << " ms";
    std::error_code ec;
    fs::remove(dir_ / "s.csv", ec);
  }
}

/// Runs `swarmbuild ARGS` with redirections of its own (which the capture does not override).
CommandResult run_redirected(const fs::path& dir, const std::string& args) {
  return run_shell("cd '" + dir.string() + "' && { timeout 60 " + std::string(SWARMBUILD_BINARY) + " " + args + "; }",
                   dir);
}

TEST_F(OutputTransactionTest, AnOutputToTheProcesssOwnStdoutIsAppendedNotReplaced) {
  write("log.txt", "the log so far\n");
  const CommandResult r = run_redirected(dir_, "run --square 4 --robots 2 --quiet --json /dev/stdout >> log.txt");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string log = read_file(dir_ / "log.txt");
  EXPECT_EQ(log.rfind("the log so far\n{", 0), 0U) << log;
  EXPECT_NE(log.find("\"completed\": true"), std::string::npos) << log;
  // and through /proc/self/fd, onto standard error's file
  const CommandResult e = run_redirected(dir_, "run --square 4 --robots 2 --quiet --final /proc/self/fd/2 2>> log.txt");
  ASSERT_EQ(e.status, 0) << e.err;
  EXPECT_EQ(read_file(dir_ / "log.txt").rfind(log, 0), 0U);
  EXPECT_GT(read_file(dir_ / "log.txt").size(), log.size());
  EXPECT_EQ(temporaries_in(dir_), 0);
}

TEST_F(OutputTransactionTest, TwoOutputsToStandardOutputAreRefused) {
  expect_one_line_error(run("run --square 4 --series - --json -"), "--series: - is also where --json writes");
  expect_one_line_error(run("run --square 4 --final - --json /dev/stdout"), "--final: - is also where --json writes");
}

TEST_F(OutputTransactionTest, HelpIntoAFullDiskFails) {
  const CommandResult r = run_redirected(dir_, "run --help > /dev/full");
  expect_one_line_error(r, "standard output: cannot write");
}

TEST_F(OutputTransactionTest, ADemoWhoseReportCannotBePrintedWritesNoFiles) {
  const CommandResult r = run_redirected(dir_, "demo --out D > /dev/full");
  expect_one_line_error(r, "standard output: cannot write");
  EXPECT_FALSE(fs::exists(dir_ / "D" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir_ / "D" / "final.txt"));
  EXPECT_FALSE(fs::exists(dir_ / "D"));
}

TEST_F(OutputTransactionTest, AVideoIntoAFifoOrADeviceIsRefusedBeforeTheRun) {
  ASSERT_EQ(::mkfifo((dir_ / "pipe.mp4").c_str(), 0600), 0);
  fs::create_symlink("/dev/full", dir_ / "full.mp4");
  for (const char* file : {"pipe.mp4", "full.mp4"}) {
    const CommandResult r = run(std::string("run --square 4 --video ") + file);
    if (r.err.find("needs ffmpeg") != std::string::npos) GTEST_SKIP() << "ffmpeg is not installed";
    expect_one_line_error(r, "not a regular file");
  }
}

const char* const kSweep = "runs = 2\nseries = true\n[target]\nsquare = 4\n[grid]\nrobots = [1, 2]\n";
const char* const kSmallSweep = "runs = 1\n[target]\nsquare = 4\n[grid]\nrobots = [1]\n";

TEST_F(OutputTransactionTest, ASweepThatCannotWriteItsResultsWritesNoManifest) {
  write("s.toml", kSmallSweep);
  fs::create_directories(dir_ / "S");
  fs::create_symlink("/dev/full", dir_ / "S" / "results.csv");
  const CommandResult r = run("sweep s.toml --out S --quiet --force");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "S" / "sweep.json"));
  EXPECT_EQ(temporaries_in(dir_), 0);
}

TEST_F(OutputTransactionTest, AForcedSweepRemovesTheSeriesFilesOfTheSweepItReplaces) {
  write("a.toml", kSweep);
  write("b.toml", kSmallSweep);
  ASSERT_EQ(run("sweep a.toml --out S --quiet").status, 0);
  ASSERT_TRUE(fs::exists(dir_ / "S" / "series-1-1.csv"));
  write("S/notes.txt", "mine\n");
  const CommandResult r = run("sweep b.toml --out S --quiet --force");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"series-0-0.csv", "series-0-1.csv", "series-1-0.csv", "series-1-1.csv"})
    EXPECT_FALSE(fs::exists(dir_ / "S" / f)) << f;
  EXPECT_TRUE(fs::exists(dir_ / "S" / "results.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "S" / "sweep.json"));
  EXPECT_EQ(read_file(dir_ / "S" / "notes.txt"), "mine\n");
}

TEST_F(OutputTransactionTest, AMergeIntoAFullDiskWritesNeitherFile) {
  write("s.toml", kSmallSweep);
  ASSERT_EQ(run("sweep s.toml --out A --shard 1/1 --quiet").status, 0);
  fs::create_directories(dir_ / "M");
  fs::create_symlink("/dev/full", dir_ / "M" / "sweep.json");
  const CommandResult r = run("merge M A");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "M" / "results.csv"));
  EXPECT_EQ(temporaries_in(dir_), 0);
}

TEST_F(OutputTransactionTest, ARefusedMergeLeavesNoFolder) {
  const CommandResult r = run("merge OUT/deeper missing-shard");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "OUT"));
}

TEST_F(OutputTransactionTest, FaultsAndReproduceRefuseAFolderThatHoldsResults) {
  fs::create_directories(dir_ / "R");
  write("R/manifest.json", "{\"program\": \"swarmbuild\"}\n");
  expect_one_line_error(run("faults --out R --runs 1 --no-plots --quiet"),
                        "--out: R already holds the results of faults (manifest.json); --resume");
  expect_one_line_error(run("reproduce --out R --runs 1 --no-plots --quiet"),
                        "--out: R already holds the results of reproduce (manifest.json); --resume");
  EXPECT_EQ(read_file(dir_ / "R" / "manifest.json"), "{\"program\": \"swarmbuild\"}\n");
}

TEST_F(OutputTransactionTest, SweepAndFaultsRecordTheCommitTheyWereBuiltFrom) {
  write("s.toml", kSmallSweep);
  ASSERT_EQ(run("sweep s.toml --out S --quiet").status, 0);
  const CommandResult j = run("run --square 4 --robots 2 --json -");
  const std::size_t at = j.out.find("\"git_commit\": ");
  ASSERT_NE(at, std::string::npos) << j.out;
  const std::string commit = j.out.substr(at + 14, j.out.find('\n', at) - at - 14);
  const std::string value = commit.substr(0, commit.find_last_not_of(',') + 1);
  EXPECT_NE(read_file(dir_ / "S" / "sweep.json").find("\"git_commit\": " + value), std::string::npos) << value;
  ASSERT_EQ(run("faults --out F --runs 1 --no-plots --quiet").status, 0);
  EXPECT_NE(read_file(dir_ / "F" / "manifest.json").find("\"git_commit\":"), std::string::npos);
}

}  // namespace
}  // namespace swarmbuild::testing
