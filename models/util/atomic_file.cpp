#include "models/util/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "models/util/input_error.h"
#include "models/util/output_files.h"

namespace scalempa {
namespace {

constexpr std::uintmax_t kMaxInputBytes = std::uintmax_t{1} << 30;

}  // namespace

void write_file_atomically(const std::string& path, const std::string& content,
                           const std::string& flag) {
  OutputFiles out;
  out.reserve(flag, path);
  out.write(path, content);
  out.commit();
}

std::string read_file(const std::string& path) {
  // Not a folder, a device or a pipe: /dev/zero would never end.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": cannot read: not a regular file");
  if (std::filesystem::file_size(path, ec) > kMaxInputBytes)
    throw InputError(path + ": cannot read: larger than 1 GiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read: " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read failed");
  return ss.str();
}

bool is_regular_file_quiet(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

}  // namespace scalempa
