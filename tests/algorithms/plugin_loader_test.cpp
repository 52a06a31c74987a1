// Plug-ins loaded in the process (algorithms/plugin_loader.hpp): a good one's algorithm runs as
// the rule it forwards to, is recorded with its digest, and loads once; every broken one is
// refused with one line naming it, registers nothing, and never takes the process down.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/test_support.hpp"
#include "swarmbuild/algorithms/plugin.hpp"
#include "swarmbuild/algorithms/plugin_loader.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/output/digest.hpp"

namespace {

namespace fs = std::filesystem;
using namespace swarmbuild;

std::string good(const std::string& name) { return std::string(SWARMBUILD_TEST_PLUGIN_DIR) + "/good/" + name + ".so"; }
std::string broken(const std::string& name) {
  return std::string(SWARMBUILD_TEST_PLUGIN_DIR) + "/broken/broken_" + name + ".so";
}

/// The record of the plug-in at `path`, and how many records name it.
int records_of(const std::string& path, algorithms::LoadedPlugin& out) {
  int n = 0;
  for (const algorithms::LoadedPlugin& p : algorithms::loaded_plugins())
    if (p.path == path) {
      out = p;
      ++n;
    }
  return n;
}

TEST(PluginLoader, APluginsAlgorithmBuildsAsTheRuleItForwardsTo) {
  ASSERT_EQ(algorithms::load_plugin(good("plugin_inert")), "");
  ASSERT_EQ(algorithms::load_plugin(good("plugin_communicative")), "");
  for (const auto& [builtin, plugin] :
       {std::pair{"inert", "plugin-inert"}, std::pair{"communicative", "plugin-communicative"}}) {
    ASSERT_NE(algorithms::find_algorithm(plugin), nullptr) << plugin;
    world::Params p;
    p.robots = 12;
    p.seed = 4;
    p.algorithm = builtin;
    const swarmbuild::testing::CheckedRun a = swarmbuild::testing::run_checked(sim::square_scenario(13, p), 1);
    p.algorithm = plugin;
    const swarmbuild::testing::CheckedRun b = swarmbuild::testing::run_checked(sim::square_scenario(13, p), 1);
    EXPECT_TRUE(a.summary.completed) << builtin;
    EXPECT_TRUE(b.violations.empty()) << plugin << ": " << b.violations.front();
    EXPECT_EQ(a.summary.steps, b.summary.steps) << plugin;
    EXPECT_EQ(a.world.block_cells(), b.world.block_cells()) << plugin;
  }
}

TEST(PluginLoader, APluginIsRecordedWithItsPathAndDigestAndLoadsOnce) {
  const std::string path = fs::absolute(good("plugin_inert")).lexically_normal().string();
  ASSERT_EQ(algorithms::load_plugin(path), "");
  // again, by another name of the same file: nothing more is loaded or registered
  swarmbuild::testing::TempDir scratch;
  const fs::path link = scratch.path() / "again.so";
  fs::create_symlink(path, link);
  EXPECT_EQ(algorithms::load_plugin(link.string()), "");
  EXPECT_EQ(algorithms::load_plugin(path), "");
  algorithms::LoadedPlugin record;
  ASSERT_EQ(records_of(path, record), 1);
  EXPECT_EQ(record.sha256, output::file_sha256(path));
  EXPECT_EQ(record.sha256.size(), 64U);
  EXPECT_EQ(record.algorithms, std::vector<std::string>{"plugin-inert"});
  algorithms::LoadedPlugin found;
  ASSERT_TRUE(algorithms::find_loaded_plugin(link.string(), found));
  EXPECT_EQ(found.path, path);
}

TEST(PluginLoader, EveryBrokenPluginIsRefusedWithOneLineNamingItAndRegistersNothing) {
  swarmbuild::testing::TempDir scratch;
  const fs::path text = scratch.path() / "notes.so";
  std::ofstream(text) << "not a library\n";
  const fs::path empty = scratch.path() / "empty.so";
  std::ofstream{empty};
  const struct {
    std::string file;
    std::string says;
  } cases[] = {
      {(scratch.path() / "missing.so").string(), "no such file"},
      {text.string(), "is not a shared library (not an ELF file)"},
      {empty.string(), "is not a shared library (not an ELF file)"},
      {scratch.path().string(), "is a folder, not a shared library"},
      // an ELF file, but a program, not a library
      {SWARMBUILD_BINARY, "is not a shared library this program can load"},
      {broken("wrong_abi"), "was built against plug-in ABI " + std::to_string(SWARMBUILD_PLUGIN_ABI + 1) +
                                ", this swarmbuild takes ABI " + std::to_string(SWARMBUILD_PLUGIN_ABI)},
      {broken("no_entry"), "has no entry point swarmbuild_plugin_entry"},
      {broken("clash"), "registers 'inert', which is already registered"},
      {broken("throws"), "threw while registering its algorithms: the test plug-in refuses to register"},
      {broken("aborts"), "died while loading (signal 6, SIGABRT)"},
      {broken("empty"), "registers no algorithm"},
  };
  const std::size_t algorithms_before = algorithms::all_algorithms().size();
  const std::size_t plugins_before = algorithms::loaded_plugins().size();
  for (const auto& c : cases) {
    const std::string problem = algorithms::load_plugin(c.file);
    const std::string named = fs::absolute(c.file).lexically_normal().string();
    EXPECT_EQ(problem.rfind(named + ": ", 0), 0U) << problem;
    EXPECT_NE(problem.find(c.says), std::string::npos) << "wanted '" << c.says << "' in: " << problem;
    EXPECT_EQ(problem.find('\n'), std::string::npos) << problem;
    // refused again, the same way: nothing of it was kept
    EXPECT_EQ(algorithms::load_plugin(c.file), problem);
  }
  EXPECT_EQ(algorithms::all_algorithms().size(), algorithms_before);
  EXPECT_EQ(algorithms::loaded_plugins().size(), plugins_before);
  EXPECT_EQ(&algorithms::algorithm_named("inert"), algorithms::all_algorithms()[1]) << "the built-in inert stays";
}

TEST(PluginLoader, APluginPathListsTheSharedLibrariesOfEachFolderInSortedOrder) {
  const std::string dir = SWARMBUILD_TEST_PLUGIN_DIR;
  std::vector<std::string> files;
  ASSERT_EQ(algorithms::plugin_path_files(dir + "/good::" + dir + "/good", files), "");
  const std::vector<std::string> one{dir + "/good/plugin_communicative.so", dir + "/good/plugin_inert.so"};
  std::vector<std::string> twice = one;
  twice.insert(twice.end(), one.begin(), one.end());
  EXPECT_EQ(files, twice);
  EXPECT_EQ(algorithms::plugin_path_files("", files), "");
  EXPECT_TRUE(files.empty());
  const std::string problem = algorithms::plugin_path_files(dir + "/good:" + dir + "/nowhere", files);
  EXPECT_EQ(problem, dir + "/nowhere: no such folder");
}

}  // namespace
