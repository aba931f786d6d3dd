#pragma once
// FNV-1a (64 bits) over bytes: the one digest of configuration texts
// (experiment.json's files, run.yaml's simulator block). Not cryptographic:
// it tells a changed file from the same one, which is all it is for.
#include <cstdint>
#include <string>
#include <string_view>

namespace micro3d {

inline constexpr std::uint64_t kFnv1a64Offset = 0xcbf29ce484222325ull;

// Continues the digest `h` over `bytes` (start from kFnv1a64Offset).
constexpr std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = kFnv1a64Offset) {
  for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  return h;
}

// A digest as 16 lowercase hex digits, how every file of the project writes one.
inline std::string digest_hex(std::uint64_t h) {
  std::string text(16, '0');
  for (int k = 15; k >= 0; --k, h >>= 4) text[k] = "0123456789abcdef"[h & 15];
  return text;
}

}  // namespace micro3d
