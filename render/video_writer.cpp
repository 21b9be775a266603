#include "render/video_writer.hpp"

#include "render/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <unordered_map>

#include "render/gif_palette.hpp"
#include "render/png_sequence.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace knot::render {

namespace fs = std::filesystem;
using core::Error;
using core::Result;

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  std::string tail = s.substr(s.size() - suffix.size());
  std::transform(tail.begin(), tail.end(), tail.begin(), [](unsigned char c) { return std::tolower(c); });
  return tail == suffix;
}

std::string avError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

// Counts the integer conversions of a template ("%%" is a literal percent).
struct TemplateScan {
  int conversions = 0;
  bool bad = false;
};

TemplateScan scanTemplate(const std::string& p) {
  TemplateScan s;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] != '%') continue;
    if (i + 1 < p.size() && p[i + 1] == '%') {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < p.size() && (p[j] == '0' || p[j] == '-' || p[j] == '+' || p[j] == ' ')) ++j;
    while (j < p.size() && std::isdigit(static_cast<unsigned char>(p[j]))) ++j;
    if (j < p.size() && (p[j] == 'd' || p[j] == 'i' || p[j] == 'u')) {
      ++s.conversions;
      i = j;
    } else {
      s.bad = true;
    }
  }
  return s;
}

}  // namespace

Result<VideoKind> videoKindForPath(const std::string& path) {
  if (isStandardOutput(path)) return VideoKind::Mp4;  // or VideoOptions::standardOutputKind
  const TemplateScan scan = scanTemplate(path);
  if (scan.bad)
    return Error::input("output '" + path + "': only %d-style frame numbers (%d, %04d) are allowed in a template");
  if (scan.conversions > 1)
    return Error::input("output '" + path + "': a frame template needs exactly one %d, not " +
                        std::to_string(scan.conversions));
  if (scan.conversions == 1) {
    if (!endsWith(path, ".png"))
      return Error::input("output '" + path + "': frame templates must end in .png (e.g. frames/%04d.png)");
    return VideoKind::PngSequence;
  }
  if (endsWith(path, ".mp4")) return VideoKind::Mp4;
  if (endsWith(path, ".gif")) return VideoKind::Gif;
  if (endsWith(path, ".webm")) return VideoKind::WebM;
  if (endsWith(path, ".png"))
    return Error::input("output '" + path + "': an animation to PNG needs a frame template such as frames/%04d.png");
  return Error::input("output '" + path + "': unknown animation format (use .mp4, .gif, .webm or a frames/%04d.png template)");
}

const char* videoKindName(VideoKind kind) {
  switch (kind) {
    case VideoKind::PngSequence: return "png";
    case VideoKind::Mp4: return "mp4";
    case VideoKind::Gif: return "gif";
    case VideoKind::WebM: return "webm";
  }
  return "png";
}

const std::vector<std::string>& h264Presets() {
  static const std::vector<std::string> presets = {"ultrafast", "superfast", "veryfast", "faster", "fast",
                                                   "medium",    "slow",      "slower",   "veryslow", "placebo"};
  return presets;
}

Result<std::string> expandFrameTemplate(const std::string& pattern, int n) {
  const TemplateScan scan = scanTemplate(pattern);
  if (scan.bad || scan.conversions != 1)
    return Error::input("frame template '" + pattern + "' needs exactly one %d conversion");
  std::vector<char> buf(pattern.size() + 64);
  // The template was checked above to hold exactly one integer conversion.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
  const int len = std::snprintf(buf.data(), buf.size(), pattern.c_str(), n);
#pragma GCC diagnostic pop
  if (len < 0 || static_cast<std::size_t>(len) >= buf.size())
    return Error::input("frame template '" + pattern + "' could not be expanded");
  return std::string(buf.data(), static_cast<std::size_t>(len));
}


namespace {

// One libavformat output with one video stream, written to a temporary file.
class AvOutput {
 public:
  ~AvOutput() { release(); }

