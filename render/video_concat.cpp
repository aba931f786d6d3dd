// Video files joined end to end by copying their packets, after FFmpeg's
// doc/examples/remux.c: no frame is decoded or encoded again. Each part is
// one encoder's whole output, so it starts on a key frame, and parts made
// with the same settings carry the same codec headers (checked: a part
// whose stream differs is refused). A part's timestamps are moved to start
// where the one before it ended; within a part they are kept, so its
// frames' order and timing, B-frames included, are its own.
#include "render/video_concat.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include "render/libav_handles.hpp"
#include "render/output_target.hpp"
#include "render/render_error.hpp"

namespace micro3d::render {
namespace {

struct Part {
  std::string path, name;
  av::Input input;
  const AVStream* stream = nullptr;
};

Part open_part(const VideoPart& part) {
  const std::string& path = part.path;
  Part p{path, part.name.empty() ? path : part.name, nullptr, nullptr};
  AVFormatContext* input = nullptr;
  // "file:" keeps a name with a colon in it from being taken for a protocol.
  if (const int err = avformat_open_input(&input, ("file:" + path).c_str(), nullptr, nullptr);
      err < 0)
    throw BadInput(path + ": cannot open the video: " + av::error_text(err));
  p.input.reset(input);
  if (const int err = avformat_find_stream_info(input, nullptr); err < 0)
    throw BadInput(path + ": cannot read the video's streams: " + av::error_text(err));
  if (input->nb_streams != 1 || input->streams[0]->codecpar->codec_type != AVMEDIA_TYPE_VIDEO)
    throw BadInput(path + ": has " + std::to_string(input->nb_streams) +
                   " streams, not one video stream");
  p.stream = input->streams[0];
  return p;
}

// What two parts must share to be one stream: "" when they do, else what
// differs.
std::string difference(const AVStream& a, const AVStream& b) {
  const AVCodecParameters &x = *a.codecpar, &y = *b.codecpar;
  if (x.codec_id != y.codec_id) return "codec";
  if (x.width != y.width || x.height != y.height)
    return "frame size (" + std::to_string(y.width) + "x" + std::to_string(y.height) + " against " +
           std::to_string(x.width) + "x" + std::to_string(x.height) + ")";
  if (x.format != y.format) return "pixel format";
  if (av_cmp_q(a.time_base, b.time_base) != 0) return "time base";
  if (av_cmp_q(a.avg_frame_rate, b.avg_frame_rate) != 0) return "frame rate";
  if (x.extradata_size != y.extradata_size ||
      (x.extradata_size > 0 && std::memcmp(x.extradata, y.extradata, x.extradata_size) != 0))
    return "encoding (codec headers)";
  return "";
}

}  // namespace

void concat_videos(const std::vector<VideoPart>& parts, const std::string& path,
                   const ConcatTarget& target) {
  if (parts.empty()) throw BadInput(path + ": no videos to join");
  std::vector<Part> in;
  for (const VideoPart& p : parts) {
    in.push_back(open_part(p));
    const std::string differs = difference(*in.front().stream, *in.back().stream);
    if (!differs.empty())
      throw BadInput(in.back().name + ": cannot follow " + in.front().name + " in one video: its " +
                     differs + " differs");
  }

  const std::unique_ptr<AtomicFile> file = create_output(path, target.extension);
  const std::string url = "file:" + file->temporary_path();
  auto fail = [&](int code, const std::string& what) {
    if (code < 0) throw RenderFailure(path + ": " + what + ": " + av::error_text(code));
  };
  AVFormatContext* output = nullptr;
  fail(avformat_alloc_output_context2(&output, nullptr, target.muxer.c_str(), url.c_str()),
       "cannot set up the " + target.muxer + " muxer");
  av::Output out(output);
  AVStream* stream = avformat_new_stream(output, nullptr);
  if (!stream) throw RenderFailure(path + ": cannot add the video stream");
  const AVStream& first = *in.front().stream;
  fail(avcodec_parameters_copy(stream->codecpar, first.codecpar), "cannot copy the stream");
  stream->codecpar->codec_tag = 0;  // the muxer's own tag for the codec
  stream->time_base = first.time_base;
  stream->avg_frame_rate = first.avg_frame_rate;
  fail(avio_open(&output->pb, url.c_str(), AVIO_FLAG_WRITE), "cannot create the file");
  AVDictionary* options = nullptr;
  for (const auto& [key, value] : target.muxer_options)
    av_dict_set(&options, key.c_str(), value.c_str(), 0);
  const int header = avformat_write_header(output, &options);
  av_dict_free(&options);
  fail(header, "cannot write the " + target.muxer + " header");

  av::Packet packet(av_packet_alloc());
  if (!packet) throw RenderFailure(path + ": cannot allocate a packet");
  // In the parts' time base: where the next part starts, and the last
  // decoding time written (each must be later than the one before).
  std::int64_t start = 0, last_dts = std::numeric_limits<std::int64_t>::min();
  for (Part& p : in) {
    std::int64_t end = start;
    for (int err; (err = av_read_frame(p.input.get(), packet.get())) != AVERROR_EOF;) {
      if (err < 0) throw BadInput(p.name + ": cannot read a packet: " + av::error_text(err));
      if (packet->pts == AV_NOPTS_VALUE || packet->dts == AV_NOPTS_VALUE)
        throw BadInput(p.name + ": a packet has no timestamp");
      packet->pts += start, packet->dts += start;
      if (packet->dts <= last_dts)
        throw BadInput(p.name + ": its first frames would decode before the last of the " +
                       "video before (a different B-frame delay)");
      last_dts = packet->dts;
      end = std::max(end, packet->pts + packet->duration);
      av_packet_rescale_ts(packet.get(), first.time_base, stream->time_base);
      packet->stream_index = stream->index;
      packet->pos = -1;
      fail(av_interleaved_write_frame(output, packet.get()), "cannot write a packet");
    }
    start = end;
  }
  fail(av_write_trailer(output), "cannot finish the file");
  fail(avio_closep(&output->pb), "cannot close the file");
  file->commit();
}

}  // namespace micro3d::render
