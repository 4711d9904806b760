#include "pvr/session/tin_request.hpp"

#include <unordered_map>

#include <nlohmann/json.hpp>

#include "pvr/core/error.hpp"
#include "pvr/session/session_settings.hpp"

namespace pvr {
namespace {

// The Greedy-Cuts / decimation stream: each new grid point gets the next
// number (first use, as TinWriter numbers them), and parts go out as they fill.
class TinPartSender : public TinStream {
 public:
  TinPartSender(Connection& out, std::uint32_t request_id, bool preview)
      : out_(out), id_(request_id), preview_(preview) {}

  bool wants_preview() const override { return preview_; }
  // An IMAGE frame of the request, numbered by its level: pvrsh shows it as a render's frame.
  void preview(const Image& image) override {
    flush();
    out_.send(make_frame(MessageType::Image, id_,
                         encode_image(part_.level, std::uint32_t(image.width()), std::uint32_t(image.height()),
                                      image.to_rgb8(), ImageEncoding::RleRgb8),
                         true));
  }

  void begin(const HeightField& dem, double epsilon, std::size_t level) override {
    part_ = {};
    part_.level = std::uint32_t(level);
    part_.epsilon = epsilon;
    part_.description = dem.description;
    part_.x0 = dem.x0, part_.y0 = dem.y0, part_.dx = dem.dx, part_.dy = dem.dy;
    dem_ = &dem;
    numbers_.clear();
    sent_in_level_ = false;
  }

  void triangle(glm::ivec2 a, glm::ivec2 b, glm::ivec2 c) override {
    part_.triangles.push_back({number(a), number(b), number(c)});
    if (part_.triangles.size() >= kTrianglesPerTinPart) flush();
  }

  void end(const std::string& stats_json) override {
    flush();
    levels_.push_back(nlohmann::json::parse(stats_json));
  }

  void finish() {
    out_.send(make_frame(MessageType::Status, id_, encode_text(nlohmann::json{{"levels", levels_}}.dump()), true));
  }

 private:
  std::uint32_t number(glm::ivec2 p) {
    const auto [it, added] = numbers_.emplace(grid_point_key(p), std::uint32_t(numbers_.size()));
    if (added) part_.vertices.push_back({p.x, p.y, dem_->at(p.x, p.y)});
    return it->second;
  }

  void flush() {
    if (part_.vertices.empty() && part_.triangles.empty() && sent_in_level_) return;
    out_.send(make_frame(MessageType::TinPart, id_, encode_tin_part(part_), true));
    sent_in_level_ = true;
    part_.first_vertex += std::uint32_t(part_.vertices.size());
    part_.vertices.clear();
    part_.triangles.clear();
  }

  Connection& out_;
  std::uint32_t id_;
  bool preview_;
  TinPartMessage part_;
  const HeightField* dem_ = nullptr;
  std::unordered_map<std::uint64_t, std::uint32_t> numbers_;
  nlohmann::json levels_ = nlohmann::json::array();
  bool sent_in_level_ = false;
};

}  // namespace

TinJob parse_tin_request(const OptionList& options) {
  TinJob job;
  job.quiet = true;
  std::vector<std::string> names;
  for (const Knob<TinJob>& k : tin_knobs().knobs())
    if (k.in(kSession) && !tin_knob_is_pvrsh_side(k.name)) names.push_back(k.option(true));
  for (const auto& [option, value] : options) {
    if (std::find(names.begin(), names.end(), option) == names.end())
      throw InputError("bad option \"" + option + "\": must be " + tcl_choice_list(names));
    tin_knobs().find(option.substr(1))->set(job, value, Spelling{option, true});
  }
  if (job.dem.empty()) throw InputError("tin needs -dem FILE");
  check_tin_levels(job, true);
  return job;
}

void stream_tin_job(const TinJob& job, Connection& out, std::uint32_t request_id) {
  TinPartSender sender(out, request_id, job.previews);
  run_tin_job(job, &sender);
  sender.finish();
}

}  // namespace pvr
