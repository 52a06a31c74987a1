#pragma once
/// \file
/// Video through ffmpeg: raw RGB frames are piped to `ffmpeg -f rawvideo`, with no folder of
/// images in between. The file appears only when ffmpeg finishes cleanly.

#include <sys/types.h>
#include <memory>
#include <string>

#include "swarmbuild/output/files.hpp"
#include "swarmbuild/render/image.hpp"

namespace swarmbuild::render {

/// The full path of `program` found on PATH, or empty when it is not installed.
[[nodiscard]] std::string find_program(const std::string& program);

/// True when `path` ends in an extension VideoWriter can encode (.mp4, .mkv, .mov, .webm).
[[nodiscard]] bool video_extension_supported(const std::string& path);

/// Encodes frames of one size into `path` with ffmpeg (H.264, or VP9 for .webm).
class VideoWriter {
 public:
  /// Starts ffmpeg. Throws output::OutputError when it is missing or cannot be started.
  VideoWriter(const std::string& path, int width, int height, double fps);
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;
  /// Stops ffmpeg and removes the partial file unless close() succeeded.
  ~VideoWriter();
  /// Sends one frame. Precondition: it has the size given at construction.
  void write(const Raster& frame);
  /// Ends the stream and waits for ffmpeg; throws output::OutputError when it failed.
  void close();

 private:
  void abandon();
  /// ": " and the last line ffmpeg wrote to its stderr (kept from the user), or "".
  [[nodiscard]] std::string ffmpeg_said() const;
  std::string path_;
  /// The file ffmpeg writes, created exclusively beside the target (output/files.hpp).
  std::unique_ptr<output::TempFile> tmp_;
  int width_;
  int height_;
  int fd_ = -1;
  pid_t pid_ = -1;
  /// ffmpeg's stderr: a file in memory (memfd), read when it fails.
  int err_fd_ = -1;
  bool closed_ = false;
};

}  // namespace swarmbuild::render
