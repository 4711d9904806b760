#include "pvr/io/vtk_xml_file.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string_view>

#include <zlib.h>

#include "pvr/io/base64.hpp"
#include "pvr/io/binary_data.hpp"

namespace pvr {

// Where an array's encoded bytes are: its header words, then its data or compressed blocks.
struct VtkXmlFile::Payload {
  std::vector<std::uint8_t> decoded;   // base64 text, decoded
  const std::uint8_t* data = nullptr;  // raw appended bytes in the file, or decoded.data()
  std::uint64_t size = 0;
  std::uint64_t file_offset = 0;  // for messages: where the encoded bytes start in the file
};

namespace {

enum class Number { Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float32, Float64 };

std::optional<Number> number_type(std::string_view name) {
  static const std::pair<const char*, Number> kNames[] = {
      {"Int8", Number::Int8},       {"UInt8", Number::UInt8},     {"Int16", Number::Int16}, {"UInt16", Number::UInt16},
      {"Int32", Number::Int32},     {"UInt32", Number::UInt32},   {"Int64", Number::Int64}, {"UInt64", Number::UInt64},
      {"Float32", Number::Float32}, {"Float64", Number::Float64}, {"Char", Number::Int8},   {"UChar", Number::UInt8}};
  for (const auto& [n, t] : kNames) {
    if (name == n) return t;
  }
  return std::nullopt;
}

std::size_t number_size(Number t) {
  switch (t) {
    case Number::Int8:
    case Number::UInt8: return 1;
    case Number::Int16:
    case Number::UInt16: return 2;
    case Number::Int32:
    case Number::UInt32:
    case Number::Float32: return 4;
    case Number::Int64:
    case Number::UInt64:
    case Number::Float64: return 8;
  }
  return 1;
}

template <class T>
T load(const std::uint8_t* p, bool swap) {
  std::uint8_t b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

std::uint64_t load_word(const std::uint8_t* p, int width, bool swap) {
  return width == 8 ? load<std::uint64_t>(p, swap) : load<std::uint32_t>(p, swap);
}

std::string_view trim_view(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// Stores a value read as double or integer into T, refusing what T cannot hold.
template <class T, class V>
bool store_value(V v, T& out) {
  if constexpr (std::is_floating_point_v<V>) {
    if (!std::isfinite(v)) return false;
  }
  if constexpr (std::is_same_v<T, float>) {
    if (std::abs(double(v)) > 3.0e38) return false;
    out = float(v);
  } else if constexpr (std::is_same_v<T, double>) {
    out = double(v);
  } else {
    if constexpr (std::is_floating_point_v<V>) {
      if (v != std::floor(v) || std::abs(v) > 9.0e18) return false;
    } else if constexpr (std::is_unsigned_v<V>) {
      if (std::uint64_t(v) > std::uint64_t(std::numeric_limits<std::int64_t>::max())) return false;
    }
    out = T(v);
  }
  return true;
}

template <class T, class V>
void convert_numbers(const std::uint8_t* src, std::uint64_t count, bool swap, std::vector<T>& out, const auto& fail) {
  for (std::uint64_t i = 0; i < count; ++i) {
    if (!store_value(load<V>(src + i * sizeof(V), swap), out[i])) fail(i);
  }
}

}  // namespace

std::string describe_element(pugi::xml_node node) {
  std::string s = std::string("<") + node.name();
  if (const auto name = node.attribute("Name")) s += std::string(" Name=\"") + name.value() + "\"";
  return s + ">";
}

InputError VtkXmlFile::error(pugi::xml_node at, const std::string& what) const {
  const std::ptrdiff_t offset = at ? at.offset_debug() : -1;
  const std::string where = at ? describe_element(at) + ": " : std::string();
  if (offset >= 0) return input_error_at_offset(path_, std::uint64_t(offset), where + what);
  return input_error(path_, where + what);
}

VtkXmlFile::VtkXmlFile(const std::string& path, const std::vector<std::string>& types)
    : path_(path), bytes_(read_file_bytes(path)) {
  // Raw appended data is not XML: parse the text up to the '_' that starts it, closed off.
  std::string_view text(reinterpret_cast<const char*>(bytes_.data()), bytes_.size());
  std::string xml;
  const std::size_t appended = text.find("<AppendedData");
  if (appended == std::string_view::npos) {
    xml.assign(text);
  } else {
    const std::size_t tag_end = text.find('>', appended);
    if (tag_end == std::string_view::npos)
      throw input_error_at_offset(path_, appended, "<AppendedData>: the file ends inside the tag");
    const bool empty = text[tag_end - 1] == '/';
    xml.assign(text.substr(0, tag_end + 1));
    if (!empty) {
      const std::size_t underscore = text.find_first_not_of(" \t\r\n", tag_end + 1);
      if (underscore == std::string_view::npos || text[underscore] != '_') {
        throw input_error_at_offset(path_, tag_end + 1, "<AppendedData>: expected '_' before the appended data");
      }
      appended_start_ = underscore + 1;
      const std::size_t close = text.rfind("</AppendedData");
      appended_end_ = close != std::string_view::npos && close > underscore ? close : bytes_.size();
      xml += "</AppendedData>";
    }
    xml += "</VTKFile>";
  }
  const pugi::xml_parse_result parsed =
      doc_.load_buffer(xml.data(), xml.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!parsed)
    throw input_error_at_offset(path_, std::uint64_t(parsed.offset),
                                std::string("not well-formed XML: ") + parsed.description());

  const pugi::xml_node root = doc_.child("VTKFile");
  if (!root) throw input_error(path_, "not a VTK XML file: expected a <VTKFile> root element");
  type_ = root.attribute("type").value();
  if (std::find(types.begin(), types.end(), type_) == types.end()) {
    std::string expected;
    for (const auto& t : types) expected += (expected.empty() ? "" : " or ") + t;
    throw error(root, "type \"" + type_ + "\" is not read here, expected " + expected);
  }
  const std::string order = root.attribute("byte_order").value();
  if (order == "BigEndian") {
    big_endian_ = true;
  } else if (!order.empty() && order != "LittleEndian") {
    throw error(root, "byte_order \"" + order + "\", expected LittleEndian or BigEndian");
  }
  const std::string header = root.attribute("header_type").value();
  if (header == "UInt64") {
    header_word_ = 8;
  } else if (!header.empty() && header != "UInt32") {
    throw error(root, "header_type \"" + header + "\", expected UInt32 or UInt64");
  }
  const std::string compressor = root.attribute("compressor").value();
  if (compressor == "vtkZLibDataCompressor") {
    zlib_ = true;
  } else if (!compressor.empty()) {
    throw error(
        root, "compressor \"" + compressor + "\" is not read: save with vtkZLibDataCompressor or without compression");
  }
  if (appended_start_) {
    const pugi::xml_node block = root.child("AppendedData");
    const std::string encoding = block.attribute("encoding").value();
    if (encoding == "base64") {
      appended_base64_ = true;
    } else if (encoding != "raw") {
      throw error(block, "encoding \"" + encoding + "\", expected raw or base64");
    }
  }
  dataset_ = root.child(type_.c_str());
  if (!dataset_) throw error(root, "no <" + type_ + "> element");
}

std::string VtkXmlFile::attribute(pugi::xml_node node, const char* name) const {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) throw error(node, std::string("no ") + name + " attribute");
  return a.value();
}

pugi::xml_node VtkXmlFile::child(pugi::xml_node node, const char* name) const {
  const pugi::xml_node c = node.child(name);
  if (!c) throw error(node, std::string("no <") + name + "> element inside");
  return c;
}

std::vector<double> VtkXmlFile::reals(pugi::xml_node node, const char* name, std::size_t n) const {
  const std::string text = attribute(node, name);
  std::vector<double> v;
  const char* p = text.data();
  const char* end = p + text.size();
  while (true) {
    while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (p >= end) break;
    double x = 0;
    const auto [next, ec] = std::from_chars(p, end, x);
    if (ec != std::errc() || !std::isfinite(x) || v.size() == n) {
      throw error(node, std::string(name) + "=\"" + text + "\": expected " + std::to_string(n) + " finite numbers");
    }
    v.push_back(x);
    p = next;
  }
  if (v.size() != n)
    throw error(node, std::string(name) + "=\"" + text + "\": expected " + std::to_string(n) + " numbers");
  return v;
}

std::vector<long long> VtkXmlFile::integers(pugi::xml_node node, const char* name, std::size_t n) const {
  std::vector<long long> out;
  for (const double x : reals(node, name, n)) {
    if (x != std::floor(x) || std::abs(x) > 1e15) {
      throw error(node, std::string(name) + "=\"" + attribute(node, name) + "\": expected integers");
    }
    out.push_back((long long)x);
  }
  return out;
}

int VtkXmlFile::components(pugi::xml_node array) const {
  if (!array.attribute("NumberOfComponents")) return 1;
  const auto c = integers(array, "NumberOfComponents", 1)[0];
  if (c < 1 || c > 64) throw error(array, "NumberOfComponents " + std::to_string(c) + ", expected 1 to 64");
  return int(c);
}

void VtkXmlFile::check_number_type(pugi::xml_node array) const {
  const std::string type = attribute(array, "type");
  if (!number_type(type)) {
    throw error(array, "type \"" + type + "\" is not read: expected Int8..Int64, UInt8..UInt64, Float32 or Float64");
  }
}

pugi::xml_node VtkXmlFile::scalar_array(pugi::xml_node point_data, const char* element,
                                        const std::string& wanted) const {
  const std::string active = point_data.attribute("Scalars").value();
  std::string names;
  pugi::xml_node chosen;
  for (pugi::xml_node a : point_data.children(element)) {
    const std::string name = a.attribute("Name").value();
    const int c = components(a);
    names += (names.empty() ? "" : ", ") + name + (c > 1 ? "(" + std::to_string(c) + ")" : "");
    const bool match = !wanted.empty()   ? name == wanted
                       : !active.empty() ? name == active
                                         : c == 1 && name != "vtkGhostType";
    if (match && !chosen) chosen = a;
  }
  if (!chosen) {
    const std::string what = !wanted.empty()   ? "no point-data array \"" + wanted + "\""
                             : !active.empty() ? "the active scalars \"" + active + "\" are not among the arrays"
                                               : std::string("no one-component point-data array to render");
    throw error(point_data, what + "; the arrays are: " + (names.empty() ? "none" : names));
  }
  if (components(chosen) != 1) {
    throw error(chosen, "has " + std::to_string(components(chosen)) +
                            " components: PVR renders one-component scalars (pick another with --array)");
  }
  check_number_type(chosen);
  return chosen;
}

VtkXmlFile::Payload VtkXmlFile::payload(pugi::xml_node array, std::uint64_t data_bytes) const {
  const std::string format = attribute(array, "format");
  Payload p;
  std::string_view text;
  std::uint64_t text_offset = 0;
  if (format == "binary") {
    text = array.child_value();
    p.file_offset = std::uint64_t(std::max<std::ptrdiff_t>(array.offset_debug(), 0));
  } else if (format == "appended") {
    if (!appended_start_) throw error(array, "format=\"appended\" but the file has no <AppendedData>");
    const auto offset = integers(array, "offset", 1)[0];
    if (offset < 0 || std::uint64_t(offset) >= appended_end_ - *appended_start_) {
      throw error(array, "offset " + std::to_string(offset) + " lies outside the appended data (" +
                             std::to_string(appended_end_ - *appended_start_) + " bytes)");
    }
    p.file_offset = *appended_start_ + std::uint64_t(offset);
    if (!appended_base64_) {
      p.data = bytes_.data() + p.file_offset;
      p.size = appended_end_ - p.file_offset;
      return p;
    }
    text =
        std::string_view(reinterpret_cast<const char*>(bytes_.data()) + p.file_offset, appended_end_ - p.file_offset);
    text_offset = p.file_offset;
  } else {
    throw error(array, "format \"" + format + "\", expected ascii, binary or appended");
  }
  // Base64: the header first (its words say how much follows), then exactly what it announces.
  const auto decode = [&](std::uint64_t most) {
    std::optional<Base64Failure> failure;
    auto out = decode_base64(text, std::size_t(std::min<std::uint64_t>(most, text.size())), failure);
    if (failure) {
      const std::string where = text_offset ? "at offset " + std::to_string(text_offset + failure->at)
                                            : "at character " + std::to_string(failure->at);
      throw error(array, "bad base64 " + where + " of the data");
    }
    return out;
  };
  std::uint64_t want = header_word_;
  if (zlib_) {
    auto head = decode(3 * std::uint64_t(header_word_));
    if (head.size() < 3 * std::size_t(header_word_))
      throw error(array, "truncated: the compression header is incomplete");
    const std::uint64_t blocks =
        load_word(head.data(), header_word_, big_endian_ != (std::endian::native == std::endian::big));
    if (blocks > text.size())
      throw error(array,
                  "the compression header claims " + std::to_string(blocks) + " blocks, more than the data could hold");
    want = (3 + blocks) * header_word_;
    head = decode(want);
    std::uint64_t compressed = 0;
    const bool swap = big_endian_ != (std::endian::native == std::endian::big);
    for (std::uint64_t b = 0; b < blocks && head.size() >= want; ++b)
      compressed += load_word(head.data() + (3 + b) * header_word_, header_word_, swap);
    want += compressed;
  } else {
    want += data_bytes;
  }
  if (want > text.size() / 4 * 3 + 3) {
    throw error(array, "truncated: " + std::to_string(want) + " bytes are expected but the base64 text holds at most " +
                           std::to_string(text.size() * 3 / 4));
  }
  p.decoded = decode(want);
  p.data = p.decoded.data();
  p.size = p.decoded.size();
  return p;
}

std::vector<std::uint8_t> VtkXmlFile::inflate_blocks(pugi::xml_node array, const Payload& p, std::uint64_t data_bytes,
                                                     std::uint64_t& header_bytes) const {
  const bool swap = big_endian_ != (std::endian::native == std::endian::big);
  const std::uint64_t w = std::uint64_t(header_word_);
  if (p.size < 3 * w) throw error(array, "truncated: the compression header is incomplete");
  const std::uint64_t blocks = load_word(p.data, header_word_, swap);
  const std::uint64_t block_size = load_word(p.data + w, header_word_, swap);
  const std::uint64_t last_size = load_word(p.data + 2 * w, header_word_, swap);
  if (blocks > (p.size - 3 * w) / w) {
    throw error(array, "truncated: the compression header lists " + std::to_string(blocks) +
                           " blocks, more than the file holds");
  }
  header_bytes = (3 + blocks) * w;
  const std::uint64_t last = blocks == 0 ? 0 : (last_size == 0 ? block_size : last_size);
  if (blocks > 0 && (last > block_size || block_size > (std::uint64_t(1) << 40))) {
    throw error(array, "compression header: block size " + std::to_string(block_size) + " and last block " +
                           std::to_string(last_size) + " are inconsistent");
  }
  const unsigned __int128 stated = blocks == 0 ? 0 : (unsigned __int128)(blocks - 1) * block_size + last;
  if (stated != data_bytes) {
    const std::string said =
        stated > std::numeric_limits<std::uint64_t>::max() ? "more than 2^64" : std::to_string(std::uint64_t(stated));
    throw error(array,
                "the compression header states " + said + " bytes, but the array needs " + std::to_string(data_bytes));
  }
  std::uint64_t compressed_total = 0;
  std::vector<std::uint64_t> compressed(blocks);
  for (std::uint64_t b = 0; b < blocks; ++b) {
    compressed[b] = load_word(p.data + (3 + b) * w, header_word_, swap);
    compressed_total += compressed[b];
    if (compressed[b] > p.size || compressed_total > p.size - header_bytes) {
      throw error(array, "truncated: compressed block " + std::to_string(b) + " ends past the end of the data");
    }
  }
  // zlib cannot inflate more than about 1032:1: refuse a header that claims more before allocating.
  if (data_bytes > compressed_total * 1100 + 64 * blocks) {
    throw error(array, "the compressed blocks (" + std::to_string(compressed_total) +
                           " bytes) cannot inflate to the stated " + std::to_string(data_bytes) + " bytes");
  }
  std::vector<std::uint8_t> out(data_bytes);
  // The blocks are independent: inflated in parallel, each at its own offsets.
  std::vector<std::uint64_t> in_at(blocks);
  for (std::uint64_t b = 0, at = header_bytes; b < blocks; ++b) in_at[b] = at, at += compressed[b];
  struct Failure {
    std::uint64_t block = 0, got = 0;
    int rc = Z_OK;
  };
  std::optional<Failure> failure;
#pragma omp parallel for schedule(dynamic, 4)
  for (std::int64_t i = 0; i < std::int64_t(blocks); ++i) {
    const std::uint64_t b = std::uint64_t(i), expect = b + 1 == blocks ? last : block_size;
    uLongf got = uLongf(expect);
    const int rc = uncompress(out.data() + b * block_size, &got, p.data + in_at[b], uLong(compressed[b]));
    if (rc != Z_OK || got != expect) {
#pragma omp critical(pvr_inflate_failure)
      if (!failure || b < failure->block) failure = Failure{b, got, rc};
    }
  }
  if (failure) {
    const std::uint64_t b = failure->block, expect = b + 1 == blocks ? last : block_size;
    throw input_error_at_offset(
        path_, p.file_offset,
        describe_element(array) + ": compressed block " + std::to_string(b) + " does not inflate to its stated " +
            std::to_string(expect) + " bytes (" +
            (failure->rc == Z_OK ? std::to_string(failure->got) + " bytes" : std::string(zError(failure->rc))) + ")");
  }
  return out;
}

template <class T>
void VtkXmlFile::read_array(pugi::xml_node array, std::uint64_t values, std::vector<T>& out) const {
  const std::string type_name = attribute(array, "type");
  const auto type = number_type(type_name);
  if (!type)
    throw error(array,
                "type \"" + type_name + "\" is not read: expected Int8..Int64, UInt8..UInt64, Float32 or Float64");
  const std::uint64_t size = number_size(*type);
  if (values > (std::uint64_t(1) << 56) / size)
    throw error(array, std::to_string(values) + " values are more than can be held");
  const std::uint64_t data_bytes = values * size;
  const std::string format = attribute(array, "format");
  const std::string what = std::to_string(values) + " " + type_name + " values";

  if (format == "ascii") {
    const std::string_view text = trim_view(array.child_value());
    // Each number takes at least one character and a separator: check before allocating.
    if (values > (text.size() + 1) / 2)
      throw error(array, "truncated: expected " + what + ", the text is too short to hold them");
    out.resize(values);
    const char* p = text.data();
    const char* end = p + text.size();
    for (std::uint64_t i = 0; i < values; ++i) {
      while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
      if (p >= end) throw error(array, "truncated: expected " + what + ", found " + std::to_string(i));
      double v = 0;
      const auto [next, ec] = std::from_chars(p, end, v);
      if (ec != std::errc() || (next < end && !std::isspace(static_cast<unsigned char>(*next)))) {
        const char* stop = p;
        while (stop < end && stop - p < 20 && !std::isspace(static_cast<unsigned char>(*stop))) ++stop;
        throw error(array, "value " + std::to_string(i) + " is not a number: '" + std::string(p, stop) + "'");
      }
      if (*type == Number::Float32 && std::abs(v) <= 3.4e38) v = double(float(v));  // as a binary Float32 would hold it
      if (!store_value(v, out[i]))
        throw error(array,
                    "value " + std::to_string(i) + " (" + std::string(p, next) + ") is not finite or out of range");
      p = next;
    }
    while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (p < end) throw error(array, "more than the expected " + what);
    return;
  }

  const Payload p = payload(array, data_bytes);
  std::vector<std::uint8_t> inflated;
  const std::uint8_t* data = nullptr;
  std::uint64_t data_offset = p.file_offset;
  if (zlib_) {
    std::uint64_t header_bytes = 0;
    inflated = inflate_blocks(array, p, data_bytes, header_bytes);
    data = inflated.data();
  } else {
    if (p.size < std::uint64_t(header_word_)) throw error(array, "truncated: the array's byte count is missing");
    const bool swap = big_endian_ != (std::endian::native == std::endian::big);
    const std::uint64_t stated = load_word(p.data, header_word_, swap);
    if (stated != data_bytes) {
      throw error(array, "the array states " + std::to_string(stated) + " bytes, but " + what + " need " +
                             std::to_string(data_bytes));
    }
    if (p.size - std::uint64_t(header_word_) < data_bytes) {
      throw input_error_at_offset(path_, p.file_offset,
                                  describe_element(array) + ": truncated: expected " + std::to_string(data_bytes) +
                                      " bytes of data, found " + std::to_string(p.size - header_word_));
    }
    data = p.data + header_word_;
    if (!p.decoded.empty()) data_offset = p.file_offset;  // base64: offsets in the decoded bytes mean little
    else data_offset = p.file_offset + header_word_;
  }
  out.resize(values);
  const bool swap = big_endian_ != (std::endian::native == std::endian::big);
  const auto fail = [&](std::uint64_t i) {
    throw input_error_at_offset(path_, data_offset,
                                describe_element(array) + ": value " + std::to_string(i) +
                                    " is not finite or does not fit the type it is read as");
  };
  switch (*type) {
    case Number::Int8: convert_numbers<T, std::int8_t>(data, values, swap, out, fail); break;
    case Number::UInt8: convert_numbers<T, std::uint8_t>(data, values, swap, out, fail); break;
    case Number::Int16: convert_numbers<T, std::int16_t>(data, values, swap, out, fail); break;
    case Number::UInt16: convert_numbers<T, std::uint16_t>(data, values, swap, out, fail); break;
    case Number::Int32: convert_numbers<T, std::int32_t>(data, values, swap, out, fail); break;
    case Number::UInt32: convert_numbers<T, std::uint32_t>(data, values, swap, out, fail); break;
    case Number::Int64: convert_numbers<T, std::int64_t>(data, values, swap, out, fail); break;
    case Number::UInt64: convert_numbers<T, std::uint64_t>(data, values, swap, out, fail); break;
    case Number::Float32: convert_numbers<T, float>(data, values, swap, out, fail); break;
    case Number::Float64: convert_numbers<T, double>(data, values, swap, out, fail); break;
  }
}

template void VtkXmlFile::read_array<float>(pugi::xml_node, std::uint64_t, std::vector<float>&) const;
template void VtkXmlFile::read_array<double>(pugi::xml_node, std::uint64_t, std::vector<double>&) const;
template void VtkXmlFile::read_array<std::int64_t>(pugi::xml_node, std::uint64_t, std::vector<std::int64_t>&) const;

}  // namespace pvr
