#pragma once
// A test of the command line: a scratch folder of its own (named after the test), the binary
// run inside it, and files written into it.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/test_support.hpp"

namespace swarmbuild::testing {

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("swarmbuild-" + std::to_string(::getpid()) + "-" +
                                                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  /// Runs `swarmbuild ARGS` (a shell command line) in the scratch folder, within `timeout` seconds.
  CommandResult run(const std::string& args, int timeout = 60) {
    return run_shell("cd '" + dir_.string() + "' && timeout " + std::to_string(timeout) + " " +
                         std::string(SWARMBUILD_BINARY) + " " + args,
                     dir_);
  }
  /// Bad input: status 2 and one line on stderr that begins "error:" and mentions `needle`.
  static void expect_one_line_error(const CommandResult& r, const std::string& needle) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err.rfind("error:", 0), 0U) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << "wanted '" << needle << "' in: " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  }
  std::filesystem::path write(const std::string& name, const std::string& content) {
    const std::filesystem::path p = dir_ / name;
    std::ofstream(p) << content;
    return p;
  }
  std::filesystem::path dir_;
};

}  // namespace swarmbuild::testing
