#pragma once
/// \file
/// SHA-256 digests of the files a run reads (OpenSSL's libcrypto), so that a summary can name the
/// exact shape file it was built from and `run --config` can refuse one that has changed since.

#include <string>
#include <string_view>

namespace swarmbuild::output {

/// The SHA-256 digest of `bytes`, as 64 lowercase hexadecimal digits.
[[nodiscard]] std::string sha256_hex(std::string_view bytes);

/// The SHA-256 digest of the whole file at `path`, or the empty string when it cannot be read.
[[nodiscard]] std::string file_sha256(const std::string& path);

}  // namespace swarmbuild::output
