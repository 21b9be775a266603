#include "app/testing/subprocess.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>

extern char** environ;

namespace knot::app {

namespace {

using Clock = std::chrono::steady_clock;

// A started child and the read ends of its stdout and stderr pipes (-1 once at EOF).
struct Running {
  std::size_t index = 0;
  pid_t pid = -1;
  int fd[2] = {-1, -1};
  Clock::time_point started;
};

void closeFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// Starts spec with its stdout and stderr on fresh pipes; fills `startError` on failure.
bool start(const ProcessSpec& spec, Running& r, ProcessResult& result) {
  int outPipe[2], errPipe[2];
  if (::pipe2(outPipe, O_CLOEXEC) != 0) {
    result.startError = std::string("cannot create a pipe: ") + std::strerror(errno);
    return false;
  }
  if (::pipe2(errPipe, O_CLOEXEC) != 0) {
    result.startError = std::string("cannot create a pipe: ") + std::strerror(errno);
    ::close(outPipe[0]);
    ::close(outPipe[1]);
    return false;
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, outPipe[1], 1);
  posix_spawn_file_actions_adddup2(&fa, errPipe[1], 2);
  std::vector<char*> argv;
  for (const std::string& a : spec.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  r.started = Clock::now();
  const int rc =
      spec.argv.empty() ? EINVAL : posix_spawn(&r.pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(outPipe[1]);
  ::close(errPipe[1]);
  if (rc != 0) {
    result.startError =
        "cannot run '" + (spec.argv.empty() ? std::string() : spec.argv[0]) + "': " + std::strerror(rc);
    ::close(outPipe[0]);
    ::close(errPipe[0]);
    return false;
  }
  r.fd[0] = outPipe[0];
  r.fd[1] = errPipe[0];
  for (int fd : r.fd) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  return true;
}

// Reads what is available on `fd` into `into`; closes it at end of file.
void drain(int& fd, std::string& into) {
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n > 0) {
      into.append(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
    closeFd(fd);  // end of file, or an error reading it
    return;
  }
}

// Waits for the child, whose pipes are closed, and records how it ended.
void reap(Running& r, ProcessResult& result) {
  int status = 0;
  while (::waitpid(r.pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - r.started).count();
  if (WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
}

}  // namespace

std::vector<ProcessResult> runProcesses(const std::vector<ProcessSpec>& specs, int jobs,
                                        const std::function<void(std::size_t, const ProcessResult&)>& onDone,
                                        const std::function<bool()>& stop) {
  std::vector<ProcessResult> results(specs.size());
  std::vector<Running> running;
  std::size_t next = 0;
  bool stopping = false;
  const std::size_t limit = static_cast<std::size_t>(jobs < 1 ? 1 : jobs);
  while (next < specs.size() || !running.empty()) {
    if (!stopping && stop && stop()) {
      stopping = true;
      for (const Running& r : running) ::kill(r.pid, SIGTERM);
      for (; next < specs.size(); ++next) results[next].startError = "not started: interrupted";
    }
    while (next < specs.size() && running.size() < limit) {
      Running r;
      r.index = next;
      if (start(specs[next], r, results[next]))
        running.push_back(r);
      else if (onDone)
        onDone(next, results[next]);
      ++next;
    }
    if (running.empty()) continue;
    std::vector<pollfd> fds;
    for (const Running& r : running)
      for (int fd : r.fd)
        if (fd >= 0) fds.push_back({fd, POLLIN, 0});
    // Reads are non-blocking, so a failed poll only costs a short wait before trying again.
    // With `stop` to watch, wake up now and then to ask it.
    const int timeout = stop ? 100 : -1;
    if (!fds.empty() && ::poll(fds.data(), fds.size(), timeout) < 0 && errno != EINTR) ::usleep(10000);
    for (std::size_t i = 0; i < running.size();) {
      Running& r = running[i];
      ProcessResult& res = results[r.index];
      if (r.fd[0] >= 0) drain(r.fd[0], res.out);
      if (r.fd[1] >= 0) drain(r.fd[1], res.err);
      if (r.fd[0] >= 0 || r.fd[1] >= 0) {
        ++i;
        continue;
      }
      reap(r, res);
      if (onDone) onDone(r.index, res);
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
    }
  }
  return results;
}

std::string selfExecutable() {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("/proc/self/exe") : p.string();
}

}  // namespace knot::app