  // Opens muxer `muxer` on a temporary file beside `finalPath` with encoder `codecName`.
  Result<void> open(const std::string& finalPath, const char* muxer, const char* codecName,
                    AVPixelFormat pixFmt, const VideoOptions& o, const char* what) {
    finalPath_ = finalPath;
    const AVCodec* codec = avcodec_find_encoder_by_name(codecName);
    if (!codec) return Error::runtime(std::string(what) + ": encoder '" + codecName + "' is not available in this FFmpeg");
    auto tmp = makeTempPathBeside(finalPath);
    if (!tmp) return tmp.error();
    tmpPath_ = *tmp;
    int rc = avformat_alloc_output_context2(&fmt_, nullptr, muxer, tmpPath_.c_str());
    if (rc < 0 || !fmt_) return fail(what, "cannot create the muxer", rc);
    fmt_->flags |= AVFMT_FLAG_BITEXACT;
    enc_ = avcodec_alloc_context3(codec);
    if (!enc_) return fail(what, "cannot allocate the encoder", AVERROR(ENOMEM));
    const AVRational rate = av_d2q(o.fps, 100000);
    enc_->width = o.width;
    enc_->height = o.height;
    enc_->pix_fmt = pixFmt;
    enc_->time_base = av_inv_q(rate);
    enc_->framerate = rate;
    enc_->sample_aspect_ratio = AVRational{1, 1};
    enc_->thread_count = 1;  // determinism: one encoder thread
    enc_->flags |= AV_CODEC_FLAG_BITEXACT;
    if (fmt_->oformat->flags & AVFMT_GLOBALHEADER) enc_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    if (pixFmt == AV_PIX_FMT_YUV420P) {
      enc_->color_range = AVCOL_RANGE_MPEG;
      enc_->colorspace = AVCOL_SPC_BT709;
      enc_->color_primaries = AVCOL_PRI_BT709;
      enc_->color_trc = AVCOL_TRC_BT709;
    }
    timeBase_ = enc_->time_base;
    return core::success();
  }

  AVCodecContext* encoder() { return enc_; }

  // Opens the encoder with `opts` and writes the header.
  Result<void> start(AVDictionary** opts, AVDictionary** muxOpts, const char* what) {
    int rc = avcodec_open2(enc_, enc_->codec, opts);
    if (rc < 0) return fail(what, "cannot open the encoder", rc);
    stream_ = avformat_new_stream(fmt_, nullptr);
    if (!stream_) return fail(what, "cannot add a stream", AVERROR(ENOMEM));
    stream_->time_base = enc_->time_base;
    stream_->avg_frame_rate = enc_->framerate;
    rc = avcodec_parameters_from_context(stream_->codecpar, enc_);
    if (rc < 0) return fail(what, "cannot copy the encoder parameters", rc);
    rc = avio_open(&fmt_->pb, tmpPath_.c_str(), AVIO_FLAG_WRITE);
    if (rc < 0) return fail(what, "cannot open the temporary file", rc);
    rc = avformat_write_header(fmt_, muxOpts);
    if (rc < 0) return fail(what, "cannot write the header", rc);
    pkt_ = av_packet_alloc();
    if (!pkt_) return fail(what, "cannot allocate a packet", AVERROR(ENOMEM));
    return core::success();
  }

  // Sends a frame (nullptr flushes) and writes every packet the encoder returns.
  Result<void> send(AVFrame* frame, const char* what) {
    if (frame) frame->pts = nextPts_++;
    int rc = avcodec_send_frame(enc_, frame);
    if (rc < 0) return fail(what, "encoding failed", rc);
    for (;;) {
      rc = avcodec_receive_packet(enc_, pkt_);
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) break;
      if (rc < 0) return fail(what, "encoding failed", rc);
      if (pkt_->duration == 0) pkt_->duration = 1;
      av_packet_rescale_ts(pkt_, timeBase_, stream_->time_base);
      pkt_->stream_index = stream_->index;
      rc = av_interleaved_write_frame(fmt_, pkt_);
      if (rc < 0) return fail(what, "writing a packet failed", rc);
    }
    return core::success();
  }

