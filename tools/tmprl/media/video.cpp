#include "media/video.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <filesystem>

#include "commands.hpp"

namespace tmprl::cli {
namespace {

namespace fs = std::filesystem;

std::string averror(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

struct VideoEncoder::Impl {
  VideoOptions o;
  std::string part;
  bool gif = false;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  std::int64_t next_pts = 0;
  bool finished = false;

  void fail(const std::string& what, int code) {
    throw ExitError(1, "video " + o.file + ": " + what + (code < 0 ? ": " + averror(code) : ""));
  }
  // Sends a frame (or nullptr to flush) and writes every packet the encoder has ready.
  void send(AVFrame* f) {
    int rc = avcodec_send_frame(codec, f);
    if (rc < 0) fail("the encoder refused a frame", rc);
    while ((rc = avcodec_receive_packet(codec, packet)) >= 0) {
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      if ((rc = av_interleaved_write_frame(format, packet)) < 0) fail("cannot write a packet", rc);
    }
    if (rc != AVERROR(EAGAIN) && rc != AVERROR_EOF) fail("the encoder failed", rc);
  }
  ~Impl() {
    if (sws) sws_freeContext(sws);
    if (frame) av_frame_free(&frame);
    if (packet) av_packet_free(&packet);
    if (codec) avcodec_free_context(&codec);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
    if (!finished && !part.empty()) {
      std::error_code ec;
      fs::remove(part, ec);  // a video cut short is not left behind
    }
  }
};

VideoEncoder::VideoEncoder(const VideoOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.o = options;
  av_log_set_level(AV_LOG_ERROR);  // the encoder's statistics are not ours to print
  m.gif = endsWith(options.file, ".gif");
  if (options.width % 2 || options.height % 2)
    throw ExitError(2, "video size must be even, not " + std::to_string(options.width) + "x" +
                           std::to_string(options.height));
  if (fs::path(options.file).has_parent_path()) fs::create_directories(fs::path(options.file).parent_path());
  m.part = options.file + ".part";
  // The container from the real name; the bytes go to the .part file until finish().
  int rc = avformat_alloc_output_context2(&m.format, nullptr, m.gif ? "gif" : nullptr, options.file.c_str());
  if (rc < 0 || !m.format) m.fail("no container for this file name (use .mp4 or .gif)", rc);
  const AVCodec* enc = avcodec_find_encoder(m.gif ? AV_CODEC_ID_GIF : AV_CODEC_ID_H264);
  if (!enc) m.fail(std::string("this FFmpeg has no ") + (m.gif ? "GIF" : "H.264") + " encoder", 0);
  m.stream = avformat_new_stream(m.format, nullptr);
  m.codec = avcodec_alloc_context3(enc);
  if (!m.stream || !m.codec) m.fail("out of memory", 0);
  m.codec->width = options.width;
  m.codec->height = options.height;
  m.codec->time_base = AVRational{1, options.fps};
  m.codec->framerate = AVRational{options.fps, 1};
  m.codec->pix_fmt = m.gif ? AV_PIX_FMT_RGB8 : AV_PIX_FMT_YUV420P;
  if (!m.gif) {
    m.codec->gop_size = 2 * options.fps;
    m.codec->max_b_frames = 0;
    // One encoder thread: the same bytes on every machine (x264's output depends on its thread
    // count, which is otherwise the core count's), and a third of the memory (no frame threads
    // each holding their frames); the frames are drawn far slower than they are encoded.
    m.codec->thread_count = 1;
    av_opt_set(m.codec->priv_data, "preset", "veryfast", 0);
    av_opt_set(m.codec->priv_data, "tune", "animation", 0);
    av_opt_set(m.codec->priv_data, "crf", "23", 0);
    // A look-ahead of 3 frames, not veryfast's 10: x264 holds 20 MB less at 1280x720, and
    // a replay's frames change little from one to the next.
    av_opt_set(m.codec->priv_data, "x264-params", "rc-lookahead=3", 0);
  }
  if (m.format->oformat->flags & AVFMT_GLOBALHEADER) m.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if ((rc = avcodec_open2(m.codec, enc, nullptr)) < 0) m.fail("cannot open the encoder", rc);
  if ((rc = avcodec_parameters_from_context(m.stream->codecpar, m.codec)) < 0) m.fail("codec parameters", rc);
  m.stream->time_base = m.codec->time_base;
  if ((rc = avio_open(&m.format->pb, m.part.c_str(), AVIO_FLAG_WRITE)) < 0)
    m.fail("cannot write " + m.part, rc);
  if ((rc = avformat_write_header(m.format, nullptr)) < 0) m.fail("cannot write the header", rc);
  m.frame = av_frame_alloc();
  m.packet = av_packet_alloc();
  m.frame->format = m.codec->pix_fmt;
  m.frame->width = options.width;
  m.frame->height = options.height;
  if ((rc = av_frame_get_buffer(m.frame, 0)) < 0) m.fail("frame buffer", rc);
  m.sws = sws_getContext(options.width, options.height, AV_PIX_FMT_RGBA, options.width, options.height,
                         m.codec->pix_fmt, SWS_POINT, nullptr, nullptr, nullptr);
  if (!m.sws) m.fail("no colour conversion to the encoder's format", 0);
}

VideoEncoder::~VideoEncoder() = default;

std::string VideoEncoder::codecName() const {
  return impl_->codec->codec->name;
}

void VideoEncoder::add(const render::Image& img) {
  Impl& m = *impl_;
  if (img.width() != m.o.width || img.height() != m.o.height)
    m.fail("a frame of " + std::to_string(img.width()) + "x" + std::to_string(img.height()) + " in a " +
               std::to_string(m.o.width) + "x" + std::to_string(m.o.height) + " video",
           0);
  int rc = av_frame_make_writable(m.frame);
  if (rc < 0) m.fail("frame not writable", rc);
  const std::uint8_t* src[1] = {img.data()};
  const int stride[1] = {4 * img.width()};
  sws_scale(m.sws, src, stride, 0, img.height(), m.frame->data, m.frame->linesize);
  m.frame->pts = m.next_pts++;
  m.send(m.frame);
}

void VideoEncoder::finish() {
  Impl& m = *impl_;
  m.send(nullptr);
  int rc = av_write_trailer(m.format);
  if (rc < 0) m.fail("cannot write the trailer", rc);
  avio_closep(&m.format->pb);
  fs::rename(m.part, m.o.file);
  m.finished = true;
}

}  // namespace tmprl::cli
