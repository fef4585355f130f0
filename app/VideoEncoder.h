#pragma once

#include <sys/types.h>

#include <filesystem>
#include <memory>
#include <string>

#include "render/Image.h"

namespace pivot::app {

/// Frames piped to Debian's ffmpeg, which encodes them as H.264 into an MP4 (or whatever the
/// file's extension names). The file is written to a temporary name beside it and renamed
/// when the video is complete, so a failed or interrupted encode leaves no half file.
class VideoEncoder {
 public:
  /// Starts ffmpeg for frames of width x height at `fps`. Throws InputError when ffmpeg is
  /// not installed (naming the package) or cannot start.
  VideoEncoder(const std::filesystem::path& file, int width, int height, int fps);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// One frame, of the size given; throws InputError when ffmpeg has stopped.
  void write(const render::Image& frame);
  /// Ends the stream and waits for ffmpeg; throws InputError with its last words when it
  /// failed. Without finish() the video is dropped.
  void finish();

 private:
  std::filesystem::path file_, partial_, log_;
  int width_, height_;
  pid_t pid_ = -1;
  int pipe_ = -1;
};

}  // namespace pivot::app
