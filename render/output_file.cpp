#include "render/output_file.hpp"

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <vector>

namespace knot::render {

namespace fs = std::filesystem;
using core::Error;
using core::Result;

namespace {

// The registry of temporary files: fixed slots of plain characters, so that a signal
// handler can read it without allocating or locking.
constexpr int kSlots = 64;
constexpr std::size_t kPathBytes = PATH_MAX;
char gTemps[kSlots][kPathBytes];
std::atomic<bool> gUsed[kSlots];
std::mutex gRegistry;  // taken by the normal code only

void registerTemp(const std::string& path) {
  if (path.size() + 1 > kPathBytes) return;
  std::lock_guard<std::mutex> lock(gRegistry);
  for (int i = 0; i < kSlots; ++i)
    if (!gUsed[i].load()) {
      std::memcpy(gTemps[i], path.c_str(), path.size() + 1);
      gUsed[i].store(true);
      return;
    }
}

void forgetTemp(const std::string& path) {
  std::lock_guard<std::mutex> lock(gRegistry);
  for (int i = 0; i < kSlots; ++i)
    if (gUsed[i].load() && path == gTemps[i]) gUsed[i].store(false);
}

const char* kindOf(mode_t m) {
  if (S_ISDIR(m)) return "a folder";
  if (S_ISCHR(m) || S_ISBLK(m)) return "a device";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

}  // namespace

bool isStandardOutput(const std::string& path) { return path == "-"; }

std::string outputName(const std::string& path) { return isStandardOutput(path) ? "standard output" : path; }

Result<void> checkOutputTarget(const std::string& path) {
  if (path.empty()) return Error::input("the output file name is empty");
  if (isStandardOutput(path)) return core::success();
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return core::success();  // absent: it will be created
  if (!S_ISREG(st.st_mode))
    return Error::input("cannot write '" + path + "': it is " + kindOf(st.st_mode) + ", not a regular file");
  if ((st.st_mode & 0222) == 0)
    return Error::input("cannot write '" + path + "': the file is read-only (its mode has no write permission)");
  return core::success();
}

Result<std::string> makeTempPathBeside(const std::string& path) {
  if (auto ok = checkOutputTarget(path); !ok) return ok.error();
  std::error_code ec;
  const bool toStdout = isStandardOutput(path);
  const fs::path p(toStdout ? "knotbench-stdout" : path);
  const fs::path dir = toStdout ? fs::temp_directory_path(ec) : p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec))
    return Error::runtime("cannot write '" + path + "': folder '" + dir.string() + "' does not exist");
  // ".NAME.part-XXXXXX", NAME cut so that the whole fits NAME_MAX.
  const std::string suffix = ".part-XXXXXX";
  std::string name = p.filename().string();
  const std::size_t room = NAME_MAX - 1 - suffix.size();
  if (name.size() > room) name.resize(room);
  std::string tmpl = (dir / ("." + name + suffix)).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  const int fd = mkstemp(buf.data());
  if (fd < 0) return Error::runtime("cannot write '" + path + "': " + std::strerror(errno));
  // mkstemp makes the file private (0600); the final file keeps the mode of the one it
  // replaces, or gets the usual 0666 & ~umask.
  struct stat st {};
  mode_t mode = 0;
  if (toStdout) {
    mode = 0600;
  } else if (::stat(path.c_str(), &st) == 0) {
    mode = st.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  ::fchmod(fd, mode);
  ::close(fd);
  const std::string temp(buf.data());
  registerTemp(temp);
  return temp;
}

namespace {

// Copies a finished temporary file to standard output, then removes it.
Result<void> copyToStandardOutput(const std::string& temp) {
  std::FILE* in = std::fopen(temp.c_str(), "rb");
  bool ok = in != nullptr;
  std::vector<char> buf(1 << 16);
  std::fflush(stdout);
  while (ok) {
    const std::size_t n = std::fread(buf.data(), 1, buf.size(), in);
    if (n == 0) {
      ok = !std::ferror(in);
      break;
    }
    ok = std::fwrite(buf.data(), 1, n, stdout) == n;
  }
  if (in) std::fclose(in);
  ok = std::fflush(stdout) == 0 && ok;
  const std::string why = std::strerror(errno);
  discardTempFile(temp);
  if (!ok) return Error::runtime("cannot write to standard output: " + why);
  return core::success();
}

}  // namespace

Result<void> commitTempFile(const std::string& temp, const std::string& path) {
  if (isStandardOutput(path)) return copyToStandardOutput(temp);
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    discardTempFile(temp);
    return Error::runtime("cannot write '" + path + "': " + ec.message());
  }
  forgetTemp(temp);
  return core::success();
}

void discardTempFile(const std::string& temp) {
  std::error_code ec;
  fs::remove(temp, ec);
  forgetTemp(temp);
}

void removeTemporaryFilesNow() {
  for (int i = 0; i < kSlots; ++i)
    if (gUsed[i].load()) ::unlink(gTemps[i]);
}

}  // namespace knot::render
