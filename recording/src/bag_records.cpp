#include "uavtrack/recording/bag_records.hpp"

#include "uavtrack/driver/byte_io.hpp"

namespace uavtrack::recording {

using driver::load_le;

std::optional<std::span<const std::uint8_t>> BagFields::find(std::string_view name) const {
  for (const auto& [k, v] : fields)
    if (k == name) return v;
  return std::nullopt;
}

std::optional<std::uint8_t> BagFields::u8(std::string_view name) const {
  const auto v = find(name);
  if (!v || v->size() != 1) return std::nullopt;
  return (*v)[0];
}

std::optional<std::uint32_t> BagFields::u32(std::string_view name) const {
  const auto v = find(name);
  if (!v || v->size() != 4) return std::nullopt;
  return load_le<std::uint32_t>(v->data());
}

std::optional<std::uint64_t> BagFields::u64(std::string_view name) const {
  const auto v = find(name);
  if (!v || v->size() != 8) return std::nullopt;
  return load_le<std::uint64_t>(v->data());
}

std::optional<std::int64_t> BagFields::time_ns(std::string_view name) const {
  const auto v = find(name);
  if (!v || v->size() != 8) return std::nullopt;
  return std::int64_t{load_le<std::uint32_t>(v->data())} * 1'000'000'000 +
         load_le<std::uint32_t>(v->data() + 4);
}

std::optional<std::string> BagFields::str(std::string_view name) const {
  const auto v = find(name);
  if (!v) return std::nullopt;
  return std::string(reinterpret_cast<const char*>(v->data()), v->size());
}

bool parse_bag_fields(std::span<const std::uint8_t> bytes, BagFields& out, std::string& error) {
  out.fields.clear();
  std::size_t at = 0;
  while (at < bytes.size()) {
    if (bytes.size() - at < 4) {
      error = "a header field's length runs past the header (at byte " + std::to_string(at) + ")";
      return false;
    }
    const std::uint32_t n = load_le<std::uint32_t>(bytes.data() + at);
    at += 4;
    if (n > bytes.size() - at) {
      error = "a header field of " + std::to_string(n) + " bytes runs past the header";
      return false;
    }
    const auto field = bytes.subspan(at, n);
    std::size_t eq = 0;
    while (eq < field.size() && field[eq] != '=') ++eq;
    if (eq == field.size()) {
      error = "a header field without '='";
      return false;
    }
    out.fields.emplace_back(std::string_view(reinterpret_cast<const char*>(field.data()), eq),
                            field.subspan(eq + 1));
    at += n;
  }
  return true;
}

RecordStep next_record(std::span<const std::uint8_t> buffer, std::size_t& pos, BagRecordView& r,
                       std::string& error) {
  if (pos >= buffer.size()) return RecordStep::end;
  const std::size_t left = buffer.size() - pos;
  r.offset = pos;
  if (left < 4) return RecordStep::cut;
  const std::uint32_t header_len = load_le<std::uint32_t>(buffer.data() + pos);
  if (header_len > left - 4) return RecordStep::cut;
  if (left - 4 - header_len < 4) return RecordStep::cut;
  const std::uint32_t data_len = load_le<std::uint32_t>(buffer.data() + pos + 4 + header_len);
  if (data_len > left - 8 - header_len) return RecordStep::cut;
  if (!parse_bag_fields(buffer.subspan(pos + 4, header_len), r.header, error))
    return RecordStep::bad;
  r.data = buffer.subspan(pos + 8 + header_len, data_len);
  pos += 8 + std::size_t{header_len} + data_len;
  return RecordStep::record;
}

namespace {
void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
}  // namespace

void append_record(std::vector<std::uint8_t>& out,
                   const std::vector<std::pair<std::string, std::vector<std::uint8_t>>>& fields,
                   std::span<const std::uint8_t> data) {
  std::size_t header_len = 0;
  for (const auto& [k, v] : fields) header_len += 4 + k.size() + 1 + v.size();
  put_u32(out, static_cast<std::uint32_t>(header_len));
  for (const auto& [k, v] : fields) {
    put_u32(out, static_cast<std::uint32_t>(k.size() + 1 + v.size()));
    out.insert(out.end(), k.begin(), k.end());
    out.push_back('=');
    out.insert(out.end(), v.begin(), v.end());
  }
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  out.insert(out.end(), data.begin(), data.end());
}

std::vector<std::uint8_t> field_u8(std::uint8_t v) { return {v}; }

std::vector<std::uint8_t> field_u32(std::uint32_t v) {
  std::vector<std::uint8_t> out;
  put_u32(out, v);
  return out;
}

std::vector<std::uint8_t> field_u64(std::uint64_t v) {
  std::vector<std::uint8_t> out;
  put_u32(out, static_cast<std::uint32_t>(v));
  put_u32(out, static_cast<std::uint32_t>(v >> 32));
  return out;
}

std::vector<std::uint8_t> field_time(std::int64_t ns) {
  std::vector<std::uint8_t> out;
  put_u32(out, static_cast<std::uint32_t>(ns / 1'000'000'000));
  put_u32(out, static_cast<std::uint32_t>(ns % 1'000'000'000));
  return out;
}

std::vector<std::uint8_t> field_str(std::string_view s) { return {s.begin(), s.end()}; }

}  // namespace uavtrack::recording
