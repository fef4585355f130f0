#include "VideoEncoder.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "error/InputError.h"

extern char** environ;

namespace pivot::app {

namespace {

std::string lastLines(const std::filesystem::path& log, int n) {
  std::ifstream in(log);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  std::string out;
  for (std::size_t i = lines.size() > static_cast<std::size_t>(n) ? lines.size() - n : 0;
       i < lines.size(); ++i) {
    if (!out.empty()) out += "; ";
    out += lines[i];
  }
  return out;
}

// The program's path through PATH, as posix_spawnp would find it; empty when it is not there.
std::filesystem::path onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::filesystem::path candidate =
        std::filesystem::path(dir.empty() ? "." : dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

}  // namespace

VideoEncoder::VideoEncoder(const std::filesystem::path& file, int width, int height, int fps)
    : file_(file), width_(width), height_(height) {
  const std::filesystem::path ffmpeg = onPath("ffmpeg");
  if (ffmpeg.empty())
    throw InputError(file.string() +
                     ": ffmpeg is not installed; install Debian's package ffmpeg "
                     "(apt-get install ffmpeg) to write videos");
  std::error_code ec;
  const std::filesystem::path folder = file.parent_path().empty() ? "." : file.parent_path();
  if (!std::filesystem::is_directory(folder, ec))
    throw InputError(file.string() + ": cannot write: no folder " + folder.string());
  // ffmpeg picks the container from the extension; the partial file keeps it.
  std::string hidden = ".";
  hidden += file.stem().string();
  partial_ = file.parent_path() / (hidden + ".partial" + file.extension().string());
  log_ = file.parent_path() / (hidden + ".ffmpeg.log");
  int fds[2];
  if (::pipe(fds) != 0) throw InputError(file.string() + ": cannot make a pipe to ffmpeg");
  ::fcntl(fds[1], F_SETFD, FD_CLOEXEC);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log_.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = std::to_string(fps);
  // H.264 needs even sizes: the scale filter rounds down by at most one pixel.
  std::vector<std::string> args{"ffmpeg",
                                "-hide_banner",
                                "-loglevel",
                                "error",
                                "-y",
                                "-f",
                                "rawvideo",
                                "-pix_fmt",
                                "rgba",
                                "-s",
                                size,
                                "-r",
                                rate,
                                "-i",
                                "-",
                                "-vf",
                                "scale=trunc(iw/2)*2:trunc(ih/2)*2",
                                "-c:v",
                                "libx264",
                                "-pix_fmt",
                                "yuv420p",
                                "-movflags",
                                "+faststart",
                                partial_.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int err = ::posix_spawn(&pid_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (err != 0) {
    ::close(fds[1]);
    std::filesystem::remove(log_, ec);
    pid_ = -1;
    throw InputError(file.string() + ": cannot start " + ffmpeg.string() + ": " +
                     std::strerror(err));
  }
  pipe_ = fds[1];
  // A stopped ffmpeg must show as a write error, not kill us.
  ::signal(SIGPIPE, SIG_IGN);
}

VideoEncoder::~VideoEncoder() {
  if (pipe_ >= 0) ::close(pipe_);
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  std::error_code ec;
  std::filesystem::remove(partial_, ec);
  std::filesystem::remove(log_, ec);
}

void VideoEncoder::write(const render::Image& frame) {
  if (frame.width != width_ || frame.height != height_)
    throw InputError(file_.string() + ": a frame of another size");
  const std::uint8_t* p = frame.rgba.data();
  std::size_t left = frame.rgba.size();
  while (left > 0) {
    const ssize_t n = ::write(pipe_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(pipe_);
      pipe_ = -1;
      int status = 0;
      ::waitpid(pid_, &status, 0);
      pid_ = -1;
      throw InputError(file_.string() + ": ffmpeg stopped: " + lastLines(log_, 3));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

void VideoEncoder::finish() {
  ::close(pipe_);
  pipe_ = -1;
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw InputError(file_.string() + ": ffmpeg failed: " + lastLines(log_, 3));
  std::error_code ec;
  std::filesystem::rename(partial_, file_, ec);
  if (ec) throw InputError(file_.string() + ": cannot move the video into place: " + ec.message());
}

}  // namespace pivot::app
