#pragma once
/// \file
/// Writing a plug-in: a shared library of one's own algorithms that every swarmbuild tool loads
/// (`swarmbuild --plugin FILE.so`, `plugins = [...]` in a config, SWARMBUILD_PLUGIN_PATH,
/// `swarmbuild.load_plugin(path)` in Python; docs/plugins.md). A plug-in defines its entry point
/// once, with SWARMBUILD_PLUGIN, and registers its algorithms there:
///
///     #include "swarmbuild/algorithms/plugin.hpp"
///
///     SWARMBUILD_PLUGIN(registrar) {
///       registrar.add(std::make_shared<MyRule>());
///     }
///
/// The entry point is one C symbol, `swarmbuild_plugin_entry`, of type PluginEntry: its first
/// member is the ABI version the plug-in was compiled against, which the host reads before it
/// calls anything of the plug-in, and refuses unless it is its own SWARMBUILD_PLUGIN_ABI.
/// The plug-in links nothing of swarmbuild: its calls into the core (World's methods, the
/// engine, the registry) are resolved against the program that loads it.

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "swarmbuild/algorithms/algorithm.hpp"

/// The version of the binary interface between swarmbuild and its plug-ins. It changes whenever
/// a plug-in compiled against the old headers could misbehave with the new program: a change to
/// the layout or the virtual functions of a type a plug-in sees (Algorithm, RobotTurn, World,
/// Robot, Scenario, Params, PluginRegistrar, PluginEntry past its first member) or to the
/// meaning of a core function it calls. A plug-in of another version is refused, never run:
/// rebuild it against the swarmbuild that is to load it.
#define SWARMBUILD_PLUGIN_ABI 1

/// The name of the one symbol a plug-in exports (what SWARMBUILD_PLUGIN defines).
#define SWARMBUILD_PLUGIN_ENTRY_SYMBOL "swarmbuild_plugin_entry"

namespace swarmbuild::algorithms {

/// What a plug-in's registration function is handed: the algorithms it adds are registered
/// once it returns, all together, and only if every name is free (none clashes with a
/// registered algorithm or another of its own) and it added at least one.
class PluginRegistrar {
 public:
  /// Adds `algorithm`, to be registered under its name(). Precondition: not null.
  void add(std::shared_ptr<const Algorithm> algorithm) { added_.push_back(std::move(algorithm)); }
  /// What was added so far, in order (the host reads it once the function returns).
  [[nodiscard]] const std::vector<std::shared_ptr<const Algorithm>>& added() const { return added_; }

 private:
  std::vector<std::shared_ptr<const Algorithm>> added_;
};

/// The registration function of a plug-in: adds its algorithms. It may throw; the host then
/// refuses the plug-in with the exception's message and registers nothing of it.
using PluginRegisterFunction = void (*)(PluginRegistrar& registrar);

/// The entry point a plug-in exports as `swarmbuild_plugin_entry`. Every ABI version keeps
/// `abi` first and 32 bits wide, so that a host of any version can read it before anything else.
struct PluginEntry {
  /// SWARMBUILD_PLUGIN_ABI as the plug-in was compiled.
  std::uint32_t abi;
  /// Its registration function (called only when `abi` is the host's).
  PluginRegisterFunction register_algorithms;
};

}  // namespace swarmbuild::algorithms

/// Defines a plug-in's entry point, followed by the body of its registration function, which
/// receives a `swarmbuild::algorithms::PluginRegistrar&` named `registrar_name`. Use it once in
/// a plug-in, at namespace scope.
#define SWARMBUILD_PLUGIN(registrar_name)                                                                      \
  static void swarmbuild_plugin_register_algorithms(::swarmbuild::algorithms::PluginRegistrar&);               \
  extern "C" __attribute__((visibility("default"), used))                                                      \
  const ::swarmbuild::algorithms::PluginEntry swarmbuild_plugin_entry{SWARMBUILD_PLUGIN_ABI,                   \
                                                                      &swarmbuild_plugin_register_algorithms}; \
  static void swarmbuild_plugin_register_algorithms(::swarmbuild::algorithms::PluginRegistrar& registrar_name)
