#include "render/video_probe.hpp"

#include <cstring>
#include <functional>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

namespace knot::render {

using core::Error;
using core::Result;

namespace {

std::string avError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

// Demuxes and decodes the first video stream, calling `onFrame` for each decoded frame
// until it returns false.
Result<VideoProbe> decodeAll(const std::string& path, const std::function<bool(const AVFrame&)>& onFrame) {
  AVFormatContext* fmt = nullptr;
  int rc = avformat_open_input(&fmt, path.c_str(), nullptr, nullptr);
  if (rc < 0) return Error::runtime("cannot open video '" + path + "': " + avError(rc));
  struct Cleanup {
    AVFormatContext** fmt;
    AVCodecContext* dec = nullptr;
    AVPacket* pkt = nullptr;
    AVFrame* frame = nullptr;
    ~Cleanup() {
      av_frame_free(&frame);
      av_packet_free(&pkt);
      avcodec_free_context(&dec);
      avformat_close_input(fmt);
    }
  } c{&fmt};
  rc = avformat_find_stream_info(fmt, nullptr);
  if (rc < 0) return Error::runtime("cannot read video '" + path + "': " + avError(rc));
  const AVCodec* codec = nullptr;
  const int si = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (si < 0 || !codec) return Error::runtime("video '" + path + "' has no decodable video stream");
  AVStream* st = fmt->streams[si];
  c.dec = avcodec_alloc_context3(codec);
  if (!c.dec || avcodec_parameters_to_context(c.dec, st->codecpar) < 0)
    return Error::runtime("cannot set up the decoder for '" + path + "'");
  c.dec->thread_count = 1;
  rc = avcodec_open2(c.dec, codec, nullptr);
  if (rc < 0) return Error::runtime("cannot open the decoder for '" + path + "': " + avError(rc));
  VideoProbe p;
  p.container = fmt->iformat->name;
  p.codec = codec->name;
  p.width = st->codecpar->width;
  p.height = st->codecpar->height;
  p.fps = st->avg_frame_rate.den ? av_q2d(st->avg_frame_rate) : 0;
  c.pkt = av_packet_alloc();
  c.frame = av_frame_alloc();
  bool more = true;
  std::int64_t lastEnd = 0;
  auto drain = [&]() -> Result<void> {
    for (;;) {
      int r = avcodec_receive_frame(c.dec, c.frame);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return core::success();
      if (r < 0) return Error::runtime("decoding '" + path + "' failed: " + avError(r));
      ++p.frames;
      if (p.pixelFormat.empty()) {
        const char* name = av_get_pix_fmt_name(static_cast<AVPixelFormat>(c.frame->format));
        p.pixelFormat = name ? name : "";
      }
      const std::int64_t pts = c.frame->best_effort_timestamp;
      if (pts != AV_NOPTS_VALUE) lastEnd = std::max(lastEnd, pts + std::max<std::int64_t>(c.frame->pkt_duration, 0));
      if (more) more = onFrame(*c.frame);
      av_frame_unref(c.frame);
    }
  };
  while (more && av_read_frame(fmt, c.pkt) >= 0) {
    if (c.pkt->stream_index == si) {
      rc = avcodec_send_packet(c.dec, c.pkt);
      av_packet_unref(c.pkt);
      if (rc < 0) return Error::runtime("decoding '" + path + "' failed: " + avError(rc));
      auto d = drain();
      if (!d) return d.error();
    } else {
      av_packet_unref(c.pkt);
    }
  }
  if (more) {
    avcodec_send_packet(c.dec, nullptr);
    auto d = drain();
    if (!d) return d.error();
  }
  p.duration = static_cast<double>(lastEnd) * av_q2d(st->time_base);
  return p;
}

}  // namespace

Result<VideoProbe> probeVideo(const std::string& path) {
  return decodeAll(path, [](const AVFrame&) { return true; });
}

Result<std::vector<std::vector<std::uint8_t>>> decodeVideoFrames(const std::string& path, int maxFrames,
                                                                 VideoProbe* probe) {
  std::vector<std::vector<std::uint8_t>> frames;
  SwsContext* sws = nullptr;
  auto r = decodeAll(path, [&](const AVFrame& f) {
    std::vector<std::uint8_t> rgba(std::size_t(f.width) * f.height * 4);
    if (f.format == AV_PIX_FMT_RGBA) {
      // Already RGBA (PNG): copy the rows exactly.
      for (int y = 0; y < f.height; ++y)
        std::memcpy(rgba.data() + std::size_t(y) * f.width * 4, f.data[0] + std::size_t(y) * f.linesize[0],
                    std::size_t(f.width) * 4);
      frames.push_back(std::move(rgba));
      return maxFrames < 0 || static_cast<int>(frames.size()) < maxFrames;
    }
    sws = sws_getCachedContext(sws, f.width, f.height, static_cast<AVPixelFormat>(f.format), f.width, f.height,
                               AV_PIX_FMT_RGBA, SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr,
                               nullptr, nullptr);
    if (!sws) return false;
    if (f.colorspace == AVCOL_SPC_BT709) {
      const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
      sws_setColorspaceDetails(sws, bt709, f.color_range == AVCOL_RANGE_JPEG, bt709, 1, 0, 1 << 16, 1 << 16);
    }
    std::uint8_t* dst[1] = {rgba.data()};
    const int dstStride[1] = {4 * f.width};
    sws_scale(sws, f.data, f.linesize, 0, f.height, dst, dstStride);
    frames.push_back(std::move(rgba));
    return maxFrames < 0 || static_cast<int>(frames.size()) < maxFrames;
  });
  sws_freeContext(sws);
  if (!r) return r.error();
  if (probe) {
    *probe = *r;
    probe->frames = static_cast<int>(frames.size());
  }
  return frames;
}

}  // namespace knot::render
