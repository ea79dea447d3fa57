#include "uavtrack/recording/bag_recording.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include "uavtrack/core/saturated_time.hpp"

namespace uavtrack::recording {

namespace {
constexpr int kOffsetMessages = 50;                     // messages the receive-time offset looks at
constexpr std::int64_t kDefaultPeriodNs = 100'000'000;  // livox_ros_driver's 10 Hz
}  // namespace

ConnectionSchema schema_of(const BagConnection& c) {
  ConnectionSchema s;
  s.parsed = parse_message_definition(c.type, c.definition);
  if (!s.parsed.error.empty()) return s;
  s.points = point_message_kind(s.parsed.schema);
  if (s.points == PointMessageKind::livox_custom)
    s.custom = custom_point_layout(s.parsed.schema, s.layout_error);
  return s;
}

std::string describe_point_schema(const BagConnection& c, const ConnectionSchema& s) {
  if (s.points == PointMessageKind::livox_custom && s.custom)
    return c.type + ": " + s.custom->describe();
  if (s.points == PointMessageKind::point_cloud2) return c.type + ": fields declared per cloud";
  return c.type;
}

BagRecording::BagRecording(const std::string& path, const std::string& topic)
    : path_(path), file_(path), reader_(file_, path) {
  if (!file_.ok()) {
    error_ = file_.error();
    return;
  }
  if (!reader_.open()) {
    error_ = reader_.error();
    return;
  }
  if (reader_.indexed() && reader_.read_index(index_)) {
    choose_topic_from_index(topic);
  } else {
    topic_ = topic;  // unindexed: the first LiDAR connection met, unless one was named
  }
}

bool BagRecording::choose_topic_from_index(const std::string& topic) {
  std::set<std::string> lidar, all;
  std::map<std::string, std::uint64_t> counts;
  for (const auto& [id, c] : reader_.connections()) {
    all.insert(c.topic + " (" + c.type + ")");
    counts[c.topic] += index_.messages.count(id) ? index_.messages.at(id) : 0;
    if (schema(c).points != PointMessageKind::none) lidar.insert(c.topic);
  }
  const auto listing = [&] {
    std::string s;
    for (const auto& t : all) s += (s.empty() ? "" : ", ") + t;
    return s.empty() ? std::string("none") : s;
  };
  if (!topic.empty()) {
    bool found = false;
    for (const auto& [id, c] : reader_.connections())
      if (c.topic == topic) {
        found = true;
        if (schema(c).points == PointMessageKind::none) {
          error_ = path_ + ": topic " + topic + " holds " + c.type +
                   ", not LiDAR points (livox_ros_driver/CustomMsg or sensor_msgs/PointCloud2)";
          return false;
        }
      }
    if (!found) {
      usage_error_ = true;
      error_ = path_ + ": no topic " + topic + " in the bag; it holds " + listing();
      return false;
    }
    topic_ = topic;
  } else if (lidar.empty()) {
    error_ = path_ +
             ": no LiDAR topic (livox_ros_driver/CustomMsg or sensor_msgs/PointCloud2) in "
             "the bag; it holds " +
             listing();
    return false;
  } else if (lidar.size() > 1) {
    usage_error_ = true;
    std::string names;
    for (const auto& t : lidar)
      names += (names.empty() ? "" : ", ") + t + " (" + std::to_string(counts[t]) + " messages)";
    error_ = path_ + ": several LiDAR topics: " + names + "; choose one with --topic";
    return false;
  } else {
    topic_ = *lidar.begin();
  }
  if (counts[topic_] == 0) {
    error_ = path_ + ": topic " + topic_ + " has no message (the index counts none)";
    return false;
  }
  return true;
}

const ConnectionSchema& BagRecording::schema(const BagConnection& c) {
  auto it = schemas_.find(c.id);
  if (it == schemas_.end()) it = schemas_.emplace(c.id, schema_of(c)).first;
  return it->second;
}

bool BagRecording::selected(const BagConnection& c) {
  if (!topic_.empty()) return c.topic == topic_;
  if (schema(c).points == PointMessageKind::none) return false;
  topic_ = c.topic;  // unindexed bag, no --topic: the first LiDAR connection met
  return true;
}

bool BagRecording::fail_at(const BagMessage& m, const std::string& what) {
  error_ = path_ + ": byte " + std::to_string(m.offset) + ": message " +
           std::to_string(messages_ + 1) + " on " + topic_ + ": " + what;
  return false;
}

void BagRecording::spread(std::vector<core::Point>& pts, std::int64_t from_ns, std::int64_t to_ns) {
  // In 128 bits: the span between two hostile stamps times the point count may leave int64.
  const __int128 span = std::max<std::int64_t>(core::saturated_difference(to_ns, from_ns), 0);
  const auto n = static_cast<__int128>(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    pts[i].t_ns = from_ns + static_cast<std::int64_t>(span * static_cast<__int128>(i) / n);
}

bool BagRecording::next(RecordedItem& item) {
  if (!error_.empty() || drained_) return false;
  BagMessage m;
  for (;;) {
    const BagReader::Next n = reader_.next(m);
    if (n != BagReader::Next::message) {
      if (n == BagReader::Next::error) error_ = reader_.error();
      if (holding_) {
        // The last message without per-point times: spread over the period before it.
        holding_ = false;
        spread(held_, held_base_ns_,
               core::saturated_sum(held_base_ns_,
                                   last_period_ns_ > 0 ? last_period_ns_ : kDefaultPeriodNs));
        item.kind = RecordedItem::Kind::points;
        item.record_ns = held_record_ns_;
        item.points = held_;
        points_out_ += held_.size();
        return true;
      }
      drained_ = true;
      if (error_.empty() && messages_ == 0)
        error_ = path_ + ": " +
                 (topic_.empty() ? std::string("no LiDAR topic (livox_ros_driver/CustomMsg or "
                                               "sensor_msgs/PointCloud2) in the bag")
                                 : "no message on topic " + topic_);
      return false;
    }
    const auto cit = reader_.connections().find(m.conn);
    if (cit == reader_.connections().end()) {
      fail_at(m, "connection " + std::to_string(m.conn) + " has no connection record before it");
      return false;
    }
    const BagConnection& c = cit->second;
    if (!selected(c)) {
      ++other_messages_;
      ++other_topics_[c.topic];
      continue;
    }
    const ConnectionSchema& s = schema(c);
    if (!s.parsed.error.empty())
      return fail_at(m,
                     "the message definition of " + c.type + " cannot be read: " + s.parsed.error);
    if (s.points == PointMessageKind::none)
      return fail_at(m, c.type +
                            " is not a point message this reader knows (a Livox custom "
                            "message with timebase and points[], or sensor_msgs/PointCloud2)");
    if (!s.layout_error.empty()) return fail_at(m, s.layout_error);
    points_.clear();
    DecodedPoints info;
    std::string why;
    const bool ok = s.points == PointMessageKind::livox_custom
                        ? read_custom_msg(s.parsed.schema, *s.custom, m.data, points_, info, why)
                        : read_point_cloud2(s.parsed.schema, m.data, points_, info, why);
    if (!ok) return fail_at(m, c.type + ": " + why);
    ++messages_;
    if (schema_note_.empty()) schema_note_ = describe_point_schema(c, s);
    if (time_note_.empty()) time_note_ = info.time_note;
    if (messages_ <= kOffsetMessages) {
      // A message is sent after its last point: that point's time is the closest to its receipt.
      std::int64_t last = info.base_ns;
      for (const core::Point& p : points_) last = std::max(last, p.t_ns);
      const std::int64_t d = core::saturated_difference(m.time_ns, last);
      receive_minus_sensor_ = std::min(receive_minus_sensor_.value_or(d), d);
    }
    if (info.per_point_time) {
      item.kind = RecordedItem::Kind::points;
      item.record_ns = m.time_ns;
      item.points = points_;
      points_out_ += points_.size();
      return true;
    }
    ++spread_messages_;
    if (!holding_) {
      holding_ = true;
      std::swap(held_, points_);
      held_base_ns_ = info.base_ns;
      held_record_ns_ = m.time_ns;
      continue;
    }
    // The held message's period ends where this one begins.
    last_period_ns_ = core::saturated_difference(info.base_ns, held_base_ns_);
    spread(held_, held_base_ns_, info.base_ns);
    std::swap(held_, points_);  // points_ now holds the one to hand out
    const std::int64_t out_record = held_record_ns_;
    held_base_ns_ = info.base_ns;
    held_record_ns_ = m.time_ns;
    item.kind = RecordedItem::Kind::points;
    item.record_ns = out_record;
    item.points = points_;
    points_out_ += points_.size();
    return true;
  }
}

std::string BagRecording::describe() const {
  std::ostringstream o;
  o << "bag       " << messages_ << " messages on " << (topic_.empty() ? "(none)" : topic_);
  if (!schema_note_.empty()) o << " (" << schema_note_ << ")";
  o << ", " << points_out_ << " points";
  if (other_messages_ > 0)
    o << "; " << other_messages_ << " messages on " << other_topics_.size() << " other topic"
      << (other_topics_.size() == 1 ? "" : "s");
  const auto& c = reader_.counters();
  o << "; chunks:";
  bool any = false;
  for (std::size_t i = 0; i < 3; ++i)
    if (c.chunks[i] > 0) {
      o << (any ? "," : "") << " " << c.chunks[i] << " "
        << to_string(static_cast<ChunkCompression>(i));
      any = true;
    }
  if (!any) o << " none";
  o << (reader_.indexed() ? "" : "; no index (read front to back)");
  if (c.unfinished_chunk) o << "; a chunk left open by the recorder";
  o << "\n";
  if (spread_messages_ > 0)
    o << "times     no per-point time (" << time_note_ << "): each message's points spread over "
      << "its period in their order (" << spread_messages_ << " messages)\n";
  else if (!time_note_.empty())
    o << "times     per point: " << time_note_ << "\n";
  return o.str();
}

}  // namespace uavtrack::recording
