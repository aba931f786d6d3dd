#include "replays/byte_io.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "replays/replay_error.hpp"

namespace micro3d::replay {
namespace {

constexpr std::array<std::uint32_t, 256> make_crc_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  return table;
}
constexpr std::array<std::uint32_t, 256> kCrcTable = make_crc_table();

}  // namespace

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc) {
  crc = ~crc;
  for (std::uint8_t b : bytes) crc = kCrcTable[(crc ^ b) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

void ByteWriter::u32(std::uint32_t v) {
  for (int k = 0; k < 4; ++k) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}

void ByteWriter::u64(std::uint64_t v) {
  for (int k = 0; k < 8; ++k) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}

void ByteWriter::f64(double v) {
  // The reader refuses non-finite numbers: never write one.
  if (!std::isfinite(v)) throw std::invalid_argument("replay writer: a number is not finite");
  u64(std::bit_cast<std::uint64_t>(v));
}

void ByteWriter::string(const std::string& s) {
  varint(s.size());
  bytes_.insert(bytes_.end(), s.begin(), s.end());
}

void ByteReader::fail(const std::string& message) const {
  throw ReplayError(file_, offset(), message);
}

void ByteReader::fail_at(std::uint64_t offset, const std::string& message) const {
  throw ReplayError(file_, offset, message);
}

void ByteReader::need(std::size_t n, const char* what) const {
  if (remaining() < n) fail(std::string("truncated ") + what);
}

std::uint8_t ByteReader::u8() {
  need(1, "byte");
  return bytes_[pos_++];
}

std::uint32_t ByteReader::u32() {
  need(4, "32-bit value");
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= static_cast<std::uint32_t>(bytes_[pos_ + k]) << (8 * k);
  pos_ += 4;
  return v;
}

std::uint64_t ByteReader::u64() {
  need(8, "64-bit value");
  std::uint64_t v = 0;
  for (int k = 0; k < 8; ++k) v |= static_cast<std::uint64_t>(bytes_[pos_ + k]) << (8 * k);
  pos_ += 8;
  return v;
}

double ByteReader::f64() {
  const std::uint64_t at = offset();
  const double v = std::bit_cast<double>(u64());
  if (!std::isfinite(v)) fail_at(at, "number is not finite");
  return v;
}

std::uint64_t ByteReader::varint() {
  const std::uint64_t at = offset();
  std::uint64_t v = 0;
  // The tenth byte holds bit 63 only: anything more overflows 64 bits.
  for (int shift = 0;; shift += 7) {
    if (at_end()) fail_at(at, "truncated varint");
    const std::uint8_t b = bytes_[pos_++];
    if (shift == 63 && b > 1) fail_at(at, "varint overflows 64 bits");
    v |= static_cast<std::uint64_t>(b & 0x7F) << shift;
    if (!(b & 0x80)) return v;
  }
}

std::int64_t ByteReader::count(std::int64_t lo, std::int64_t hi, const char* what) {
  const std::uint64_t at = offset();
  const std::uint64_t v = varint();
  if (v > static_cast<std::uint64_t>(hi) || static_cast<std::int64_t>(v) < lo)
    fail_at(at, std::string(what) + " " + std::to_string(v) + " out of range [" +
                    std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<std::int64_t>(v);
}

std::string ByteReader::string() {
  const std::uint64_t at = offset();
  const std::uint64_t n = varint();
  if (n > remaining()) fail_at(at, "string length " + std::to_string(n) + " runs past the chunk");
  std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
  pos_ += n;
  return s;
}

}  // namespace micro3d::replay
