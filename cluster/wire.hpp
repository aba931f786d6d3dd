#pragma once
// The bytes of cluster messages: fixed-width little-endian integers, doubles
// by their bit patterns (a double arrives as the same bits, so a result
// computed on a worker is the result computed here), length-prefixed
// strings, and genomes packed eight bits to a byte. MPI carries these as
// MPI_BYTE buffers; nothing here knows MPI, so the format is tested alone
// (tests/cluster_test.cpp). Every node runs the same binary
// (docs/CLUSTER.md), so there is no version negotiation.
#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "nsga2/problem.hpp"

namespace micro3d::cluster {

static_assert(std::endian::native == std::endian::little, "cluster messages assume little-endian");

class ByteWriter {
 public:
  void u32(std::uint32_t v) { raw(&v, sizeof v); }
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void i32(std::int32_t v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  void text(const std::string& s) {
    u64(s.size());
    raw(s.data(), s.size());
  }
  // A genome of known length: its bits, eight to a byte.
  void genome(const Genome& g) {
    const std::size_t first = bytes_.size();
    bytes_.resize(first + (g.size() + 7) / 8, 0);
    for (std::size_t k = 0; k < g.size(); ++k)
      if (g[k]) bytes_[first + k / 8] |= static_cast<char>(1u << (k % 8));
  }
  const std::vector<char>& bytes() const { return bytes_; }
  std::vector<char> take() { return std::move(bytes_); }

 private:
  void raw(const void* p, std::size_t n) {
    const std::size_t at = bytes_.size();
    bytes_.resize(at + n);
    std::memcpy(bytes_.data() + at, p, n);
  }
  std::vector<char> bytes_;
};

// Reads what a ByteWriter wrote; a short or malformed message throws
// std::runtime_error (a bug or a different binary, never user input).
class ByteReader {
 public:
  ByteReader(const char* data, std::size_t size) : data_(data), size_(size) {}
  explicit ByteReader(const std::vector<char>& v) : ByteReader(v.data(), v.size()) {}

  std::uint32_t u32() { return get<std::uint32_t>(); }
  std::uint64_t u64() { return get<std::uint64_t>(); }
  std::int32_t i32() { return get<std::int32_t>(); }
  double f64() { return get<double>(); }
  std::string text() {
    const std::uint64_t n = u64();
    need(n);
    std::string s(data_ + at_, n);
    at_ += n;
    return s;
  }
  Genome genome(std::size_t bits) {
    need((bits + 7) / 8);
    Genome g(bits);
    for (std::size_t k = 0; k < bits; ++k)
      g[k] = static_cast<std::uint8_t>((static_cast<unsigned char>(data_[at_ + k / 8]) >> (k % 8)) &
                                       1u);
    at_ += (bits + 7) / 8;
    return g;
  }
  bool done() const { return at_ == size_; }

 private:
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, data_ + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  void need(std::uint64_t n) const {
    if (n > size_ - at_) throw std::runtime_error("cluster message: truncated");
  }
  const char* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

}  // namespace micro3d::cluster
