#include "sim/render/video_encoder.h"
#include "src/common/errors.h"


#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace mrms::render {

namespace {

// ffmpeg's error output can be long; the end says what went wrong
std::string last_lines(const std::string& text, int max_lines) {
  std::size_t pos = text.size();
  while (pos > 0 && (text[pos - 1] == '\n' || text[pos - 1] == '\r')) {
    --pos;
  }
  const std::size_t end = pos;
  int lines = 0;
  while (pos > 0) {
    if (text[pos - 1] == '\n' && ++lines == max_lines) {
      break;
    }
    --pos;
  }
  return text.substr(pos, end - pos);
}

// "12.5" rather than "12.500000"; ffmpeg accepts decimal frame rates
std::string format_rate(double fps) {
  std::ostringstream out;
  out.precision(12);
  out << fps;
  return out.str();
}

}  // namespace

ToolStatus VideoEncoder::check_encoder_available(const std::string& ffmpeg) {
  ToolStatus status;
  const std::filesystem::path found = find_executable(ffmpeg);
  if (found.empty()) {
    status.message = "'" + ffmpeg + "' not found on PATH; install the Debian package ffmpeg";
    return status;
  }
  const ProcessExit result = run_process({found.string(), "-hide_banner", "-encoders"});
  if (!result.succeeded()) {
    status.message = found.string() + " -encoders failed (" + result.describe() + "): " +
                     last_lines(result.stderr_text, 3);
    return status;
  }
  // encoder lines look like " V....D libx264   libx264 H.264 / AVC ..."
  std::istringstream lines(result.stdout_text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string flags;
    std::string name;
    fields >> flags >> name;
    if (name == "libx264" && !flags.empty() && flags[0] == 'V') {
      status.available = true;
      status.message = found.string() + " with libx264";
      return status;
    }
  }
  status.message = found.string() + " has no libx264 encoder (ffmpeg -encoders does not list it)";
  return status;
}

VideoEncoder::VideoEncoder(const std::filesystem::path& output, const VideoOptions& options)
    : output_(output), options_(options) {
  check_even_frame_size(options.width_px, options.height_px);
  if (!(options.fps > 0.0 && std::isfinite(options.fps))) {
    throw std::invalid_argument("VideoOptions.fps: expected a positive frame rate, got " +
                                std::to_string(options.fps));
  }
  if (options.crf < 0 || options.crf > 51) {
    throw std::invalid_argument("VideoOptions.crf: expected 0..51, got " + std::to_string(options.crf));
  }
  if (options.encoder_threads < 1 || options.encoder_threads > 64) {
    throw std::invalid_argument("VideoOptions.encoder_threads: expected 1..64, got " +
                                std::to_string(options.encoder_threads));
  }
  if (output.empty() || !output.has_filename()) {
    throw std::invalid_argument("VideoEncoder: expected an output file path, got '" +
                                output.string() + "'");
  }
  partial_ = std::make_unique<StagedFile>(output, ".mp4");

  const std::string size = std::to_string(options.width_px) + "x" + std::to_string(options.height_px);
  const std::vector<std::string> argv = {
      options.ffmpeg, "-hide_banner", "-loglevel", "error", "-nostdin",
      // input: raw frames on stdin
      "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size, "-r", format_rate(options.fps), "-i", "-",
      // output: H.264 in yuv420p for players, index at the front for streaming
      "-an", "-c:v", "libx264", "-preset", options.preset, "-crf", std::to_string(options.crf),
      "-threads", std::to_string(options.encoder_threads),
      "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4",
      // -y only on our own reserved temporary file
      "-y", partial_->partial().string()};
  try {
    ffmpeg_ = std::make_unique<PipedProcess>(argv);
  } catch (const std::runtime_error& error) {
    throw ExternalToolError(std::string("VideoEncoder: ") + error.what() +
                            " (is the Debian package ffmpeg installed?)");
  }
}

VideoEncoder::~VideoEncoder() {
  if (ffmpeg_) {
    ffmpeg_->terminate();
    ffmpeg_.reset();
  }
  // partial_ removes the unfinished file
}

void VideoEncoder::fail(const std::string& what) {
  std::string detail;
  if (ffmpeg_) {
    const ProcessExit result = ffmpeg_->finish();
    detail = " (ffmpeg " + result.describe() + ")";
    const std::string tail = last_lines(result.stderr_text, 5);
    if (!tail.empty()) {
      detail += ": " + tail;
    }
    ffmpeg_.reset();
  }
  partial_->discard();
  throw ExternalToolError("VideoEncoder: " + what + " for " + output_.string() + detail);
}

void VideoEncoder::write_frame(const Image& frame) {
  if (!ffmpeg_) {
    throw std::runtime_error("VideoEncoder: write_frame after finish or failure for " + output_.string());
  }
  check_image_consistent(frame);
  if (frame.width != options_.width_px || frame.height != options_.height_px) {
    throw std::invalid_argument("VideoEncoder::write_frame: expected a " +
                                std::to_string(options_.width_px) + "x" +
                                std::to_string(options_.height_px) + " frame, got " +
                                std::to_string(frame.width) + "x" + std::to_string(frame.height));
  }
  if (!ffmpeg_->write_all(frame.rgb.data(), frame.rgb.size())) {
    fail("ffmpeg stopped reading frames (broken pipe) after " + std::to_string(frames_written_) +
         " frames");
  }
  ++frames_written_;
}

void VideoEncoder::finish() {
  if (!ffmpeg_) {
    throw std::runtime_error("VideoEncoder: finish called twice or after a failure for " +
                             output_.string());
  }
  if (frames_written_ == 0) {
    fail("no frames were written");
  }
  const ProcessExit result = ffmpeg_->finish();
  ffmpeg_.reset();
  if (!result.succeeded()) {
    partial_->discard();
    throw ExternalToolError("VideoEncoder: ffmpeg failed for " + output_.string() + " (" +
                            result.describe() + "): " + last_lines(result.stderr_text, 5));
  }
  try {
    partial_->commit();
  } catch (const OutputError& error) {
    throw OutputError(std::string("VideoEncoder: ") + error.what());
  }
}

}  // namespace mrms::render
