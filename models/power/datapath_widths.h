#pragma once
// Word widths of the datapath, which every part's inventory and action costs are written in.
namespace scalempa {

inline constexpr int kWord = 16;      // the datapath's fixed-point word (the paper: as MOPED)
inline constexpr int kObbWords = 15;  // centre 3, half extents 3, rotation 9
inline constexpr int kObbBits = kObbWords * kWord;
inline constexpr int kSatTemporaries = 21;  // per SAT pipeline stage: R (9), t (3), |R| + eps (9)

}  // namespace scalempa
