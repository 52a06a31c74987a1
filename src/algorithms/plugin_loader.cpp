// Loading plug-ins: tried in a forked child, then loaded for good (algorithms/plugin_loader.hpp).

#include "swarmbuild/algorithms/plugin_loader.hpp"

#include <dlfcn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <string_view>

#include "swarmbuild/algorithms/plugin.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/output/digest.hpp"
#include "swarmbuild/output/text.hpp"

namespace swarmbuild::algorithms {

namespace {

namespace fs = std::filesystem;

/// The plug-ins loaded so far.
struct Loaded {
  std::mutex mutex;
  std::vector<LoadedPlugin> list;
};
Loaded& loaded() {
  static Loaded l;
  return l;
}

/// `file` absolute, without `.` or `..`.
std::string resolved(const std::string& file) {
  std::error_code ec;
  const fs::path p = fs::absolute(file, ec);
  return ec ? file : p.lexically_normal().string();
}

/// The loaded plug-in that is `path` (by name, or the same file under another name), or null.
const LoadedPlugin* already_loaded(const std::vector<LoadedPlugin>& list, const std::string& path) {
  for (const LoadedPlugin& p : list) {
    std::error_code ec;
    if (p.path == path || fs::equivalent(p.path, path, ec)) return &p;
  }
  return nullptr;
}

/// " (by the plug-in FILE)" when a plug-in registered `name`, else "".
std::string owner_of(const std::vector<LoadedPlugin>& list, std::string_view name) {
  for (const LoadedPlugin& p : list)
    for (const std::string& a : p.algorithms)
      if (a == name) return " (by the plug-in " + p.path + ")";
  return {};
}

/// The signal's name, for a report.
std::string signal_name(int sig) {
  switch (sig) {
    case SIGABRT:
      return "SIGABRT";
    case SIGSEGV:
      return "SIGSEGV";
    case SIGBUS:
      return "SIGBUS";
    case SIGFPE:
      return "SIGFPE";
    case SIGILL:
      return "SIGILL";
    case SIGKILL:
      return "SIGKILL";
    case SIGTERM:
      return "SIGTERM";
    default:
      return strsignal(sig);
  }
}

/// Opens the plug-in at `path`, checks its entry point and has it register into a registrar;
/// with `keep`, registers what it added and records it. Returns "" or the problem (without
/// the file's name).
std::string open_and_register(const std::string& path, bool keep, const std::string& sha256) {
  // every symbol resolved now, so that a missing one is reported here, not in the middle of a run
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = ::dlerror();
    const std::string text = why != nullptr ? why : "unknown reason";
    if (text.find("undefined symbol") != std::string::npos)
      return "cannot be loaded: " + text + " (a symbol this program does not have: built against another swarmbuild?)";
    return "is not a shared library this program can load (" + text + ")";
  }
  // the ABI version, before anything of the plug-in is called
  const auto* entry = static_cast<const PluginEntry*>(::dlsym(handle, SWARMBUILD_PLUGIN_ENTRY_SYMBOL));
  if (entry == nullptr)
    return "has no entry point " SWARMBUILD_PLUGIN_ENTRY_SYMBOL
           " (define it with SWARMBUILD_PLUGIN, swarmbuild/algorithms/plugin.hpp)";
  if (entry->abi != SWARMBUILD_PLUGIN_ABI)
    return "was built against plug-in ABI " + std::to_string(entry->abi) + ", this swarmbuild takes ABI " +
           std::to_string(SWARMBUILD_PLUGIN_ABI) + ": rebuild it against this swarmbuild";
  if (entry->register_algorithms == nullptr) return "has no registration function in its entry point";
  // its algorithms, all checked before any is registered
  PluginRegistrar registrar;
  std::vector<std::string> names;
  try {
    entry->register_algorithms(registrar);
    const std::lock_guard lock(loaded().mutex);
    std::set<std::string> seen;
    for (const auto& a : registrar.added()) {
      if (!a) return "registers a null algorithm";
      std::string name(a->name());
      if (name.empty()) return "registers an algorithm with no name";
      if (find_algorithm(name) != nullptr)
        return "registers '" + name + "', which is already registered" + owner_of(loaded().list, name);
      if (!seen.insert(name).second) return "registers '" + name + "' twice";
      names.push_back(std::move(name));
    }
  } catch (const std::exception& e) {
    return std::string("threw while registering its algorithms: ") + e.what();
  } catch (...) {
    return "threw while registering its algorithms (not a std::exception)";
  }
  if (names.empty()) return "registers no algorithm";
  if (!keep) return {};
  for (const auto& a : registrar.added()) register_algorithm(a);
  const std::lock_guard lock(loaded().mutex);
  loaded().list.push_back(LoadedPlugin{path, sha256, std::move(names)});
  return {};
}

/// The last line `text` holds that is not blank, cut to a sane length.
std::string last_line(const std::string& text) {
  std::size_t end = text.find_last_not_of(" \t\r\n");
  if (end == std::string::npos) return {};
  const std::size_t begin = text.rfind('\n', end);
  std::string line =
      text.substr(begin == std::string::npos ? 0 : begin + 1, end + 1 - (begin == std::string::npos ? 0 : begin + 1));
  if (line.size() > 300) line = line.substr(0, 300) + "...";
  return line;
}

/// Tries the plug-in in a forked child: "" when it would load, else the problem.
std::string probe(const std::string& path, const std::string& sha256) {
  int report[2];
  if (::pipe(report) != 0) return std::string("cannot be tried: pipe: ") + std::strerror(errno);
  // what the child prints goes to a scratch file, read back for the report
  std::FILE* printed = std::tmpfile();
  // nothing buffered is written twice (by a plug-in that calls exit())
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(report[0]);
    ::close(report[1]);
    if (printed != nullptr) std::fclose(printed);
    return std::string("cannot be tried: fork: ") + std::strerror(errno);
  }
  if (child == 0) {
    // the child: load it, say how it went, and leave without running the parent's exit handlers
    ::close(report[0]);
    if (printed != nullptr) {
      ::dup2(::fileno(printed), STDOUT_FILENO);
      ::dup2(::fileno(printed), STDERR_FILENO);
    }
    const std::string problem = open_and_register(path, false, sha256);
    const std::string message = problem.empty() ? std::string("ok") : "!" + problem;
    const ssize_t wrote = ::write(report[1], message.data(), message.size());
    ::_exit(wrote == static_cast<ssize_t>(message.size()) ? 0 : 3);
  }
  // the parent: the child's report, then how it ended
  ::close(report[1]);
  std::string message;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(report[0], buffer, sizeof buffer);
    if (n > 0) {
      message.append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  ::close(report[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  std::string output;
  if (printed != nullptr) {
    std::rewind(printed);
    char chunk[4096];
    std::size_t n = 0;
    while ((n = std::fread(chunk, 1, sizeof chunk, printed)) > 0 && output.size() < (1U << 20)) output.append(chunk, n);
    std::fclose(printed);
  }
  const std::string said = last_line(output);
  const std::string printed_note = said.empty() ? std::string() : "; it printed: " + said;
  if (WIFSIGNALED(status))
    return "died while loading (signal " + std::to_string(WTERMSIG(status)) + ", " + signal_name(WTERMSIG(status)) +
           ")" + printed_note;
  if (message == "ok" && WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
  if (!message.empty() && message.front() == '!') return message.substr(1);
  if (WIFEXITED(status))
    return "ended the process while loading (exit status " + std::to_string(WEXITSTATUS(status)) + ")" + printed_note;
  return "could not be tried" + printed_note;
}

/// The checks made before anything of the file is run: "" or the problem.
std::string check_file(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) return "no such file";
  if (fs::is_directory(st)) return "is a folder, not a shared library";
  if (!fs::is_regular_file(st)) return "is not a regular file, so not a shared library";
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  if (!in.read(magic, sizeof magic) && !in.eof()) return "cannot be read";
  if (!in || std::memcmp(magic,
                         "\x7f"
                         "ELF",
                         4) != 0)
    return "is not a shared library (not an ELF file)";
  return {};
}

}  // namespace

std::string load_plugin(const std::string& file) {
  const std::string path = resolved(file);
  const std::string named = output::one_line(path);
  {
    const std::lock_guard lock(loaded().mutex);
    if (already_loaded(loaded().list, path) != nullptr) return {};
  }
  if (const std::string problem = check_file(path); !problem.empty()) return named + ": " + problem;
  const std::string sha256 = output::file_sha256(path);
  if (sha256.empty()) return named + ": cannot be read";
  // tried apart first: a crash or an abort there is reported, not suffered
  if (const std::string problem = probe(path, sha256); !problem.empty())
    return named + ": " + output::one_line(problem);
  if (const std::string problem = open_and_register(path, true, sha256); !problem.empty())
    return named + ": " + output::one_line(problem);
  return {};
}

std::string plugin_path_files(const std::string& path_list, std::vector<std::string>& files) {
  files.clear();
  std::size_t begin = 0;
  while (begin <= path_list.size()) {
    std::size_t end = path_list.find(':', begin);
    if (end == std::string::npos) end = path_list.size();
    const std::string folder = path_list.substr(begin, end - begin);
    begin = end + 1;
    if (folder.empty()) continue;
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) return output::one_line(folder) + ": no such folder";
    std::vector<std::string> here;
    for (fs::directory_iterator it(folder, ec), last; !ec && it != last; it.increment(ec)) {
      std::error_code fec;
      if (it->path().extension() == ".so" && fs::is_regular_file(it->path(), fec)) here.push_back(it->path().string());
    }
    if (ec) return output::one_line(folder) + ": cannot be listed: " + ec.message();
    std::sort(here.begin(), here.end());
    files.insert(files.end(), here.begin(), here.end());
  }
  return {};
}

std::string load_plugin_path_from_environment() {
  const char* list = std::getenv("SWARMBUILD_PLUGIN_PATH");
  if (list == nullptr || *list == '\0') return {};
  std::vector<std::string> files;
  if (std::string problem = plugin_path_files(list, files); !problem.empty())
    return "SWARMBUILD_PLUGIN_PATH: " + problem;
  for (const std::string& f : files)
    if (std::string problem = load_plugin(f); !problem.empty()) return "SWARMBUILD_PLUGIN_PATH: " + problem;
  return {};
}

std::vector<LoadedPlugin> loaded_plugins() {
  const std::lock_guard lock(loaded().mutex);
  return loaded().list;
}

bool find_loaded_plugin(const std::string& file, LoadedPlugin& out) {
  const std::lock_guard lock(loaded().mutex);
  const LoadedPlugin* p = already_loaded(loaded().list, resolved(file));
  if (p == nullptr) return false;
  out = *p;
  return true;
}

}  // namespace swarmbuild::algorithms
