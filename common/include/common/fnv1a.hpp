// FNV-1a 64 — the checksum of dictionary files and of every file a generated dataset lists:
// the same on every machine, and cheap enough to run over every encoded frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace icub {

inline constexpr std::uint64_t kFnv1a64OffsetBasis = 14695981039346656037ull;

// Continues `hash` over `bytes`; starting from the offset basis, a file hashed in chunks gives
// the same value as hashed at once.
inline std::uint64_t fnv1a64(std::span<const unsigned char> bytes,
                             std::uint64_t hash = kFnv1a64OffsetBasis) {
  for (const unsigned char b : bytes) hash = (hash ^ b) * 1099511628211ull;
  return hash;
}

inline std::uint64_t fnv1a64(const void* data, std::size_t size) {
  return fnv1a64(std::span(static_cast<const unsigned char*>(data), size));
}

inline std::uint64_t fnv1a64(std::string_view bytes) {
  return fnv1a64(bytes.data(), bytes.size());
}

}  // namespace icub
