#include "render/video_join.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "render/output_file.hpp"
#include "render/video_probe.hpp"
#include "render/video_writer.hpp"

extern "C" {
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
}

namespace knot::render {

using core::Error;
using core::Result;
namespace fs = std::filesystem;

namespace {

std::string avError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

// Quotes a path for a concat list ('…' with embedded quotes escaped).
std::string concatQuote(const std::string& path) {
  std::string q = "'";
  for (char c : path) {
    if (c == '\'') q += "'\\''";
    else q += c;
  }
  return q + "'";
}

}  // namespace

Result<int> joinVideos(const std::vector<std::string>& parts, const std::string& output) {
  if (parts.empty()) return Error::input("join: no parts given");
  auto kind = videoKindForPath(output);
  if (!kind) return kind.error();
  if (*kind != VideoKind::Mp4 && *kind != VideoKind::WebM)
    return Error::input("join: '" + output + "' must be .mp4 or .webm (join PNG frames by listing them together)");
  // Every part must match the first in codec, size and rate.
  VideoProbe first;
  // A part must be a video of the output's kind: H.264 for MP4, VP8/VP9 for WebM.
  const bool mp4 = *kind == VideoKind::Mp4;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    auto p = probeVideo(parts[i]);
    if (!p) return Error::input("join: '" + parts[i] + "' is not a video: " + p.error().message);
    const bool fits = mp4 ? p->codec == "h264" : (p->codec == "vp9" || p->codec == "vp8");
    if (!fits)
      return Error::input("join: '" + parts[i] + "' is not " + (mp4 ? "an H.264 (MP4)" : "a VP9 (WebM)") +
                          " video part (its stream is " + p->codec + ")");
    if (i == 0) {
      first = *p;
      continue;
    }
    if (p->codec != first.codec || p->width != first.width || p->height != first.height ||
        std::abs(p->fps - first.fps) > 1e-6)
      return Error::input("join: '" + parts[i] + "' (" + p->codec + " " + std::to_string(p->width) + "x" +
                          std::to_string(p->height) + ") does not match '" + parts[0] + "' (" + first.codec + " " +
                          std::to_string(first.width) + "x" + std::to_string(first.height) + ")");
  }
  // The concat demuxer reads a list file; it lives beside the output and is removed after.
  auto listPath = makeTempPathBeside(output);
  if (!listPath) return listPath.error();
  auto tmpOut = makeTempPathBeside(output);
  if (!tmpOut) {
    discardTempFile(*listPath);
    return tmpOut.error();
  }
  struct Cleanup {
    std::string list, out;
    AVFormatContext* in = nullptr;
    AVFormatContext* mux = nullptr;
    AVPacket* pkt = nullptr;
    ~Cleanup() {
      av_packet_free(&pkt);
      avformat_close_input(&in);
      if (mux) {
        if (mux->pb) avio_closep(&mux->pb);
        avformat_free_context(mux);
      }
      discardTempFile(list);
      if (!out.empty()) discardTempFile(out);
    }
  } c{*listPath, *tmpOut};
  {
    std::ofstream list(c.list);
    list << "ffconcat version 1.0\n";
    for (const std::string& p : parts) list << "file " << concatQuote(fs::absolute(p).string()) << '\n';
    if (!list) return Error::runtime("join: cannot write the list file beside '" + output + "'");
  }
  av_log_set_level(AV_LOG_ERROR);
  const AVInputFormat* concat = av_find_input_format("concat");
  if (!concat) return Error::runtime("join: this FFmpeg has no concat demuxer");
  AVDictionary* opts = nullptr;
  av_dict_set(&opts, "safe", "0", 0);
  int rc = avformat_open_input(&c.in, c.list.c_str(), concat, &opts);
  av_dict_free(&opts);
  if (rc < 0) return Error::runtime("join: cannot read the parts: " + avError(rc));
  rc = avformat_find_stream_info(c.in, nullptr);
  if (rc < 0) return Error::runtime("join: cannot read the parts: " + avError(rc));
  const int si = av_find_best_stream(c.in, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (si < 0) return Error::input("join: the parts hold no video stream");
  rc = avformat_alloc_output_context2(&c.mux, nullptr, *kind == VideoKind::Mp4 ? "mp4" : "webm", c.out.c_str());
  if (rc < 0) return Error::runtime("join: cannot create the muxer: " + avError(rc));
  c.mux->flags |= AVFMT_FLAG_BITEXACT;
  AVStream* in = c.in->streams[si];
  AVStream* st = avformat_new_stream(c.mux, nullptr);
  if (!st || avcodec_parameters_copy(st->codecpar, in->codecpar) < 0)
    return Error::runtime("join: cannot set up the output stream");
  st->codecpar->codec_tag = 0;
  st->time_base = in->time_base;
  st->avg_frame_rate = in->avg_frame_rate;
  rc = avio_open(&c.mux->pb, c.out.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) return Error::runtime("join: cannot open '" + c.out + "': " + avError(rc));
  AVDictionary* mopts = nullptr;
  if (*kind == VideoKind::Mp4) av_dict_set(&mopts, "movflags", "+faststart", 0);
  rc = avformat_write_header(c.mux, &mopts);
  av_dict_free(&mopts);
  if (rc < 0) return Error::runtime("join: cannot write the header: " + avError(rc));
  c.pkt = av_packet_alloc();
  int packets = 0;
  while ((rc = av_read_frame(c.in, c.pkt)) >= 0) {
    if (c.pkt->stream_index != si) {
      av_packet_unref(c.pkt);
      continue;
    }
    av_packet_rescale_ts(c.pkt, in->time_base, st->time_base);
    c.pkt->stream_index = st->index;
    c.pkt->pos = -1;
    rc = av_interleaved_write_frame(c.mux, c.pkt);
    if (rc < 0) return Error::runtime("join: writing a packet failed: " + avError(rc));
    ++packets;
  }
  if (rc != AVERROR_EOF) return Error::runtime("join: reading the parts failed: " + avError(rc));
  rc = av_write_trailer(c.mux);
  if (rc < 0) return Error::runtime("join: cannot write the trailer: " + avError(rc));
  avio_closep(&c.mux->pb);
  auto committed = commitTempFile(c.out, output);
  c.out.clear();
  if (!committed) return committed.error().prefixed("join: ");
  return packets;
}

}  // namespace knot::render
