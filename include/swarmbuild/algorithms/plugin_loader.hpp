#pragma once
/// \file
/// Loading plug-ins (algorithms/plugin.hpp) into a program: the CLI's `--plugin`, configs'
/// `plugins = [...]`, SWARMBUILD_PLUGIN_PATH and Python's load_plugin all come here. A plug-in
/// is first tried in a child process (forked, so a plug-in that aborts or crashes in its static
/// constructors or its registration is reported, never takes the program down), then loaded for
/// good; it is never unloaded. Every plug-in loaded is recorded, with its file's SHA-256, for
/// the summaries and manifests of the runs it may have made.
///
/// The program must make swarmbuild::core's symbols visible to the libraries it loads (the CLI
/// exports them; Python's module makes itself global first; docs/plugins.md).

#include <string>
#include <vector>

namespace swarmbuild::algorithms {

/// A plug-in loaded into this process.
struct LoadedPlugin {
  /// The file, absolute and without `.` or `..` (symbolic links kept).
  std::string path;
  /// The SHA-256 of its bytes when it was loaded, 64 lowercase hex digits.
  std::string sha256;
  /// The names it registered, in its order.
  std::vector<std::string> algorithms;
};

/// Loads the plug-in at `file` and registers its algorithms. Returns "" when done (or when that
/// file is loaded already), else one line naming the file and what is wrong, and registers
/// nothing: "FILE: no such file", "... is not a shared library (...)", "... has no entry point
/// swarmbuild_plugin_entry ...", "... was built against plug-in ABI 2, this swarmbuild takes 1
/// ...", "... registers 'inert', which is already registered", "... registers no algorithm",
/// "... threw while registering: ...", "... died loading (signal 6, SIGABRT) ...".
/// Not thread-safe: load plug-ins before any other thread starts (a fork copies only the
/// calling thread).
[[nodiscard]] std::string load_plugin(const std::string& file);

/// The plug-ins the colon-separated folders of `path_list` hold (SWARMBUILD_PLUGIN_PATH's form):
/// every regular file ending in ".so" of each folder, in sorted order, folders in their order;
/// empty entries are skipped. Returns "" and sets `files`, or the problem with a folder.
[[nodiscard]] std::string plugin_path_files(const std::string& path_list, std::vector<std::string>& files);

/// Loads every plug-in of SWARMBUILD_PLUGIN_PATH (plugin_path_files), in order; "" when all
/// loaded (or the variable is unset or empty), else the first problem, prefixed with
/// "SWARMBUILD_PLUGIN_PATH: ".
[[nodiscard]] std::string load_plugin_path_from_environment();

/// Every plug-in loaded into this process, in the order they were loaded.
[[nodiscard]] std::vector<LoadedPlugin> loaded_plugins();

/// Whether the plug-in at `file` (resolved as LoadedPlugin::path, or the same file under another
/// name) is loaded; if so, sets `out` to its record.
[[nodiscard]] bool find_loaded_plugin(const std::string& file, LoadedPlugin& out);

}  // namespace swarmbuild::algorithms
