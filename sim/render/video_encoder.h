#ifndef MRMS_SIM_RENDER_VIDEO_ENCODER_H_
#define MRMS_SIM_RENDER_VIDEO_ENCODER_H_

// Writing RGB frames to an H.264 MP4 file by piping them to an ffmpeg child process.

#include <filesystem>
#include <memory>
#include <string>

#include "sim/render/image.h"
#include "src/common/staged_output.h"
#include "sim/render/subprocess.h"

namespace mrms::render {

// Encoding settings. Sizes must be even (yuv420p).
struct VideoOptions {
  int width_px{640};
  int height_px{480};
  double fps{30.0};               // output frame rate [frames/s]
  int crf{20};                    // x264 constant rate factor: 0 lossless .. 51 worst
  std::string preset{"veryfast"};  // x264 speed/size trade-off
  // x264's threads. Its output depends on the thread count, so a fixed count keeps a clip's
  // bytes the same on every machine and whatever else runs; clips are made side by side
  // (one encoder each), so one thread per encoder loses little.
  int encoder_threads{1};
  std::string ffmpeg{"ffmpeg"};    // program name (searched on PATH) or path
};

// H.264 MP4 writer. Frames go to a hidden temporary file next to the output, which
// finish() renames onto the output path only when ffmpeg succeeded, so an existing file
// at that path is never left half-overwritten. Not thread-safe; one writer per clip.
class VideoEncoder {
 public:
  // Checks that `ffmpeg` is on PATH and lists the libx264 encoder, so a tool can fail
  // before any simulation starts.
  static ToolStatus check_encoder_available(const std::string& ffmpeg = "ffmpeg");

  // Starts ffmpeg writing to a temporary file in output's directory. Throws
  // std::invalid_argument for bad options (naming the field) and std::runtime_error if
  // the directory is not writable or ffmpeg cannot be started.
  VideoEncoder(const std::filesystem::path& output, const VideoOptions& options);

  // Abandons an unfinished clip: stops ffmpeg and deletes the temporary file.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Appends one frame (top-row-first RGB of the configured size). Throws
  // std::invalid_argument for a wrong size and std::runtime_error if ffmpeg has stopped
  // reading (broken pipe), with ffmpeg's exit status and last error lines.
  void write_frame(const Image& frame);

  // Closes the stream, waits for ffmpeg and moves the file into place. Throws
  // std::runtime_error (and removes the temporary file) if ffmpeg failed or no frame was
  // written.
  void finish();

  int frames_written() const { return frames_written_; }
  const std::filesystem::path& output() const { return output_; }

 private:
  [[noreturn]] void fail(const std::string& what);

  std::filesystem::path output_;
  std::unique_ptr<StagedFile> partial_;  // where ffmpeg writes until finish()
  VideoOptions options_;
  std::unique_ptr<PipedProcess> ffmpeg_;
  int frames_written_{0};
};

}  // namespace mrms::render

#endif  // MRMS_SIM_RENDER_VIDEO_ENCODER_H_
