#pragma once
// A 16-bit maximal-length linear feedback shift register, the random source of the Sampling
// Module's lanes (Sec. IV-C: "a group of Linear Feedback Shift Registers").
//
// Feedback polynomial x^16 + x^14 + x^13 + x^11 + 1, primitive over GF(2) (the 16-bit entry of
// the usual tables of maximal-length taps, e.g. Xilinx XAPP 052, and the example of Wikipedia's
// "Linear-feedback shift register"), in Galois form: shift right, and when the bit shifted out
// is 1 XOR the tap mask 0xB400 (bits 15, 13, 12, 10 = exponents 16, 14, 13, 11). Every nonzero
// state lies on one cycle of 2^16 - 1 = 65535 states; zero is the lock-up state and never seeded.
//
// A register may use another primitive polynomial (kMaximalTaps): with one polynomial for all,
// the registers of a lane walk the same cycle at fixed offsets, so each joint's word would be a
// lagged copy of another's. The table holds eight 4-tap Galois masks whose period is 65535
// (checked exhaustively, tests/models/lfsr_test.cpp); a lane's register r uses entry r mod 8.
#include <array>
#include <cstdint>

namespace scalempa {

class Lfsr16 {
 public:
  static constexpr std::uint16_t kTaps = 0xB400;
  static constexpr std::uint32_t kPeriod = 65535;
  static constexpr std::array<std::uint16_t, 8> kMaximalTaps = {0xB400, 0xD008, 0xCA00, 0xA801,
                                                                0x9C00, 0xC801, 0x8805, 0xA140};

  // `state` must be nonzero (see seed_from); `taps` a maximal-length mask.
  explicit constexpr Lfsr16(std::uint16_t state, std::uint16_t taps = kTaps)
      : state_(state), taps_(taps) {}

  // A nonzero state from any 64-bit word: all 65535 nonzero states equally likely up to the
  // word's tiny modulo bias.
  static constexpr std::uint16_t seed_from(std::uint64_t word) {
    return static_cast<std::uint16_t>(word % kPeriod + 1);
  }

  constexpr std::uint16_t state() const { return state_; }
  constexpr std::uint16_t taps() const { return taps_; }

  // One clock: one shift.
  constexpr void step() {
    const bool out = state_ & 1u;
    state_ = static_cast<std::uint16_t>(state_ >> 1);
    if (out) state_ ^= taps_;
  }
  // `n` clocks; in hardware an n-step register is the one-step XOR network unrolled n times.
  constexpr void advance(std::uint32_t n) {
    for (std::uint32_t i = 0; i < n; ++i) step();
  }
  // The same n clocks through a precomputed leap (see Lfsr16Leap).
  template <class Leap>
  void leap(const Leap& l) {
    state_ = l.apply(state_);
  }

 private:
  std::uint16_t state_;
  std::uint16_t taps_;
};

// n clocks of a register with given taps at once, for the software stream's speed: the Galois
// step is linear over GF(2), so n steps send each state bit to a fixed word, and the state after
// n steps is the XOR of its bits' images, kept as two byte tables (two lookups instead of n
// branchy steps). Exactly Lfsr16::advance(n) (tests/models/lfsr_test.cpp).
class Lfsr16Leap {
 public:
  Lfsr16Leap(std::uint16_t taps, std::uint32_t n) {
    std::array<std::uint16_t, 16> image{};
    for (int b = 0; b < 16; ++b) {
      Lfsr16 r(static_cast<std::uint16_t>(1u << b), taps);
      r.advance(n);
      image[static_cast<std::size_t>(b)] = r.state();
    }
    lo_[0] = hi_[0] = 0;
    for (unsigned v = 1; v < 256; ++v) {
      const unsigned low = static_cast<unsigned>(__builtin_ctz(v));
      lo_[v] = static_cast<std::uint16_t>(lo_[v & (v - 1)] ^ image[low]);
      hi_[v] = static_cast<std::uint16_t>(hi_[v & (v - 1)] ^ image[low + 8]);
    }
  }
  std::uint16_t apply(std::uint16_t state) const {
    return static_cast<std::uint16_t>(lo_[state & 0xffu] ^ hi_[state >> 8]);
  }

 private:
  std::array<std::uint16_t, 256> lo_, hi_;
};

}  // namespace scalempa
