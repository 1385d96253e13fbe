#include "render/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <vector>

namespace heavesim::render {

namespace {

std::string AvError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

void Ok(int code, const std::string& what) {
  if (code < 0) throw std::runtime_error("video: " + what + ": " + AvError(code));
}

}  // namespace

struct VideoWriter::Impl {
  std::string path;
  int w = 0, h = 0;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  long next_pts = 0;
  bool header_written = false, closed = false;

  // frames wait here for the encoder thread, which owns every FFmpeg call after the
  // header: rendering the next frame overlaps with converting and encoding this one
  static constexpr std::size_t kMaxQueued = 3;
  std::thread worker;
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<std::vector<uint8_t>> queue, spare;
  bool stopping = false;
  std::exception_ptr error;
  long frames_added = 0;

  ~Impl() {
    StopWorker();
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  // hands every packet the encoder has ready to the muxer
  void Drain() {
    for (;;) {
      const int rc = avcodec_receive_packet(codec, packet);
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
      Ok(rc, "encoding " + path);
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      Ok(av_interleaved_write_frame(format, packet), "writing " + path);
    }
  }

  // BGR (swapped by AddFrame) -> yuv420p, then into the encoder
  void Encode(const std::vector<uint8_t>& bgr) {
    Ok(av_frame_make_writable(frame), "frame buffer");
    const uint8_t* src[1] = {bgr.data()};
    const int src_stride[1] = {3 * w};
    sws_scale(sws, src, src_stride, 0, h, frame->data, frame->linesize);
    frame->pts = next_pts++;
    Ok(avcodec_send_frame(codec, frame), "encoding " + path);
    Drain();
  }

  // copies an RGB (3 bytes a pixel) or RGBA (4) frame into the queue
  void Queue(const uint8_t* rgb, int bytes_per_pixel) {
    Impl& v = *this;
    if (v.closed) throw std::logic_error("video: AddFrame after Close on " + v.path);
    std::vector<uint8_t> buffer;
    {
      // wait for room (the encoder is at most kMaxQueued frames behind)
      std::unique_lock<std::mutex> lock(v.mutex);
      v.changed.wait(lock, [&] { return v.queue.size() < Impl::kMaxQueued || v.error; });
      if (v.error) std::rethrow_exception(v.error);
      if (!v.spare.empty()) {
        buffer = std::move(v.spare.back());
        v.spare.pop_back();
      }
    }
    // the copy swaps R and B on the way: swscale's BGR24 -> yuv420p path is its fast
    // special case (about 4x faster than RGB24 through the general scaler, FFmpeg 5.1)
    const std::size_t pixels = static_cast<std::size_t>(v.w) * v.h;
    buffer.resize(3 * pixels);
    uint8_t* dst = buffer.data();
    auto swap = [&](auto stride) {  // the stride as a constant, so the loop vectorises
      for (std::size_t k = 0; k < pixels; ++k, dst += 3, rgb += decltype(stride)::value)
        dst[0] = rgb[2], dst[1] = rgb[1], dst[2] = rgb[0];
    };
    if (bytes_per_pixel == 4)
      swap(std::integral_constant<int, 4>{});
    else
      swap(std::integral_constant<int, 3>{});
    {
      std::lock_guard<std::mutex> lock(v.mutex);
      v.queue.push_back(std::move(buffer));
      ++v.frames_added;
    }
    v.changed.notify_all();
  }

  void Work() {
    for (;;) {
      std::vector<uint8_t> rgb;
      {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [&] { return !queue.empty() || stopping; });
        if (queue.empty()) return;
        rgb = std::move(queue.front());
        queue.pop_front();
      }
      try {
        Encode(rgb);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        error = std::current_exception();
        queue.clear();
        changed.notify_all();
        return;
      }
      std::lock_guard<std::mutex> lock(mutex);
      spare.push_back(std::move(rgb));
      changed.notify_all();
    }
  }

