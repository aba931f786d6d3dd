#pragma once
// Little-endian fixed-width values, LEB128 varints (zigzag for signed) and
// length-prefixed strings: the primitives of the replay format. The reader
// checks every read against the end of its buffer and reports the absolute
// file offset of what it could not read.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace micro3d::replay {

// CRC-32 (IEEE 802.3, reflected, as zlib and PNG): detects every single-bit
// error and every burst up to 32 bits in a chunk.
std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

inline std::uint64_t zigzag(std::int64_t v) {
  return (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
}
inline std::int64_t unzigzag(std::uint64_t u) {
  return static_cast<std::int64_t>(u >> 1) ^ -static_cast<std::int64_t>(u & 1);
}

class ByteWriter {
 public:
  std::vector<std::uint8_t>& bytes() { return bytes_; }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  void clear() { bytes_.clear(); }
  std::size_t size() const { return bytes_.size(); }

  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u32(std::uint32_t v);
  void u64(std::uint64_t v);
  void f64(double v);
  void varint(std::uint64_t v) {
    while (v >= 0x80) {
      bytes_.push_back(static_cast<std::uint8_t>(v | 0x80));
      v >>= 7;
    }
    bytes_.push_back(static_cast<std::uint8_t>(v));
  }
  void svarint(std::int64_t v) { varint(zigzag(v)); }
  void string(const std::string& s);
  void raw(std::span<const std::uint8_t> b) { bytes_.insert(bytes_.end(), b.begin(), b.end()); }

 private:
  std::vector<std::uint8_t> bytes_;
};

class ByteReader {
 public:
  // `base`: the file offset of bytes[0], for error messages.
  ByteReader(std::span<const std::uint8_t> bytes, std::uint64_t base, const std::string& file)
      : bytes_(bytes), base_(base), file_(file) {}

  std::uint8_t u8();
  std::uint32_t u32();
  std::uint64_t u64();
  double f64();  // throws unless finite
  std::uint64_t varint();
  std::int64_t svarint() { return unzigzag(varint()); }
  // A varint that must lie in [lo, hi]; `what` names it in the error.
  std::int64_t count(std::int64_t lo, std::int64_t hi, const char* what);
  std::string string();

  bool at_end() const { return pos_ == bytes_.size(); }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  std::uint64_t offset() const { return base_ + pos_; }  // of the next byte
  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void fail_at(std::uint64_t offset, const std::string& message) const;

 private:
  void need(std::size_t n, const char* what) const;

  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
  std::uint64_t base_ = 0;
  const std::string& file_;
};

}  // namespace micro3d::replay
