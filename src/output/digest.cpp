#include "swarmbuild/output/digest.hpp"

#include <openssl/evp.h>

#include <array>
#include <fstream>
#include <memory>

namespace swarmbuild::output {

namespace {

/// A digest under way, freed whatever happens.
class Sha256 {
 public:
  Sha256() : ctx_(EVP_MD_CTX_new(), &EVP_MD_CTX_free) {
    if (!ctx_ || EVP_DigestInit_ex(ctx_.get(), EVP_sha256(), nullptr) != 1) ctx_.reset();
  }
  [[nodiscard]] bool ok() const { return ctx_ != nullptr; }
  void add(const char* data, std::size_t n) {
    if (ctx_ && EVP_DigestUpdate(ctx_.get(), data, n) != 1) ctx_.reset();
  }
  [[nodiscard]] std::string hex() {
    std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
    unsigned int n = 0;
    if (!ctx_ || EVP_DigestFinal_ex(ctx_.get(), md.data(), &n) != 1) return {};
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string out;
    for (unsigned int i = 0; i < n; ++i) {
      out.push_back(kDigits[md[i] >> 4]);
      out.push_back(kDigits[md[i] & 15U]);
    }
    return out;
  }

 private:
  std::unique_ptr<EVP_MD_CTX, void (*)(EVP_MD_CTX*)> ctx_;
};

}  // namespace

std::string sha256_hex(std::string_view bytes) {
  Sha256 h;
  h.add(bytes.data(), bytes.size());
  return h.hex();
}

std::string file_sha256(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  Sha256 h;
  std::array<char, 1 << 16> buf{};
  while (in && h.ok()) {
    in.read(buf.data(), buf.size());
    h.add(buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) return {};
  return h.hex();
}

}  // namespace swarmbuild::output