  // Flushes the encoder, writes the trailer, closes and renames the file into place.
  Result<void> finish(const char* what) {
    auto flushed = send(nullptr, what);
    if (!flushed) return flushed;
    int rc = av_write_trailer(fmt_);
    if (rc < 0) return fail(what, "cannot write the trailer", rc);
    rc = avio_closep(&fmt_->pb);
    if (rc < 0) return fail(what, "cannot close the file", rc);
    auto committed = commitTempFile(tmpPath_, finalPath_);
    tmpPath_.clear();
    release();
    return committed;
  }

  // Frees everything and removes the temporary file.
  void release() {
    if (pkt_) av_packet_free(&pkt_);
    if (enc_) avcodec_free_context(&enc_);
    if (fmt_) {
      if (fmt_->pb) avio_closep(&fmt_->pb);
      avformat_free_context(fmt_);
      fmt_ = nullptr;
    }
    if (!tmpPath_.empty()) {
      discardTempFile(tmpPath_);
      tmpPath_.clear();
    }
  }

 private:
  Error fail(const char* what, const std::string& msg, int rc) {
    std::string m = std::string(what) + " '" + finalPath_ + "': " + msg;
    if (rc < 0) m += " (" + avError(rc) + ")";
    release();
    return Error::runtime(m);
  }

  std::string finalPath_, tmpPath_;
  AVFormatContext* fmt_ = nullptr;
  AVCodecContext* enc_ = nullptr;
  AVStream* stream_ = nullptr;
  AVPacket* pkt_ = nullptr;
  AVRational timeBase_{1, 30};
  std::int64_t nextPts_ = 0;
};

Result<void> checkFrame(const FrameView& f, const VideoOptions& o, const std::string& path) {
  if (!f.rgba || f.width != o.width || f.height != o.height)
    return Error::internal("VideoWriter::write(): frame of " + std::to_string(f.width) + "x" +
                           std::to_string(f.height) + " for '" + path + "' which is " +
                           std::to_string(o.width) + "x" + std::to_string(o.height));
  return core::success();
}

// MP4 (H.264) and WebM (VP9): RGBA -> yuv420p (BT.709, limited range) with swscale.
class YuvVideoWriter : public VideoWriter {
 public:
  YuvVideoWriter(VideoKind kind, std::string path, VideoOptions o)
      : VideoWriter(kind, std::move(path)), o_(std::move(o)) {}
  ~YuvVideoWriter() override { abort(); }

