#pragma once
// Video files from rendered frames, through FFmpeg's libraries (libavcodec, libavformat,
// libswscale): H.264 in an MP4 (or any container the file name says), or an animated GIF.
// No program is run; the encoder is called in-process.

#include <memory>
#include <string>

#include "tmprl/render/image.hpp"

namespace tmprl::cli {

struct VideoOptions {
  std::string file;  ///< .mp4 (H.264) or .gif
  int width = 1280, height = 720;
  int fps = 30;  ///< video frames per second
};

class VideoEncoder {
 public:
  /// Opens the file for writing (as FILE.part; finish() renames it). Throws ExitError.
  explicit VideoEncoder(const VideoOptions& options);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;
  /// One frame, of the options' size.
  void add(const render::Image& frame);
  /// Flushes the encoder, writes the trailer, and moves the file into place.
  void finish();
  /// The encoder's name, e.g. "libx264".
  std::string codecName() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tmprl::cli
