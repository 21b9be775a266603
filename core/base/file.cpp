#include "core/base/file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace knot::core {

Result<std::string> readBoundedFile(const std::string& path, std::size_t limit) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return Error::input("'" + path + "' is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error::input("cannot read '" + path + "': " + std::strerror(errno));
  std::string out;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    out.append(buf, static_cast<std::size_t>(in.gcount()));
    if (out.size() > limit) {
      const std::size_t mib = limit >> 20;
      return Error::input("'" + path + "' is larger than the limit of " +
                          (mib > 0 ? std::to_string(mib) + " MiB" : std::to_string(limit) + " bytes"));
    }
  }
  if (in.bad()) return Error::input("cannot read '" + path + "': the read failed");
  return out;
}

}  // namespace knot::core
