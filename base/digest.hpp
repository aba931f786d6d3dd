#pragma once
// FNV-1a (64 bits) over bytes: the one digest of configuration texts
// (experiment.json's files, run.yaml's simulator block). Not cryptographic:
// it tells a changed file from the same one, which is all it is for.
#include <cstdint>
#include <string_view>

namespace micro3d {

inline constexpr std::uint64_t kFnv1a64Offset = 0xcbf29ce484222325ull;

// Continues the digest `h` over `bytes` (start from kFnv1a64Offset).
constexpr std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = kFnv1a64Offset) {
  for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  return h;
}

}  // namespace micro3d
