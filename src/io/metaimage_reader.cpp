// MetaImage (ITK): "Key = Value" lines; ElementDataFile is the last one and
// names a raw file, or LOCAL when the payload follows the header (.mha).
#include "pvr/core/error.hpp"
#include "pvr/io/binary_data.hpp"
#include "pvr/io/header_lines.hpp"
#include "pvr/io/scalar_type_names.hpp"
#include "pvr/io/volume_readers.hpp"

namespace pvr {
namespace {

bool parse_bool(const HeaderLines& header, const std::string& value) {
  const std::string v = to_lower(value);
  if (v == "true" || v == "1") return true;
  if (v == "false" || v == "0") return false;
  throw header.error("expected True or False, found '" + value + "'");
}

}  // namespace

Volume read_metaimage(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(path);
  HeaderLines header(bytes, path);
  std::optional<ScalarType> type;
  std::optional<glm::ivec3> dims;
  glm::dvec3 spacing{1.0};
  ByteOrder order = ByteOrder::Little;
  std::string data_file;
  long long header_size = 0;
  std::string line;
  bool saw_any_key = false;
  while (header.next(line)) {
    if (trim(line).empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      throw header.error(saw_any_key ? "expected 'Key = Value', found '" + line + "'"
                                     : "not a MetaImage header: expected 'Key = Value' lines");
    }
    saw_any_key = true;
    const std::string key = trim(line.substr(0, eq));
    const std::string value = trim(line.substr(eq + 1));
    const auto f = HeaderLines::fields(value);
    if (key == "ObjectType") {
      if (value != "Image") throw header.error("ObjectType '" + value + "' is not supported, expected Image");
    } else if (key == "NDims") {
      if (header.to_integer(value, "NDims") != 3)
        throw header.error("NDims " + value + " is not supported, expected 3");
    } else if (key == "DimSize") {
      if (f.size() != 3) throw header.error("expected 3 values for DimSize, found " + std::to_string(f.size()));
      dims = header.to_dims(f, 0, "DimSize");
    } else if (key == "ElementSpacing" || (key == "ElementSize" && spacing == glm::dvec3(1.0))) {
      if (f.size() != 3) throw header.error("expected 3 values for " + key);
      spacing = header.to_spacing(f, 0, key);
    } else if (key == "ElementType") {
      type = metaimage_scalar_type(value);
      if (!type)
        throw header.error("unknown ElementType '" + value +
                           "', expected MET_UCHAR, MET_SHORT, MET_USHORT, MET_FLOAT, ...");
    } else if (key == "ElementByteOrderMSB" || key == "BinaryDataByteOrderMSB") {
      order = parse_bool(header, value) ? ByteOrder::Big : ByteOrder::Little;
    } else if (key == "CompressedData") {
      if (parse_bool(header, value)) throw header.error("compressed MetaImage data is not supported");
    } else if (key == "ElementNumberOfChannels") {
      if (header.to_integer(value, key) != 1) throw header.error("only single-channel images are supported");
    } else if (key == "HeaderSize") {
      header_size = header.to_integer(value, "HeaderSize");
      if (header_size < -1) throw header.error("HeaderSize must be -1 or non-negative");
    } else if (key == "ElementDataFile") {
      data_file = value;
      break;  // by definition the last header line
    }
  }
  if (data_file.empty()) throw input_error(path, "header has no ElementDataFile line");
  if (!dims) throw input_error(path, "header has no DimSize line");
  if (!type) throw input_error(path, "header has no ElementType line");

  Volume volume;
  set_volume_dims(volume, *dims, path);
  volume.spacing = spacing;
  if (data_file == "LIST" || data_file.find('%') != std::string::npos) {
    throw input_error(path, "ElementDataFile '" + data_file + "': multi-file data is not supported");
  }
  const bool local = data_file == "LOCAL";
  const std::string data_path = local ? path : join_path(directory_of(path), data_file);
  const std::vector<std::uint8_t> detached =
      local ? std::vector<std::uint8_t>{} : read_detached_data(path, "ElementDataFile", data_file, data_path);
  const std::vector<std::uint8_t>& data = local ? bytes : detached;
  const std::uint64_t offset = payload_offset(data, local ? header.offset() : 0, header_size,
                                              std::uint64_t(volume.voxel_count()) * scalar_size(*type), data_path);
  decode_voxels(data, offset, *type, order, volume, data_path, /*exact_size=*/true);
  volume.description = path;
  return volume;
}

}  // namespace pvr