  Result<void> init() {
    const bool mp4 = kind_ == VideoKind::Mp4;
    const char* what = mp4 ? "MP4" : "WebM";
    auto opened = out_.open(path_, mp4 ? "mp4" : "webm", mp4 ? "libx264" : "libvpx-vp9",
                            AV_PIX_FMT_YUV420P, o_, what);
    if (!opened) return opened;
    AVDictionary* opts = nullptr;
    AVDictionary* mux = nullptr;
    if (mp4) {
      av_dict_set(&opts, "preset", o_.h264Preset.c_str(), 0);
      av_dict_set(&opts, "crf", std::to_string(o_.h264Crf).c_str(), 0);
      av_dict_set(&opts, "profile", "high", 0);
      av_dict_set(&opts, "x264-params", "sync-lookahead=0:sliced-threads=0:lookahead-threads=1:mbtree=0", 0);
      // To standard output: fragmented MP4, which a pipe can play as it arrives.
      av_dict_set(&mux, "movflags", isStandardOutput(path_) ? "+frag_keyframe+empty_moov+default_base_moof" : "+faststart", 0);
      out_.encoder()->gop_size = static_cast<int>(std::lround(std::max(1.0, o_.fps * 2)));
    } else {
      av_dict_set(&opts, "crf", std::to_string(o_.vp9Crf).c_str(), 0);
      av_dict_set(&opts, "b", "0", 0);
      av_dict_set(&opts, "deadline", "good", 0);
      av_dict_set(&opts, "cpu-used", "4", 0);
      av_dict_set(&opts, "row-mt", "0", 0);
      out_.encoder()->gop_size = static_cast<int>(std::lround(std::max(1.0, o_.fps * 2)));
    }
    auto started = out_.start(&opts, &mux, what);
    av_dict_free(&opts);
    av_dict_free(&mux);
    if (!started) return started;
    sws_ = sws_getContext(o_.width, o_.height, AV_PIX_FMT_RGBA, o_.width, o_.height, AV_PIX_FMT_YUV420P,
                          SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INP, nullptr, nullptr, nullptr);
    if (!sws_) return Error::runtime(std::string(what) + " '" + path_ + "': cannot create the colour converter");
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(sws_, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
    rgba_ = av_frame_alloc();
    if (!rgba_) return Error::runtime(std::string(what) + ": out of memory");
    rgba_->format = AV_PIX_FMT_RGBA;
    rgba_->width = o_.width;
    rgba_->height = o_.height + 1;  // one spare row of zeros below the picture
    if (av_frame_get_buffer(rgba_, 64) < 0) return Error::runtime(std::string(what) + ": out of memory");
    std::memset(rgba_->buf[0]->data, 0, rgba_->buf[0]->size);
    frame_ = av_frame_alloc();
    if (!frame_) return Error::runtime(std::string(what) + ": out of memory");
    frame_->format = AV_PIX_FMT_YUV420P;
    frame_->width = o_.width;
    frame_->height = o_.height;
    if (av_frame_get_buffer(frame_, 0) < 0) return Error::runtime(std::string(what) + ": out of memory");
    for (int i = 0; i < AV_NUM_DATA_POINTERS && frame_->buf[i]; ++i) std::memset(frame_->buf[i]->data, 0, frame_->buf[i]->size);
    open_ = true;
    return core::success();
  }

  Result<void> write(int, const FrameView& f) override {
    const char* what = kind_ == VideoKind::Mp4 ? "MP4" : "WebM";
    if (!open_) return Error::internal("VideoWriter::write(): '" + path_ + "' is not open");
    auto ok = checkFrame(f, o_, path_);
    if (!ok) return ok;
    if (!av_frame_is_writable(frame_)) {
      // The encoder still holds the last picture: take a fresh one, zeroed, because
      // av_frame_make_writable copies only the visible pixels and leaves the padding
      // between row width and line size uninitialised, which the encoder reads.
      av_frame_unref(frame_);
      frame_->format = AV_PIX_FMT_YUV420P;
      frame_->width = o_.width;
      frame_->height = o_.height;
      if (av_frame_get_buffer(frame_, 0) < 0) return Error::runtime(std::string(what) + ": out of memory");
      for (int i = 0; i < AV_NUM_DATA_POINTERS && frame_->buf[i]; ++i)
        std::memset(frame_->buf[i]->data, 0, frame_->buf[i]->size);
    }
    // swscale may read a little past the end of each input row, so the frame is copied
    // into a padded buffer whose padding stays zero: the output never depends on whatever
    // memory follows the caller's pixels.
    for (int y = 0; y < f.height; ++y)
      std::memcpy(rgba_->data[0] + std::size_t(y) * rgba_->linesize[0], f.rgba + std::size_t(y) * f.width * 4,
                  std::size_t(f.width) * 4);
    sws_scale(sws_, rgba_->data, rgba_->linesize, 0, f.height, frame_->data, frame_->linesize);
    auto sent = out_.send(frame_, what);
    if (!sent) {
      abort();
      return sent;
    }
    ++frames_;
    return core::success();
  }

  Result<std::vector<std::string>> finish() override {
    const char* what = kind_ == VideoKind::Mp4 ? "MP4" : "WebM";
    if (!open_) return Error::internal("VideoWriter::finish(): '" + path_ + "' is not open");
    if (frames_ == 0) {
      abort();
      return Error::input(std::string(what) + " '" + path_ + "': no frames to write");
    }
    auto done = out_.finish(what);
    freeConverter();
    open_ = false;
    if (!done) return done.error();
    return std::vector<std::string>{path_};
  }

  void abort() override {
    out_.release();
    freeConverter();
    open_ = false;
  }

 private:
  void freeConverter() {
    if (sws_) sws_freeContext(sws_);
    sws_ = nullptr;
    if (frame_) av_frame_free(&frame_);
    if (rgba_) av_frame_free(&rgba_);
  }

  VideoOptions o_;
  AvOutput out_;
  SwsContext* sws_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVFrame* rgba_ = nullptr;  // padded copy of the input frame
  bool open_ = false;
};

// GIF: the first pass spools every frame (RGB, in an anonymous temporary file) and builds
// a colour histogram; finish() builds one palette from it by median cut, then the second
// pass maps each frame to it (gif_palette.hpp) and encodes PAL8 frames.
class GifVideoWriter : public VideoWriter {
 public:
  GifVideoWriter(std::string path, VideoOptions o) : VideoWriter(VideoKind::Gif, std::move(path)), o_(std::move(o)) {}
  ~GifVideoWriter() override { abort(); }

