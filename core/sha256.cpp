#include "core/sha256.h"

#include <openssl/evp.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <vector>

#include "core/errors.h"

namespace wedge {

namespace {

// The hex digest of the bytes `feed` passes to its callback, in as many pieces as it likes.
std::string digest_of(
    const std::function<void(const std::function<void(const void*, size_t)>&)>& feed) {
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> context(EVP_MD_CTX_new(),
                                                                  &EVP_MD_CTX_free);
  EVP_DigestInit_ex(context.get(), EVP_sha256(), nullptr);
  feed([&](const void* data, size_t size) { EVP_DigestUpdate(context.get(), data, size); });
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  EVP_DigestFinal_ex(context.get(), digest.data(), &length);
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) {
    char pair[3];
    std::snprintf(pair, sizeof pair, "%02x", digest[i]);
    hex += pair;
  }
  return hex;
}

}  // namespace

std::string sha256_of_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open for hashing");
  return digest_of([&](const std::function<void(const void*, size_t)>& update) {
    std::vector<char> buffer(1 << 16);
    while (in) {
      in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      update(buffer.data(), static_cast<size_t>(in.gcount()));
    }
  });
}

std::string sha256_hex(const void* data, size_t size) {
  return digest_of(
      [&](const std::function<void(const void*, size_t)>& update) { update(data, size); });
}

}  // namespace wedge