  void StopWorker() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      stopping = true;
    }
    changed.notify_all();
    if (worker.joinable()) worker.join();
  }
};

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps, const std::string& preset, int crf)
    : impl_(std::make_unique<Impl>()) {
  Impl& v = *impl_;
  if (width < 16 || height < 16 || width % 2 || height % 2)
    throw std::invalid_argument("video: width and height must be even and >= 16 (yuv420p), got " +
                                std::to_string(width) + "x" + std::to_string(height));
  if (!(fps > 0 && fps <= 240))
    throw std::invalid_argument("video: fps must be in (0, 240], got " + std::to_string(fps));
  static const char* kPresets[] = {"ultrafast", "superfast", "veryfast", "faster",   "fast",
                                   "medium",    "slow",      "slower",   "veryslow", "placebo"};
  if (std::find(std::begin(kPresets), std::end(kPresets), preset) == std::end(kPresets))
    throw std::invalid_argument("video: unknown libx264 preset '" + preset +
                                "' (ultrafast, superfast, veryfast, faster, fast, medium, slow, slower, veryslow)");
  if (crf < 0 || crf > 51) throw std::invalid_argument("video: crf must be 0..51, got " + std::to_string(crf));
  v.path = path;
  v.w = width, v.h = height;
  // libx264 prints its settings and statistics at FFmpeg's default level: keep a
  // progress bar clean, unless the program chose a level of its own
  if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_WARNING);

  // the MP4 container, its H.264 stream and the libx264 encoder
  Ok(avformat_alloc_output_context2(&v.format, nullptr, "mp4", path.c_str()), "mp4 muxer for " + path);
  const AVCodec* encoder = avcodec_find_encoder_by_name("libx264");
  if (!encoder) throw std::runtime_error("video: FFmpeg has no libx264 encoder");
  v.stream = avformat_new_stream(v.format, nullptr);
  v.codec = avcodec_alloc_context3(encoder);
  if (!v.stream || !v.codec) throw std::runtime_error("video: out of memory");
  const AVRational rate = av_d2q(fps, 100000);
  v.codec->width = width;
  v.codec->height = height;
  v.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  v.codec->time_base = av_inv_q(rate);
  v.codec->framerate = rate;
  v.codec->gop_size = static_cast<int>(std::lround(fps * 2));  // a key frame every 2 s: seekable
  v.codec->max_b_frames = 2;
  if (v.format->oformat->flags & AVFMT_GLOBALHEADER) v.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  // the default "veryfast" keeps a 2-core machine ahead of real time at x264's default quality
  av_opt_set(v.codec->priv_data, "preset", preset.c_str(), 0);
  av_opt_set_int(v.codec->priv_data, "crf", crf, 0);
  // libx264 on the encoder thread alone: that thread already overlaps encoding with the next
  // frame's drawing, and x264's own frame threads only contend with llvmpipe's for the cores
  // (12 % more frames per second at 720p on 2 cores, docs/rendering.md "Speed"); one thread
  // also makes the stream the same bytes on any machine, where frame threads follow its cores
  v.codec->thread_count = 1;
  Ok(avcodec_open2(v.codec, encoder, nullptr), "opening libx264");
  Ok(avcodec_parameters_from_context(v.stream->codecpar, v.codec), "stream parameters");
  v.stream->time_base = v.codec->time_base;
  v.stream->avg_frame_rate = rate;

  Ok(avio_open(&v.format->pb, path.c_str(), AVIO_FLAG_WRITE), "opening " + path);
  Ok(avformat_write_header(v.format, nullptr), "writing the header of " + path);
  v.header_written = true;

  // the frame the encoder reads, and the RGB -> yuv420p converter
  v.frame = av_frame_alloc();
  v.packet = av_packet_alloc();
  if (!v.frame || !v.packet) throw std::runtime_error("video: out of memory");
  v.frame->format = AV_PIX_FMT_YUV420P;
  v.frame->width = width;
  v.frame->height = height;
  Ok(av_frame_get_buffer(v.frame, 0), "frame buffer");
  v.sws = sws_getContext(width, height, AV_PIX_FMT_BGR24, width, height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr,
                         nullptr, nullptr);
  if (!v.sws) throw std::runtime_error("video: swscale BGR24 -> yuv420p unavailable");
  v.worker = std::thread([&v] { v.Work(); });
}

VideoWriter::~VideoWriter() {
  try {
    Close();
  } catch (...) {
    // a destructor must not throw; Close() reports errors to callers that call it
  }
}

void VideoWriter::AddFrame(const uint8_t* rgb) { impl_->Queue(rgb, 3); }
void VideoWriter::AddFrameRgba(const uint8_t* rgba) { impl_->Queue(rgba, 4); }

