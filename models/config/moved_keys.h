#pragma once
// Keys that older configs used and that now live elsewhere: an unknown-key error says where, so
// a config written before the move is fixed from the message alone.
#include <string>

namespace scalempa {

// "; it moved to NEW" for a key that moved, else empty.
std::string moved_key_hint(const std::string& path);

}  // namespace scalempa