  Result<void> init() {
    if (o_.gifColors < 2 || o_.gifColors > 256)
      return Error::input("GIF '" + path_ + "': colours must be between 2 and 256");
    // Checks the folder and encoder now, so a bad path fails before any frame is rendered.
    auto opened = out_.open(path_, "gif", "gif", AV_PIX_FMT_PAL8, o_, "GIF");
    if (!opened) return opened;
    spool_ = std::tmpfile();
    if (!spool_) {
      out_.release();
      return Error::runtime("GIF '" + path_ + "': cannot create a temporary spool file: " + std::strerror(errno));
    }
    open_ = true;
    return core::success();
  }

  Result<void> write(int, const FrameView& f) override {
    if (!open_) return Error::internal("VideoWriter::write(): '" + path_ + "' is not open");
    auto ok = checkFrame(f, o_, path_);
    if (!ok) return ok;
    rgb_.resize(std::size_t(f.width) * f.height * 3);
    for (std::size_t i = 0, n = std::size_t(f.width) * f.height; i < n; ++i) {
      rgb_[3 * i] = f.rgba[4 * i];
      rgb_[3 * i + 1] = f.rgba[4 * i + 1];
      rgb_[3 * i + 2] = f.rgba[4 * i + 2];
    }
    histogram_.add(rgb_.data(), std::size_t(f.width) * f.height);
    if (std::fwrite(rgb_.data(), 1, rgb_.size(), spool_) != rgb_.size()) {
      abort();
      return Error::runtime("GIF '" + path_ + "': cannot spool frame (disk full?)");
    }
    ++frames_;
    return core::success();
  }

  Result<std::vector<std::string>> finish() override {
    if (!open_) return Error::internal("VideoWriter::finish(): '" + path_ + "' is not open");
    if (frames_ == 0) {
      abort();
      return Error::input("GIF '" + path_ + "': no frames to write");
    }
    // Pass 2: one palette for the whole animation (the last entry stays transparent, so
    // the encoder can leave unchanged pixels out of each frame).
    const GifPalette palette = histogram_.buildPalette(o_.gifColors - 1);
    GifMapper mapper(palette, o_.gifDither);
    AVDictionary* opts = nullptr;
    AVDictionary* mux = nullptr;
    av_dict_set(&mux, "loop", "0", 0);
    auto started = out_.start(&opts, &mux, "GIF");
    av_dict_free(&opts);
    av_dict_free(&mux);
    if (!started) return finishFailed(started.error());
    AVFrame* frame = av_frame_alloc();
    if (!frame) return finishFailed(Error::runtime("GIF: out of memory"));
    frame->format = AV_PIX_FMT_PAL8;
    frame->width = o_.width;
    frame->height = o_.height;
    if (av_frame_get_buffer(frame, 0) < 0) {
      av_frame_free(&frame);
      return finishFailed(Error::runtime("GIF: out of memory"));
    }
    std::rewind(spool_);
    const std::size_t bytes = std::size_t(o_.width) * o_.height * 3;
    rgb_.resize(bytes);
    std::vector<std::uint8_t> indices(std::size_t(o_.width) * o_.height);
    for (int n = 0; n < frames_; ++n) {
      if (std::fread(rgb_.data(), 1, bytes, spool_) != bytes) {
        av_frame_free(&frame);
        return finishFailed(Error::runtime("GIF '" + path_ + "': cannot read the spooled frames back"));
      }
      mapper.map(rgb_.data(), o_.width, o_.height, indices.data());
      if (av_frame_make_writable(frame) < 0) {
        av_frame_free(&frame);
        return finishFailed(Error::runtime("GIF: out of memory"));
      }
      for (int y = 0; y < o_.height; ++y)
        std::memcpy(frame->data[0] + std::size_t(y) * frame->linesize[0], indices.data() + std::size_t(y) * o_.width,
                    std::size_t(o_.width));
      auto* pal = reinterpret_cast<std::uint32_t*>(frame->data[1]);
      for (int i = 0; i < 256; ++i) pal[i] = palette.argb(i);
      auto sent = out_.send(frame, "GIF");
      if (!sent) {
        av_frame_free(&frame);
        return finishFailed(sent.error());
      }
    }
    av_frame_free(&frame);
    auto done = out_.finish("GIF");
    closeSpool();
    open_ = false;
    if (!done) return done.error();
    return std::vector<std::string>{path_};
  }

