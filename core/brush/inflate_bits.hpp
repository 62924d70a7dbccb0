#pragma once
// The bit reader of the inflater (RFC 1951 3.1.1: bits are packed from the least significant
// bit of each byte). Reading past the end yields zero bits but is remembered, so a truncated
// stream is detected without ever touching memory outside the input.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace ink::inflate_detail {

class BitReader {
 public:
  BitReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  /// Tops the buffer up to at least 56 bits (zero bits once past the end).
  void refill() {
    if (pos_ < size_ && size_ - pos_ >= 8) {
      // Whole bytes that fit, from one 8-byte read (a plain load on little-endian machines).
      std::uint64_t word;
      std::memcpy(&word, data_ + pos_, 8);
      if constexpr (std::endian::native == std::endian::big) {
        std::uint64_t le = 0;
        for (int i = 0; i < 8; ++i, word >>= 8) le = le << 8 | (word & 0xff);
        word = le;
      }
      buf_ |= word << count_;
      pos_ += (63 - count_) >> 3;
      count_ |= 56;
      return;
    }
    while (count_ <= 56) {
      std::uint64_t byte = pos_ < size_ ? data_[pos_] : 0;
      if (pos_ >= size_) ++padded_;
      ++pos_;
      buf_ |= byte << count_;
      count_ += 8;
    }
  }
  /// The next `n` bits (n <= 32) without consuming them; call refill() first.
  std::uint32_t peek(unsigned n) const { return std::uint32_t(buf_ & ((std::uint64_t(1) << n) - 1)); }
  void drop(unsigned n) {
    buf_ >>= n;
    count_ -= n;
  }
  std::uint32_t bits(unsigned n) {
    if (count_ < n) refill();
    std::uint32_t v = peek(n);
    drop(n);
    return v;
  }
  /// True once a consumed bit lay beyond the input.
  bool overrun() const { return padded_ * 8 > count_; }

  /// Discards the bits up to the next byte boundary and hands back the unread buffered bytes, so
  /// that bytes can be read directly (stored blocks, the zlib trailer).
  void alignToByte() {
    drop(count_ % 8);
    std::size_t buffered = count_ / 8;
    pos_ -= buffered;
    padded_ = padded_ > buffered ? padded_ - buffered : 0;
    buf_ = 0;
    count_ = 0;
  }
  /// After alignToByte(): the bytes still unread, and consuming them.
  std::size_t bytesLeft() const { return pos_ < size_ ? size_ - pos_ : 0; }
  const std::uint8_t* bytePtr() const { return data_ + pos_; }
  void skipBytes(std::size_t n) { pos_ += n; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;     // next byte to load (may pass size_ by the padding)
  std::size_t padded_ = 0;  // zero bytes loaded past the end, still counted in buf_ or consumed
  std::uint64_t buf_ = 0;
  unsigned count_ = 0;
};

}  // namespace ink::inflate_detail
