#pragma once
/// FNV-1a 64: a small, stable, portable hash for naming things (design hashes, stream indices).
/// Not for security; stable across platforms and versions, which std::hash is not.
#include <cstdint>
#include <string>
#include <string_view>

namespace automode {

constexpr uint64_t fnv1a64(std::string_view text) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

/// 16 lower-case hex digits of fnv1a64(text).
inline std::string fnv1a64_hex(std::string_view text) {
  static constexpr char digits[] = "0123456789abcdef";
  uint64_t h = fnv1a64(text);
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) out[i] = digits[h & 0xf];
  return out;
}

}  // namespace automode
