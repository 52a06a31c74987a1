#pragma once
/// \file
/// What program wrote a result: every summary and sweep manifest records both.

#include <string_view>

namespace swarmbuild {

/// The program version (CMakeLists.txt's project version).
[[nodiscard]] std::string_view version();
/// The git commit the library was built from ("-dirty" when the tree had uncommitted changes;
/// "unknown" outside a git checkout).
[[nodiscard]] std::string_view git_commit();

}  // namespace swarmbuild
