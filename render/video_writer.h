// H.264 MP4 through FFmpeg's libraries (libavformat muxer, libx264 encoder, libswscale
// RGB -> yuv420p), no shelling out. No FFmpeg header leaks out of this interface.
//
//   VideoWriter video("run.mp4", 1280, 720, 30.0);
//   for (...) video.AddFrameRgba(renderer.rgba().data());
//   video.Close();  // flushes the encoder and writes the trailer (the destructor does too)
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace heavesim::render {

class VideoWriter {
 public:
  /// Opens the file and the encoder. Width and height must be even (yuv420p) and fps in
  /// (0, 240]: std::invalid_argument otherwise; std::runtime_error with FFmpeg's message
  /// when the file or the encoder cannot be opened.
  /// preset and crf are libx264's (speed against size; 23 is x264's default quality).
  VideoWriter(const std::string& path_mp4, int width, int height, double fps, const std::string& preset = "veryfast",
              int crf = 23);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Queues one frame (width * height * 3 bytes of RGB, top row first; copied, so the
  /// caller may reuse its buffer at once). An encoder thread converts and encodes it;
  /// AddFrame waits when that thread is 3 frames behind, and rethrows its errors.
  void AddFrame(const uint8_t* rgb);
  /// The same from width * height * 4 bytes of RGBA (the alpha is ignored).
  void AddFrameRgba(const uint8_t* rgba);
  /// Encodes what is queued, flushes the encoder and writes the trailer; further frames
  /// are an error. Throws std::runtime_error with FFmpeg's message on failure.
  void Close();
  long frames_written() const;  // frames accepted by AddFrame

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What a video file holds, read back through libavformat (tests, checks).
struct VideoInfo {
  std::string codec;         // e.g. "h264"
  std::string pixel_format;  // e.g. "yuv420p"
  int width = 0, height = 0;
  long frames_in_header = 0;  // the container's frame count (mp4: from the sample table)
  long packets = 0;           // video packets counted by reading the file through
  double duration_s = 0.0;
  double fps = 0.0;
};

/// Throws std::runtime_error with FFmpeg's message if the file cannot be read.
VideoInfo ProbeVideo(const std::string& path);

/// Decodes the first frame of a video back to RGB (top row first), for checks of what
/// the encoder kept. Throws std::runtime_error as ProbeVideo.
std::vector<uint8_t> DecodeFirstFrameRgb(const std::string& path, int* width, int* height);

}  // namespace heavesim::render