void VideoWriter::Close() {
  Impl& v = *impl_;
  if (v.closed || !v.header_written) return;
  v.closed = true;
  // the queued frames first, then the encoder's delayed ones, then the trailer (mp4 index)
  v.StopWorker();
  if (v.error) std::rethrow_exception(v.error);
  Ok(avcodec_send_frame(v.codec, nullptr), "flushing " + v.path);
  v.Drain();
  Ok(av_write_trailer(v.format), "writing the trailer of " + v.path);
  Ok(avio_closep(&v.format->pb), "closing " + v.path);
}

long VideoWriter::frames_written() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->frames_added;
}

VideoInfo ProbeVideo(const std::string& path) {
  AVFormatContext* format = nullptr;
  Ok(avformat_open_input(&format, path.c_str(), nullptr, nullptr), "opening " + path);
  struct Closer {
    AVFormatContext** f;
    ~Closer() { avformat_close_input(f); }
  } closer{&format};
  Ok(avformat_find_stream_info(format, nullptr), "reading the streams of " + path);
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  Ok(index, "finding a video stream in " + path);
  const AVStream* stream = format->streams[index];
  VideoInfo info;
  info.codec = avcodec_get_name(stream->codecpar->codec_id);
  const char* pix = av_get_pix_fmt_name(static_cast<AVPixelFormat>(stream->codecpar->format));
  info.pixel_format = pix ? pix : "";
  info.width = stream->codecpar->width;
  info.height = stream->codecpar->height;
  info.frames_in_header = stream->nb_frames;
  info.fps = av_q2d(stream->avg_frame_rate);
  if (stream->duration != AV_NOPTS_VALUE) info.duration_s = stream->duration * av_q2d(stream->time_base);
  // count the packets: one per frame for a video stream
  AVPacket* packet = av_packet_alloc();
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == index) ++info.packets;
    av_packet_unref(packet);
  }
  av_packet_free(&packet);
  return info;
}

std::vector<uint8_t> DecodeFirstFrameRgb(const std::string& path, int* width, int* height) {
  AVFormatContext* format = nullptr;
  Ok(avformat_open_input(&format, path.c_str(), nullptr, nullptr), "opening " + path);
  AVCodecContext* decoder = nullptr;
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* sws = nullptr;
  struct Cleanup {
    AVFormatContext** f;
    AVCodecContext** d;
    AVPacket** p;
    AVFrame** fr;
    SwsContext** s;
    ~Cleanup() {
      sws_freeContext(*s);
      av_frame_free(fr);
      av_packet_free(p);
      avcodec_free_context(d);
      avformat_close_input(f);
    }
  } cleanup{&format, &decoder, &packet, &frame, &sws};
  Ok(avformat_find_stream_info(format, nullptr), "reading the streams of " + path);
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  Ok(index, "finding a video stream in " + path);
  const AVCodec* codec = avcodec_find_decoder(format->streams[index]->codecpar->codec_id);
  if (!codec) throw std::runtime_error("video: no decoder for " + path);
  decoder = avcodec_alloc_context3(codec);
  Ok(avcodec_parameters_to_context(decoder, format->streams[index]->codecpar), "decoder parameters");
  Ok(avcodec_open2(decoder, codec, nullptr), "opening the decoder");
  // feed packets until the decoder gives a frame (then drain at the end of the file)
  bool got = false;
  while (!got) {
    const int rc = av_read_frame(format, packet);
    if (rc < 0) {
      avcodec_send_packet(decoder, nullptr);
    } else if (packet->stream_index != index) {
      av_packet_unref(packet);
      continue;
    } else {
      Ok(avcodec_send_packet(decoder, packet), "decoding " + path);
      av_packet_unref(packet);
    }
    const int r = avcodec_receive_frame(decoder, frame);
    if (r == 0)
      got = true;
    else if (r != AVERROR(EAGAIN))
      Ok(r < 0 ? r : AVERROR_EOF, "decoding " + path);
    if (!got && rc < 0 && r == AVERROR(EAGAIN)) throw std::runtime_error("video: no frame in " + path);
  }
  *width = frame->width;
  *height = frame->height;
  sws = sws_getContext(frame->width, frame->height, static_cast<AVPixelFormat>(frame->format), frame->width,
                       frame->height, AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (!sws) throw std::runtime_error("video: swscale to RGB24 unavailable");
  std::vector<uint8_t> rgb(static_cast<std::size_t>(frame->width) * frame->height * 3);
  uint8_t* dst[1] = {rgb.data()};
  const int dst_stride[1] = {3 * frame->width};
  sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, dst_stride);
  return rgb;
}

}  // namespace heavesim::render