  void abort() override {
    out_.release();
    closeSpool();
    open_ = false;
  }

 private:
  Result<std::vector<std::string>> finishFailed(Error e) {
    abort();
    return e;
  }
  void closeSpool() {
    if (spool_) std::fclose(spool_);
    spool_ = nullptr;
  }

  VideoOptions o_;
  AvOutput out_;
  std::FILE* spool_ = nullptr;  // removed by the OS when closed or when the process ends
  GifHistogram histogram_;
  std::vector<std::uint8_t> rgb_;
  bool open_ = false;
};

}  // namespace

Result<std::unique_ptr<VideoWriter>> VideoWriter::open(const std::string& path, const VideoOptions& options) {
  auto kind = isStandardOutput(path) ? Result<VideoKind>(options.standardOutputKind) : videoKindForPath(path);
  if (!kind) return kind.error();
  if (*kind == VideoKind::PngSequence && isStandardOutput(path))
    return Error::input("output '-': PNG frames are files; standard output takes one video (mp4, gif or webm)");
  if (options.width < 1 || options.height < 1 || options.width > 16384 || options.height > 16384)
    return Error::input("output '" + path + "': size " + std::to_string(options.width) + "x" +
                        std::to_string(options.height) + " is not a usable image size");
  if (!(options.fps > 0) || !std::isfinite(options.fps) || options.fps > 1000)
    return Error::input("output '" + path + "': fps must be between 0 and 1000");
  if (*kind == VideoKind::Mp4) {
    const auto& presets = h264Presets();
    if (std::find(presets.begin(), presets.end(), options.h264Preset) == presets.end()) {
      std::string list;
      for (const std::string& p : presets) list += (list.empty() ? "" : ", ") + p;
      return Error::input("output '" + path + "': unknown x264 preset '" + options.h264Preset + "' (use one of " + list + ")");
    }
  }
  av_log_set_level(AV_LOG_ERROR);
  switch (*kind) {
    case VideoKind::PngSequence:
      return openPngSequence(path, options);
    case VideoKind::Mp4:
    case VideoKind::WebM: {
      if (options.width % 2 || options.height % 2) {
        const int w = options.width & ~1, h = options.height & ~1;
        return Error::input(std::string(*kind == VideoKind::Mp4 ? "MP4 (H.264" : "WebM (VP9") +
                            " yuv420p) needs an even width and height, and " + std::to_string(options.width) +
                            "x" + std::to_string(options.height) + " is not; use e.g. --size " +
                            std::to_string(std::max(2, w)) + "x" + std::to_string(std::max(2, h)));
      }
      auto w = std::make_unique<YuvVideoWriter>(*kind, path, options);
      auto ok = w->init();
      if (!ok) return ok.error();
      return std::unique_ptr<VideoWriter>(std::move(w));
    }
    case VideoKind::Gif: {
      auto w = std::make_unique<GifVideoWriter>(path, options);
      auto ok = w->init();
      if (!ok) return ok.error();
      return std::unique_ptr<VideoWriter>(std::move(w));
    }
  }
  return Error::internal("VideoWriter::open(): unknown kind");
}

}  // namespace knot::render
