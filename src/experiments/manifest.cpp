// manifest.json of `reproduce` and `faults`, and the check that a resume matches it.

#include "swarmbuild/experiments/manifest.hpp"

#include <filesystem>

#include "swarmbuild/experiments/plugins.hpp"
#include "swarmbuild/experiments/sweep.hpp"
#include "swarmbuild/version.hpp"
#include "text_files.hpp"

namespace swarmbuild::experiments {

using nlohmann::json;

std::string manifest_path(const std::string& out) { return detail::path_in(out, "manifest.json"); }

json resumable_manifest(const std::string& out, const std::string& version, const json& conditions, bool resume) {
  json manifest;
  manifest["program"] = "swarmbuild";
  manifest["version"] = version;
  // the commit the program was built from, as `run --json` records it (git_commit)
  manifest["git_commit"] = std::string(git_commit());
  manifest["conditions"] = conditions;
  // the plug-ins loaded (none: no key, so that the manifest keeps its bytes)
  record_plugins(manifest);
  const std::string path = manifest_path(out);
  std::error_code ec;
  if (!resume || !std::filesystem::exists(path, ec)) return manifest;
  json old;
  try {
    old = json::parse(detail::read_bounded_text(path, detail::kMaxManifestBytes));
  } catch (const json::exception& e) {
    throw SweepError(path + ": not a swarmbuild manifest: " + e.what());
  }
  if (old.is_object() && old.value("plugins", json()) != manifest.value("plugins", json()))
    throw SweepError("--resume: " + out + " was written with other plug-ins (manifest.json's plugins: " +
                     old.value("plugins", json::array()).dump() + "; now " +
                     manifest.value("plugins", json::array()).dump() + "); load the same ones, or use another --out");
  const json* was = old.is_object() && old.contains("conditions") ? &old["conditions"] : nullptr;
  if (was != nullptr && *was == conditions) return manifest;
  std::string diff;
  for (auto it = conditions.begin(); it != conditions.end(); ++it) {
    const bool had = was != nullptr && was->is_object() && was->contains(it.key());
    if (had && (*was)[it.key()] == it.value()) continue;
    diff += (diff.empty() ? "" : ", ") + it.key() + " " + (had ? (*was)[it.key()].dump() : "(none)") + " there, " +
            it.value().dump() + " now";
  }
  // a condition recorded only when not its default (another algorithm) may be gone now
  if (was != nullptr && was->is_object())
    for (auto it = was->begin(); it != was->end(); ++it)
      if (!conditions.contains(it.key()))
        diff += (diff.empty() ? "" : ", ") + it.key() + " " + it.value().dump() + " there, (none) now";
  if (diff.empty()) diff = path + " differs";
  throw SweepError("--resume: " + out + " was written under other conditions (" + diff +
                   "); use the same options or another --out");
}

}  // namespace swarmbuild::experiments
